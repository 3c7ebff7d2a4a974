"""Checks of asset references in levels: safe, present, and sane files.

Which file a reference means is :mod:`game.core.assets`' job (the level's folder,
the game's assets, the shared ``assets/``); this module judges it. Absolute paths,
``..`` and links that lead outside are rejected; the file is checked by
:mod:`game.core.assetcheck` (its header, then a whole decode, as the game loads it),
by every command that loads a level.
"""

from __future__ import annotations

import os

from game.core.assetcheck import KIND_OF_CATEGORY, inspect_file
from game.core.assets import Assets


def check_asset(ref: str, level_dir, category: str | None = None
                ) -> tuple[str | None, dict[str, int]]:
    """(why an asset reference is unsafe or broken or None, {real path: bytes held}).

    ``level_dir`` is the level's folder or a :class:`~game.core.assets.Assets` (which
    adds the game's own assets folder); ``category`` ("textures", "models", ...) is the
    kind of asset the key names, None for a generic reference. The lookup is the
    resolver's, the one the renderer, the MD2 loader and sounds use, so what validates
    is what loads. Every file a reference may mean must really (after following links)
    be inside those folders; the file it resolves to must exist and pass the checks of
    its content (:func:`~game.core.assetcheck.inspect_file`), whose bytes once loaded
    count toward the level's memory budget. Without a category, any file of that name
    in a folder or its category folders will do, and all are checked.
    """
    assets = level_dir if isinstance(level_dir, Assets) else Assets(level_dir)
    candidates = assets.candidates(ref, category)
    for p in candidates:
        if os.path.lexists(p) and not assets.inside(p):
            return f"{ref!r} is a link that leads outside assets/ and the level folder", {}
    files = [p for p in candidates if p.is_file()]
    if not files:
        return assets.missing(ref, category), {}
    kind = KIND_OF_CATEGORY.get(category)
    held = {}
    for p in files if category is None else files[:1]:
        try:
            found = inspect_file(p, kind)
        except OSError as exc:
            return f"asset {ref!r}: cannot read it ({exc.strerror or exc})", {}
        if found.problem:
            return f"asset {ref!r}: {found.problem}", {}
        held[os.path.realpath(p)] = found.bytes
    return None, held
