"""The games: found among installed packages through the entry-point group ``retro3d.games``.

A package registers a game in its ``pyproject.toml``::

    [project.entry-points."retro3d.games"]
    asteroids = "asteroids:SPEC"     # the value is the game's GameSpec

The built-in games register the same way (retro3d's own pyproject.toml); nothing
here names them. A level file only names a game (``[level] game = "asteroids"``):
it is looked up among the registered games, never imported from a path, so a level
never executes code.

A broken plugin (it fails to import, its object is not a GameSpec, its spec fails
:func:`~game.core.spec.spec_problems`, two packages register one name) never stops
the other games: it is remembered as a one-line problem naming the plugin, which
:func:`get` raises (a UserError, exit 2) only when a level needs that game.
"""

from __future__ import annotations

import importlib.metadata as md
from contextlib import contextmanager
from dataclasses import dataclass

from game.core.errors import UserError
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
    problem: str | None = None  # why it is broken; None for a working game

    def describe(self) -> str:
        return f"game plugin {self.name!r} ({self.dist}, {self.value})"


_entries: dict[str, Entry] | None = None  # loaded once per process
_extra: dict[str, Entry] = {}  # games registered in-process (tests: registered())


def _dist_label(ep) -> str:
    dist = getattr(ep, "dist", None)
    if dist is None:
        return "no package"
    return f"{dist.metadata['Name']} {dist.version}"


def load_entries(eps) -> dict[str, Entry]:
    """Load entry points into entries by game name; broken ones carry their problem."""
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
        if len(group) > 1:
            where = " and ".join(f"{_dist_label(e)} ({e.value})" for e in group)
            out[name] = Entry(name, _dist_label(group[0]), group[0].value,
                              problem=f"the name {name!r} is registered twice: by {where}")
            continue
        out[name] = _load(group[0])
    return out


def _load(ep) -> Entry:
    entry = Entry(ep.name, _dist_label(ep), ep.value)
    try:
        spec = ep.load()
    except Exception as exc:  # a plugin's import may fail any way; it must not stop the rest
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
        return _broken(entry, f"cannot import it ({type(exc).__name__}"
                              f"{': ' + first if first else ''})")
    problems = spec_problems(spec)
    if not problems and spec.name != ep.name:
        problems = [f"its spec is named {spec.name!r}; the entry point must use that name"]
    if problems:
        more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
        return _broken(entry, problems[0] + more)
    return Entry(entry.name, entry.dist, entry.value, spec=spec)


def _broken(entry: Entry, problem: str) -> Entry:
    return Entry(entry.name, entry.dist, entry.value, problem=problem)


def entries() -> dict[str, Entry]:
    """Every registered game, working or broken, by name (installed, then in-process)."""
    global _entries
    if _entries is None:
        _entries = load_entries(md.entry_points(group=GROUP))
    return {**_entries, **_extra}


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
                raise ValueError(f"game {getattr(spec, 'name', spec)!r}: {problems[0]}")
            _extra[spec.name] = Entry(spec.name, "in-process", f"{type(spec).__module__}",
                                      spec=spec)
            added.append(spec.name)
        yield
    finally:
        for name in added:
            _extra.pop(name, None)
