"""The avatar's target lock: the ship under the reticle, picked by the world's ray query.

The reticle is the ship's boresight: the ray from the avatar along its nose. The lock
key (``t`` by default) cycles through the ships in view, nearest the reticle first:

1. the ship the boresight ray meets first (``world.intersect`` against ships and the
   planets that may hide them), if any;
2. then every other ship within ``LOCK_RANGE`` whose line of sight is clear (a ray
   query toward it meets that ship before any planet), by its angle off the nose.

With no lock the key takes the first of that order; with one, the next after it
(wrapping round). A lock holds while its ship lives and is in range; then it is lost.
"""

from __future__ import annotations

import math

from pyglm import glm

LOCK_RANGE = 600.0  # units; ships farther away cannot be locked
SOLID = ("ship", "planet")  # what a lock ray can meet: targets and what hides them
X = glm.vec3(1.0, 0.0, 0.0)


def boresight(avatar) -> tuple[glm.vec3, glm.vec3]:
    """(origin, unit direction) of the reticle's ray."""
    return glm.vec3(avatar.position), avatar.orientation * X


def under_reticle(avatar):
    """The ship the boresight ray meets first, or None (a planet in front hides it)."""
    origin, direction = boresight(avatar)
    obj, _ = avatar.world.intersect(origin, direction, LOCK_RANGE, (avatar,), SOLID)
    return obj if obj is not None and obj.kind == "ship" else None


def in_sight(avatar, ship) -> bool:
    """True when the ray toward ``ship`` meets it before any planet, within range."""
    to = ship.position - avatar.position
    dist = glm.length(to)
    if dist > LOCK_RANGE or dist < 1e-6:
        return dist < 1e-6
    obj, _ = avatar.world.intersect(avatar.position, to / dist, dist + ship.radius, (avatar,),
                                    SOLID)
    return obj is ship


def candidates(avatar) -> list:
    """Lockable ships, the one under the reticle first, then by angle off the nose."""
    origin, nose = boresight(avatar)
    first = under_reticle(avatar)

    def angle(ship):
        to = ship.position - origin
        d = glm.length(to)
        return math.acos(max(-1.0, min(1.0, glm.dot(to / d, nose)))) if d > 1e-6 else 0.0

    others = [s for s in avatar.world.objects_of("ship") if s.alive and s is not first
              and in_sight(avatar, s)]
    others.sort(key=lambda s: (angle(s), s.id))
    return ([first] if first is not None else []) + others


class TargetLock:
    """Which ship the avatar has locked, if any."""

    def __init__(self):
        self.target = None

    def cycle(self, avatar):
        """The lock key: the next ship in :func:`candidates` order (None if there is none)."""
        order = candidates(avatar)
        if not order:
            self.target = None
        elif self.target in order:
            self.target = order[(order.index(self.target) + 1) % len(order)]
        else:
            self.target = order[0]
        if self.target is not None:
            avatar.world.emit("locked", id=self.target.id, name=self.target.name)
        return self.target

    def update(self, avatar) -> None:
        """Drop a lock whose ship died or flew out of range."""
        t = self.target
        if t is not None and (not t.alive or glm.distance(t.position, avatar.position)
                              > LOCK_RANGE):
            self.target = None
            avatar.world.emit("lock_lost", id=t.id, name=t.name)
