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
# The name pip installs this package by (PyPI's "retro3d" is another project); the
# import package is `game`, the command `retro3d`.
DISTRIBUTION = "retro3d-engine"


def data_dir(name: str) -> Path:
    """The folder of shipped data called ``name`` (``"assets"`` or ``"levels"``)."""
    packaged = resources.files("game") / "_data" / name
    if packaged.is_dir():
        return Path(str(packaged))
    return _CHECKOUT / name


ASSETS_DIR = data_dir("assets")  # textures/, meshes/, models/, sounds/
LEVELS_DIR = data_dir("levels")  # one folder per game, TOML level files inside
# The source tree the package runs from (a clone, an unpacked sdist, an editable install),
# or None for an installed wheel, whose folder (site-packages) is no place to write into.
CHECKOUT = (_CHECKOUT if not (resources.files("game") / "_data").is_dir()
            and (_CHECKOUT / "pyproject.toml").is_file() else None)


def in_installed_package(path) -> bool:
    """Whether ``path`` lies inside this package installed from a wheel (site-packages:
    the package, its shipped levels and assets), where nothing is ever written; a
    shipped level there is read, never edited."""
    path = Path(path).resolve()
    return CHECKOUT is None and any(path.is_relative_to(root.resolve())
                                    for root in (_CHECKOUT / "game", LEVELS_DIR, ASSETS_DIR))


def output_dir(name: str) -> Path:
    """Where a command writes ``name`` (``"docs"``, ``"assets"``) without ``--out``: the
    checkout's own folder, or (installed from a wheel) that folder under the current one."""
    return CHECKOUT / name if CHECKOUT is not None else Path(name)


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


def level_names() -> list[str]:
    """Every level name a LEVEL argument accepts, sorted (``space/flyby``, ...)."""
    return [name for name, _ in packaged_levels()]


def unknown_level(ref: str) -> str:
    """Why ``ref`` is neither a level file nor a level name, with the closest one.

    A name (``space/levl1``) is matched against :func:`level_names`; a file name
    (``levels/space/levl1.toml``) against the files in its folder.
    """
    import difflib

    from game.core.errors import program

    path = Path(ref)
    if path.suffix:
        folder = path.parent
        known = sorted(p.name for p in folder.glob("*.toml")) if folder.is_dir() else []
        words, hint, word = "level file not found", "", path.name
    else:
        known = level_names()
        words, hint = "no such level file or level name", f"{program()} levels lists the names"
        word = str(ref).replace("\\", "/")
    # 0.75: a letter or two off a name of 12 (space/levl1); "space/nope" is no level3
    close = difflib.get_close_matches(word, known, n=1, cutoff=0.75)
    if close:
        hint = f"did you mean {str(path.with_name(close[0]) if path.suffix else close[0])!r}?"
    return f"{words} ({hint})" if hint else words
