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

The checks are generic over the schema (``game.core.schema``): pydantic validates
each table strictly (``"5"`` is not a number, ``5.5`` not an integer), then a walk
over the validated values finds asset references (which must stay inside ``assets/``
or the level's folder), counts (summed against a level-wide budget) and non-finite
numbers. Nothing in a level is ever executed.
"""

from __future__ import annotations

import json
import math
import os
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path

from pydantic import Field, ValidationError

from game.core import registry, schema
from game.core.assetref import check_asset
from game.core.assets import Assets
from game.core.errors import UserError, escape_controls
from game.core.levelmsg import (
    dotted,
    explain,
    key_lines,
    line_of,
    range_words,
    scan_keys,
    show,
    suggest,
)
from game.core.paths import level_path
from game.core.schema import Model, Name
from game.core.world import World

MAX_FILE_BYTES = 2 * 1024 * 1024  # bytes; a level is text (10,000 objects fit)
MAX_OBJECTS = 10_000  # objects a level may place
MAX_ISSUES = 50  # problems reported per file; more are summarised
MAX_DEPTH = 16  # arrays and tables inside each other; a level needs about 5
MAX_LINE_CHARS = 10_000  # characters in one line; inline tables and keys are one line
MAX_KEY_PREFIXES = 100_000  # dotted-key prefixes in a file (a.b.c = 1 has 2)
MAX_TABLE_KEYS = 1000  # keys in one table; the largest schema table has about 25
MAX_ARRAY_ITEMS = MAX_OBJECTS  # items in one array; [[objects]] is the longest
MAX_INT_DIGITS = 4300  # digits in an integer literal (Python's own conversion limit)
TOP_LEVEL = ("level", "settings", "objects")


class LevelHeader(Model):
    """The ``[level]`` table."""

    game: str = Field(description="The game: space or troll.", max_length=32, examples=["space"])
    name: str = Field("", max_length=100, description="Title shown to the player.")
    seed: int = Field(0, ge=0, le=2**63 - 1, description="Default random seed.")
    next: Name | None = Field(None, description="File stem of the level that follows.")


@dataclass(frozen=True)
class Issue:
    """One problem in a level file: where it is and what was expected."""

    path: str
    line: int | None
    loc: str
    message: str

    def __str__(self) -> str:
        told = re.search(r"\bline \d", self.message)  # tomllib's "(at line 3, column 1)"
        line = f" (line {self.line})" if self.line and not told else ""
        where = f"{self.path}: {self.loc}" if self.loc else str(self.path)
        return escape_controls(f"{where}: {self.message}{line}")


class Level:
    """A validated level: header, settings and object params, not yet a world."""

    def __init__(self, path: Path, header: LevelHeader, spec, settings, objects: list):
        self.path = path
        self.header = header
        self.spec = spec  # game.core.spec.GameSpec
        self.settings = settings
        self.objects = objects  # validated Params, in file order
        self.unmet: list[Issue] = []  # the game's rules it breaks, when checked apart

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
            except (ValueError, ArithmeticError) as exc:
                raise UserError(f"{self.path}: objects[{i}] ({params.kind}): {exc}") from None
            world.join(obj)
            world.level_objects.append(obj)
            if params.name:
                by_name[params.name] = obj
        if not setup:
            return world
        try:
            self.spec.setup(world, self.settings, by_name)
        except (ValueError, ArithmeticError) as exc:
            raise UserError(f"{self.path}: {exc}") from None
        return world


# -- where keys are: a small scan of the TOML text ---------------------------------------
def _strict_json(data) -> str:
    """Level data as JSON, for strict validation (TOML dates become tables, never text)."""
    return json.dumps(data, default=lambda v: {"$toml_date": str(v)}, allow_nan=True)


class _Checker:
    """Collects the issues of one level file."""

    def __init__(self, text: str, path):
        self.path = str(path)
        self.text = text
        self.lines: dict[tuple, int] | None = None
        self.issues: list[Issue] = []

    def add(self, loc: tuple, message: str, line: int | None = None) -> None:
        if line is None and loc:
            if self.lines is None:
                self.lines = key_lines(self.text)
            line = line_of(self.lines, loc)
        self.issues.append(Issue(self.path, line, dotted(loc), message))

    def validate(self, model: type, data, prefix: tuple):
        """A validated model, or None after recording every error."""
        try:
            return model.model_validate_json(_strict_json(data), strict=True)
        except ValidationError as exc:
            for err in exc.errors(include_url=False, include_context=True):
                if len(self.issues) > MAX_ISSUES:  # explaining costs; the rest are counted
                    self.issues.append(Issue(self.path, None, "", f"stopped after {MAX_ISSUES} "
                                             "problems; fix these first"))
                    break
                loc = tuple(err["loc"])
                loc = loc[:-1] if loc[-1:] == ("[key]",) else loc  # a table's key itself
                self.add(prefix + loc, explain(err, model))
            return None


def _shape(value) -> tuple[int, tuple[str, int, tuple] | None]:
    """(how deeply arrays and tables nest, the first oversized table or array or None).

    The walk stops past MAX_DEPTH; an oversized one is ("table" or "array", size,
    where). Checked before pydantic sees the data, whose errors for a table of
    300,000 unknown keys would take gigabytes.
    """
    stack, deepest = [(value, 0, ())], 0
    while stack:
        item, d, loc = stack.pop()
        deepest = max(deepest, d)
        if d > MAX_DEPTH:
            break
        if isinstance(item, dict):
            if len(item) > MAX_TABLE_KEYS:
                return deepest, ("table", len(item), loc)
            stack.extend((v, d + 1, loc + (k,)) for k, v in item.items())
        elif isinstance(item, list):
            if len(item) > MAX_ARRAY_ITEMS:
                return deepest, ("array", len(item), loc)
            stack.extend((v, d + 1, loc + (i,)) for i, v in enumerate(item))
    return deepest, None


def _syntax_line(exc: tomllib.TOMLDecodeError, text: str) -> tuple[int | None, str]:
    msg = str(exc)
    m = re.search(r"\(at line (\d+), column \d+\)", msg)
    if m:
        return int(m.group(1)), msg
    if "end of document" in msg:
        return text.count("\n") + 1, msg + " (the file may be truncated)"
    return None, msg


def _prescan(c: _Checker, text: str) -> bool:
    """Bounds the TOML parser cannot keep itself: True (and an issue) if one is passed."""
    scan = scan_keys(text, MAX_LINE_CHARS, MAX_DEPTH, MAX_KEY_PREFIXES)
    if scan.long_line:
        chars, line = scan.long_line
        c.add((), f"a line of {chars} characters, at most {MAX_LINE_CHARS}", line)
    elif scan.deep_key:
        parts, line = scan.deep_key
        c.add((), f"a dotted key of {parts} parts or more, at most {MAX_DEPTH}", line)
    elif scan.prefixes_line:
        c.add((), f"over {MAX_KEY_PREFIXES} parts of dotted keys in all, too many for a "
              "level", scan.prefixes_line)
    return bool(c.issues)


def check_text(text: str, path, deep: bool = False,
               rules: bool = True) -> tuple[Level | None, list[Issue]]:
    """Validate level text: (the level, []) or (None, every issue found).

    ``deep`` also decodes every image, mesh and model the level names, as the game
    will (``validate`` does; a load checks their headers only). With ``rules=False``
    the game's rules between objects (``GameSpec.check``: a troll level's one avatar)
    do not fail the level; their issues are ``level.unmet`` (the editor opens an
    unfinished level so it can be finished).
    """
    c = _Checker(text, path)
    if _prescan(c, text):
        return None, c.issues
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        line, msg = _syntax_line(exc, text)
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
    depth, oversized = _shape(data)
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
    for i, params in enumerate(objects):  # references to other objects by name
        if params is None:
            continue
        for key in getattr(params, "references", lambda: ())():
            ref = getattr(params, key)
            if ref is not None and ref not in names:
                c.add(("objects", i, key), f"no object is named {ref!r}{suggest(ref, names)}")
    if not c.issues:
        _check_chains(c, objects, names)
    if c.issues:
        return None, _cap(c.issues)
    _check_values(c, Assets(Path(path).parent, spec.assets), settings, objects, deep)
    unmet: list[Issue] = []
    if not c.issues and spec.check is not None:  # the game's rules between sound objects
        rc = c
        if not rules:  # reported apart, on the level
            rc = _Checker(text, path)
            rc.lines = c.lines
        try:
            spec.check(objects, lambda loc, message: rc.add(tuple(loc), message))
        except Exception as exc:  # a plugin's bug is one line naming it, not a traceback
            c.add(("level", "game"), f"game {spec.name!r}: its check() failed "
                  f"({type(exc).__name__}: {exc}); the plugin that registers it is broken")
        unmet = rc.issues if not rules else []
    if c.issues:
        return None, _cap(c.issues)
    level = Level(Path(path), header, spec, settings, objects)
    level.unmet = _cap(unmet) if unmet else []
    return level, []


def _chain_keys(params) -> tuple:
    return getattr(params, "chains", lambda: ())() if params is not None else ()


def _check_chains(c: _Checker, objects: list, names: dict[str, int]) -> None:
    """Hierarchies by reference (``parent``): no loops, at most MAX_CHAIN_DEPTH deep.

    Linear in the number of objects: each object's depth is found once, walking up
    until an object whose depth is known (iteratively, so any length is safe).
    """
    limit = schema.MAX_CHAIN_DEPTH
    for key in sorted({k for p in objects for k in _chain_keys(p)}):
        up: dict[int, int] = {}  # object -> the object its key names, when that has the key
        for i, p in enumerate(objects):
            ref = getattr(p, key, None) if key in _chain_keys(p) else None
            if ref is not None and key in _chain_keys(objects[names[ref]]):
                up[i] = names[ref]
        depth: dict[int, int] = {}  # object -> ancestors above it; -1 once reported
        for start in up:
            path, on_path, j = [], set(), start
            while j in up and j not in depth and j not in on_path:
                on_path.add(j)
                path.append(j)
                j = up[j]
            if j in on_path:  # walked into its own path: a loop
                loop = path[path.index(j):] + [j]
                shown = " -> ".join(objects[q].name or f"objects[{q}]" for q in loop)
                c.add(("objects", loop[0], key), f"{key} chain loops ({shown})")
                base = -1
            else:
                base = depth.get(j, 0)
            for q in reversed(path):
                base = base + 1 if base >= 0 else -1
                depth[q] = base
                if base == limit + 1:  # the first too deep on this branch, once
                    c.add(("objects", q, key), f"{limit + 1} {key}s above this object; "
                          f"a {key} chain may be at most {limit} deep")


def _cap(issues: list[Issue]) -> list[Issue]:
    issues = sorted(issues, key=lambda i: (i.message.startswith("stopped after"), i.line or 0))
    if len(issues) > MAX_ISSUES:
        rest = len(issues) - MAX_ISSUES
        issues = issues[:MAX_ISSUES] + [Issue(issues[0].path, None, "", f"... {rest} more")]
    return issues


def _check_values(c: _Checker, assets: Assets, settings, objects, deep: bool) -> None:
    """Generic checks over every validated value: assets, counts, finite numbers."""
    total, first_count = 0, None
    seen: dict[tuple, str | None] = {}  # (ref, category) -> problem; objects share textures
    tables = [(("settings",), settings)] + [(("objects", i), p) for i, p in enumerate(objects)]
    for prefix, model in tables:
        for loc, value, meta in schema.walk(model):
            loc = prefix + loc
            if isinstance(value, float) and not math.isfinite(value):
                c.add(loc, f"expected a finite number, got {value}")
            elif isinstance(value, int | float) and not isinstance(value, bool):
                b = schema.bounds(meta)
                if not schema.within(value, b):  # a narrower Field() bound pydantic let pass
                    c.add(loc, f"expected a number {range_words(b)}, got {show(value)}")
                if isinstance(value, int) and schema.has_marker(meta, schema.COUNT):
                    total += value
                    first_count = first_count or (loc if value else None)
            elif isinstance(value, str) and schema.has_marker(meta, schema.ASSET):
                key = (value, schema.asset_category(meta))
                if key not in seen:
                    seen[key] = check_asset(value, assets, key[1], deep)
                problem = seen[key]
                if problem:
                    c.add(loc, problem)
    if total > schema.MAX_TOTAL_COUNT:
        c.add(
            first_count,
            f"the level asks for {total} things in all its counts; "
            f"at most {schema.MAX_TOTAL_COUNT} together",
        )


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
        hint = "" if path.suffix else " (shipped levels are listed by: python -m game levels)"
        return None, Issue(p, None, "", f"level file not found{hint}")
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


def check_file(path: str | os.PathLike, deep: bool = False) -> tuple[Level | None, list[Issue]]:
    """Read and validate a level file: (level, []) or (None, issues); ``deep``: see
    :func:`check_text`.

    ``path`` may also name a shipped level (``space/level1``; ``python -m game levels``).
    """
    path = level_path(path)
    text, issue = read_level_text(path)
    if issue:
        return None, [issue]
    return check_text(text, path, deep)


def _raise(issues: list[Issue]):
    more = len(issues) - 1
    suffix = f" (and {more} more; run: python -m game validate)" if more else ""
    raise UserError(f"{issues[0]}{suffix}")


def parse_level(text: str, path, rules: bool = True) -> Level:
    """Validate level text; raise UserError naming ``path``, the line and the field.

    ``rules``: see :func:`check_text`."""
    level, issues = check_text(text, path, rules=rules)
    if issues:
        _raise(issues)
    return level


def load_level(path: str | os.PathLike) -> Level:
    """Read and validate a level file; UserError (one line) if anything is wrong."""
    level, issues = check_file(path)
    if issues:
        _raise(issues)
    return level
