"""``new-level``: write a commented level template that validates."""

from __future__ import annotations

import argparse
import os
from pathlib import Path


def add_parser(sub) -> None:
    p = sub.add_parser(
        "new-level",
        help="write a commented level template for a game",
        description="Write a new level file with every setting (commented, with its default) "
        "and one example object of each kind; it validates as written.",
    )
    p.add_argument("path", metavar="PATH", help="the level file to create (.toml)")
    p.add_argument("--game", required=True, metavar="GAME",
                   help="the game the level is for (`games` lists them: space, troll, ...)")
    p.add_argument("--force", action="store_true", help="overwrite an existing file")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from game.core.errors import UserError
    from game.core.files import atomic_write_text
    from game.core.level import parse_level
    from game.leveldoc.template import template

    path = Path(args.path)
    if os.path.lexists(path):
        if not args.force:
            raise UserError(f"{path}: already exists (use --force to overwrite)")
        if not path.is_file():  # --force replaces a level, never a device, pipe or folder
            raise UserError(f"{path}: cannot write the level (not a regular file; --force "
                            "replaces only a regular file)")
    if not path.parent.is_dir():
        raise UserError(f"{path}: folder {path.parent} does not exist")
    text = template(args.game)
    parse_level(text, path)  # never write a template that would not load
    try:
        atomic_write_text(path, text)
    except OSError as exc:  # a folder in the way, no permission, read-only disk
        raise UserError(f"{path}: cannot write the level ({exc.strerror})") from None
    print(f"wrote {path}")
    return 0
