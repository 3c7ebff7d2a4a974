"""Checks of asset references in levels: safe, present, and sane files.

Which file a reference means is :mod:`game.core.assets`' job (the level's folder,
the game's assets, the shared ``assets/``); this module judges it. Absolute paths,
``..`` and links that lead outside are rejected; a referenced PNG is checked by its
header only (size limits), never decoded here.
"""

from __future__ import annotations

import os
from pathlib import Path

from game.core.assets import Assets

MAX_ASSET_BYTES = 64 * 1024 * 1024  # bytes; one referenced asset file
MAX_IMAGE_SIDE = 8192  # pixels; a referenced PNG's width or height
MAX_IMAGE_PIXELS = 4096 * 4096  # pixels; a referenced PNG's width * height

def check_asset(ref: str, level_dir, category: str | None = None) -> str | None:
    """Why an asset reference is unsafe or broken, or None if it is fine.

    ``level_dir`` is the level's folder or a :class:`~game.core.assets.Assets` (which
    adds the game's own assets folder); ``category`` ("textures", "models", ...) is the
    kind of asset the key names, None for a generic reference. The lookup is the
    resolver's, the one the renderer, the MD2 loader and sounds use, so what validates
    is what loads. Every file a reference may mean must really (after following links)
    be inside those folders; the file it resolves to must exist and pass the checks
    of its content below (size limits, a PNG's header). Without a category, any file
    of that name in a folder or its category folders will do, and all are checked.
    """
    assets = level_dir if isinstance(level_dir, Assets) else Assets(level_dir)
    candidates = assets.candidates(ref, category)
    for p in candidates:
        if os.path.lexists(p) and not assets.inside(p):
            return f"{ref!r} is a link that leads outside assets/ and the level folder"
    files = [p for p in candidates if p.is_file()]
    if not files:
        return assets.missing(ref, category)
    for p in files if category is None else files[:1]:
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
