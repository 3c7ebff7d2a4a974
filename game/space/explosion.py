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

from game.api import PARTICLE_BYTES, Count, GameObject, ObjectParams, Vec3

try:  # the clip ufunc itself: np.clip's Python wrapper costs more than the clipping
    from numpy._core.umath import clip as _clip
except ImportError:  # numpy 1.x
    from numpy.core.umath import clip as _clip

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


# Rows of the explosion's one state array (a column per particle): each field is a
# contiguous block, and each rate sits as far below what it changes as the next, so a
# step is two in-place block updates ([pos, vel] += [vel, acc] dt and [age, size,
# color] += [1, dsize, dcolor] dt) and dropping the dead is one fancy index for
# everything, instead of nine arrays each time.
ROWS = {"pos": slice(0, 3), "vel": slice(3, 6), "acc": slice(6, 9), "age": 9, "size": 10,
        "color": slice(11, 15), "one": 15, "dsize": 16, "dcolor": slice(17, 21),
        "lifetime": 21}
N_ROWS = 22


def _field(name: str, doc: str) -> property:
    rows = ROWS[name]
    if isinstance(rows, slice):
        return property(lambda self: self._s[rows].T, doc=doc)  # an (N, k) view
    return property(lambda self: self._s[rows], doc=doc)  # an (N,) view


class Explosion(GameObject):
    """A burst of fading particles held in numpy arrays, one row per particle."""

    kind = "explosion"
    max_count = 1000  # most of them a level may place: 60 steps of a crowd take under 10 s
    transparent = True
    depth_sorted = False  # additive glow: drawn in any order
    Params = ExplosionParams

    @classmethod
    def memory(cls, params) -> int:
        """Its particles, simulated and drawn."""
        return cls.memory_bytes + params.count * PARTICLE_BYTES

    pos = _field("pos", "(N, 3) positions, units")
    vel = _field("vel", "(N, 3) velocities, units/s")
    acc = _field("acc", "(N, 3) accelerations, units/s^2")
    age = _field("age", "(N,) ages, s")
    size = _field("size", "(N,) billboard half-widths, units")
    dsize = _field("dsize", "(N,) growth, units/s")
    color = _field("color", "(N, 4) colours (r, g, b, a) in [0, 1]")
    dcolor = _field("dcolor", "(N, 4) colour change, 1/s")
    lifetime = _field("lifetime", "(N,) lifetimes, s")

    def __init__(self, position, rng: np.random.Generator, velocity=(0, 0, 0), count=COUNT,
                 speed_scale=SPEED_SCALE, size_scale=SIZE_SCALE, name=None):
        super().__init__(position=position, velocity=velocity, name=name)
        n = int(count)
        self._s = s = np.zeros((N_ROWS, n))
        # the draws in the seed's order, from world.np_rng (the state hash covers it)
        s[ROWS["lifetime"]] = lifetime = rand(rng, 2.0, 1.0, n)  # s
        s[ROWS["one"]] = 1.0  # age's rate
        s[ROWS["size"]] = 0.001 * size_scale  # units
        s[ROWS["dsize"]] = rand(rng, 0.5, 0.25, n) * size_scale / lifetime  # units/s
        s[ROWS["pos"]] = np.array(tuple(self.position), dtype=np.float64)[:, None]
        drift = np.array(tuple(self.velocity), dtype=np.float64)
        self.vel[:] = rand(rng, 0.0, 0.4, (n, 3)) * speed_scale + drift  # units/s
        self.acc[:] = rand(rng, 0.0, 1.0, (n, 3)) * speed_scale  # units/s^2
        color = self.color
        color[:, 0] = 1.0
        color[:, 1] = rand(rng, 0.5, 0.25, n)
        color[:, 3] = 1.0
        dcolor = self.dcolor
        dcolor[:, 1] = -0.25 / lifetime
        dcolor[:, 3] = -1.0 / lifetime

    @classmethod
    def from_params(cls, p: ExplosionParams, world):
        return cls(p.position, world.np_rng, p.velocity, p.count, p.speed_scale, p.size_scale,
                   p.name)

    @property
    def count(self) -> int:
        """Live particles."""
        return self._s.shape[1]

    def animate(self, dt):
        """Step every particle at once; drop the dead; die with the last one."""
        s = self._s
        s[0:6] += s[3:9] * dt  # pos += vel dt and vel += acc dt (with the old vel)
        s[9:15] += s[15:21] * dt  # age += 1 dt, size += dsize dt, color += dcolor dt
        color = s[11:15]
        _clip(color, 0.0, 1.0, out=color)  # np.clip(color, 0.0, 1.0, out=color)
        live = s[9] <= s[21]
        if np.count_nonzero(live) != len(live):  # C at once, unlike ndarray.all()
            self._s = s = s.take(np.flatnonzero(live), axis=1)
        if s.shape[1] == 0:
            self.kill()
            return
        # the cloud's centre: mean()'s own sum and division, without its Python wrapper
        self.position = glm.vec3(*(np.add.reduce(s[0:3], axis=1) / s.shape[1]).tolist())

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
