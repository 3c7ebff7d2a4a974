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

    level.toml: objects[1].radius: expected a number > 0 and <= 1000000, got -3 (line 12)
 :func:`check_file`
returns every problem instead (``python -m game validate``).

The checks are generic over the schema (``game.core.schema``): pydantic validates
each table strictly (``"5"`` is not a number, ``5.5`` not an integer), then a walk
over the validated values finds asset references (which must stay inside ``assets/``
or the level's folder), counts (summed against a level-wide budget) and non-finite
numbers. Nothing in a level is ever executed.
"""

from __future__ import annotations

import difflib
import json
import math
import os
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path

from pydantic import Field, ValidationError

from game.core import schema
from game.core.errors import UserError
from game.core.schema import Model, Name
from game.core.world import World

MAX_FILE_BYTES = 4 * 1024 * 1024  # bytes; a level is text written by a person
MAX_OBJECTS = 10_000  # objects a level may place
MAX_ISSUES = 50  # problems reported per file; more are summarised
MAX_DEPTH = 16  # arrays and tables inside each other; a level needs about 5
MAX_ASSET_BYTES = 64 * 1024 * 1024  # bytes; one referenced asset file
MAX_IMAGE_SIDE = 8192  # pixels; a referenced PNG's width or height
MAX_IMAGE_PIXELS = 4096 * 4096  # pixels; a referenced PNG's width * height
ASSETS_DIR = Path(__file__).resolve().parents[2] / "assets"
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
        line = f" (line {self.line})" if self.line and "line" not in self.message else ""
        where = f"{self.path}: {self.loc}" if self.loc else str(self.path)
        return f"{where}: {self.message}{line}"


class Level:
    """A validated level: header, settings and object params, not yet a world."""

    def __init__(self, path: Path, header: LevelHeader, spec, settings, objects: list):
        self.path = path
        self.header = header
        self.spec = spec  # game.registry.GameSpec
        self.settings = settings
        self.objects = objects  # validated Params, in file order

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

    def build(self, seed: int | None = None) -> World:
        """A fresh world with every object joined and the game's rules installed.

        ``world.level_objects[i]`` is the object made from ``objects[i]`` (the editor
        uses it). A kind that rejects its params raises UserError; nothing is shared
        with an earlier world, so a failed build leaves no half-loaded state behind.
        """
        seed = self.header.seed if seed is None else seed
        world = World(seed=seed, game=self.header.game)
        world.level_path = self.path
        world.assets_dir = self.path.parent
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
        try:
            self.spec.setup(world, self.settings, by_name)
        except (ValueError, ArithmeticError) as exc:
            raise UserError(f"{self.path}: {exc}") from None
        return world


# -- where keys are: a small scan of the TOML text ---------------------------------------
_BARE = r"[A-Za-z0-9_\-]+|\"[^\"]*\"|'[^']*'"
_KEY_RE = re.compile(rf"^\s*((?:{_BARE})(?:\s*\.\s*(?:{_BARE}))*)\s*=")
_AOT_RE = re.compile(rf"^\s*\[\[\s*((?:{_BARE})(?:\s*\.\s*(?:{_BARE}))*)\s*\]\]")
_TABLE_RE = re.compile(rf"^\s*\[\s*((?:{_BARE})(?:\s*\.\s*(?:{_BARE}))*)\s*\]")
_PART_RE = re.compile(_BARE)


def _parts(dotted: str) -> list[str]:
    return [p.strip("\"'") for p in _PART_RE.findall(dotted)]


def key_lines(text: str) -> dict[tuple, int]:
    """Map key paths like ("objects", 2, "radius") to their 1-based line numbers.

    Table headers map to their own line (("objects", 2) is the third ``[[objects]]``).
    Keys inside inline tables and arrays are not mapped; :func:`line_of` falls back to
    the enclosing key.
    """
    lines: dict[tuple, int] = {}
    arrays: dict[tuple, int] = {}  # array-of-tables path -> current index
    table: tuple = ()
    in_string = None
    for n, line in enumerate(text.splitlines(), 1):
        if in_string:
            if line.count(in_string) % 2 == 1:
                in_string = None
            continue
        m = _AOT_RE.match(line)
        if m:
            path = _resolve(_parts(m.group(1)), arrays)
            arrays[path] = arrays.get(path, -1) + 1
            table = path + (arrays[path],)
            lines.setdefault(path, n)
            lines[table] = n
            continue
        m = _TABLE_RE.match(line)
        if m:
            table = _resolve(_parts(m.group(1)), arrays)
            lines[table] = n
            continue
        m = _KEY_RE.match(line)
        if m:
            lines.setdefault(table + tuple(_parts(m.group(1))), n)
            rest = line[m.end() :]
            for quote in ('"""', "'''"):
                if rest.count(quote) % 2 == 1:
                    in_string = quote
    return lines


def _resolve(parts: list[str], arrays: dict[tuple, int]) -> tuple:
    """A header's path with the current index of every array of tables on the way."""
    out: tuple = ()
    for i, part in enumerate(parts):
        out += (part,)
        if out in arrays and i < len(parts) - 1:
            out += (arrays[out],)
    return out


def line_of(lines: dict[tuple, int], loc: tuple) -> int | None:
    """The line of ``loc`` or of its nearest enclosing key or table."""
    loc = tuple(loc)
    while loc:
        if loc in lines:
            return lines[loc]
        loc = loc[:-1]
    return None


def dotted(loc) -> str:
    """("objects", 2, "position", 0) -> "objects[2].position[0]"."""
    out = ""
    for part in loc:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


# -- what pydantic's errors mean for someone editing a TOML file ------------------------
_EXPECTED = {
    "float_type": "a number",
    "float_parsing": "a number",
    "int_type": "an integer",
    "int_parsing": "an integer",
    "int_from_float": "an integer",
    "string_type": "text in quotes",
    "bool_type": "true or false",
    "bool_parsing": "true or false",
    "list_type": "an array [...]",
    "tuple_type": "an array [...]",
    "dict_type": "a table",
    "model_type": "a table",
    "model_attributes_type": "a table",
}


def show(value) -> str:
    """A value as its TOML type and a short text."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, dict):
        return "a table" if set(value) != {"$toml_date"} else f"the date {value['$toml_date']}"
    if isinstance(value, list):
        return f"an array of {len(value)}"
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def num(x) -> str:
    """A bound as people write it: 1000000, not 1e+06."""
    if isinstance(x, float) and x.is_integer() and abs(x) < 1e16:
        return str(int(x))
    return str(x)


def range_words(b: dict) -> str:
    """">= 0 and <= 60" for the bounds of a number."""
    lo = f">= {num(b['ge'])}" if "ge" in b else (f"> {num(b['gt'])}" if "gt" in b else "")
    hi = f"<= {num(b['le'])}" if "le" in b else (f"< {num(b['lt'])}" if "lt" in b else "")
    return " and ".join(x for x in (lo, hi) if x)


def _bound(ctx: dict) -> str:
    for key, op in (("ge", ">="), ("gt", ">"), ("le", "<="), ("lt", "<")):
        if key in ctx:
            return f"{op} {num(ctx[key])}"
    return ""


def suggest(word: str, choices) -> str:
    """' (did you mean 'x'?)' for the closest choice, or a list of them if none is close."""
    choices = sorted(str(c) for c in choices)
    if not choices:
        return ""
    close = difflib.get_close_matches(str(word), choices, n=1, cutoff=0.6)
    if close:
        return f" (did you mean {close[0]!r}?)"
    if len(choices) <= 12:
        return f" (expected one of: {', '.join(choices)})"
    return ""


def explain(err: dict, model: type) -> str:
    """What was expected, in words, for one pydantic error."""
    kind, ctx, value = err["type"], err.get("ctx") or {}, err.get("input")
    loc = tuple(err["loc"])
    if kind == "extra_forbidden":
        parent = schema.annotation_at(model, loc[:-1]) if loc[:-1] else (model, [])
        fields = parent[0].model_fields if parent and schema.is_model(parent[0]) else {}
        return f"unknown key {loc[-1]!r}{suggest(loc[-1], fields)}"
    if kind == "missing":
        if loc and isinstance(loc[-1], int):
            found = schema.annotation_at(model, loc[:-1])
            n = len(found[0].__args__) if found and hasattr(found[0], "__args__") else "more"
            return f"too few values: expected {n}"
        return "required key is missing"
    if kind in _EXPECTED:
        return f"expected {_EXPECTED[kind]}, got {show(value)}"
    if kind in ("greater_than", "greater_than_equal", "less_than", "less_than_equal"):
        found = schema.annotation_at(model, loc)
        rng = range_words(schema.bounds(found[1]) if found else {}) or _bound(ctx)
        return f"expected a number {rng}, got {show(value)}"
    if kind == "finite_number":
        return f"expected a finite number, got {show(value)}"
    if kind in ("too_long", "too_short"):
        what = "entries" if err["msg"].startswith("List") else "values"
        limit = ctx.get("max_length") if kind == "too_long" else ctx.get("min_length")
        word = "at most" if kind == "too_long" else "at least"
        got = ctx.get("actual_length", "")
        return f"expected {word} {limit} {what}, got {got}".rstrip(", got")
    if kind == "string_too_long":
        return f"expected at most {ctx.get('max_length')} characters"
    if kind == "string_too_short":
        n = ctx.get("min_length")
        return "must not be empty" if n == 1 else f"expected at least {n} characters"
    if kind == "string_pattern_mismatch":
        return f"expected letters, digits, _ or - only, got {show(value)}"
    if kind == "literal_error":
        return f"expected {ctx.get('expected', '')}, got {show(value)}"
    if kind == "value_error":
        return str(ctx.get("error", err["msg"]))
    return f"{err['msg'][0].lower()}{err['msg'][1:]}, got {show(value)}"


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
            for err in exc.errors():
                self.add(prefix + tuple(err["loc"]), explain(err, model))
            return None


def _depth(value, limit: int = 64) -> int:
    """How deeply arrays and tables nest (counting stops past ``limit``)."""
    stack, deepest = [(value, 0)], 0
    while stack:
        item, d = stack.pop()
        deepest = max(deepest, d)
        if d > limit:
            break
        if isinstance(item, dict):
            stack.extend((v, d + 1) for v in item.values())
        elif isinstance(item, list):
            stack.extend((v, d + 1) for v in item)
    return deepest


def _syntax_line(exc: tomllib.TOMLDecodeError, text: str) -> tuple[int | None, str]:
    msg = str(exc)
    m = re.search(r"\(at line (\d+), column \d+\)", msg)
    if m:
        return int(m.group(1)), msg
    if "end of document" in msg:
        return text.count("\n") + 1, msg + " (the file may be truncated)"
    return None, msg


def check_text(text: str, path) -> tuple[Level | None, list[Issue]]:
    """Validate level text: (the level, []) or (None, every issue found)."""
    from game.registry import games

    c = _Checker(text, path)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        line, msg = _syntax_line(exc, text)
        c.add((), f"invalid TOML: {msg}", line)
        return None, c.issues
    except RecursionError:
        c.add((), f"arrays or tables nested deeper than {MAX_DEPTH} levels")
        return None, c.issues
    if _depth(data) > MAX_DEPTH:
        c.add((), f"arrays or tables nested deeper than {MAX_DEPTH} levels")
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
    registry = games()
    if header.game not in registry:
        c.add(("level", "game"), f"unknown game {header.game!r}{suggest(header.game, registry)}")
        return None, c.issues
    spec = registry[header.game]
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
    if c.issues:
        return None, _cap(c.issues)
    _check_values(c, Path(path).parent, settings, objects)
    if c.issues:
        return None, _cap(c.issues)
    return Level(Path(path), header, spec, settings, objects), []


def _cap(issues: list[Issue]) -> list[Issue]:
    issues = sorted(issues, key=lambda i: (i.message.startswith("stopped after"), i.line or 0))
    if len(issues) > MAX_ISSUES:
        rest = len(issues) - MAX_ISSUES
        issues = issues[:MAX_ISSUES] + [Issue(issues[0].path, None, "", f"... {rest} more")]
    return issues


def _check_values(c: _Checker, level_dir: Path, settings, objects) -> None:
    """Generic checks over every validated value: assets, counts, finite numbers."""
    total, first_count = 0, None
    seen: dict[str, str | None] = {}  # ref -> problem; many objects share a texture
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
                if value not in seen:
                    seen[value] = check_asset(value, level_dir)
                problem = seen[value]
                if problem:
                    c.add(loc, problem)
    if total > schema.MAX_TOTAL_COUNT:
        c.add(
            first_count,
            f"the level asks for {total} things in all its counts; "
            f"at most {schema.MAX_TOTAL_COUNT} together",
        )


def _inside(path: Path, roots) -> bool:
    real = Path(os.path.realpath(path))
    return any(real == r or r in real.parents for r in roots)


def asset_candidates(ref: str, level_dir: Path) -> list[Path]:
    """Existing files a reference may mean, in the level folder and under assets/."""
    found = []
    for root in (Path(level_dir), ASSETS_DIR):
        p = root / ref
        if os.path.lexists(p):
            found.append(p)
        if not Path(ref).suffix:
            if p.parent.is_dir():
                found += sorted(p.parent.glob(glob_escape(p.name) + ".*"))
            if "/" not in ref and root.is_dir():
                found += sorted(root.glob(f"*/{glob_escape(ref)}.*"))
    return found


def glob_escape(name: str) -> str:
    """Names are plain (letters, digits, _ . -), so only [ would matter; be safe anyway."""
    return re.sub(r"([\[\]*?])", r"[\1]", name)


def check_asset(ref: str, level_dir: Path) -> str | None:
    """Why an asset reference is unsafe or broken, or None if it is fine.

    Every file it may resolve to must really be (after following links) inside
    ``assets/`` or the level's folder. A reference with a file extension must exist;
    a bare name (``sun``) names a generated asset the renderer finds by its category
    (``assets/textures/sun.png``) and may be missing here.
    """
    roots = [Path(os.path.realpath(r)) for r in (level_dir, ASSETS_DIR)]
    candidates = asset_candidates(ref, level_dir)
    for p in candidates:
        if not _inside(p, roots):
            return f"{ref!r} is a link that leads outside assets/ and the level folder"
    files = [p for p in candidates if p.is_file()]
    if Path(ref).suffix and not files:
        return f"asset {ref!r} not found in the level folder or assets/"
    for p in files:
        size = p.stat().st_size
        if size > MAX_ASSET_BYTES:
            return f"asset {ref!r} is {size} bytes, at most {MAX_ASSET_BYTES}"
        if p.suffix.lower() == ".png":
            problem = _check_png(p)
            if problem:
                return f"asset {ref!r}: {problem}"
    return None


def _check_png(p: Path) -> str | None:
    """Read only the PNG header: reject images too large to decode."""
    with open(p, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return "not a PNG file"
    w, h = int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")
    if w > MAX_IMAGE_SIDE or h > MAX_IMAGE_SIDE or w * h > MAX_IMAGE_PIXELS:
        return f"{w}x{h} pixels, at most {MAX_IMAGE_SIDE} a side and {MAX_IMAGE_PIXELS} in all"
    return None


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
        return None, Issue(p, None, "", "level file not found")
    except OSError as exc:
        return None, Issue(p, None, "", f"cannot read level file ({exc.strerror})")
    if not raw.strip():
        return None, Issue(p, None, "", "empty file (expected a [level] table)")
    if b"\x00" in raw:
        return None, Issue(p, None, "", "not a text file (contains NUL bytes)")
    try:
        return raw.decode("utf-8"), None
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        return None, Issue(p, line, "", "not a text file (invalid UTF-8)")


def check_file(path: str | os.PathLike) -> tuple[Level | None, list[Issue]]:
    """Read and validate a level file: (level, []) or (None, issues)."""
    path = Path(path)
    text, issue = read_level_text(path)
    if issue:
        return None, [issue]
    return check_text(text, path)


def _raise(issues: list[Issue]):
    more = len(issues) - 1
    suffix = f" (and {more} more; run: python -m game validate)" if more else ""
    raise UserError(f"{issues[0]}{suffix}")


def parse_level(text: str, path) -> Level:
    """Validate level text; raise UserError naming ``path``, the line and the field."""
    level, issues = check_text(text, path)
    if issues:
        _raise(issues)
    return level


def load_level(path: str | os.PathLike) -> Level:
    """Read and validate a level file; UserError (one line) if anything is wrong."""
    level, issues = check_file(path)
    if issues:
        _raise(issues)
    return level
