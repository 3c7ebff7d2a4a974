"""``validate``: check level files and print every problem, one per line."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def add_parser(sub) -> None:
    p = sub.add_parser(
        "validate",
        help="check level files; print each problem with file, line and field",
        description="Check each level file against the schema (docs/levels.md) and print "
        "every problem as FILE: FIELD: what was expected (line N). Also builds each valid level "
        "once, to catch problems between objects, draws it (no window) to check every "
        "texture and mesh the game's code asks for, checks that level.next names a level "
        "file in the same folder, and warns (exit code unchanged) where a path asks an "
        "object for more than its top speed. Exit 2 if any file is invalid, else 0.",
    )
    p.add_argument("paths", nargs="+", metavar="LEVEL",
                   help="level files (TOML) or level names")
    p.add_argument("-q", "--quiet", action="store_true", help="print only the problems")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from game.core.advice import level_warnings
    from game.core.drawcheck import draw_issues
    from game.core.errors import UserError, escape_controls
    from game.core.level import check_file

    bad = 0
    for path in args.paths:
        level, issues = check_file(path)  # every asset decoded, as every command does
        if level is not None:
            try:
                issues = draw_issues(level, level.build())
            except UserError as exc:
                issues = [str(exc)]
            chained = next_issue(level)
            if chained is not None:
                issues = [*issues, chained]
        for issue in issues:
            print(f"error: {issue}", file=sys.stderr)
        if level is not None and not issues:  # valid: what it would do that it may not mean
            for warning in level_warnings(level):
                print(f"warning: {escape_controls(str(warning))}", file=sys.stderr)
        if issues:
            bad += 1
        elif not args.quiet:
            print(escape_controls(f"{path}: ok"))
    return 2 if bad else 0


def next_issue(level):
    """The problem with ``level.next`` (an Issue), or None when it names a level file.

    ``play`` opens ``<next>.toml`` from the level's own folder after a win (N), so that
    file must exist; the message names the line of the key and the levels there are.
    """
    from game.core.level import Issue
    from game.core.levelmsg import key_lines, line_of, suggest

    name = level.header.next
    if name is None:
        return None
    folder = Path(level.path).parent
    if (folder / f"{name}.toml").is_file():
        return None
    try:
        line = line_of(key_lines(Path(level.path).read_text(encoding="utf-8-sig")),
                       ("level", "next"))
    except (OSError, UnicodeDecodeError):
        line = None
    others = sorted(p.stem for p in folder.glob("*.toml") if p.name != Path(level.path).name)
    return Issue(str(level.path), line, "level.next",
                 f"no level {name!r} in this folder (looked for {name}.toml)"
                 f"{suggest(name, others)}")
