"""``docs``: write docs/levels.md and docs/api.md from the code (or check they are current).

In a checkout they go into its ``docs/`` folder; installed from a wheel, into ``docs/``
under the current folder (never into site-packages), unless ``--out`` says where.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from game.core.paths import CHECKOUT, output_dir

DOCS_DIR = output_dir("docs")  # the checkout's docs/, else docs/ under the current folder
DOCS = DOCS_DIR / "levels.md"
IMAGES = DOCS_DIR / "images"
API_DOCS = DOCS_DIR / "api.md"
WHERE = "the checkout's docs/" if CHECKOUT is not None else "docs/ under the current folder"


def add_parser(sub) -> None:
    p = sub.add_parser(
        "docs",
        help="write docs/levels.md from the level schema and docs/api.md from game.api",
        description="Generate the level-file reference (every key with type, unit, range, "
        "default and description, and an example per object kind) from the pydantic models, "
        "and the reference of the public API (game.api) from its code. Without --out and "
        f"--api-out they are written into (or, with --check, compared with) {WHERE}"
        + ("" if CHECKOUT is not None else ": an installed package has no docs folder, and "
           "its own folder is never written into") + ".",
    )
    p.add_argument("--out", default=str(DOCS), metavar="FILE",
                   help="the level-file reference to write")
    p.add_argument("--api-out", default=str(API_DOCS), metavar="FILE",
                   help="the API reference to write")
    p.add_argument("--check", action="store_true",
                   help="write nothing; exit 2 unless both files are current")
    p.add_argument("--images", action="store_true",
                   help="also render every shipped level, the editor and a contact sheet "
                   "into --images-out (offscreen, deterministic; takes a minute)")
    p.add_argument("--images-out", default=str(IMAGES), metavar="DIR",
                   help="folder for --images")
    p.add_argument("--measure", nargs="*", metavar="LEVEL", default=None,
                   help="first measure each shipped level's difficulty (or the LEVELs "
                   "named): its pilot bot on 64 seeds, idle on 8, into "
                   "levels/difficulty.jsonl, which docs/levels.md shows (minutes)")
    p.add_argument("--workers", type=int, default=None, metavar="K",
                   help="processes for --measure (default: every core)")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from game.apidoc import generate_api_docs
    from game.core.errors import UserError
    from game.difficulty import measure, stale_levels
    from game.leveldoc.reference import generate_docs
    from game.sweep import default_workers

    if args.measure is not None and not args.check:
        measure(args.measure or None, args.workers or default_workers())
    for text, out in ((generate_docs(), Path(args.out)),
                      (generate_api_docs(), Path(args.api_out))):
        write_or_check(text, out, args.check)
    stale = stale_levels()  # the files are what the measurement says; is it still true?
    if stale and args.check:
        raise UserError(stale[0] + (f" (and {len(stale) - 1} more)" if len(stale) > 1 else ""))
    for line in stale:
        print(f"warning: {line}")
    if args.images and not args.check:
        from game.docimages import write_images

        write_images(Path(args.images_out), CHECKOUT or Path.cwd())
    return 0


def write_or_check(text: str, out: Path, check: bool) -> None:
    from game.core.errors import UserError, program
    from game.core.files import atomic_write_text

    if check:
        if not out.is_file():
            raise UserError(f"{out}: not found, so nothing to compare with (--check reads "
                            f"{WHERE} or --out; write them with: {program()} docs)")
        if out.read_text(encoding="utf-8") != text:
            raise UserError(f"{out}: out of date; run: {program()} docs")
        print(f"{out}: current")
        return
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        atomic_write_text(out, text)
    except OSError as exc:  # a folder in the way, no permission, read-only disk
        raise UserError(f"{out}: cannot write the docs ({exc.strerror})") from None
    print(f"wrote {out}")
