"""``games``: list the installed games, the package each comes from, and their kinds."""

from __future__ import annotations

import argparse
import inspect


def add_parser(sub) -> None:
    p = sub.add_parser(
        "games",
        help="list the installed games, their packages and object kinds",
        description="List every game registered through the entry-point group "
        "retro3d.games: its name (what [level] game names), the package it comes from, "
        "and each object kind with a one-line description. A broken plugin is listed "
        "with its problems; it stops only the levels that need it. A plugin whose game "
        "name another package registers already is listed as refused.",
    )
    p.set_defaults(run=run)


def summary(doc: str | None) -> str:
    """The first paragraph of a docstring on one line ("" without one)."""
    return " ".join(inspect.cleandoc(doc or "").split("\n\n")[0].split())


def run(args: argparse.Namespace) -> int:
    import sys

    from game.core.registry import GROUP, entries, refused

    found = entries()
    if not found:
        print(f"no games installed (the entry-point group {GROUP} is empty)", file=sys.stderr)
        return 0
    for name, entry in found.items():
        print(f"{name}  ({entry.dist}, {entry.value})")
        if entry.problem:
            if len(entry.problems) > 1:  # every problem, one a line
                print(f"  broken: {len(entry.problems)} problems")
                for problem in entry.problems:
                    print(f"    {problem}")
            else:
                print(f"  broken: {entry.problem}")
            continue
        spec = entry.spec
        if spec.description:
            print(f"  {spec.description}")
        width = max(len(k) for k in spec.kinds)
        for kind, cls in sorted(spec.kinds.items()):
            print(f"  {kind:<{width}}  {summary(cls.__doc__)}")
    for entry in refused():  # a second package with a name that is taken
        print(f"{entry.name}  ({entry.dist}, {entry.value})")
        print(f"  {entry.problem}")
    return 0
