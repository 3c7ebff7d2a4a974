"""``simulate``: run a level headlessly and print a JSON summary."""

from __future__ import annotations

import argparse

from game.commands import integer


def add_parser(sub) -> None:
    p = sub.add_parser(
        "simulate",
        help="run a level headlessly and print a JSON summary",
        description="Run LEVEL for N ticks without a window or GL, then print one JSON object "
        "with level, seed, ticks, sim_time, objects, events, outcome and state_hash. "
        "`play LEVEL --replay FILE --exit-at-end` prints the same line as "
        "`simulate LEVEL --inputs FILE`.",
    )
    p.add_argument("level", metavar="LEVEL",
                   help="level file (TOML) or level name (space/level1)")
    p.add_argument("--ticks", type=integer, default=None, metavar="N",
                   help="simulation steps to run (required without --inputs; default with it: "
                   "the recording's length)")
    p.add_argument("--seed", type=integer, default=None, metavar="SEED",
                   help="random seed (default: the input file's, else the level's)")
    p.add_argument("--inputs", default=None, metavar="FILE",
                   help="input file (JSON lines) to replay")
    p.add_argument("--bot", default=None, metavar="NAME",
                   help="let a bot of the level's game play (idle, random, or the game's own "
                   "such as pilot), seeded with the run's seed")
    p.add_argument("--record", default=None, metavar="FILE",
                   help="with --bot: save what the bot pressed as an input file "
                   "(play --replay FILE shows it)")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from game.core.errors import UserError
    from game.core.files import check_writable
    from game.sim import MAX_TICKS, simulate, summary_line

    if args.ticks is None and not args.inputs:
        raise UserError("--ticks: required without --inputs (with it, the default is the "
                        "recording's length)")
    if args.ticks is not None and not 0 <= args.ticks <= MAX_TICKS:
        raise UserError(f"--ticks: expected 0 to {MAX_TICKS}, got {args.ticks}")
    if args.seed is not None and not 0 <= args.seed < 2**63:
        raise UserError(f"--seed: expected 0 to 2^63-1, got {args.seed}")
    if args.bot is not None and args.inputs is not None:
        raise UserError("--bot and --inputs: give one of them (a bot plays instead of a file)")
    if args.record is not None and args.bot is None:
        raise UserError("--record: needs --bot (play --record records a player)")
    if args.record is not None:
        check_writable(args.record, "--record")
    result = simulate(args.level, args.ticks, args.seed, args.inputs, args.bot, args.record)
    print(summary_line(result))
    return 0
