"""Where the shipped data lives: ``assets/`` and ``levels/``, in a checkout or a wheel.

The repository keeps both folders at its top level. A wheel carries copies of them
inside the package as ``game/_data/assets`` and ``game/_data/levels`` (the build
puts them there; see setup.py), found through :mod:`importlib.resources`. A checkout
or an editable install has no ``_data`` and uses the top-level folders.

The shipped levels of every game, the built-in ones and installed plugins alike,
come from the game's spec (``GameSpec.levels``): :func:`packaged_levels` is the one
list of ``GAME/NAME`` level names that every command, the title screen and the
tests use.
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


def game_level_dirs() -> dict[str, Path]:
    """Game name -> the folder of its shipped levels, for every working game that has one.

    The folder is the game's ``GameSpec.levels`` (inside its package, so its wheel
    carries it); the built-in games' are the top-level ``levels/<name>``.
    """
    from game.core.registry import games

    out = {}
    for name, spec in sorted(games().items()):
        folder = getattr(spec, "levels", None)
        if folder is not None and Path(folder).is_dir():
            out[name] = Path(folder)
    return out


def game_level_files(game: str) -> list[Path]:
    """The shipped level files of ``game``, sorted ([] for a game that ships none)."""
    folder = game_level_dirs().get(game)
    return sorted(folder.glob("*.toml")) if folder is not None else []


def packaged_level(ref: str) -> Path | None:
    """The shipped level a name such as ``space/level1`` or ``marble/level2`` means, or None.

    Only a ``GAME/NAME`` reference without a suffix is a level name, GAME an installed
    game with a levels folder; anything that exists as a file is a path and never
    shadowed by a packaged level.
    """
    parts = ref.replace("\\", "/").split("/")
    if len(parts) != 2 or not all(p and p.replace("-", "_").isidentifier() for p in parts):
        return None
    folder = game_level_dirs().get(parts[0])
    if folder is None:
        return None
    candidate = folder / f"{parts[1]}.toml"
    return candidate if candidate.is_file() else None


def level_path(ref) -> Path:
    """A LEVEL argument as a path: an existing file as given, else a packaged level name."""
    path = Path(ref)
    if path.exists():
        return path
    return packaged_level(str(ref)) or path


def packaged_levels() -> list[tuple[str, Path]]:
    """Every shipped level as (name, path), sorted by name (``marble/level1``, ``space/level1``).

    The levels of every installed game that ships some (``GameSpec.levels``): one list
    serves ``python -m game levels``, LEVEL arguments, the title screen and the tests.
    """
    return sorted((f"{game}/{path.stem}", path) for game in game_level_dirs()
                  for path in game_level_files(game))


def shipped_level_name(path) -> str | None:
    """The ``GAME/NAME`` of a shipped level file, or None for a file elsewhere."""
    try:
        path = Path(path).resolve()
    except OSError:
        return None
    for game, folder in game_level_dirs().items():
        try:
            rel = path.relative_to(folder.resolve())
        except (ValueError, OSError):
            continue
        if len(rel.parts) == 1 and rel.suffix == ".toml":
            return f"{game}/{rel.stem}"
    return None
