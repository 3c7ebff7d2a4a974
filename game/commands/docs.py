"""``docs``: write docs/levels.md and docs/api.md from the code (or check they are current)."""

from __future__ import annotations

import argparse
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]  # the checkout the docs live in
DOCS = ROOT / "docs" / "levels.md"
IMAGES = ROOT / "docs" / "images"
API_DOCS = DOCS.with_name("api.md")


def add_parser(sub) -> None:
    p = sub.add_parser(
        "docs",
        help="write docs/levels.md from the level schema and docs/api.md from game.api",
        description="Generate the level-file reference (every key with type, unit, range, "
        "default and description, and an example per object kind) from the pydantic models, "
        "and the reference of the public API (game.api) from its code.",
    )
    p.add_argument("--out", default=str(DOCS), help="where to write (default: docs/levels.md)")
    p.add_argument("--api-out", default=str(API_DOCS),
                   help="where to write the API reference (default: docs/api.md)")
    p.add_argument("--check", action="store_true", help="exit 2 if the file is not current")
    p.add_argument("--images", action="store_true",
                   help="also render every shipped level, the editor and a contact sheet "
                   "into docs/images/ (offscreen, deterministic; takes a minute)")
    p.add_argument("--images-out", default=str(IMAGES), metavar="DIR",
                   help="folder for --images (default: docs/images)")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from game.apidoc import generate_api_docs
    from game.leveldoc import generate_docs

    for text, out in ((generate_docs(), Path(args.out)),
                      (generate_api_docs(), Path(args.api_out))):
        write_or_check(text, out, args.check)
    if args.images and not args.check:
        from game.docimages import write_images

        write_images(Path(args.images_out), ROOT)
    return 0


def write_or_check(text: str, out: Path, check: bool) -> None:
    from game.core.errors import UserError
    from game.core.files import atomic_write_text

    if check:
        current = out.read_text(encoding="utf-8") if out.is_file() else ""
        if current != text:
            raise UserError(f"{out}: out of date; run: python -m game docs")
        print(f"{out}: current")
        return
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        atomic_write_text(out, text)
    except OSError as exc:  # a folder in the way, no permission, read-only disk
        raise UserError(f"{out}: cannot write the docs ({exc.strerror})") from None
    print(f"wrote {out}")
