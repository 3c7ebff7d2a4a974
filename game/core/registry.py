"""The games: found among installed packages through the entry-point group ``retro3d.games``.

A package registers a game in its ``pyproject.toml``::

    [project.entry-points."retro3d.games"]
    asteroids = "asteroids:SPEC"     # the value is the game's GameSpec

The built-in games register the same way (retro3d's own pyproject.toml); nothing
here names them. A level file only names a game (``[level] game = "asteroids"``):
it is looked up among the registered games, never imported from a path, so a level
never executes code.

A broken plugin (it fails to import, its object is not a GameSpec, its spec fails
:func:`~game.core.spec.spec_problems`) never stops the other games: it is remembered
as a one-line problem naming the plugin and every problem of its spec, which
:func:`get` raises (a UserError, exit 2) only when a level needs that game.

A plugin that registers a name another package has already (a second ``space``) is
refused: the name stays with the first (retro3d's own games first, then by package
name), which keeps working; the refused one is :func:`refused`, listed by ``python
-m game games`` and named in one warning line.
"""

from __future__ import annotations

import importlib.metadata as md
from contextlib import contextmanager
from dataclasses import dataclass

from game.core.errors import UserError, warn
from game.core.levelmsg import suggest
from game.core.paths import DISTRIBUTION
from game.core.spec import GameSpec, spec_problems

GROUP = "retro3d.games"


@dataclass(frozen=True)
class Entry:
    """One registered game: its name, where it comes from, and its spec or its problem."""

    name: str
    dist: str  # the distribution (package) that registers it, "name version"
    value: str  # the entry point, "module:attribute"
    spec: GameSpec | None = None
    problem: str | None = None  # why it is broken (every problem, "; "); None: it works
    problems: tuple[str, ...] = ()  # the same, one by one

    def describe(self) -> str:
        return f"game plugin {self.name!r} ({self.dist}, {self.value})"

    @property
    def builtin(self) -> bool:
        """Whether it is one of retro3d's own games (its entry point is in ``game``)."""
        return self.value.startswith(ENGINE_PACKAGE)


_entries: dict[str, Entry] | None = None  # loaded once per process
_refused: list[Entry] = []  # plugins refused for a name another package has
_extra: dict[str, Entry] = {}  # games registered in-process (tests: registered())
ENGINE_PACKAGE = "game."  # entry points into retro3d's own package: the built-in games


def _dist_label(ep) -> str:
    dist = getattr(ep, "dist", None)
    if dist is None:
        return "no package"
    return f"{dist.metadata['Name']} {dist.version}"


def _precedence(ep) -> tuple:
    """Who keeps a name two packages register: retro3d's own game, then by package."""
    return (not ep.value.startswith(ENGINE_PACKAGE), _dist_label(ep), ep.value)


def load_entries(eps, refused: list | None = None) -> dict[str, Entry]:
    """Load entry points into entries by game name; broken ones carry their problem.

    Of two packages registering one name the first by :func:`_precedence` keeps it;
    the others are appended to ``refused`` (as entries whose problem says why).
    """
    seen: dict[str, list] = {}
    for ep in eps:
        same = seen.setdefault(ep.name, [])
        # One object named twice is one registration: a package found twice on sys.path,
        # or its metadata left behind under an older distribution name (a checkout's
        # retro3d.egg-info from before the engine was retro3d-engine; that one is named).
        twin = next((i for i, e in enumerate(same) if e.value == ep.value), None)
        if twin is None:
            same.append(ep)
        elif _dist_label(ep).split(" ")[0] == DISTRIBUTION:
            same[twin] = ep
    out = {}
    for name, group in sorted(seen.items()):
        first, *others = sorted(group, key=_precedence)
        out[name] = _load(first)
        for ep in others:
            if refused is not None:
                refused.append(Entry(name, _dist_label(ep), ep.value, problem=(
                    f"refused: the name {name!r} is registered by {_dist_label(first)} "
                    f"({first.value}) already")))
    return out


def _load(ep) -> Entry:
    entry = Entry(ep.name, _dist_label(ep), ep.value)
    # BaseException: a plugin that calls sys.exit() or raises KeyboardInterrupt while it
    # imports or registers is broken too, and must not stop the other games
    try:
        spec = ep.load()
    except BaseException as exc:  # any failure of the plugin's own code
        return _broken(entry, f"cannot import it ({_what(exc)})")
    try:
        problems = spec_problems(spec)
        if not problems and spec.name != ep.name:
            problems = [f"its spec is named {spec.name!r}; the entry point must use that name"]
    except BaseException as exc:  # a spec whose attributes raise
        problems = [f"its spec cannot be checked ({_what(exc)})"]
    if problems:
        return Entry(entry.name, entry.dist, entry.value, problem="; ".join(problems),
                     problems=tuple(problems))
    return Entry(entry.name, entry.dist, entry.value, spec=spec)


def _what(exc: BaseException) -> str:
    """``KeyError: radius``: an exception's type and the first line of its text."""
    text = str(exc).strip()
    first = text.splitlines()[0] if text else ""
    return f"{type(exc).__name__}{': ' + first if first else ''}"


def _broken(entry: Entry, problem: str) -> Entry:
    return Entry(entry.name, entry.dist, entry.value, problem=problem)


def entries() -> dict[str, Entry]:
    """Every registered game, working or broken, by name (installed, then in-process)."""
    global _entries
    if _entries is None:
        _refused.clear()
        _entries = load_entries(md.entry_points(group=GROUP), _refused)
        for entry in _refused:
            warn(f"{entry.describe()} {entry.problem}")
    return {**_entries, **_extra}


def refused() -> list[Entry]:
    """The plugins refused because another package registers their name already."""
    entries()
    return list(_refused)


def games() -> dict[str, GameSpec]:
    """The working games by name (what ``[level] game`` may name)."""
    return {name: e.spec for name, e in entries().items() if e.spec is not None}


def get(name: str) -> GameSpec:
    """The game a level names; UserError naming the plugin if it is broken or unknown."""
    entry = entries().get(name)
    if entry is None:
        raise UserError(unknown_message(name))
    if entry.problem:
        raise UserError(f"{entry.describe()} is broken: {entry.problem}")
    return entry.spec


def unknown_message(name: str) -> str:
    """Why no game is called ``name``: a typo, or no games installed at all."""
    known = entries()
    if not known:
        return (f"unknown game {name!r}: no game is installed (the entry-point group "
                f"{GROUP} is empty; reinstall {DISTRIBUTION}: pip install -e . in its "
                "checkout)")
    return f"unknown game {name!r}{suggest(name, known)}"


def reload() -> None:
    """Forget the loaded entry points (after installing a package in this process)."""
    global _entries
    _entries = None


@contextmanager
def registered(*specs: GameSpec):
    """Register games for the duration of a ``with`` block, checked as plugins are.

    For tests and tools that make a game in-process instead of installing a package.
    """
    added = []
    try:
        for spec in specs:
            problems = spec_problems(spec)
            if problems:
                raise ValueError(f"game {getattr(spec, 'name', spec)!r}: {'; '.join(problems)}")
            taken = entries().get(spec.name)
            if taken is not None and taken.spec is not spec:  # the same spec: no change
                raise ValueError(f"game {spec.name!r}: the name is registered by "
                                 f"{taken.dist} ({taken.value}) already")
            _extra[spec.name] = Entry(spec.name, "in-process", f"{type(spec).__module__}",
                                      spec=spec)
            added.append(spec.name)
        yield
    finally:
        for name in added:
            _extra.pop(name, None)
