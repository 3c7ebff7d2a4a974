"""``play``: the interactive game in a window (the default command).

With no LEVEL the title screen opens (game and level select, options, quit); with
one the level starts at once. ``--replay FILE`` watches a recording instead. The
loop, the menus, the options, the best scores and the replay live in ``game.ui``.
"""

from __future__ import annotations

import argparse

from game.commands import integer


def __getattr__(name: str):
    """``Player`` stays importable from here for a release (plugins' play tests used it),
    with a DeprecationWarning: ``game.api.tools.HeadlessPlay`` is the public play loop."""
    if name == "Player":
        import warnings

        from game.ui.player import Player

        warnings.warn("game.commands.play.Player is internal and deprecated; use "
                      "game.api.tools.HeadlessPlay", DeprecationWarning, stacklevel=2)
        return Player
    raise AttributeError(name)


def add_parser(sub) -> None:
    p = sub.add_parser(
        "play",
        help="play a level in a window (the default command)",
        description="Open a window: the title screen, or LEVEL at once. Esc, P or a "
        "gamepad's Start pauses; F3 shows FPS, F11 or Alt+Enter toggles fullscreen, F12 "
        "saves a screenshot, F5 reloads a level whose file changed.",
    )
    p.add_argument("level", nargs="?", default=None, metavar="LEVEL",
                   help="level file (TOML) or level name (space/level1); "
                   "none: the title screen")
    p.add_argument("--seed", type=integer, default=None, metavar="SEED",
                   help="random seed (default: the level's)")
    p.add_argument("--record", default=None, metavar="FILE",
                   help="save the inputs to this file on exit")
    p.add_argument("--replay", default=None, metavar="FILE",
                   help="watch a recording (input file): of the level it names, or of "
                   "LEVEL (a warning if they differ); Space pauses, [ and ] change the "
                   "speed, Esc quits")
    p.add_argument("--exit-at-end", action="store_true",
                   help="with --replay: quit at the recording's end and print the JSON "
                   "summary that simulate --inputs prints")
    p.add_argument("--dev", action="store_true",
                   help="F5 reloads the level even when no file changed")
    p.add_argument("--playtest", action="store_true",
                   help="a play-test (the editor's F5): runs go into no best scores")
    p.add_argument("--size", default="960x540", metavar="WxH", help="window size in pixels")
    p.add_argument("--fullscreen", action="store_true", help="use the whole screen")
    p.set_defaults(run=run)


def replay_script(args: argparse.Namespace):
    """The recording of ``--replay``, read once (a bad file: one line, no window); LEVEL
    defaults to the level its header names, and a LEVEL that differs warns in one line."""
    from game.core.errors import UserError, program, warn
    from game.core.inputs import InputScript, level_mismatch
    from game.core.paths import level_path

    script = InputScript.load(args.replay)
    if not args.level:
        if script.level is None:
            raise UserError(f"--replay {args.replay}: the recording does not name its level "
                            "(it is older than recordings that do); name the LEVEL it was "
                            f"made on ({program()} play LEVEL --replay FILE)")
        args.level = script.level
    else:
        mismatch = level_mismatch(script, args.level, level_path(args.level),
                                  f"--replay {args.replay}")
        if mismatch:
            warn(mismatch)
    return script


def run(args: argparse.Namespace) -> int:
    from game.core.errors import UserError
    from game.core.files import check_writable
    from game.core.level import load_level
    from game.render.context import parse_size
    from game.ui.player import Player
    from game.ui.signals import StopSignals

    if args.seed is not None and not 0 <= args.seed < 2**63:
        raise UserError(f"--seed: expected 0 to 2^63-1, got {args.seed}")
    if args.exit_at_end and not args.replay:
        raise UserError("--exit-at-end: only with --replay FILE")
    if args.replay and args.record:
        raise UserError("--record: not with --replay (the recording exists already)")
    if args.record:  # refused before playing, not after: the session would be lost
        check_writable(args.record, "--record")
    replay = None
    if args.replay:
        replay = replay_script(args)
    size = parse_size(args.size)
    if args.level is not None:
        load_level(args.level)  # a mistyped name or a bad file: one line, before a window opens
    with StopSignals() as stop:  # from before the window opens: SDL then leaves them to us
        player = Player(args.level, args.seed, args.record, size, args.fullscreen,
                        replay=replay, exit_at_end=args.exit_at_end, dev=args.dev,
                        playtest=args.playtest)
        return player.run(stop=stop)
