"""MD2 models by asset name, loaded once per file version and shared by every object.

A level with fifty trolls reads and converts ``troll.md2`` once: :func:`load_model`
keeps each model under (file, modification time, size, scale), so an edited file is
read anew at the next build (the play loop's reload) and an unchanged one never is.
"""

from __future__ import annotations

from pathlib import Path

from game.core.assets import Assets
from game.core.errors import UserError
from game.md2.model import Md2Model

_MODELS: dict[tuple, Md2Model] = {}  # (resolved path, mtime_ns, size, scale) -> model


def load_model(assets: Assets, name: str, scale: float = 1.0, where: str = "") -> Md2Model:
    """The MD2 model ``name`` means to ``assets`` (``world.assets``), loaded once.

    ``scale`` is metres per file unit. A name the resolver cannot find is a UserError
    starting with ``where`` (say the level and the object: "level.toml: troll grumble").
    """
    path = assets.find(name, "models")
    if path is None:
        raise UserError(f"{where + ': ' if where else ''}model: {assets.missing(name, 'models')}")
    stat = path.stat()
    key = (path.resolve(), stat.st_mtime_ns, stat.st_size, float(scale))
    if key not in _MODELS:
        _MODELS[key] = Md2Model.load(path, scale=scale)
    return _MODELS[key]


def forget_models(paths) -> None:
    """Drop the cached models of these files (changed on disk: the next load reads them)."""
    gone = {Path(p).resolve() for p in paths}
    for key in [k for k in _MODELS if k[0] in gone]:
        del _MODELS[key]
