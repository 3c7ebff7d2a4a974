"""``levels``: list the shipped levels by the names every LEVEL argument accepts."""

from __future__ import annotations

import argparse


def add_parser(sub) -> None:
    p = sub.add_parser(
        "levels",
        help="list the shipped levels (name, game, title)",
        description="List the levels that ship with the installed package. Each NAME "
        "(such as space/level1) works wherever a command takes a LEVEL, as does a file path.",
    )
    p.add_argument("--json", action="store_true", help="one JSON object per level")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    import json
    import tomllib

    from game.core.paths import packaged_levels

    rows = []
    for name, path in packaged_levels():
        try:
            header = tomllib.loads(path.read_text(encoding="utf-8-sig")).get("level", {})
        except (OSError, ValueError):
            header = {}  # a broken shipped file still shows up; validate says why
        rows.append({"name": name, "game": str(header.get("game", "?")),
                     "title": str(header.get("name", "")), "path": str(path)})
    if args.json:
        for row in rows:
            print(json.dumps(row))
        return 0
    width = max((len(r["name"]) for r in rows), default=4)
    print(f"{'NAME':<{width}}  {'GAME':<6} TITLE")
    for r in rows:
        print(f"{r['name']:<{width}}  {r['game']:<6} {r['title']}")
    return 0
