"""Checks of asset references in levels: safe, present, and sane files.

Which file a reference means is :mod:`game.core.assets`' job (the level's folder,
the game's assets, the shared ``assets/``); this module judges it. Absolute paths,
``..`` and links that lead outside are rejected; the file is checked by
:mod:`game.core.assetcheck`: its header (size, an image's pixels) always, its whole
content too when ``deep`` (``validate`` decodes it as the game will).
"""

from __future__ import annotations

import os

from game.core.assetcheck import KIND_OF_CATEGORY, check_file, check_header
from game.core.assets import Assets


def check_asset(ref: str, level_dir, category: str | None = None,
                deep: bool = False) -> str | None:
    """Why an asset reference is unsafe or broken, or None if it is fine.

    ``level_dir`` is the level's folder or a :class:`~game.core.assets.Assets` (which
    adds the game's own assets folder); ``category`` ("textures", "models", ...) is the
    kind of asset the key names, None for a generic reference. The lookup is the
    resolver's, the one the renderer, the MD2 loader and sounds use, so what validates
    is what loads. Every file a reference may mean must really (after following links)
    be inside those folders; the file it resolves to must exist and pass the checks
    of its content (:func:`~game.core.assetcheck.check_header`, and with ``deep``
    :func:`~game.core.assetcheck.check_file`). Without a category, any file of that
    name in a folder or its category folders will do, and all are checked.
    """
    assets = level_dir if isinstance(level_dir, Assets) else Assets(level_dir)
    candidates = assets.candidates(ref, category)
    for p in candidates:
        if os.path.lexists(p) and not assets.inside(p):
            return f"{ref!r} is a link that leads outside assets/ and the level folder"
    files = [p for p in candidates if p.is_file()]
    if not files:
        return assets.missing(ref, category)
    kind = KIND_OF_CATEGORY.get(category)
    for p in files if category is None else files[:1]:
        try:
            problem = check_file(p, kind) if deep else check_header(p, kind)
        except OSError as exc:
            problem = f"cannot read it ({exc.strerror or exc})"
        if problem:
            return f"asset {ref!r}: {problem}"
    return None
