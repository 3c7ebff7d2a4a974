"""The commented level ``python -m game new-level`` writes for a game, and that validates.

:func:`template` lists every setting commented out with its default, then one example
object of each kind, spread along +X; the kinds no shipped level places are left
commented out (:func:`shipped_kinds`). Apart from :mod:`game.leveldoc.reference`
because it writes a level file, not documentation; both describe keys with
:mod:`game.leveldoc.fields`.
"""

from __future__ import annotations

from typing import get_args, get_origin

from game.core import schema
from game.core.paths import game_level_files
from game.leveldoc.fields import example_entry, example_value, first_line, toml_value

TEMPLATE_SPACING = 40.0  # units between the template's objects along +X


def shipped_kinds(game: str) -> set[str]:
    """Kinds placed by the game's own shipped levels (its spec's ``levels`` folder).

    The template places these and leaves the others commented out.
    """
    import tomllib

    kinds: set[str] = set()
    for path in game_level_files(game):
        try:
            data = tomllib.loads(path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError):
            continue
        for entry in data.get("objects", []) if isinstance(data.get("objects"), list) else []:
            if isinstance(entry, dict) and isinstance(entry.get("kind"), str):
                kinds.add(entry["kind"])
    return kinds


def template(game: str) -> str:
    """A commented level for ``game`` that validates.

    Every settings key is commented out with its default; one example object of each
    kind follows, spread along +X (kinds no shipped level places are commented out).
    """
    from game.core import registry
    from game.core.errors import UserError

    try:
        spec = registry.get(game)
    except UserError as exc:
        raise UserError(f"--game: {exc}") from None
    lines = [
        f"# A new {game} level. Keys and ranges: docs/levels.md",
        "# Check it with: python -m game validate THIS_FILE",
        "",
        "[level]",
        f'game = "{game}"  # the game whose kinds and rules this level uses',
        'name = "Untitled"  # title shown to the player',
        "seed = 1  # default random seed (simulate --seed overrides it)",
        "",
        "[settings]",
        "# Every setting has a default; remove the # to change one.",
    ]
    tables = []
    for name, info in spec.settings.model_fields.items():
        tp = schema.unwrap(info.annotation, info.metadata)[0]
        args = get_args(tp)
        if get_origin(tp) is list and args and schema.is_model(schema.unwrap(args[0])[0]):
            tables.append((name, info, schema.unwrap(args[0])[0]))
            continue
        value = example_value(info)
        text = toml_value(value) if value is not None else "..."
        lines.append(f"# {name} = {text}  # {info.description or ''}".rstrip(" #"))
    for name, info, model in tables:  # arrays of tables last: keys after them would join them
        lines.append(f"# [[settings.{name}]]  # {info.description or ''}".rstrip(" #"))
        for key, value in example_entry(model).items():
            lines.append(f"# {key} = {toml_value(value)}")
    shipped = shipped_kinds(game)
    palette = set(spec.palette) if spec.palette is not None else set(spec.kinds)
    spot = 0
    for kind, cls in sorted(spec.kinds.items()):
        entry = {"kind": kind, **example_entry(cls.Params)}
        placed = getattr(cls, "in_template", True) and (not shipped or kind in shipped)
        if placed and isinstance(entry.get("position"), list | tuple):
            entry["position"] = [TEMPLATE_SPACING * spot, 0.0, *entry["position"][2:]]
            spot += 1
        lines += ["", f"# {first_line(cls.__doc__)}"]
        if not placed:
            made = "" if kind in palette else "made during play; "
            lines.append(f"# (optional: {made}uncomment to place one)")
        block = ["[[objects]]"]
        for key, value in entry.items():
            info = cls.Params.model_fields[key]
            desc = "" if key == "kind" else f"  # {info.description or ''}"
            block.append(f"{key} = {toml_value(value)}{desc}".rstrip(" #"))
        lines += block if placed else [f"# {b}" for b in block]
    return "\n".join(lines) + "\n"
