"""The troll hunt's ``pilot`` bot and its ``state`` observation (headless runs at scale).

The pilot plays with the inputs a player has (the spec's controls): the gamepad's
sticks to walk (``move_x``, ``move_y``) and to turn and look (``look_x``, ``look_y``),
and the throw key. It hunts the nearest troll (one that chases it first), and:

* walks to a throwing distance of its target (a stone alerts a troll from any
  distance, so there is nowhere to snipe from safely), holds its ground while a hit
  troll runs at it and backs off only when it comes within a few metres of its reach,
  or when one squares up for a swing (the wind-up is the warning); it follows one that
  flees, and steers clear of the other trolls' notice distance, so none sees its back;
* turns toward where the troll will be when the stone arrives (a lead for the
  flight time) and looks up or down to the pitch of the ballistic arc that lands
  there (the low of the two solutions of the throw's range equation);
* throws when the aim is within its tolerance and its stone is ready.

Its seed sets its style, drawn once per run: how many ticks it holds a decision (a
reaction time), how far from its target it throws, how much room it keeps from a
charging troll, and how fine its aim must be before it throws.
"""

from __future__ import annotations

import math
import random

from pyglm import glm

from game.api import InputState, Observation

THROW_KEY = "space"  # keys[0] of the spec's "throw" action
STANDOFF = (1.0, 3.5)  # m beyond a calm troll's notice_dist where the pilot throws from
THROW_DIST = (11.0, 16.0)  # m from a fleeing troll it closes to (seeded)
ROOM = (4.0, 7.0)  # m beyond a charging troll's reach where it starts to back off (seeded)
RING = 2.5  # m; the band of distances it is content to throw from
CLEAR = 2.5  # m beyond another troll's notice_dist it keeps away from
STONE_CAP = 3.0  # s; the longest flight the aim solves for


class Style:
    """A pilot's habits, drawn from its seed."""

    def __init__(self, seed: int):
        rng = random.Random(f"troll pilot {int(seed)}")
        self.react = rng.randint(1, 3)  # ticks a decision is held
        self.standoff = rng.uniform(*STANDOFF)  # m beyond a calm troll's notice_dist
        self.throw_dist = rng.uniform(*THROW_DIST)  # m from a fleeing troll
        self.room = rng.uniform(*ROOM)  # m beyond a charging troll's reach it keeps
        self.yaw_tol = math.radians(rng.uniform(0.6, 1.4))  # rad of yaw error it throws at
        self.pitch_tol = math.radians(rng.uniform(0.3, 0.8))  # rad of pitch error


def _clamp(v: float) -> float:
    return max(-1.0, min(1.0, v))


def _wrap(a: float) -> float:
    return math.atan2(math.sin(a), math.cos(a))


def arc_pitch(speed: float, g: float, dist: float, rise: float) -> float | None:
    """The low elevation (rad) that throws ``dist`` m away and ``rise`` m up, or None."""
    if dist < 1e-6:
        return None
    v2 = speed * speed
    disc = v2 * v2 - g * (g * dist * dist + 2.0 * rise * v2)
    if disc < 0.0:
        return None  # out of range
    if g <= 0.0:
        return math.atan2(rise, dist)
    return math.atan((v2 - math.sqrt(disc)) / (g * dist))


def _target(me, trolls):
    chasing = [t for t in trolls if t.state_name in ("chase", "attack")]
    pool = chasing or trolls
    return min(pool, key=lambda t: (glm.distance(t.position, me.position), t.id))


def choose(world, style: Style) -> InputState:
    """The inputs to hold now."""
    avatars = world.objects_of("avatar")
    me = avatars[0] if avatars else None
    trolls = [t for t in world.objects_of("troll") if t.vulnerable()]
    if me is None or me.dead or not trolls:
        return InputState()
    target = _target(me, trolls)
    p, dt = me.p, world.dt
    eye = me.eye()
    # where the troll will be when a stone gets there: two passes of the flight time
    aim = target.hit_center()
    flight = 0.0
    for _ in range(2):
        aim = target.hit_center() + (target.velocity - me.velocity) * flight
        flat = math.hypot(aim.x - eye.x, aim.y - eye.y)
        flight = min(STONE_CAP, flat / max(p.throw_speed * 0.9, 1e-6))
    yaw = math.atan2(aim.y - eye.y, aim.x - eye.x)
    yaw_err = _wrap(yaw - me.yaw)
    flat = math.hypot(aim.x - eye.x, aim.y - eye.y)
    elevation = arc_pitch(p.throw_speed, p.gravity, flat, aim.z - eye.z)
    want_pitch = 0.0 if elevation is None else elevation - math.radians(p.throw_pitch_deg)
    pitch_err = want_pitch - me.pitch
    # rad the decision turns at full stick over the ticks it is held: it lands on the aim
    turn_step = math.radians(p.turn_rate_deg) * dt * style.react
    look_step = math.radians(p.look_rate_deg) * dt * style.react
    axes = {"look_x": _clamp(-yaw_err / turn_step), "look_y": _clamp(pitch_err / look_step)}
    # walking: just beyond a calm troll's notice distance (it stays put for the first
    # stone), holding its ground while a hit troll charges until it comes within some
    # room of its reach or squares up, and after one that flees
    dist = math.hypot(target.position.x - me.position.x, target.position.y - me.position.y)
    toward = glm.vec2(target.position.x - me.position.x, target.position.y - me.position.y)
    toward = toward / max(dist, 1e-6)
    reach = max(target.ai.attack_dist, target.ai.hit_dist, target.radius + me.radius)
    want = {"escape": style.throw_dist}.get(target.state_name,
                                             target.ai.notice_dist + style.standoff)
    move = glm.vec2(0.0)
    if target.state_name == "attack" or (target.state_name == "chase"
                                          and dist < reach + style.room):
        move -= toward  # out of its reach: it runs slower than the pilot walks
    elif dist > want + RING or elevation is None:
        move += toward
    elif dist < want and target.state_name == "dont_care":
        move -= toward
    for other in trolls:
        if other is target:
            continue
        off = glm.vec2(me.position.x - other.position.x, me.position.y - other.position.y)
        d = glm.length(off)
        keep = other.ai.notice_dist + CLEAR
        if 1e-6 < d < keep:
            move += off / d * (2.0 * (keep - d) / keep)
    if glm.length(move) > 1.0:
        move = glm.normalize(move)
    heading = glm.vec2(math.cos(me.yaw), math.sin(me.yaw))
    left = glm.vec2(-heading.y, heading.x)
    axes["move_y"] = _clamp(glm.dot(move, heading))
    axes["move_x"] = _clamp(-glm.dot(move, left))  # the stick's right is the avatar's -left
    held = frozenset()
    aimed = abs(yaw_err) < style.yaw_tol and abs(pitch_err) < style.pitch_tol
    if aimed and elevation is not None and me.reload <= 0.0 and me.ammo > 0:
        held = frozenset((THROW_KEY,))
    return InputState(held=held, axes=axes)


def pilot(seed: int):
    """The ``pilot`` bot: a policy that stones every troll (see the module)."""
    style = Style(seed)
    last = {"input": InputState(), "until": -1}

    def policy(world) -> InputState:
        if world.tick >= last["until"]:
            last["input"], last["until"] = choose(world, style), world.tick + style.react
        elif THROW_KEY in last["input"].held:  # a throw is one press, not held on
            last["input"] = InputState(axes=last["input"].axes)
        return last["input"]

    return policy


def observe(world) -> dict:
    """The ``state`` observation: the hunter, its nearest troll (relative), what is left."""
    avatars = world.objects_of("avatar")
    me = avatars[0] if avatars else None
    trolls = [t for t in world.objects_of("troll") if t.vulnerable()]
    out = {"position": (0.0,) * 3, "heading": (0.0, 0.0), "pitch": 0.0, "health": 0.0,
           "ammo": 0.0, "troll": (0.0,) * 3, "troll_velocity": (0.0,) * 3,
           "trolls": float(len(trolls))}
    if me is None:
        return out
    out.update(position=tuple(me.position), heading=(math.cos(me.yaw), math.sin(me.yaw)),
               pitch=float(me.pitch), health=max(0.0, float(me.health)),
               ammo=float(me.ammo))
    if trolls:
        near = min(trolls, key=lambda t: (glm.distance(t.position, me.position), t.id))
        out.update(troll=tuple(near.position - me.position),
                   troll_velocity=tuple(near.velocity))
    return out


INF = math.inf
OBSERVATION = Observation({
    "position": (3, -INF, INF), "heading": (2, -INF, INF), "pitch": (1, -INF, INF),
    "health": (1, 0.0, INF), "ammo": (1, 0.0, INF), "troll": (3, -INF, INF),
    "troll_velocity": (3, -INF, INF), "trolls": (1, 0.0, INF),
}, observe)
