"""A scripted pilot that plays a space level by pressing keys, and records them.

It exists to make the recorded input files that tests replay
(``levels/space/level1.win.jsonl``): each tick it looks at the world, decides which
of the avatar's default keys to hold, and the changes are written as an input file
(``game.api.tools.InputRecorder``), which ``simulate --inputs`` replays. Nothing is
hand-tuned per level.

Run: ``python -m game.space.autopilot LEVEL OUT.jsonl [--ticks N]``. It prints the
outcome and the tick the level ended at.

The pilot: aim at the nearest enemy with a lead for the bullet's flight time,
turning with left/right and climbing/diving with e/q toward it; keep away from
planets; thrust when far, brake when close; fire when the aim is within a few
degrees and the target is in range.
"""

from __future__ import annotations

import argparse
import math
import sys

from pyglm import glm

from game.api.tools import InputRecorder, InputTracker, load_level

AIM_DEADBAND = 0.01  # sin of the angle below which the pilot stops turning
FIRE_COS = math.cos(math.radians(2.5))  # fires when aimed this well
FAR = 45.0  # units; thrust beyond this distance
NEAR = 18.0  # units; brake inside this distance
PLANET_MARGIN = 10.0  # units beyond a planet's zone that the pilot keeps clear of


def choose_keys(world) -> set[str]:
    """The default-layout keys to hold this tick."""
    avatars = world.objects_of("avatar")  # not world.viewer: a level camera may hold it
    me = avatars[0] if avatars else None
    if me is None or not me.alive:
        return set()
    ships = world.objects_of("ship")
    if not ships:
        return set()
    target = min(ships, key=lambda s: (glm.distance(s.position, me.position), s.id))
    to = target.position - me.position
    dist = glm.length(to)
    flight = dist / me.bullet_speed  # s
    aim = target.position + (target.velocity - me.velocity) * flight - me.position
    direction = glm.normalize(aim)
    for planet in world.objects_of("planet"):
        off = me.position - planet.position
        d = glm.length(off)
        clear = planet.zone_radius() + PLANET_MARGIN
        if d < clear:
            direction = glm.normalize(direction + off / d * (2.0 * (clear - d) / clear))
    local = glm.inverse(me.orientation) * direction  # x ahead, y left, z up
    keys = set()
    if local.x < 0.0:
        keys.add("left" if local.y >= 0.0 else "right")
    elif local.y > AIM_DEADBAND:
        keys.add("left")
    elif local.y < -AIM_DEADBAND:
        keys.add("right")
    if local.z > AIM_DEADBAND:
        keys.add("e")
    elif local.z < -AIM_DEADBAND:
        keys.add("q")
    closing = glm.dot(me.velocity - target.velocity, to) / max(dist, 1e-6)
    if dist > FAR or (dist > NEAR and closing < 5.0):
        keys.add("up")
    elif dist < NEAR and closing > 0.0:
        keys.add("down")
    nose = me.orientation * glm.vec3(1, 0, 0)
    in_range = dist < me.bullet_speed * 1.8
    if in_range and glm.dot(nose, glm.normalize(aim)) > FIRE_COS:
        keys.add("space")
    return keys


def fly(level_path: str, max_ticks: int, seed: int | None = None):
    """Play the level with :func:`choose_keys`; return (world, recorder)."""
    world = load_level(level_path).build(seed)
    recorder = InputRecorder(round(1.0 / world.dt))
    tracker = InputTracker()
    held: set[str] = set()
    while world.tick < max_ticks and world.outcome == "running":
        keys = choose_keys(world)
        down, up = keys - held, held - keys
        recorder.record(world.tick, down, up)
        tracker.apply(sorted(down), sorted(up))
        held = keys
        world.step(tracker.snapshot())
    return world, recorder


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m game.space.autopilot")
    parser.add_argument("level")
    parser.add_argument("out")
    parser.add_argument("--ticks", type=int, default=60 * 60 * 5)
    parser.add_argument("--seed", type=int, default=None)
    args = parser.parse_args(argv)
    world, recorder = fly(args.level, args.ticks, args.seed)
    recorder.save(args.out)
    print(f"{world.outcome} at tick {world.tick}")
    return 0 if world.outcome == "won" else 1


if __name__ == "__main__":
    sys.exit(main())
