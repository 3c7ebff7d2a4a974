"""How one key of a level reads in the docs: its type, unit, range and default, in TOML.

The words a reader of TOML thinks in (``number``, ``array of 3 numbers``, ``0 ≤ x ≤
1``), a value written as one line of TOML (:func:`toml_value`, which the editor and
the template write with too), example entries made from a model's examples and
defaults, and a model's keys as a Markdown table (:func:`key_table`, which docs/api.md
uses as well). Apart from :mod:`game.leveldoc.reference` because it describes any
pydantic model, not the documents made of them.
"""

from __future__ import annotations

import inspect
import re
from typing import Literal, get_args, get_origin

import tomlkit
from pydantic_core import PydanticUndefined

from game.core import schema

_SHORT_UNIT_RE = re.compile(r",\s+(m/s\^2|m/s|m|s|deg/s|deg|kg)(?=[\s.,;)]|$)")
_UNIT_RE = re.compile(
    r"\b(units/s\^2|units/s|units|m/s\^2|m/s|metres|meters|seconds|degrees/s|degrees|radians"
    r"|pixels|cells|Hz|per second)\b",
    re.IGNORECASE,
)


def num(x) -> str:
    if isinstance(x, float) and x.is_integer() and abs(x) < 1e16:
        return str(int(x))
    return str(x)


def type_text(ann, meta) -> str:
    """A field's type as a reader of TOML thinks of it."""
    tp, meta, optional = schema.unwrap(ann, meta)
    text = _type_text(tp, meta)
    return f"{text} (optional)" if optional else text


def _type_text(tp, meta) -> str:
    origin, args = get_origin(tp), get_args(tp)
    if schema.has_marker(meta, schema.ASSET):
        from game.core.assets import NOUNS

        category = schema.asset_category(meta)
        return f"{NOUNS[category]} reference" if category in NOUNS else "asset reference"
    if schema.has_marker(meta, schema.COUNT):
        return "count (integer)"
    if tp is bool:
        return "true/false"
    if tp is int:
        return "integer"
    if tp is float:
        return "number"
    if tp is str:
        return "name" if any(getattr(m, "pattern", None) for m in meta) else "text"
    if origin is Literal:
        return "one of " + ", ".join(f'"{a}"' for a in args)
    if origin is tuple and args:
        inner = {_type_text(*schema.unwrap(a)[:2]) for a in args}
        word = inner.pop() if len(inner) == 1 else "value"
        return f"array of {len(args)} {word}s"
    if origin is list and args:
        inner_tp, inner_meta, _ = schema.unwrap(args[0])
        if schema.is_model(inner_tp):
            return f"array of `{inner_tp.__name__}` tables"
        return f"array of {_type_text(inner_tp, inner_meta)}s"
    if origin is dict and len(args) == 2:
        key = _type_text(*schema.unwrap(args[0])[:2])
        return f"table of {key} = {_type_text(*schema.unwrap(args[1])[:2])}"
    if schema.is_model(tp):
        return f"`{tp.__name__}` table"
    return getattr(tp, "__name__", str(tp))


def range_text(ann, meta) -> str:
    """Bounds of a number (of each element of an array) or of a length."""
    tp, meta, _ = schema.unwrap(ann, meta)
    origin, args = get_origin(tp), get_args(tp)
    b = schema.bounds(meta)
    parts = []
    if origin is tuple and args:
        inner = {range_text(a, ()) for a in args}
        return ("each " + inner.pop()) if len(inner) == 1 and "" not in inner else ""
    if tp in (int, float):
        lo = f"{num(b['ge'])} ≤ " if "ge" in b else (f"{num(b['gt'])} < " if "gt" in b else "")
        hi = f" ≤ {num(b['le'])}" if "le" in b else (f" < {num(b['lt'])}" if "lt" in b else "")
        return f"{lo}x{hi}" if lo or hi else ""
    if "min_length" in b and b["min_length"]:
        parts.append(f"at least {b['min_length']}")
    if "max_length" in b:
        parts.append(f"at most {b['max_length']}")
    if parts:
        word = "characters" if tp is str else "items"
        if origin is list and args:
            inner = range_text(args[0], ())
            return f"{', '.join(parts)} {word}" + (f"; each {inner}" if inner else "")
        return f"{', '.join(parts)} {word}"
    return ""


def unit_text(ann, meta, description: str, name: str = "") -> str:
    """The unit, from the description's words, the key's name or the type used."""
    m = _UNIT_RE.search(description or "")
    if m:
        return m.group(1).lower()
    m = _SHORT_UNIT_RE.search(description or "")
    if m:
        return m.group(1)
    if name.endswith("_deg"):  # the code base's convention for angles in degrees
        return "degrees"
    tp, meta, _ = schema.unwrap(ann, meta)
    if ann is schema.Color or get_args(tp) == get_args(schema.Color):
        return "RGB 0..1"
    return ""


def default_of(info):
    """The default value, or PydanticUndefined when the key is required."""
    if info.default_factory is not None:
        return info.default_factory()
    return info.default


_BARE_KEY = re.compile(r"^[A-Za-z0-9_\-]+$")


def toml_value(value) -> str:
    """A Python value written as one line of TOML (tables inline)."""
    value = _plain(value)
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int | float):
        return repr(value)
    if isinstance(value, str):
        return tomlkit.item(value).as_string()
    if isinstance(value, list):
        return "[" + ", ".join(toml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        items = [
            f"{k if _BARE_KEY.match(k) else tomlkit.item(k).as_string()} = {toml_value(v)}"
            for k, v in value.items()
        ]
        return "{" + ", ".join(items) + "}" if items else "{}"
    raise TypeError(f"no TOML form for {value!r}")


def _plain(value):
    if isinstance(value, tuple | list):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items() if v is not None}
    if hasattr(value, "model_dump"):
        return _plain(value.model_dump(exclude_none=True))
    return value


def default_text(info) -> str:
    value = default_of(info)
    if value is PydanticUndefined:
        return "**required**"
    if value is None:
        return "none"
    if value == []:
        return "[]"
    return f"`{toml_value(value)}`"


def example_value(info):
    """A value for examples: the field's own example, else its default, else None."""
    if info.examples:
        return info.examples[0]
    value = default_of(info)
    return None if value is PydanticUndefined else value


def example_entry(model: type) -> dict:
    """Every key of a model with an example or default value (None ones left out)."""
    out = {}
    for name, info in model.model_fields.items():
        value = example_value(info)
        if value is None and info.is_required():
            tp = schema.unwrap(info.annotation, info.metadata)[0]
            value = example_entry(tp) if schema.is_model(tp) else None
        if value is not None:
            out[name] = _plain(value)
    return out


def first_line(doc: str | None) -> str:
    """A docstring's first paragraph on one line, in Markdown."""
    if not doc:
        return ""
    return inspect.cleandoc(doc).split("\n\n")[0].replace("\n", " ").replace("``", "`")


def key_table(model: type, skip=()) -> list[str]:
    rows = [
        "| Key | Type | Unit | Range | Default | Description |",
        "|---|---|---|---|---|---|",
    ]
    for name, info in model.model_fields.items():
        if name in skip:
            continue
        desc = (info.description or "").replace("|", "\\|")
        rows.append(
            f"| `{name}` | {type_text(info.annotation, info.metadata)} "
            f"| {unit_text(info.annotation, info.metadata, desc, name)} "
            f"| {range_text(info.annotation, info.metadata)} | {default_text(info)} | {desc} |"
        )
    return rows


def toml_block(table: str, entry: dict) -> list[str]:
    """An ``[[table]]`` entry as a fenced TOML block, nested tables written inline."""
    body = [f"{key} = {toml_value(value)}" for key, value in entry.items()]
    return ["```toml", f"[[{table}]]", *body, "```"]
