"""The space shooter's ``pilot`` bot and its ``state`` observation (headless runs at scale).

The pilot presses the keys a player has (the spec's controls): each decision it aims
at the nearest raider with a lead for the bullet's flight time, yawing with
left/right and climbing or diving with e/q toward it; it keeps away from planets,
thrusts when far, brakes when close and fires when the aim is within a few degrees
and the target is in range. Nothing is tuned per level.

Its seed sets its style, drawn once per run: how many ticks it holds a decision
(a reaction time), how close its aim must be to fire and the distances it thrusts
and brakes at. Space levels draw nothing from their own seed that steers a ship,
so the pilot's style is what makes one seed's run differ from another's.
"""

from __future__ import annotations

import math
import random

from pyglm import glm

from game.api import InputState, Observation

NOSE = glm.vec3(1.0, 0.0, 0.0)  # the model's nose, +X
AIM_DEADBAND = 0.01  # sin of the angle below which the pilot stops turning
PLANET_MARGIN = 10.0  # units beyond a planet's zone that the pilot keeps clear of
CLOSING = 5.0  # units/s; between NEAR and FAR it thrusts until closing this fast
KEYS = {"thrust": "up", "brake": "down", "left": "left", "right": "right", "climb": "e",
        "dive": "q", "fire": "space"}  # the keys[0] of the spec's actions


class Style:
    """A pilot's habits, drawn from its seed."""

    def __init__(self, seed: int):
        rng = random.Random(f"space pilot {int(seed)}")
        self.react = rng.randint(1, 3)  # ticks a decision is held
        self.fire_cos = math.cos(math.radians(rng.uniform(1.8, 3.2)))  # fires when aimed so
        self.far = rng.uniform(38.0, 52.0)  # units; thrust beyond this distance
        self.near = rng.uniform(15.0, 21.0)  # units; brake inside this distance


def choose(world, style: Style) -> frozenset[str]:
    """The keys to hold now."""
    avatars = world.objects_of("avatar")  # not world.viewer: a level camera may hold it
    me = avatars[0] if avatars else None
    ships = world.objects_of("ship")
    if me is None or not me.alive or not ships:
        return frozenset()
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
        keys.add("climb")
    elif local.z < -AIM_DEADBAND:
        keys.add("dive")
    closing = glm.dot(me.velocity - target.velocity, to) / max(dist, 1e-6)
    if dist > style.far or (dist > style.near and closing < CLOSING):
        keys.add("thrust")
    elif dist < style.near and closing > 0.0:
        keys.add("brake")
    nose = me.orientation * glm.vec3(1, 0, 0)
    in_range = dist < me.bullet_speed * 1.8
    if in_range and glm.dot(nose, glm.normalize(aim)) > style.fire_cos:
        keys.add("fire")
    return frozenset(KEYS[k] for k in keys)


def pilot(seed: int):
    """The ``pilot`` bot: a policy that hunts the raiders down (see the module)."""
    style = Style(seed)
    held = {"keys": frozenset(), "until": -1}

    def policy(world) -> InputState:
        if world.tick >= held["until"]:
            held["keys"], held["until"] = choose(world, style), world.tick + style.react
        return InputState(held=held["keys"])

    return policy


def observe(world) -> dict:
    """The ``state`` observation: the ship, its nearest raider (relative), what is left."""
    avatars = world.objects_of("avatar")
    me = avatars[0] if avatars else None
    ships = world.objects_of("ship")
    zero = (0.0, 0.0, 0.0)
    if me is None:
        return {"position": zero, "velocity": zero, "nose": zero, "health": 0.0,
                "enemy": zero, "enemy_velocity": zero, "enemies": float(len(ships))}
    enemy = enemy_velocity = zero
    if ships:  # the nearest; of those as near, the first joined (ships are in id order)
        here, near, best = me.position, None, math.inf
        for ship in ships:
            d = glm.distance(ship.position, here)
            if near is None or d < best:
                near, best = ship, d
        enemy, enemy_velocity = tuple(near.position - here), tuple(near.velocity - me.velocity)
    return {"position": tuple(me.position), "velocity": tuple(me.velocity),
            "nose": tuple(me.orientation * NOSE), "health": max(0.0, float(me.health)),
            "enemy": enemy, "enemy_velocity": enemy_velocity, "enemies": float(len(ships))}


INF = math.inf
FIELDS = {"position": (3, -INF, INF), "velocity": (3, -INF, INF), "nose": (3, -INF, INF),
          "health": (1, 0.0, INF), "enemy": (3, -INF, INF), "enemy_velocity": (3, -INF, INF),
          "enemies": (1, 0.0, INF)}
OBSERVATION = Observation(FIELDS, observe)
