"""The command line: ``retro3d [COMMAND] ...`` (or ``python -m game``); no command means ``play``.

Every mistake on the command line is one ``error: ...`` line on stderr and exit code 2,
as a bad level file is: argparse's own complaints included (:class:`Parser`), a
mistyped command gets "did you mean", and usage lines and hints name the command the
user ran (:func:`game.core.errors.program`).
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys

HELP = ("-h", "--help")
TOP_OPTIONS = (*HELP, "--version")  # options of the command line itself, not of play

# The explicit list of subcommand modules under game.commands, in help order.
COMMANDS = ["simulate", "play", "render", "bench", "assets", "inspect"]
COMMANDS += ["sweep"]  # bots over seeds, at scale
COMMANDS += ["levels", "validate", "new_level", "docs", "edit"]  # levels and the editor
COMMANDS += ["games"]  # the installed games (plugins)


class DefaultsFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """argparse's defaults formatter, silent where a default says nothing (None, False)
    or the help already says what it is."""

    def _get_help_string(self, action):
        text = action.help or ""
        if "default" in text or any(action.default is v for v in (None, False, argparse.SUPPRESS)):
            return text
        return super()._get_help_string(action)


class Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are a UserError (one line, exit 2) ending in a hint
    to ``--help``, whose unknown choices get "did you mean", and whose help shows defaults."""

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("formatter_class", DefaultsFormatter)
        super().__init__(*args, **kwargs)

    def error(self, message: str):
        from game.core.errors import UserError

        raise UserError(f"{message.removeprefix('argument ')}; try: {self.prog} --help")

    def _check_value(self, action, value):
        if action.choices is None or value in action.choices:
            return
        from game.core.levelmsg import suggest

        if isinstance(action, argparse._SubParsersAction):
            raise argparse.ArgumentError(None, f"unknown command {value!r}"
                                               f"{suggest(value, action.choices)}")
        raise argparse.ArgumentError(action, f"unknown value {value!r}"
                                             f"{suggest(value, action.choices)}")


def build_parser() -> argparse.ArgumentParser:
    from game import __version__
    from game.core.errors import program
    from game.core.paths import DISTRIBUTION

    prog = program()
    parser = Parser(
        prog=prog,
        description="retro3d: a retro 3D game framework and its two games.",
        epilog=f"No COMMAND means play: `{prog}` opens the title screen, `{prog} LEVEL` "
        f"plays a level (a file, or a name `{prog} levels` lists).",
    )
    parser.add_argument("--version", action="version", version=f"{DISTRIBUTION} {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMANDS:
        importlib.import_module(f"game.commands.{name}").add_parser(sub)
    parser.commands = sub.choices  # name -> its parser, for the default command's test
    return parser


def means_play(argv: list[str], commands) -> bool:
    """Whether a command line without a command is ``play``'s: nothing, play's options,
    or a LEVEL first (``x.toml``, ``space/level2``, an existing file). Any other first
    word is a command, mistyped if it is not one."""
    if not argv:
        return True
    first = argv[0]
    if first in commands:
        return False
    if first.startswith("-"):
        return first not in TOP_OPTIONS
    return first.endswith(".toml") or "/" in first or "\\" in first or os.path.exists(first)


def console() -> None:
    """The program (``retro3d``, ``python -m game``): :func:`main`, then the exit.

    The exit skips the interpreter's last garbage collection over every object, which
    frees nothing a dying process needs (files are closed and saved by then) and took
    0.7 of the 1.0 s between a window's last frame and the process's end (measured on
    this 2-core machine under load): a SIGTERM must end ``play`` within a second.
    """
    import gc

    code = main()
    gc.freeze()  # everything alive now is left to the exit, not traced once more
    sys.exit(code)


def main(argv: list[str] | None = None) -> int:
    """Parse, dispatch, and turn a UserError into one line on stderr and exit 2."""
    from game.core.errors import UserError

    argv = sys.argv[1:] if argv is None else list(argv)
    try:
        parser = build_parser()
        if "play" in COMMANDS and means_play(argv, parser.commands):
            argv = ["play", *argv]
        try:
            args = parser.parse_args(argv)
        except SystemExit as exc:  # --help and --version print, then exit 0
            return int(exc.code or 0)
        if not getattr(args, "run", None):
            parser.print_help()
            return 2
        return int(args.run(args) or 0)
    except UserError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:  # `... | head` closed the pipe: stop quietly, as Unix tools do
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # no error at exit
        return 141
