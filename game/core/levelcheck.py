"""The checks of a level file: the issues found, bounds kept before the TOML parser,
and the generic checks after pydantic.

:func:`game.core.level.check_text` runs them in order. Before parsing, a scan of the
text keeps what ``tomllib`` cannot bound itself (a line's length, a dotted key's
parts, their prefixes in all); after it, the shape of the data (nesting, a table's
keys, an array's items) before pydantic sees it, whose errors for a table of 300,000
unknown keys would take gigabytes.

The value checks are generic over the schema (``game.core.schema``): pydantic
validates each table strictly (``"5"`` is not a number, ``5.5`` not an integer), then
a walk over the validated values finds asset references (which must stay inside
``assets/`` or the level's folder), counts (summed against a level-wide budget) and
non-finite numbers; ``parent`` chains between objects may not loop or run too deep.
Every problem is an :class:`Issue` naming the file, the field and its line.
"""

from __future__ import annotations

import json
import math
import os
import re
import tomllib
from dataclasses import dataclass, field

from pydantic import ValidationError

from game.core import schema
from game.core.assetcheck import KIND_OF_CATEGORY, Checked, inspect_file, kind_of
from game.core.assetref import check_asset
from game.core.assets import Assets
from game.core.errors import escape_controls
from game.core.levelmsg import dotted, explain, key_lines, line_of, range_words, scan_keys, show

MAX_OBJECTS = 10_000  # objects a level may place
MAX_ISSUES = 50  # problems reported per file; more are summarised
MAX_DEPTH = 16  # arrays and tables inside each other; a level needs about 5
MAX_LINE_CHARS = 10_000  # characters in one line; inline tables and keys are one line
MAX_KEY_PREFIXES = 100_000  # dotted-key prefixes in a file (a.b.c = 1 has 2)
MAX_TABLE_KEYS = 1000  # keys in one table; the largest schema table has about 25
MAX_ARRAY_ITEMS = MAX_OBJECTS  # items in one array; [[objects]] is the longest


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


def _strict_json(data) -> str:
    """Level data as JSON, for strict validation (TOML dates become tables, never text)."""
    return json.dumps(data, default=lambda v: {"$toml_date": str(v)}, allow_nan=True)


class Checker:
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


# -- before pydantic: what the TOML parser does not bound ----------------------------------
def shape_of(value) -> tuple[int, tuple[str, int, tuple] | None]:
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


def syntax_line(exc: tomllib.TOMLDecodeError, text: str) -> tuple[int | None, str]:
    """(the line, the message) of a TOML syntax error; a cut-off file is said to be."""
    msg = str(exc)
    m = re.search(r"\(at line (\d+), column \d+\)", msg)
    if m:
        return int(m.group(1)), msg
    if "end of document" in msg:
        return text.count("\n") + 1, msg + " (the file may be truncated)"
    return None, msg


def prescan(c: Checker, text: str) -> bool:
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


# -- after pydantic: between objects and over every value --------------------------------
def _chain_keys(params) -> tuple:
    return getattr(params, "chains", lambda: ())() if params is not None else ()


def check_chains(c: Checker, objects: list, names: dict[str, int]) -> None:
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


def capped(issues: list[Issue]) -> list[Issue]:
    """The issues by line, at most MAX_ISSUES of them and a count of the rest."""
    issues = sorted(issues, key=lambda i: (i.message.startswith("stopped after"), i.line or 0))
    if len(issues) > MAX_ISSUES:
        rest = len(issues) - MAX_ISSUES
        issues = issues[:MAX_ISSUES] + [Issue(issues[0].path, None, "", f"... {rest} more")]
    return issues


MAX_LEVEL_BYTES = 192 * 1024 * 1024  # bytes; what a level's assets and objects may hold
BUDGET_PARTS = {"image": "textures", "heightmap": "height maps", "mesh": "meshes",
                "model": "models", "sound": "sounds"}


class Budget:
    """The bytes a level holds once loaded, by part, and where the sum passed the limit."""

    def __init__(self):
        self.parts: dict[str, int] = {}
        self.files: set[str] = set()  # every file once, however many objects name it
        self.over: tuple | None = None  # the loc whose bytes passed MAX_LEVEL_BYTES

    @property
    def total(self) -> int:
        return sum(self.parts.values())

    def add(self, part: str, n: int, loc: tuple) -> None:
        self.parts[part] = self.parts.get(part, 0) + n
        if self.over is None and self.total > MAX_LEVEL_BYTES:
            self.over = loc

    def add_file(self, real: str, part: str, n: int, loc: tuple) -> None:
        """A file's bytes, the first time any table names it."""
        if real not in self.files:
            self.files.add(real)
            self.add(part, n, loc)

    def message(self) -> str:
        mb = 1024 * 1024
        parts = ", ".join(f"{name} {n / mb:.0f} MB" for name, n in
                          sorted(self.parts.items(), key=lambda kv: -kv[1]) if n >= mb)
        return (f"the level would hold {self.total / mb:.0f} MB once loaded ({parts}); "
                f"a level may hold at most {MAX_LEVEL_BYTES // mb} MB")


@dataclass
class TableStats:
    """What the value checks found in one table, kept with the level so that an edit of
    one object re-checks that object alone (the editor)."""

    count: int = 0  # its Count keys summed
    first_count: tuple | None = None  # where its first non-zero Count key is, in the table
    memory: int = 0  # bytes the object holds itself (GameObject.memory)
    files: dict = field(default_factory=dict)  # real path -> (budget part, bytes, key)


def check_table(c: Checker, assets: Assets, prefix: tuple, model, spec,
                seen: dict) -> TableStats:
    """The generic checks of one validated table (the settings or one object)."""
    out = TableStats()
    if prefix[0] == "objects":
        out.memory = spec.kinds[model.kind].memory(model)
    for key_loc, value, meta in schema.walk(model):  # stats keep locations in the table
        loc = prefix + key_loc  # (the editor moves tables); issues name the whole path
        if isinstance(value, float) and not math.isfinite(value):
            c.add(loc, f"expected a finite number, got {value}")
        elif isinstance(value, int | float) and not isinstance(value, bool):
            b = schema.bounds(meta)
            if not schema.within(value, b):  # a narrower Field() bound pydantic let pass
                c.add(loc, f"expected a number {range_words(b)}, got {show(value)}")
            if isinstance(value, int) and schema.has_marker(meta, schema.COUNT):
                out.count += value
                out.first_count = out.first_count or (key_loc if value else None)
        elif isinstance(value, str) and schema.has_marker(meta, schema.ASSET):
            category = schema.asset_category(meta)
            key = (value, category)
            if key not in seen:
                seen[key] = check_asset(value, assets, category)
            problem, held = seen[key]
            if problem:
                c.add(loc, problem)
            kind = KIND_OF_CATEGORY.get(category) or kind_of(value) or "image"
            part = BUDGET_PARTS.get(kind, "other files")
            for real, n in held.items():
                out.files.setdefault(real, (part, n, key_loc))
    return out


def check_values(c: Checker, assets: Assets, settings, objects, spec,
                 known: list | None = None) -> list[TableStats]:
    """Generic checks over every validated value: assets, counts, finite numbers, the
    count of each kind, and the memory budget of assets, sounds and objects; the
    stats of each table (settings first, then the objects).

    Every asset is checked as the game loads it (header, then a whole decode): one
    check path for ``validate`` and every command that loads a level. Checking stops
    after MAX_ISSUES problems. ``known`` holds the stats of tables checked before
    (None where a table changed): those are not checked again.
    """
    seen: dict[tuple, tuple] = {}  # (ref, category) -> (problem, files); shared textures
    tables = [(("settings",), settings)] + [(("objects", i), p) for i, p in enumerate(objects)]
    stats: list[TableStats] = []
    for k, (prefix, model) in enumerate(tables):
        if known is not None and known[k] is not None:
            stats.append(known[k])
            continue
        if len(c.issues) >= MAX_ISSUES:
            c.add((), f"stopped after {MAX_ISSUES} problems; fix these first")
            return stats
        stats.append(check_table(c, assets, prefix, model, spec, seen))
    check_kind_counts(c, objects, spec)
    budget = Budget()
    total, first_count = 0, None
    for (prefix, _), st in zip(tables, stats, strict=True):
        total += st.count
        if first_count is None and st.first_count is not None:
            first_count = prefix + st.first_count
        if st.memory:
            budget.add("objects", st.memory, prefix)
        for real, (part, n, loc) in st.files.items():
            budget.add_file(real, part, n, prefix + loc)
    check_sounds(c, assets, spec, budget)
    if total > schema.MAX_TOTAL_COUNT:
        c.add(
            first_count,
            f"the level asks for {total} things in all its counts; "
            f"at most {schema.MAX_TOTAL_COUNT} together",
        )
    if budget.over is not None and not c.issues:
        c.add(budget.over, budget.message())
    return stats


def check_kind_counts(c: Checker, objects, spec) -> None:
    """No kind placed more often than its ``max_count`` (what a step can carry)."""
    counts: dict[str, list[int]] = {}
    for i, p in enumerate(objects):
        counts.setdefault(p.kind, []).append(i)
    for kind, where in counts.items():
        most = spec.kinds[kind].max_count
        if len(where) > most:
            c.add(("objects", where[most], "kind"),
                  f"{len(where)} objects of kind {kind!r}, a level may place at most {most}")


def check_sounds(c: Checker, assets: Assets, spec, budget: Budget) -> None:
    """The game's sounds as this level finds them (its own folder first): each checked
    and decoded, and counted in the budget, at the line that names the game."""
    names = sorted(set(spec.sounds.values()) | {f"music_{spec.name}"})
    for name in names:
        path = assets.find(name, "sounds")
        if path is None:  # a missing sound is silence, not an error
            continue
        try:
            found = inspect_file(path, "sound")
        except OSError as exc:
            found = Checked(f"cannot read it ({exc.strerror or exc})")
        if found.problem:
            c.add(("level", "game"), f"the game's sound {name!r} ({path}): {found.problem}")
        elif not name.startswith("music_"):  # music is streamed, never held whole
            budget.add_file(os.path.realpath(path), "sounds", found.bytes, ("level", "game"))
