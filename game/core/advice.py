"""Advice on a valid level: things that load but will not do what the author meant.

Warnings, not errors: ``validate`` prints them as ``warning: FILE: FIELD: ...`` and
still exits 0, and the editor shows them on save. Today one check:

* a path that asks for more than the kind's top speed: the curve the object is meant
  to follow (:func:`game.core.spline.make_curve`, whatever its kind: through the keys,
  or a Bezier through its control points) is sampled, and where its speed exceeds the
  top speed the object falls behind its path. The kind says which of its level keys
  is its top speed with the class attribute ``top_speed_key`` (and, with
  ``path_on_ground = True``, that it walks only the path's x, y); a kind without one
  (a camera) moves along its path at any speed and is not checked.
"""

from __future__ import annotations

import math

from game.core.spline import PathParams, make_curve

SLACK = 1.05  # a path may ask this much over the top speed before a warning
SAMPLES = 16  # speed samples per stretch between two keys (64 over a Bezier curve)


def top_speed(params, kind_class) -> tuple[str, float] | None:
    """(key, units/s) that bounds how fast this object moves, or None.

    ``kind_class.top_speed_key`` names the level key; None (the default) means the
    kind follows a path at any speed.
    """
    key = getattr(kind_class, "top_speed_key", None)
    value = getattr(params, key, None) if key else None
    if isinstance(value, int | float) and not isinstance(value, bool):
        return key, float(value)
    return None


def _speed(curve, t: float, planar: bool) -> float:
    v = curve.velocity(t)
    return math.hypot(v.x, v.y) if planar else math.sqrt(v.x * v.x + v.y * v.y + v.z * v.z)


def path_warnings(index: int, params, kind_class) -> list[str]:
    """The too-fast stretches of every path of one object (``objects[index]``, an
    object of ``kind_class``)."""
    bound = top_speed(params, kind_class)
    if bound is None or bound[1] <= 0:
        return []
    key, top = bound
    planar = bool(getattr(kind_class, "path_on_ground", False))  # walks the keys' x, y
    out = []
    for field, value in params:
        if not isinstance(value, PathParams):
            continue
        curve = make_curve(value)
        keys = value.keys
        if value.curve == "bezier":  # control points: one stretch, first to last time
            stretches = [(None, curve.start, curve.end, 4 * SAMPLES)]
        else:
            stretches = [(k + 1, a.time, b.time, SAMPLES)
                         for k, (a, b) in enumerate(zip(keys, keys[1:], strict=False))]
            if value.loop:  # the closing stretch, back to the first key (k 0)
                stretches.append((0, keys[-1].time, curve.end, SAMPLES))
        for k, t0, t1, n in stretches:
            times = [t0 + (t1 - t0) * (i + 0.5) / n for i in range(n)]
            speed, when = max((_speed(curve, t, planar), t) for t in times)
            if speed <= top * SLACK:
                continue
            where = f"{field}.keys[{k}]" if k else f"{field}.loop" if k == 0 else field
            what = "the loop's way back to keys[0]" if k == 0 else "the path"
            out.append(f"objects[{index}].{where}: {what} moves {speed:.3g} units/s at "
                       f"{when:.3g} s, over the {params.kind}'s {key} {top:g}; it will "
                       "fall behind its path")
    return out


def level_warnings(level) -> list[str]:
    """Every warning about a loaded level, each naming the file and the field."""
    out = []
    for i, params in enumerate(level.objects):
        cls = level.spec.kinds[params.kind]
        out += [f"{level.path}: {w}" for w in path_warnings(i, params, cls)]
    return out
