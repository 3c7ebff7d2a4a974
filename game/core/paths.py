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


def packaged_level(ref: str) -> Path | None:
    """The shipped level a name such as ``space/level1`` means, or None.

    Only a ``GAME/NAME`` reference without a suffix is a level name; anything that
    exists as a file is a path and never shadowed by a packaged level.
    """
    parts = ref.replace("\\", "/").split("/")
    if len(parts) != 2 or not all(p and p.replace("-", "_").isidentifier() for p in parts):
        return None
    candidate = LEVELS_DIR / parts[0] / f"{parts[1]}.toml"
    return candidate if candidate.is_file() else None


def level_path(ref) -> Path:
    """A LEVEL argument as a path: an existing file as given, else a packaged level name."""
    path = Path(ref)
    if path.exists():
        return path
    return packaged_level(str(ref)) or path


def packaged_levels() -> list[tuple[str, Path]]:
    """Every shipped level as (name, path), sorted by name (``space/level1``, ...)."""
    found = []
    if LEVELS_DIR.is_dir():
        for path in sorted(LEVELS_DIR.glob("*/*.toml")):
            found.append((f"{path.parent.name}/{path.stem}", path))
    return found
