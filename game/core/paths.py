"""Where the shipped data lives: ``assets/`` and ``levels/``, in a checkout or a wheel.

The repository keeps both folders at its top level. A wheel carries copies of them
inside the package as ``game/_data/assets`` and ``game/_data/levels`` (the build
puts them there; see setup.py), found through :mod:`importlib.resources`. A checkout
or an editable install has no ``_data`` and uses the top-level folders.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

_CHECKOUT = Path(__file__).resolve().parents[2]  # the repository root in a checkout


def data_dir(name: str) -> Path:
    """The folder of shipped data called ``name`` (``"assets"`` or ``"levels"``)."""
    packaged = resources.files("game") / "_data" / name
    if packaged.is_dir():
        return Path(str(packaged))
    return _CHECKOUT / name


ASSETS_DIR = data_dir("assets")  # textures/, meshes/, models/, sounds/
LEVELS_DIR = data_dir("levels")  # one folder per game, TOML level files inside
