"""``explosion``: a particle system with the seed's parameters, in numpy arrays.

Every particle starts at the centre with, in the seed's Rand(mean, var) notation
(uniform in [mean - var, mean + var], drawn from ``world.np_rng``)::

    lifetime = Rand(2, 1)                   s
    size = 0.001, dsize = Rand(0.5, 0.25) / lifetime
    velocity = (Rand(0, 0.4), Rand(0, 0.4), Rand(0, 0.4))
    acceleration = (Rand(0, 1), Rand(0, 1), Rand(0, 1))
    color = (1, Rand(0.5, 0.25), 0, 1), dcolor = (0, -0.25, 0, -1) / lifetime

The seed's lengths suit a unit-sized model; ``speed_scale`` multiplies velocity and
acceleration and ``size_scale`` the sizes, so one explosion fits a ship. The seed's
weight (acceleration = force / weight) is left out: no force acts on a particle, so
its acceleration stays the drawn constant. A step is: position += velocity dt;
velocity += acceleration dt; age += dt; size += dsize dt; color += dcolor dt. Dead
particles (age > lifetime) are dropped from the arrays; the system kills itself
when the last one dies.
"""

from __future__ import annotations

import numpy as np
from pydantic import Field
from pyglm import glm

from game.core.gameobject import GameObject
from game.core.schema import Count, ObjectParams, Vec3

COUNT = 160  # particles in a default explosion
SPEED_SCALE = 12.0  # the seed's velocities and accelerations are multiplied by this
SIZE_SCALE = 8.0  # the seed's sizes are multiplied by this


def rand(rng: np.random.Generator, mean, var, size) -> np.ndarray:
    """The seed's Rand(mean, var) as an array: uniform in [mean - var, mean + var]."""
    return mean + var * (2.0 * rng.random(size) - 1.0)


class ExplosionParams(ObjectParams):
    """Level keys of an explosion (ships make them when destroyed)."""

    kind: str = "explosion"
    position: Vec3 = Field((0.0, 0.0, 0.0), description="Centre, units.")
    velocity: Vec3 = Field((0.0, 0.0, 0.0), description="Drift of the whole cloud, units/s.")
    count: Count = Field(COUNT, ge=1, le=5000, description="Number of particles.")
    speed_scale: float = Field(SPEED_SCALE, gt=0, le=1000, description="Velocity multiplier.")
    size_scale: float = Field(SIZE_SCALE, gt=0, le=1000, description="Size multiplier.")


class Explosion(GameObject):
    """A burst of fading particles held in numpy arrays, one row per particle."""

    kind = "explosion"
    transparent = True
    depth_sorted = False  # additive glow: drawn in any order
    Params = ExplosionParams

    def __init__(self, position, rng: np.random.Generator, velocity=(0, 0, 0), count=COUNT,
                 speed_scale=SPEED_SCALE, size_scale=SIZE_SCALE, name=None):
        super().__init__(position=position, velocity=velocity, name=name)
        n = int(count)
        self.lifetime = rand(rng, 2.0, 1.0, n)  # s
        self.age = np.zeros(n)  # s
        self.size = np.full(n, 0.001 * size_scale)  # units
        self.dsize = rand(rng, 0.5, 0.25, n) * size_scale / self.lifetime  # units/s
        self.pos = np.tile(np.array(tuple(self.position), dtype=np.float64), (n, 1))
        drift = np.array(tuple(self.velocity), dtype=np.float64)
        self.vel = rand(rng, 0.0, 0.4, (n, 3)) * speed_scale + drift  # units/s
        self.acc = rand(rng, 0.0, 1.0, (n, 3)) * speed_scale  # units/s^2
        self.color = np.zeros((n, 4))
        self.color[:, 0] = 1.0
        self.color[:, 1] = rand(rng, 0.5, 0.25, n)
        self.color[:, 3] = 1.0
        self.dcolor = np.zeros((n, 4))
        self.dcolor[:, 1] = -0.25 / self.lifetime
        self.dcolor[:, 3] = -1.0 / self.lifetime

    @classmethod
    def from_params(cls, p: ExplosionParams, world):
        return cls(p.position, world.np_rng, p.velocity, p.count, p.speed_scale, p.size_scale,
                   p.name)

    @property
    def count(self) -> int:
        """Live particles."""
        return len(self.age)

    def animate(self, dt):
        """Step every particle at once; drop the dead; die with the last one."""
        self.pos += self.vel * dt
        self.vel += self.acc * dt
        self.age += dt
        self.size += self.dsize * dt
        self.color += self.dcolor * dt
        np.clip(self.color, 0.0, 1.0, out=self.color)
        live = self.age <= self.lifetime
        if not live.all():
            for name in ("lifetime", "age", "size", "dsize", "pos", "vel", "acc", "color",
                         "dcolor"):
                setattr(self, name, getattr(self, name)[live])
        if self.count == 0:
            self.kill()
            return
        self.position = glm.vec3(*self.pos.mean(axis=0))  # for back-to-front sorting

    def draw(self, renderer):
        """All particles in one array draw, positions interpolated back by 1 - alpha."""
        if self.count == 0:
            return
        dt = self.world.dt if self.world else 0.0
        positions = self.pos - self.vel * ((1.0 - renderer.alpha) * dt)
        renderer.particles(positions.astype(np.float32), self.size.astype(np.float32),
                           self.color.astype(np.float32), "glow")

    def state(self):
        s = super().state()
        s.update(lifetime=self.lifetime, age=self.age, size=self.size, pos=self.pos,
                 vel=self.vel, color=self.color)
        return s
