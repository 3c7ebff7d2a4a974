"""``validate``: check level files and print every problem, one per line."""

from __future__ import annotations

import argparse
import sys


def add_parser(sub) -> None:
    p = sub.add_parser(
        "validate",
        help="check level files; print each problem with file, line and field",
        description="Check each level file against the schema (docs/levels.md) and print "
        "every problem as FILE: FIELD: what was expected (line N). Also builds each valid level "
        "once, to catch problems between objects. Exit 2 if any file is invalid, else 0.",
    )
    p.add_argument("paths", nargs="+", metavar="PATH",
                   help="level files (TOML) or shipped level names")
    p.add_argument("-q", "--quiet", action="store_true", help="print only the problems")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from game.core.errors import UserError
    from game.core.level import check_file

    bad = 0
    for path in args.paths:
        level, issues = check_file(path)
        if level is not None:
            try:
                level.build()
            except UserError as exc:
                issues = [str(exc)]
        for issue in issues:
            print(f"error: {issue}", file=sys.stderr)
        if issues:
            bad += 1
        elif not args.quiet:
            print(f"{path}: ok")
    return 2 if bad else 0
