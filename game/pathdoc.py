"""docs/levels.md's "Path timing": when an object on a path is where, worked out by the code.

Every figure in the worked example (where the object is at a time, how fast it goes)
is computed here from the example path by :func:`game.core.spline.make_curve`, the
function the kinds use, so the page cannot drift from what a level does.
"""

from __future__ import annotations

import math

from game.core.spline import PathParams, make_curve

KEYS = [((0.0, 0.0, 5.0), 0.0), ((40.0, 0.0, 5.0), 4.0), ((40.0, 40.0, 5.0), 8.0)]
EXAMPLE = """\
[[objects]]
kind = "ship"
name = "patrol"            # the object's own keys come before its [objects.path]
max_speed = 16.0

[objects.path]             # from here on, every key = value belongs to the path
loop = true
curve = "{curve}"
keys = [
    {{ position = [0, 0, 5], time = 0 }},
    {{ position = [40, 0, 5], time = 4 }},
    {{ position = [40, 40, 5], time = 8 }},
]
"""


def _path(curve: str) -> PathParams:
    return PathParams.model_validate({"loop": True, "curve": curve, "keys": [
        {"position": p, "time": t} for p, t in KEYS]})


def _where(curve, t: float) -> str:
    p = curve.position(t)
    return f"({p.x:.1f}, {p.y:.1f}, {p.z:.1f})"


def _speed(curve, t: float) -> str:
    v = curve.velocity(t)
    return f"{math.sqrt(v.x * v.x + v.y * v.y + v.z * v.z):.1f}"


def closing_warning() -> str:
    """What ``validate`` says of the example's catmull-rom ship (its closing stretch)."""
    from game.core.advice import path_warnings
    from game.core.gameobject import GameObject

    class Ship(GameObject):  # a kind whose top speed is its max_speed key, as a ship's
        top_speed_key = "max_speed"

    class Params:  # the ship's validated keys, as path advice reads them
        kind, max_speed, path = "ship", 16.0, _path("catmull-rom")

        def __iter__(self):
            return iter([("max_speed", self.max_speed), ("path", self.path)])

    found = path_warnings(0, Params(), Ship)
    return found[-1] if found else "(no warning)"


def path_timing_markdown() -> list[str]:
    """The "Path timing" section of docs/levels.md."""
    kb = make_curve(_path("catmull-rom"))
    bz = make_curve(_path("bezier"))
    period = kb.end - kb.start
    warning = closing_warning()
    rows = ["| t (s) | catmull-rom: where | units/s | bezier: where | units/s |",
            "| ---: | --- | ---: | --- | ---: |"]
    for t in (0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0):
        rows.append(f"| {t:g} | {_where(kb, t)} | {_speed(kb, t)} | {_where(bz, t)} | "
                    f"{_speed(bz, t)} |")
    return [
        "### Path timing",
        "",
        "A key's `time` is seconds of game time from the start of the level, the clock the "
        "kinds that follow paths read (a kind may start it later, for an object made "
        "during play). What a key's time means depends on the curve:",
        "",
        "* `kochanek-bartels` and `catmull-rom` pass through every key at its `time`. "
        "Between two keys the object covers that stretch in the time between them, so a "
        "long stretch in a short time is fast; the speed also swells and eases along "
        "the stretch as the curve bends (tension, continuity and bias change how). Before "
        "the first key's time the object waits at the first key; after the last key an "
        "open path stops there.",
        "* With `loop = true` a last stretch runs from the last key back to the first, and "
        "the whole lap repeats every `period` seconds: the object is at key *i* at "
        "`time_i`, `time_i + period`, `time_i + 2 period`, ... The closing stretch takes "
        "`period - (last time - first time)`; without a `period` it takes as long as the "
        "first stretch (`period` = last time + the first gap).",
        "* `bezier` passes through the first key only (and the last, on an open path); "
        "the keys between pull the curve toward them. It runs uniformly in the curve's "
        "parameter from the first key's time to the last key's (a loop: for `period` "
        "seconds, returning to the first key), so the middle keys' times say nothing "
        "about when the object passes near them (they must still increase). Its speed "
        "follows the control polygon: where control points lie far apart the object "
        "is fast.",
        "",
        f"A worked example: the three keys below, looping, with no `period`, so a lap "
        f"takes {period:g} s (last time 8 + first gap 4) and the closing stretch from "
        f"(40, 40, 5) back to (0, 0, 5) takes 4 s. Where the object is and how fast it "
        f"goes, as the game computes it:",
        "",
        *rows,
        "",
        "The catmull-rom ship is at (40, 0, 5) at 4 s and at (40, 40, 5) at 8 s, then back "
        "at the start at 12 s, 24 s, ...; its closing stretch is the longest (56.6 units "
        "in 4 s), so it is fastest there, faster than this ship's `max_speed` of 16: "
        f"`validate` warns `{warning}`. The bezier ship passes neither of the later keys: "
        "at 4 s and 8 s it is inside the triangle they make, back at the start at 12 s. "
        "The editor draws each curve as you drag its keys.",
        "",
        "```toml",
        EXAMPLE.format(curve="catmull-rom").rstrip(),
        "```",
        "",
        "**Keys after `[objects.path]` belong to the path.** In TOML a table header runs "
        "to the next header, so an object's own keys (`name`, `max_speed`, ...) written "
        "after its `[objects.path]` line are read as keys of the path, and `validate` "
        "says `objects[0].path.name: unknown key`. Put the object's keys first, as above, "
        "or write the path inline: `path = { loop = true, keys = [...] }`.",
        "",
    ]
