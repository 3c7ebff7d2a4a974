"""``docs``: write docs/levels.md from the schema in code (or check it is current)."""

from __future__ import annotations

import argparse
from pathlib import Path

DOCS = Path(__file__).resolve().parents[2] / "docs" / "levels.md"


def add_parser(sub) -> None:
    p = sub.add_parser(
        "docs",
        help="write docs/levels.md from the level schema",
        description="Generate the level-file reference (every key with type, unit, range, "
        "default and description, and an example per object kind) from the pydantic models.",
    )
    p.add_argument("--out", default=str(DOCS), help="where to write (default: docs/levels.md)")
    p.add_argument("--check", action="store_true", help="exit 2 if the file is not current")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from game.core.errors import UserError
    from game.core.files import atomic_write_text
    from game.leveldoc import generate_docs

    text = generate_docs()
    out = Path(args.out)
    if args.check:
        current = out.read_text(encoding="utf-8") if out.is_file() else ""
        if current != text:
            raise UserError(f"{out}: out of date; run: python -m game docs")
        print(f"{out}: current")
        return 0
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        atomic_write_text(out, text)
    except OSError as exc:  # a folder in the way, no permission, read-only disk
        raise UserError(f"{out}: cannot write the docs ({exc.strerror})") from None
    print(f"wrote {out}")
    return 0
