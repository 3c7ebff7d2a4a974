"""``bullet``: a stone thrown under gravity; it hits trolls (any hittable kind) or the ground.

Motion is the seed's: acceleration = (0, 0, -g); velocity += acceleration*dt;
position += velocity*dt (``game.api.euler_step``). Against trolls it uses
the swept-sphere test with the velocity it is about to move with, so a fast throw
never passes through a troll between two steps; when it would reach two in one step,
the nearer along its flight takes the hit (delivered in ``animate``, as the space
bullet does). Below the terrain it has hit the ground.
"""

from __future__ import annotations

import math

from pydantic import Field
from pyglm import glm

from game.api import (
    HITTABLE,
    Emitter,
    Finite,
    GameObject,
    NonNegative,
    ObjectParams,
    Positive,
    Vec3,
    euler_step,
    ground_height,
    ground_of,
    swept_sphere,
)
from game.troll.effects import DUST

GRAVITY = 9.81  # m/s^2
RADIUS = 0.12  # m, the stone's bounding sphere
LIFETIME = 12.0  # s; a stone thrown off the map is removed after this


class BulletParams(ObjectParams):
    """Level keys of a bullet (mostly for tests: the avatar throws them in play)."""

    kind: str = "bullet"
    position: Vec3 = (0.0, 0.0, 2.0)
    velocity: Vec3 = (10.0, 0.0, 5.0)
    gravity: NonNegative = Field(GRAVITY, le=1000, description="Downward acceleration, m/s^2.")
    radius: Positive = Field(RADIUS, le=10, description="Bounding sphere, m.")
    damage: Finite = Field(1.0, ge=0, le=1000, description="Health a hit removes.")


class Bullet(GameObject):
    """A ballistic projectile."""

    kind = "bullet"
    Params = BulletParams
    interacts_with = (HITTABLE,)

    def __init__(self, position, velocity, gravity=GRAVITY, radius=RADIUS, damage=1.0,
                 owner=None, name=None):
        super().__init__(position=position, velocity=velocity, radius=radius, name=name)
        self.acceleration = glm.vec3(0.0, 0.0, -float(gravity))
        self.damage = float(damage)
        self.owner = owner
        self.age = 0.0  # s
        self.landed: glm.vec3 | None = None  # where it hit the ground, for tests
        self._hit = None  # the nearest troll this step's sweep reaches
        self._hit_t = math.inf  # s into the step

    @classmethod
    def from_params(cls, p: BulletParams, world):
        return cls(p.position, p.velocity, p.gravity, p.radius, p.damage, name=p.name)

    def control(self, dt):
        self._hit, self._hit_t = None, math.inf

    def interact(self, other):
        """Swept sphere against a hittable object over this step; keep the nearest hit."""
        if not other.vulnerable() or (self.owner is not None and not self.owner.hostile_to(other)):
            return
        step_velocity = self.velocity + self.acceleration * self.world.dt
        t = swept_sphere(self.position, step_velocity, self.radius, other.hit_center(),
                         other.velocity, other.radius, self.world.dt)
        if t is not None and t < self._hit_t:
            self._hit, self._hit_t = other, t

    def animate(self, dt):
        if not self.alive:
            return
        target = self._hit
        if target is not None and target.alive and target.vulnerable():
            self.world.emit("hit", target=target.kind, id=target.id, by=self.id)
            self.world.damage(target, self.damage, self.owner, cause="stone")
            self.kill()
            return
        self.position, self.velocity = euler_step(
            self.position, self.velocity, self.acceleration, dt)
        self.age += dt
        ground = ground_height(self.world, self.position.x, self.position.y)
        if self.position.z < ground:
            self.landed = glm.vec3(self.position)
            puff = glm.vec3(self.position.x, self.position.y, ground)  # on it, not under it
            self.world.join(Emitter(DUST, puff))
            self.world.emit("hit", target="ground", by=self.id)
            self.kill()
            return
        terrain = ground_of(self.world)
        if self.age > LIFETIME:
            self.kill()
        elif terrain is not None:
            x0, y0, x1, y1 = terrain.bounds
            if not (x0 <= self.position.x <= x1 and y0 <= self.position.y <= y1):
                self.kill()  # off the map: it will never come down on anything

    def draw(self, renderer):
        renderer.push()
        renderer.translate(self.lerp_position(renderer.alpha))
        renderer.sphere(self.radius, "rock", (0.8, 0.8, 0.75, 1.0), slices=8, stacks=6)
        renderer.pop()

    def state(self):
        s = super().state()
        s.update(age=self.age, damage=self.damage)
        return s
