"""Level error messages: where a key stands in the TOML text, and what was expected.

``key_lines`` maps every key path to its line so an error can name the line;
``explain`` turns a pydantic error into words a level author understands, with a
"did you mean" suggestion for unknown keys.
"""

from __future__ import annotations

import difflib
import json
import re
import tomllib
from dataclasses import dataclass

from game.core import schema

_BASIC = r'"(?:[^"\\\n]|\\.)*"'  # a basic string key, escapes included
_BARE = rf"[A-Za-z0-9_\-]+|{_BASIC}|'[^'\n]*'"
_CHAIN = rf"(?:{_BARE})(?:[ \t]*\.[ \t]*(?:{_BARE}))*"
_KEY_RE = re.compile(rf"^\s*({_CHAIN})\s*=")
_AOT_RE = re.compile(rf"^\s*\[\[\s*({_CHAIN})\s*\]\]")
_TABLE_RE = re.compile(rf"^\s*\[\s*({_CHAIN})\s*\]")
_PART_RE = re.compile(_BARE)
# Wherever TOML lets a key start (line start, a table header, an inline table), the
# pre-scan looks for a dotted key; inside strings it may find one too (harmless: a
# longer-than-allowed "key" in text is only counted, and no text field is that long).
_ANY_KEY_RE = re.compile(
    rf"(?:^[ \t]*\[\[?[ \t]*({_CHAIN})[ \t]*\])|(?:(?:^|[{{,])[ \t]*({_CHAIN})[ \t]*=)",
    re.MULTILINE,
)


def _part(text: str) -> str:
    """One key part as TOML reads it: quotes removed, escapes decoded."""
    if text.startswith('"'):
        try:
            return tomllib.loads(f"k = {text}")["k"]
        except (tomllib.TOMLDecodeError, ValueError):
            return text[1:-1]
    return text.strip("'")


def _parts(dotted: str) -> list[str]:
    return [_part(p) for p in _PART_RE.findall(dotted)]


@dataclass
class KeyScan:
    """What :func:`scan_keys` found: the first place each bound is passed, by line."""

    long_line: tuple[int, int] | None = None  # (characters, line) of the first long line
    deep_key: tuple[int, int] | None = None  # (parts, line) of the first too-long key
    prefixes_line: int | None = None  # where all dotted keys' prefixes passed the limit


def scan_keys(text: str, max_chars: int, max_parts: int, max_prefixes: int) -> KeyScan:
    """Measure the text before a TOML parser sees it, in one linear pass.

    tomllib keeps a record for every prefix of every dotted key (``a.b.c = 1``
    costs ``a`` and ``a.b``), and building them for one key of 20,000 parts takes
    gigabytes; so the parts of each key, and all prefixes together, are counted here
    first, with the length of the longest line (TOML ends lines at \\n only).
    """
    scan = KeyScan()
    lines = text.split("\n")
    if max(map(len, lines)) > max_chars:
        n = next(i for i, line in enumerate(lines, 1) if len(line) > max_chars)
        scan.long_line = (len(lines[n - 1]), n)
        return scan
    prefixes = 0
    for m in _ANY_KEY_RE.finditer(text):
        chain = m.group(1) or m.group(2)
        if "." not in chain:
            continue
        parts = len(_PART_RE.findall(chain))
        prefixes += parts - 1
        if parts > max_parts:
            scan.deep_key = (parts, text.count("\n", 0, m.start()) + 1)
            return scan
        if prefixes > max_prefixes:
            scan.prefixes_line = text.count("\n", 0, m.start()) + 1
            return scan
    return scan


def key_lines(text: str) -> dict[tuple, int]:
    """Map key paths like ("objects", 2, "radius") to their 1-based line numbers.

    Table headers map to their own line (("objects", 2) is the third ``[[objects]]``).
    Keys inside inline tables and arrays are not mapped; :func:`line_of` falls back to
    the enclosing key. Lines are counted as TOML counts them: a U+2028 or U+0085 in a
    comment or a string ends no line.
    """
    lines: dict[tuple, int] = {}
    arrays: dict[tuple, int] = {}  # array-of-tables path -> current index
    table: tuple = ()
    in_string = None
    for n, line in enumerate(text.split("\n"), 1):  # TOML ends lines at \n only (not U+2028)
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


_BARE_KEY = re.compile(r"^[A-Za-z0-9_\-]+$")


def dotted(loc) -> str:
    """("objects", 2, "position", 0) -> "objects[2].position[0]".

    A key that is not bare is written quoted, as TOML would (``settings."a b"``), with
    control characters escaped (``"\\u001b[2J"``), so no key can split or colour a line.
    """
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
            continue
        text = str(part)
        if not _BARE_KEY.match(text):
            text = json.dumps(text)
        out += f".{text}" if out else text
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
        what = "an integer" if isinstance(value, int) and found and found[0] is int else "a number"
        return f"expected {what} {rng}, got {show(value)}"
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
