"""``assets``: regenerate every generated asset (textures, meshes, models, sounds, music)."""

from __future__ import annotations

import argparse
import importlib
from pathlib import Path

from game.core.paths import output_dir

ASSETS = output_dir("assets")  # the checkout's assets/, else assets/ under the current folder

# The explicit list of generator modules under game.assetgen, run in this order.
GENERATORS = ["textures", "meshes", "sounds", "music", "troll", "heightmaps"]


def generate_all(assets_dir: Path, only: list[str] | None = None) -> list[Path]:
    """Run the generators (all, or those named in ``only``); return the files written."""
    out: list[Path] = []
    for name in GENERATORS:
        if only and name not in only:
            continue
        out += importlib.import_module(f"game.assetgen.{name}").generate(Path(assets_dir))
    return out


def add_parser(sub) -> None:
    p = sub.add_parser(
        "assets",
        help="regenerate the generated assets under assets/",
        description="Run every generator in game/assetgen (deterministic: the same bytes "
        "every time) and write its files under --out: by default the checkout's assets/, "
        "or (installed from a wheel) assets/ under the current folder, never the installed "
        "package's own copy.",
    )
    p.add_argument("--out", default=str(ASSETS), metavar="DIR", help="the assets folder")
    p.add_argument("--only", action="append", choices=GENERATORS, metavar="NAME",
                   help=f"run only this generator ({', '.join(GENERATORS)}); repeatable")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from game.core.errors import UserError

    out = Path(args.out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UserError(f"--out: cannot create {out} ({exc.strerror})") from None
    try:
        files = generate_all(out, args.only)
    except OSError as exc:  # a file where a folder should be, a folder where a file
        where = exc.filename2 or exc.filename or out
        raise UserError(f"--out: cannot write {where} ({exc.strerror})") from None
    print(f"wrote {len(files)} files under {out}")
    return 0
