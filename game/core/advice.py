"""Advice on a valid level: things that load but will not do what the author meant.

Warnings, not errors: ``validate`` prints them as ``warning: FILE: FIELD: ...`` and
still exits 0, and the editor shows them. Today one check:

* path keys that ask for more than the kind's top speed: between two keys the
  object would have to cover the chord (a lower bound of the curve's length) faster
  than it can move, so it falls behind its path. The top speed is the kind's
  ``max_speed`` (ships) or ``run_speed`` (trolls) key; kinds with neither (cameras)
  move along their paths at any speed and are not checked.
"""

from __future__ import annotations

import math

from game.core.spline import PathParams

SPEED_KEYS = ("max_speed", "run_speed")  # the level key that bounds a kind's speed
SLACK = 1.05  # a path may ask this much over the top speed before a warning


def top_speed(params) -> float | None:
    for key in SPEED_KEYS:
        value = getattr(params, key, None)
        if isinstance(value, int | float) and not isinstance(value, bool):
            return float(value)
    return None


def path_warnings(index: int, params) -> list[str]:
    """The too-fast stretches of every path of one object (``objects[index]``)."""
    top = top_speed(params)
    if top is None or top <= 0:
        return []
    key = next(k for k in SPEED_KEYS if getattr(params, k, None) is not None)
    out = []
    for field, value in params:
        if not isinstance(value, PathParams):
            continue
        planar = params.kind == "troll"  # a troll walks the keys' x, y on the ground
        for k, (a, b) in enumerate(zip(value.keys, value.keys[1:], strict=False)):
            dt = b.time - a.time
            pa, pb = a.position, b.position
            dist = math.dist(pa[:2], pb[:2]) if planar else math.dist(pa, pb)
            if dt <= 0 or dist / dt <= top * SLACK:
                continue
            out.append(f"objects[{index}].{field}.keys[{k + 1}]: {dist:.3g} units in "
                       f"{dt:g} s is {dist / dt:.3g} units/s, over the {params.kind}'s "
                       f"{key} {top:g}; it will fall behind its path")
    return out


def level_warnings(level) -> list[str]:
    """Every warning about a loaded level, each naming the file and the field."""
    out = []
    for i, params in enumerate(level.objects):
        out += [f"{level.path}: {w}" for w in path_warnings(i, params)]
    return out
