"""Every bound on what the commands read, gathered from the modules that enforce them.

Each row names the limit, its value (the constant itself, imported, so the table
cannot drift from the code) and what passing it gives. The engine's rows come from
its modules; a game's own bounds (a terrain's size) from its spec
(``GameSpec.limits``), so no game is named here. ``python -m game docs`` puts
the table in docs/levels.md. Anything past a limit is refused with one line naming
the file (and the line or field where there is one), exit code 2.
"""

from __future__ import annotations


def limit_rows(specs=None) -> list[tuple[str, list[tuple[str, int | float, str]]]]:
    """(section, [(what, value, unit)]) for every limit, in reading order.

    ``specs``: the games whose own limits follow the engine's (default: every
    installed game), a section each.
    """
    from game.core import assetcheck, clock, heightmap, inputs, level, levelcheck, schema, spline
    from game.editor import history, typed
    from game.md2 import format as md2
    from game.render import context

    if specs is None:
        from game.core.registry import games

        specs = games().values()
    rows = [
        ("Level files", [
            ("file size", level.MAX_FILE_BYTES, "bytes"),
            ("one line", level.MAX_LINE_CHARS, "characters"),
            ("arrays and tables inside each other", level.MAX_DEPTH, "levels"),
            ("parts of one dotted key (a.b.c = 1 has 3)", level.MAX_DEPTH, "parts"),
            ("dotted-key prefixes in the whole file", level.MAX_KEY_PREFIXES, "prefixes"),
            ("keys in one table", level.MAX_TABLE_KEYS, "keys"),
            ("items in one array", level.MAX_ARRAY_ITEMS, "items"),
            ("digits of an integer", level.MAX_INT_DIGITS, "digits"),
            ("objects", level.MAX_OBJECTS, "objects"),
            ("problems reported per file", level.MAX_ISSUES, "problems"),
        ]),
        ("Objects of one kind (what 60 steps of a dense crowd of them take: under 10 s; "
         "`python -m game bench hostile`)", kind_rows()),
        ("Values in levels", [
            ("any coordinate or distance", schema.LIMIT, "units"),
            ("least size, mass or time of a positive key", schema.MIN_POSITIVE, "units"),
            ("a time", schema.MAX_SECONDS, "seconds"),
            ("one count key (particles, ...)", schema.MAX_COUNT, "things"),
            ("all count keys of a level together", schema.MAX_TOTAL_COUNT, "things"),
            ("a side of a grid or height field", schema.MAX_GRID, "cells"),
            ("a chain of parents (moon -> planet -> sun)", schema.MAX_CHAIN_DEPTH, "parents"),
            ("keys of one spline path", spline.MAX_KEYS, "keys"),
        ]),
        ("Assets a level names", [
            ("one asset file", assetcheck.MAX_ASSET_BYTES, "bytes"),
            ("an OBJ mesh", assetcheck.MAX_MESH_BYTES, "bytes"),
            ("a PNG or JPEG image's side", assetcheck.MAX_IMAGE_SIDE, "pixels"),
            ("a PNG or JPEG image in all", assetcheck.MAX_IMAGE_PIXELS, "pixels"),
            ("an MD2 file", md2.MAX_FILE_BYTES, "bytes"),
            ("MD2 triangles", md2.MAX_TRIANGLES, "triangles"),
            ("MD2 vertices per frame", md2.MAX_VERTS, "vertices"),
            ("MD2 texture coordinates", md2.MAX_ST, "pairs"),
            ("MD2 glcmds stream", md2.MAX_GLCMDS, "int32s"),
            ("MD2 frame scale and translate", md2.MAX_COORD, "file units"),
            ("MD2 frames", md2.MAX_FRAMES, "frames"),
            ("MD2 skins", md2.MAX_SKINS, "skins"),
            ("MD2 skin side", md2.MAX_SKIN_SIZE, "pixels"),
            ("a height-map PNG's side", heightmap.MAX_PNG_SIDE, "pixels"),
            ("a sound, decoded at the mixer's 44.1 kHz stereo", assetcheck.MAX_SOUND_BYTES,
             "bytes"),
            ("what a level holds once loaded: textures with their mipmaps, height maps, "
             "meshes, models, the game's sounds, objects and their particle buffers",
             levelcheck.MAX_LEVEL_BYTES, "bytes"),
        ]),
        ("Input files (simulate --inputs, play --record)", [
            ("file size", inputs.MAX_FILE_BYTES, "bytes"),
            ("one line", inputs.MAX_LINE_BYTES, "bytes"),
            ("lines (a recording stops here, with a warning)", inputs.MAX_LINES, "lines"),
            ("different key and axis names", inputs.MAX_NAMES, "names"),
            ("one key or axis name", inputs.MAX_NAME_CHARS, "characters"),
            ("a tick", clock.MAX_TICKS, "ticks"),
        ]),
        ("Commands", [
            ("simulate --ticks", clock.MAX_TICKS, "ticks"),
            ("a side of --size (render, play, bench)", context.MAX_SIZE, "pixels"),
            ("--size in all (render, play, bench)", context.MAX_FRAME_PIXELS, "pixels"),
            ("a value typed in the editor", typed.MAX_TYPED_CHARS, "characters"),
            ("editor undo steps", history.MAX_UNDO, "edits"),
            ("what the editor's undo and redo steps hold", history.MAX_UNDO_BYTES, "bytes"),
        ]),
    ]
    for spec in sorted(specs, key=lambda sp: sp.name):
        if spec.limits:
            rows.append((f"Values in {spec.name} levels", [tuple(r) for r in spec.limits]))
    return rows


def kind_rows() -> list[tuple[str, int, str]]:
    """A row per kind of the built-in games that may be placed fewer times than the
    level-wide object limit (``GameObject.max_count``)."""
    from game.core import registry
    from game.core.levelcheck import MAX_OBJECTS

    rows = []
    for name, entry in sorted(registry.entries().items()):
        if entry.spec is None or not entry.builtin:
            continue  # other packages' games document their own kinds
        for kind, cls in sorted(entry.spec.kinds.items()):
            if cls.max_count < MAX_OBJECTS:
                rows.append((f"`{kind}` in a {name} level", cls.max_count, "objects"))
    return rows


def number_text(value: int | float, unit: str) -> str:
    """A limit as people read it: 2,097,152 bytes (2 MB), 0.001, 1,000,000."""
    if isinstance(value, float) and not value.is_integer():
        return f"{value:g}"
    text = f"{int(value):,}"
    if unit == "bytes" and value >= 1024 * 1024 and value % (1024 * 1024) == 0:
        text += f" ({int(value) // (1024 * 1024)} MB)"
    return text


def limits_markdown(specs=None) -> list[str]:
    """The limits as Markdown: one table per section."""
    out = []
    for section, rows in limit_rows(specs):
        out += [f"### {section}", "", "| limit | bound | unit |", "| --- | ---: | --- |"]
        for what, value, unit in rows:
            sign = "≥" if "least" in what else "≤"
            out.append(f"| {what} | {sign} {number_text(value, unit)} | {unit} |")
        out.append("")
    return out
