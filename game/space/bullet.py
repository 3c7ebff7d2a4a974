"""``bullet``: a glowing billboard shot with a lifetime and swept collision.

A bullet moves in a straight line (no forces). Each step it sweeps its bounding
sphere against every possible target along the relative velocity (the seed's ray
method, :func:`game.api.swept_sphere`'s arithmetic written out in
``Bullet.interact_all``): a hit is a ray parameter t below dt, so no speed tunnels
through a ship. The nearest hit of the step wins.

Targets are the kinds that declare ``hittable`` (ships, the avatar, planets), except
those of the owner's ``team`` (no friendly fire among enemies; planets have no team,
so every shot hits them). A bullet with no owner hits all of them; it never hits
its owner. A hit is ``world.damage(target, damage, owner)`` (which checks the team
and lowers health) and leaves a small spark burst.
"""

from __future__ import annotations

import math

from pydantic import Field
from pyglm import glm

from game.api import (
    HITTABLE,
    Color,
    GameObject,
    NonNegative,
    ObjectParams,
    Positive,
    Vec3,
    euler_step,
)
from game.space.explosion import Explosion

EPSILON = 1e-12  # swept_sphere's: below this a closing speed squared counts as zero
dot, distance2 = glm.dot, glm.distance2
# A target whose centre is farther than 2 (reach + |dv| dt) cannot be hit in a step (the
# sweep needs reach + |dv| dt at most); the test is squared, (x + y)^2 <= 2 x^2 + 2 y^2,
# so this many times reach^2 + dt^2 |dv|^2. Twice the distance leaves the float32
# rounding of the sweep's sums (parts in ten million) far inside.
FAR = 8.0
NO_FORCE = glm.vec3(0.0)  # units/s^2: a bullet flies straight (euler_step does not change it)
# the GameObject defaults Bullet.interact writes out
_HOSTILE_TO, _VULNERABLE, _HIT_CENTER = (GameObject.hostile_to, GameObject.vulnerable,
                                         GameObject.hit_center)

LIFETIME = 2.0  # s, before a bullet fades out
RADIUS = 0.25  # units, the collision sphere
SIZE = 1.6  # units, half the drawn billboard's width (the seed scales r and u to it)
SPARK_COUNT = 24  # particles of the small burst a hit leaves, so a player sees it land
SPARK_SPEED = 5.0  # speed scale of that burst (see explosion.py)
SPARK_SIZE = 2.5  # size scale of that burst


class BulletParams(ObjectParams):
    """Level keys of a bullet (rarely placed by hand; ships fire them)."""

    kind: str = "bullet"
    position: Vec3 = Field((0.0, 0.0, 0.0), description="Start, units.")
    velocity: Vec3 = Field((0.0, 0.0, 0.0), description="Velocity, units/s.")
    lifetime: Positive = Field(LIFETIME, description="Seconds before it vanishes.")
    damage: NonNegative = Field(1.0, description="Hull or health points a hit takes.")
    radius: Positive = Field(RADIUS, description="Collision radius, units.")
    color: Color = Field((1.0, 0.9, 0.5), description="Glow colour.")


class Bullet(GameObject):
    """A straight-flying shot; dies on its first hit or at the end of its lifetime."""

    kind = "bullet"
    max_count = 5000  # most of them a level may place: 60 steps of a crowd take under 10 s
    interacts_with = (HITTABLE,)
    transparent = True
    depth_sorted = False  # additive glow: drawn in any order
    Params = BulletParams
    # interact_all never kills the bullet (animate delivers the hit): the world may
    # hand it every target kind in one call
    _interact_all_kinds = True

    def __init__(
        self,
        position=(0, 0, 0),
        velocity=(0, 0, 0),
        owner=None,
        lifetime=LIFETIME,
        damage=1.0,
        radius=RADIUS,
        color=(1.0, 0.9, 0.5),
        name=None,
    ):
        super().__init__(position=position, velocity=velocity, radius=radius, name=name)
        self.owner = owner
        self.lifetime = float(lifetime)
        self.damage = float(damage)
        self.color = tuple(color)
        self.age = 0.0  # s
        self._hit = None  # the nearest target hit this step
        self._hit_t = math.inf  # s into the step

    @classmethod
    def from_params(cls, p: BulletParams, world):
        return cls(p.position, p.velocity, None, p.lifetime, p.damage, p.radius, p.color, p.name)

    @classmethod
    def fire(cls, shooter, speed: float, damage: float, color, lifetime=LIFETIME) -> Bullet:
        """Join a bullet leaving ``shooter``'s nose at ``speed`` relative to it."""
        nose = shooter.orientation * glm.vec3(1.0, 0.0, 0.0)
        muzzle = shooter.position + nose * (shooter.radius + RADIUS + 0.1)
        bullet = cls(muzzle, shooter.velocity + nose * speed, shooter, lifetime, damage,
                     color=color)
        shooter.world.join(bullet)
        shooter.world.emit("fired", by=shooter.kind, id=shooter.id)
        return bullet

    def control(self, dt):
        """Age; reset this step's nearest hit."""
        self.age += dt
        self._hit, self._hit_t = None, math.inf
        if self.age >= self.lifetime:
            self.kill()

    def reach(self, kind):
        """The sweep of one step: the radius plus the distance flown in it."""
        return self.radius + glm.length(self.velocity) * self.world.dt

    def interact(self, other):
        """Sweep against one target; remember it if it is the nearest hit so far."""
        self.interact_all((other,))

    def interact_all(self, others):
        """Sweep against every target of a kind (or several); keep the nearest hit so far.

        What :meth:`interact` on each would do, in one loop with this bullet's values
        read once: a bullet meets every target, every step. The owner's
        ``hostile_to`` and the target's ``vulnerable`` and ``hit_center`` are asked
        only where a kind overrides them; those defaults and ``swept_sphere`` are
        written out, the same operations in the same order. A target too far away to
        be reached in this step is passed over first (:data:`FAR`).
        """
        owner = self.owner
        plain_owner = owner is None or type(owner).hostile_to is _HOSTILE_TO
        team = owner.team if owner is not None and plain_owner else None
        position, velocity = self.position, self.velocity
        radius, dt = self.radius, self.world.dt
        far_dt = FAR * dt * dt
        best, best_t = self._hit, self._hit_t
        seen = plain_center = None
        for other in others:
            if other is self or other is owner:
                continue
            cls = type(other)
            if cls is not seen:  # the class's hooks, looked up once a run of one class
                seen, plain_center = cls, cls.hit_center is _HIT_CENTER
            center = other.position if plain_center else other.hit_center()
            reach = radius + other.radius
            if distance2(position, center) > FAR * reach * reach \
                    + far_dt * distance2(velocity, other.velocity):
                continue  # farther than twice what closing at |dv| for dt could cover
            if not other.alive:  # after the far test, which passes over most targets
                continue
            if plain_owner:  # the default hostile_to: not on the owner's team
                if team is not None and team == other.team:
                    continue
            elif not owner.hostile_to(other):
                continue
            if cls.vulnerable is not _VULNERABLE and not other.vulnerable():
                continue
            # swept_sphere(position, velocity, radius, center, other.velocity,
            # other.radius, dt), written out
            oc = position - center
            c = dot(oc, oc) - reach * reach
            if c <= 0.0:
                t = 0.0
            else:
                d = velocity - other.velocity
                b = dot(oc, d)
                if b >= 0.0:  # before a: most targets are behind (None either way)
                    continue
                a = dot(d, d)
                if a < EPSILON:
                    continue
                disc = b * b - a * c
                if disc < 0.0:
                    continue
                t = (-b - math.sqrt(disc)) / a
                if t > dt:
                    continue
            if t < best_t:
                best, best_t = other, t
        self._hit, self._hit_t = best, best_t

    def animate(self, dt):
        """Deliver the hit of this step, or fly on."""
        target = self._hit
        if target is not None and target.alive:
            where = self.position + self.velocity * self._hit_t
            self.position = glm.vec3(where)
            self.world.join(Explosion(where, self.world.np_rng, target.velocity, SPARK_COUNT,
                                      SPARK_SPEED, SPARK_SIZE))
            self.world.emit("hit", target=target.kind, id=target.id,
                            by=getattr(self.owner, "kind", None))
            self.world.damage(target, self.damage, self.owner, cause="shot")
            self.kill()
            return
        self.position, self.velocity = euler_step(self.position, self.velocity, NO_FORCE, dt)

    def draw(self, renderer):
        """One additive glow billboard, fading over the last quarter of its life."""
        fade = min(1.0, 4.0 * (self.lifetime - self.age) / self.lifetime)
        renderer.billboard(self.lerp_position(renderer.alpha), SIZE, "glow",
                           (*self.color, max(fade, 0.0)))

    def state(self):
        s = super().state()
        s.update(age=self.age, damage=self.damage, owner=self.owner)
        return s
