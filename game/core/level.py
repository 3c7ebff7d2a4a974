"""Level files: TOML with a ``[level]`` table, game settings and ``[[objects]]``.

A minimal example (``docs/levels.md``, made by ``python -m game docs``, describes
every key)::

    [level]
    game = "space"         # which game's rules and object kinds
    name = "First light"
    seed = 1               # default random seed; --seed overrides it

    [settings]             # game-wide settings, see the game's Settings model
    skybox = "starfield"

    [[objects]]
    kind = "planet"        # a key of the game's registry
    name = "sun"
    radius = 8.0

Loading validates everything before building anything, so a bad file never gives a
half-loaded level: it raises :class:`~game.core.errors.UserError` with one line
naming the file, the field, its line and what was expected::

    level.toml: objects[1].radius: expected a number >= 0.001 and <= 1000000, got -3 (line 12)
 :func:`check_file`
returns every problem instead (``python -m game validate``).

:func:`check_text` runs the checks in order: bounds on the text, the TOML parser,
strict pydantic validation of each table, then generic checks over the validated
values. Those checks and most of the bounds they keep are in
:mod:`game.core.levelcheck`. Nothing in a level is ever executed.
"""

from __future__ import annotations

import os
import re
import tomllib
from pathlib import Path

from pydantic import Field

from game.core import registry
from game.core.assets import Assets
from game.core.errors import UserError, program
from game.core.faults import (
    code_place,
    describe_failure,
    level_line,
    object_label,
    spec_failure,
)
from game.core.levelcheck import (
    MAX_ARRAY_ITEMS,
    MAX_DEPTH,
    MAX_ISSUES,
    MAX_KEY_PREFIXES,
    MAX_LINE_CHARS,
    MAX_OBJECTS,
    MAX_TABLE_KEYS,
    Checker,
    Issue,
    capped,
    check_chains,
    check_values,
    prescan,
    shape_of,
    syntax_line,
)
from game.core.levelmsg import scan_keys, show, suggest
from game.core.paths import level_path, unknown_level
from game.core.schema import Model, Name, Title
from game.core.world import World

MAX_FILE_BYTES = 2 * 1024 * 1024  # bytes; a level is text (10,000 objects fit)
MAX_INT_DIGITS = 4300  # digits in an integer literal (Python's own conversion limit)
TOP_LEVEL = ("level", "settings", "objects")


class LevelHeader(Model):
    """The ``[level]`` table."""

    game: str = Field(description="The game whose kinds and rules the level uses (python -m "
                      "game games lists them).", max_length=32, examples=["space"])
    name: Title = Field("", description="Title shown to the player (printable text).")
    seed: int = Field(0, ge=0, le=2**63 - 1, description="Default random seed.")
    next: Name | None = Field(None, description="File stem of the level that follows.")
    demo: bool = Field(False, description="An attract mode with no goal (no player): it "
                       "runs until you leave; the title lists it as a demo, and the level "
                       "sweeps and best scores leave it out.")


class Level:
    """A validated level: header, settings and object params, not yet a world."""

    def __init__(self, path: Path, header: LevelHeader, spec, settings, objects: list):
        self.path = path
        self.header = header
        self.spec = spec  # game.core.spec.GameSpec
        self.settings = settings
        self.objects = objects  # validated Params, in file order
        self.unmet: list[Issue] = []  # the game's rules it breaks, when checked apart
        self.stats: list | None = None  # each table's value checks (check_edit reuses them)

    def __eq__(self, other) -> bool:
        if not isinstance(other, Level):
            return NotImplemented
        return (self.header, self.spec.name, self.settings, self.objects) == (
            other.header,
            other.spec.name,
            other.settings,
            other.objects,
        )

    __hash__ = None

    def build(self, seed: int | None = None, setup: bool = True) -> World:
        """A fresh world with every object joined and the game's rules installed.

        ``world.level_objects[i]`` is the object made from ``objects[i]`` (the editor
        uses it). A kind that rejects its params raises UserError; nothing is shared
        with an earlier world, so a failed build leaves no half-loaded state behind.
        ``setup=False`` leaves out the game's setup (links, rules, the cast check): the
        editor draws a level that does not build yet from its objects alone.
        """
        seed = self.header.seed if seed is None else seed
        world = World(seed=seed, game=self.header.game)
        world.spec = self.spec
        world.level_path = self.path
        world.assets = Assets(self.path.parent, self.spec.assets)
        world.level_objects = []
        by_name = {}
        for i, params in enumerate(self.objects):
            cls = self.spec.kinds[params.kind]
            try:
                obj = cls.from_params(params, world)
            except UserError:
                raise
            except (ValueError, ArithmeticError) as exc:  # the kind refuses its keys
                raise refusal(self.path, self.spec.name, params, i, exc) from None
            except Exception as exc:  # the kind's bug: one line naming it
                raise describe_failure(self.path, self.spec.name, object_label(params),
                                       "from_params", exc, cls.__module__, i) from exc
            world.join(obj)
            world.level_objects.append(obj)
            if params.name:
                by_name[params.name] = obj
        if not setup:
            return world
        try:
            self.spec.setup(world, self.settings, by_name)
        except UserError:
            raise
        except (ValueError, ArithmeticError) as exc:
            raise UserError(f"{self.path}: {exc}") from None
        except Exception as exc:  # the game's bug: one line naming it
            raise spec_failure(world, "setup", exc, self.spec.setup) from exc
        for obj in world.objects:  # the start pose is the pose setup left (a frame drawn
            obj.save_previous()    # before the first step shows it, at any alpha)
        return world


def refusal(path, game: str, params, index: int, exc: Exception) -> UserError:
    """A kind's ``from_params`` refusing its keys (a ValueError): one line with its line."""
    issue = Issue(str(path), level_line(path, index), f"objects[{index}]",
                  f"game {game!r}, {object_label(params)}: {exc}")
    return UserError(str(issue))


def check_text(text: str, path, rules: bool = True) -> tuple[Level | None, list[Issue]]:
    """Validate level text: (the level, []) or (None, every issue found).

    Every image, mesh, model, height map and sound the level names is decoded as the
    game will, by every command (one check path: ``validate``, ``simulate``,
    ``render``, ``play`` and ``edit`` refuse the same files). With ``rules=False``
    the game's rules between objects (``GameSpec.check``: a troll level's one avatar)
    do not fail the level; their issues are ``level.unmet`` (the editor opens an
    unfinished level so it can be finished).
    """
    c = Checker(text, path)
    if prescan(c, text):
        return None, c.issues
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        line, msg = syntax_line(exc, text)
        c.add((), f"invalid TOML: {msg}", line)
        return None, c.issues
    except ValueError:  # an integer literal too long for int() (tomllib lets it through)
        m = re.search(rf"[0-9_]{{{MAX_INT_DIGITS + 1},}}", text)
        line = text.count("\n", 0, m.start()) + 1 if m else None
        c.add((), f"an integer of more than {MAX_INT_DIGITS} digits", line)
        return None, c.issues
    except RecursionError:
        c.add((), f"arrays or tables nested deeper than {MAX_DEPTH} levels")
        return None, c.issues
    depth, oversized = shape_of(data)
    if depth > MAX_DEPTH:
        c.add((), f"arrays or tables nested deeper than {MAX_DEPTH} levels")
        return None, c.issues
    if oversized:
        what, size, loc = oversized
        most = MAX_TABLE_KEYS if what == "table" else MAX_ARRAY_ITEMS
        unit = "keys" if what == "table" else "items"
        if loc == ("objects",):
            c.add(loc, f"{size} objects, a level may have at most {MAX_OBJECTS}")
        else:
            c.add(loc, f"a {what} of {size} {unit}, at most {most}")
        return None, c.issues
    for key in data:
        if key not in TOP_LEVEL:
            c.add((key,), f"unknown top-level table{suggest(key, TOP_LEVEL)}")
    if "level" not in data:
        c.add((), "required table [level] is missing (it names the game)")
        return None, c.issues
    header = c.validate(LevelHeader, data["level"], ("level",))
    if header is None:
        return None, c.issues
    try:
        spec = registry.get(header.game)
    except UserError as exc:  # unknown, or a broken plugin: the message names it
        c.add(("level", "game"), str(exc))
        return None, c.issues
    settings = c.validate(spec.settings, data.get("settings", {}), ("settings",))
    entries = data.get("objects", [])
    if not isinstance(entries, list):
        c.add(("objects",), "expected [[objects]] tables")
        entries = []
    objects: list = [None] * len(entries)  # validated params by entry index
    if len(entries) > MAX_OBJECTS:
        c.add(("objects",), f"{len(entries)} objects, a level may have at most {MAX_OBJECTS}")
        return None, c.issues
    names: dict[str, int] = {}
    for i, entry in enumerate(entries):  # names first: one bad object hides no other's
        if isinstance(entry, dict) and isinstance(entry.get("name"), str):
            names.setdefault(entry["name"], i)
    for i, entry in enumerate(entries):
        where = ("objects", i)
        if len(c.issues) >= MAX_ISSUES:
            c.add((), f"stopped after {MAX_ISSUES} problems; fix these first")
            break
        if not isinstance(entry, dict):
            c.add(where, f"expected a table, got {show(entry)}")
            continue
        kind = entry.get("kind")
        if kind is None:
            c.add(where + ("kind",), f"required key is missing{suggest('', spec.kinds)}")
            continue
        if not isinstance(kind, str):  # an array or a table cannot even be looked up
            c.add(where + ("kind",), f"expected a kind name in quotes, got {show(kind)}"
                  f"{suggest('', spec.kinds)}")
            continue
        if kind not in spec.kinds:
            c.add(where + ("kind",), f"unknown kind {show(kind)}{suggest(kind, spec.kinds)}")
            continue
        params = objects[i] = c.validate(spec.kinds[kind].Params, entry, where)
        if params is None:
            continue
        if params.name and names[params.name] != i:
            first = f"objects[{names[params.name]}]"
            c.add(where + ("name",), f"{params.name!r} is already the name of {first}")
    return _between_objects(c, Path(path), header, spec, settings, objects, names, rules)


def _between_objects(c: Checker, path: Path, header: LevelHeader, spec, settings,
                     objects: list, names: dict[str, int], rules: bool,
                     known: list | None = None) -> tuple[Level | None, list[Issue]]:
    """The checks after each object's own: references, chains, values and the budget
    (``known``: see :func:`~game.core.levelcheck.check_values`), the game's rules."""
    for i, params in enumerate(objects):  # references to other objects by name
        if params is None:
            continue
        for key in getattr(params, "references", lambda: ())():
            ref = getattr(params, key)
            if ref is not None and ref not in names:
                c.add(("objects", i, key), f"no object is named {ref!r}{suggest(ref, names)}")
    if not c.issues:
        check_chains(c, objects, names)
    if c.issues:
        return None, capped(c.issues)
    stats = check_values(c, Assets(path.parent, spec.assets), settings, objects, spec, known)
    unmet: list[Issue] = []
    if not c.issues and spec.check is not None:  # the game's rules between sound objects
        rc = c
        if not rules:  # reported apart, on the level
            rc = Checker(c.text, c.path)
            rc.lines = c.lines
        try:
            spec.check(objects, lambda loc, message: rc.add(tuple(loc), message))
        except Exception as exc:  # a plugin's bug is one line naming it, not a traceback
            place = code_place(exc, getattr(spec.check, "__module__", None))
            c.add(("level", "game"), f"game {spec.name!r}: its check() failed "
                  f"({type(exc).__name__}: {exc}{', at ' + place if place else ''}); the "
                  "plugin that registers it is broken")
        unmet = rc.issues if not rules else []
    if c.issues:
        return None, capped(c.issues)
    level = Level(path, header, spec, settings, objects)
    level.unmet = capped(unmet) if unmet else []
    level.stats = stats
    return level, []


class NotOneObject(Exception):
    """:func:`check_edit` cannot check this change alone; check the whole text."""


def check_edit(level: Level, index: int, chunk: str, text: str, rules: bool = True,
               removed: int = 1) -> tuple[Level | None, list[Issue]]:
    """What :func:`check_text` gives for ``text``, where the ``removed`` tables from
    ``objects[index]`` on are replaced by ``chunk``, their new ``[[objects]]`` tables
    (none: they were deleted; one more: one was added): those are checked alone, and
    the checks between objects run over the other tables' results kept from before (a
    10,000-object level's edit costs one object's check).

    NotOneObject when the change is more than whole ``[[objects]]`` tables (another
    table in the chunk, dotted keys): check the whole text then.
    """
    scan = scan_keys(chunk, MAX_LINE_CHARS, MAX_DEPTH, 0)  # 0: any dotted key stops it
    if scan.long_line or scan.deep_key or scan.prefixes_line or level.stats is None:
        raise NotOneObject
    try:
        data = tomllib.loads(chunk)
    except (tomllib.TOMLDecodeError, ValueError, RecursionError):
        raise NotOneObject from None
    entries = data.get("objects", [])
    if not set(data) <= {"objects"} or not isinstance(entries, list):
        raise NotOneObject
    depth, oversized = shape_of(data)
    count = len(level.objects) - removed + len(entries)
    if depth > MAX_DEPTH or oversized or count > MAX_OBJECTS or not all(
            isinstance(e, dict) and e.get("kind") in level.spec.kinds for e in entries):
        raise NotOneObject
    c = Checker(text, level.path)
    fresh = [c.validate(level.spec.kinds[e["kind"]].Params, e, ("objects", index + k))
             for k, e in enumerate(entries)]
    if c.issues:
        return None, capped(c.issues)
    objects = level.objects[:index] + fresh + level.objects[index + removed:]
    names: dict[str, int] = {}
    for i, p in enumerate(objects):
        if p.name:
            names.setdefault(p.name, i)
    for k, params in enumerate(fresh):  # a new name another object has: at the later one
        twin = next((i for i, p in enumerate(objects)
                     if p.name == params.name and i != index + k), None) if params.name else None
        if twin is not None:
            first, second = sorted((twin, index + k))
            c.add(("objects", second, "name"),
                  f"{params.name!r} is already the name of objects[{first}]")
    stats = level.stats  # the settings' stats come first
    known = stats[:index + 1] + [None] * len(fresh) + stats[index + 1 + removed:]
    return _between_objects(c, level.path, level.header, level.spec, level.settings, objects,
                            names, rules, known)


def read_level_text(path: Path) -> tuple[str | None, Issue | None]:
    """The file's text, or the one issue that makes it unreadable as a level."""
    p = str(path)
    try:
        if path.is_dir():
            return None, Issue(p, None, "", "is a folder, not a level file")
        if path.exists() and not path.is_file():
            return None, Issue(p, None, "", "not a regular file (a device or a pipe?)")
        size = path.stat().st_size
        if size > MAX_FILE_BYTES:
            return None, Issue(p, None, "", f"{size} bytes, a level file may have {MAX_FILE_BYTES}")
        with open(path, "rb") as f:
            raw = f.read(MAX_FILE_BYTES + 1)  # the file may grow while we read it
        if len(raw) > MAX_FILE_BYTES:
            return None, Issue(p, None, "", f"over {MAX_FILE_BYTES} bytes, too large for a level")
    except FileNotFoundError:
        return None, Issue(p, None, "", unknown_level(p))
    except OSError as exc:
        return None, Issue(p, None, "", f"cannot read level file ({exc.strerror})")
    if not raw.strip():
        return None, Issue(p, None, "", "empty file (expected a [level] table)")
    if b"\x00" in raw:
        return None, Issue(p, None, "", "not a text file (contains NUL bytes)")
    try:
        return raw.decode("utf-8-sig"), None  # -sig: a BOM (Notepad writes one) is not text
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        return None, Issue(p, line, "", "not a text file (invalid UTF-8)")


def check_file(path: str | os.PathLike, deep: bool | None = None
               ) -> tuple[Level | None, list[Issue]]:
    """Read and validate a level file: (level, []) or (None, issues); see
    :func:`check_text`.

    ``deep`` is deprecated and changes nothing: every check decodes the assets now.

    ``path`` may also name a shipped level (``space/level1``; ``python -m game levels``).
    """
    if deep is not None:
        import warnings

        warnings.warn("check_file(deep=...) is deprecated: every check decodes the assets",
                      DeprecationWarning, stacklevel=2)
    path = level_path(path)
    text, issue = read_level_text(path)
    if issue:
        return None, [issue]
    return check_text(text, path)


def raise_issues(issues: list[Issue]):
    """Raise the first issue as a UserError, with a count of the others."""
    more = len(issues) - 1
    suffix = f" (and {more} more; run: {program()} validate)" if more else ""
    raise UserError(f"{issues[0]}{suffix}")


def parse_level(text: str, path, rules: bool = True) -> Level:
    """Validate level text; raise UserError naming ``path``, the line and the field.

    ``rules``: see :func:`check_text`."""
    level, issues = check_text(text, path, rules=rules)
    if issues:
        raise_issues(issues)
    return level


def load_level(path: str | os.PathLike) -> Level:
    """Read and validate a level file; UserError (one line) if anything is wrong."""
    level, issues = check_file(path)
    if issues:
        raise_issues(issues)
    return level


# the checks and most bounds live in game.core.levelcheck; their names stay importable
# from here, where the commands, the docs and the tests look for them
__all__ = ["MAX_ARRAY_ITEMS", "MAX_DEPTH", "MAX_FILE_BYTES", "MAX_INT_DIGITS", "MAX_ISSUES",
           "MAX_KEY_PREFIXES", "MAX_LINE_CHARS", "MAX_OBJECTS", "MAX_TABLE_KEYS", "Issue",
           "Level", "LevelHeader", "NotOneObject", "check_edit", "check_file", "check_text",
           "load_level", "parse_level", "raise_issues", "read_level_text"]
