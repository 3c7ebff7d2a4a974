"""Asset references in levels: they resolve only inside ``assets/`` or the level's folder.

A reference is a plain name (looked up by category, e.g. ``assets/textures/<name>.png``)
or a relative path. Absolute paths, ``..`` and links that lead outside are rejected;
a referenced PNG is checked by its header only (size limits), never decoded here.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

from game.core.paths import ASSETS_DIR

MAX_ASSET_BYTES = 64 * 1024 * 1024  # bytes; one referenced asset file
MAX_IMAGE_SIDE = 8192  # pixels; a referenced PNG's width or height
MAX_IMAGE_PIXELS = 4096 * 4096  # pixels; a referenced PNG's width * height

def _inside(path: Path, roots) -> bool:
    real = Path(os.path.realpath(path))
    return any(real == r or r in real.parents for r in roots)


def asset_candidates(ref: str, level_dir: Path) -> list[Path]:
    """Existing files a reference may mean, in the level folder and under assets/."""
    found = []
    for root in (Path(level_dir), ASSETS_DIR):
        p = root / ref
        if os.path.lexists(p):
            found.append(p)
        if not Path(ref).suffix:
            if p.parent.is_dir():
                found += sorted(p.parent.glob(glob_escape(p.name) + ".*"))
            if "/" not in ref and root.is_dir():
                found += sorted(root.glob(f"*/{glob_escape(ref)}.*"))
    return found


def glob_escape(name: str) -> str:
    """Names are plain (letters, digits, _ . -), so only [ would matter; be safe anyway."""
    return re.sub(r"([\[\]*?])", r"[\1]", name)


def check_asset(ref: str, level_dir: Path) -> str | None:
    """Why an asset reference is unsafe or broken, or None if it is fine.

    Every file it may resolve to must really be (after following links) inside
    ``assets/`` or the level's folder. A reference with a file extension must exist;
    a bare name (``sun``) names an asset the renderer finds by its category
    (``assets/textures/sun.png``), so some file of that name must exist in a folder of
    assets/ or in the level's folder: a typo is caught here, not at the first draw.
    """
    roots = [Path(os.path.realpath(r)) for r in (level_dir, ASSETS_DIR)]
    candidates = asset_candidates(ref, level_dir)
    for p in candidates:
        if not _inside(p, roots):
            return f"{ref!r} is a link that leads outside assets/ and the level folder"
    files = [p for p in candidates if p.is_file()]
    if not files:
        if Path(ref).suffix:
            return f"asset {ref!r} not found in the level folder or assets/"
        return f"no asset is named {ref!r} (looked for {ref}.* in assets/*/ and the level folder)"
    for p in files:
        size = p.stat().st_size
        if size > MAX_ASSET_BYTES:
            return f"asset {ref!r} is {size} bytes, at most {MAX_ASSET_BYTES}"
        if p.suffix.lower() == ".png":
            problem = _check_png(p)
            if problem:
                return f"asset {ref!r}: {problem}"
    return None


def _check_png(p: Path) -> str | None:
    """Read only the PNG header: reject images too large to decode."""
    with open(p, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return "not a PNG file"
    w, h = int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")
    if w > MAX_IMAGE_SIDE or h > MAX_IMAGE_SIDE or w * h > MAX_IMAGE_PIXELS:
        return f"{w}x{h} pixels, at most {MAX_IMAGE_SIDE} a side and {MAX_IMAGE_PIXELS} in all"
    return None
