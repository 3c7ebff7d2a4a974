"""The ``trolls`` case: N animated MD2 trolls with their AI on troll level 1's terrain.

The level is the shipped ``troll/level1`` (terrain, sky sphere, fog, sun) with its
own trolls replaced by N on a grid in front of the avatar, 8 to 40 m away, so every
one is drawn. A timed frame is one simulation step plus one drawn frame (glFinish),
as the play loop does at 60 Hz; both parts are reported too.
"""

from __future__ import annotations

import math
from pathlib import Path

from game.core.paths import packaged_level

LEVEL_NAME = "troll/level1"  # the shipped level the case crowds
CROWD = "troll"  # the kind of that level's game the case places N of
LEVEL = packaged_level(LEVEL_NAME)
NEAR, FAR = 8.0, 40.0  # m, the rows of trolls in front of the avatar
SPREAD = 50.0  # degrees either side of the view axis


def troll_level_text(count: int, level: Path = LEVEL) -> str:
    """Level 1's text with its trolls replaced by ``count`` on a grid in view."""
    import tomlkit

    doc = tomlkit.parse(level.read_text(encoding="utf-8"))
    objects = tomlkit.aot()
    for obj in doc["objects"]:
        if obj["kind"] != CROWD:
            objects.append(obj)
    rows = max(1, round(math.sqrt(count / 2)))
    cols = math.ceil(count / rows)
    for k in range(count):
        i, j = divmod(k, cols)
        dist = NEAR + (FAR - NEAR) * (i + 0.5) / rows
        ang = math.radians(-SPREAD + 2 * SPREAD * (j + 0.5) / cols)
        t = tomlkit.table()
        t["kind"] = CROWD
        t["name"] = f"troll{k}"
        t["position"] = [round(dist * math.cos(ang), 3), round(dist * math.sin(ang), 3)]
        t["yaw_deg"] = float((k * 137) % 360)
        objects.append(t)
    doc["objects"] = objects
    return tomlkit.dumps(doc)


def run_trolls(count: int, frames: int, size, profile=None) -> dict:
    """ms per frame (step + draw) of ``count`` trolls, with each part's median."""
    from game.commands.bench.level import run_frames
    from game.core.level import parse_level

    level = parse_level(troll_level_text(count), LEVEL)
    result = {"case": "trolls", "count": count}
    result.update(run_frames(level, frames, size, profile))
    return result
