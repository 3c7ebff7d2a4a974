"""``simulate``: run a level headlessly and print a JSON summary."""

from __future__ import annotations

import argparse
import json


def add_parser(sub) -> None:
    p = sub.add_parser(
        "simulate",
        help="run a level headlessly and print a JSON summary",
        description="Run LEVEL for N ticks without a window or GL, then print one JSON object "
        "with level, seed, ticks, sim_time, objects, events, outcome and state_hash.",
    )
    p.add_argument("level", help="level file (TOML) or shipped level name (space/level1)")
    p.add_argument("--ticks", type=int, required=True, help="simulation steps to run")
    p.add_argument("--seed", type=int, default=None,
                   help="random seed (default: the input file's, else the level's)")
    p.add_argument("--inputs", default=None, help="input file (JSON lines) to replay")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from game.core.errors import UserError
    from game.sim import MAX_TICKS, simulate

    if not 0 <= args.ticks <= MAX_TICKS:
        raise UserError(f"--ticks: expected 0 to {MAX_TICKS}, got {args.ticks}")
    if args.seed is not None and not 0 <= args.seed < 2**63:
        raise UserError(f"--seed: expected 0 to 2^63-1, got {args.seed}")
    print(json.dumps(simulate(args.level, args.ticks, args.seed, args.inputs), sort_keys=False))
    return 0
