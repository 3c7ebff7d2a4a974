"""``emitter``: a particle system that emits continuously, the seed's ParticleSystem.

Every step the emitter adds ``rate`` x dt particles (the fraction carries over), each
drawn with the seed's Rand(mean, variance) (a :class:`UniformRange`: uniform in
[mean - variance, mean + variance]; the "variance" is that half-width, not a
statistical variance) from ``world.np_rng``: its lifetime, speed, direction inside a cone of
half-angle ``spread_deg`` around ``direction``, gravity, drag, and its colour and
size at birth and at death. A particle then lives in numpy arrays (one row each)::

    velocity += (-gravity * Z - drag * velocity) * dt
    position += velocity * dt
    age += dt                       (gone when age > lifetime)
    colour, size = mix(start, end, age / lifetime)

A negative gravity makes smoke rise. ``prewarm`` seconds of emitting are run in the
emitter's first step, so a fire that a level places is burning when the level starts
(the READY frame shows it). ``burst`` particles leave at once when the
emitter starts; after ``duration`` seconds (0: never) it stops emitting and, once its
last particle is gone, leaves the world.

Attached (``attach`` names an object, or a kind builds one with :meth:`Emitter.on`)
it rides on that object: ``offset`` and ``direction`` are in the object's own frame,
new particles take ``inherit`` of its velocity, and ``rate`` is scaled by the object's
``throttle`` (0..1) when it has one (a ship's engine). When the object dies the
emitter stops emitting where it was, and leaves once its particles are gone.

All particles of a frame are drawn with one ``renderer.particles`` call per texture:
``blend = "add"`` glows, ``"alpha"`` covers what is behind (smoke, dust).
"""

from __future__ import annotations

import math
from functools import partial
from typing import Literal

import numpy as np
from pydantic import BaseModel, Field, model_validator
from pyglm import glm

from game.common.cone import basis, cone
from game.common.ground import ground_height
from game.common.particles import (
    COLUMNS,
    FIELDS,
    LOOK_END,
    LOOK_START,
    N_FIELDS,
    ROWS_OF,
    LiveColumn,
    Particles,
)
from game.common.uniform import (  # noqa: F401 (moved there, still importable from here)
    Rand,
    RandColor,
    UniformColor,
    UniformRange,
    rand,
    rgba,
)
from game.core.clock import DT
from game.core.draw import PARTICLE_BYTES
from game.core.gameobject import GameObject
from game.core.schema import (
    AssetRef,
    Count,
    Direction,
    Fraction,
    Model,
    Name,
    NonNegative,
    ObjectParams,
    Seconds,
    Vec3,
)

Z = np.array([0.0, 0.0, 1.0])
MAX_PARTICLES = 20_000  # live particles of one emitter at most
SMALL_EMIT = 8  # particles at most that emit() makes in Python floats, not arrays
MAX_PREWARM = 5.0  # s; 300 steps of its particles in the first step, at most


# (key, lowest value the range may reach, highest): checked against mean -+ variance
RANGES = {"rate": (0.0, 1e5), "lifetime": (1e-3, 600.0), "speed": (0.0, 1e4),
          "spread_deg": (0.0, 180.0), "gravity": (-1e3, 1e3), "drag": (0.0, 100.0),
          "size_start": (0.0, 1e3), "size_end": (0.0, 1e3)}


def _within(key: str) -> str:
    lo, hi = RANGES[key]
    return f" mean - variance to mean + variance within {lo:g} to {hi:g}."


class EmitterSpec(Model):
    """How an emitter emits and how its particles live (the keys of ``emitter``)."""

    rate: UniformRange = Field(default_factory=lambda: rand(20.0), description="Particles per "
                       "second, drawn each step." + _within("rate"))
    burst: Count = Field(0, le=MAX_PARTICLES, description="Particles emitted at once at the "
                         "start.")
    duration: Seconds = Field(0.0, description="Seconds it emits; 0: for ever.")
    prewarm: float = Field(0.0, ge=0, le=MAX_PREWARM, description="Seconds it has "
                           "already emitted when the level starts (a camp fire alight at "
                           "the first frame): made step by step in its first step.")
    max_particles: Count = Field(2000, ge=1, le=MAX_PARTICLES,
                                 description="Live particles at most; more wait.")
    lifetime: UniformRange = Field(default_factory=lambda: rand(2.0, 0.5),
                           description="Seconds each particle lives." + _within("lifetime"))
    speed: UniformRange = Field(default_factory=lambda: rand(2.0, 0.5),
                        description="Start speed, units/s." + _within("speed"))
    direction: Direction = Field((0.0, 0.0, 1.0), description="Axis of the emission cone "
                                 "(in the attached object's frame when attached).")
    spread_deg: UniformRange = Field(default_factory=lambda: rand(15.0, 5.0),
                             description="Angle from the axis, degrees (180: all round)."
                             + _within("spread_deg"))
    radius: NonNegative = Field(0.0, le=1e4, description="Particles start anywhere in a "
                                "ball this big around the emitter, units.")
    gravity: UniformRange = Field(default_factory=lambda: rand(0.0), description="Downward "
                          "acceleration, units/s^2; negative rises." + _within("gravity"))
    drag: UniformRange = Field(default_factory=lambda: rand(0.0), description="Velocity lost per "
                       "second, 1/s." + _within("drag"))
    inherit: Fraction = Field(0.0, description="Fraction of the attached object's velocity "
                          "new particles take.")
    size_start: UniformRange = Field(default_factory=lambda: rand(0.3, 0.1),
                             description="Half-width at birth, units." + _within("size_start"))
    size_end: UniformRange = Field(default_factory=lambda: rand(1.0, 0.2),
                           description="Half-width at death, units." + _within("size_end"))
    color_start: UniformColor = Field(default_factory=lambda: rgba((1.0, 0.8, 0.4, 1.0)),
                                   description="Colour and alpha at birth.")
    color_end: UniformColor = Field(default_factory=lambda: rgba((1.0, 0.2, 0.0, 0.0)),
                                 description="Colour and alpha at death.")
    texture: AssetRef = Field("glow", description="Sprite texture.")
    blend: Literal["add", "alpha"] = Field(
        "add", description="add: particles glow (fire, exhaust, sparks); alpha: they cover "
        "what is behind them (smoke, dust).")

    @model_validator(mode="after")
    def _ranges(self):
        for key, (lo, hi) in RANGES.items():
            r = getattr(self, key)
            if r.mean - r.variance < lo or r.mean + r.variance > hi:
                raise ValueError(f"{key}: mean - variance to mean + variance "
                                 f"({r.mean - r.variance:g} to {r.mean + r.variance:g}) "
                                 f"must lie within {lo:g} to {hi:g}")
        return self


class EmitterParams(EmitterSpec, ObjectParams):
    """Level keys of an emitter."""

    kind: str = "emitter"
    position: Vec3 = Field((0.0, 0.0, 0.0), description="Where it emits, units (unused "
                           "when attached).")
    on_ground: bool = Field(False, description="position's z is the height above the "
                            "terrain under it (a troll level's ground).")
    attach: Name | None = Field(None, description="Name of an object it rides on.")
    offset: Vec3 = Field((0.0, 0.0, 0.0), description="Where on the attached object, in its "
                         "own frame, units.")

    def references(self):
        return ("attach",)


def spec_of(params: BaseModel) -> EmitterSpec:
    """The EmitterSpec part of any params (EmitterParams or an EmitterSpec)."""
    keys = EmitterSpec.model_fields
    return EmitterSpec(**{k: getattr(params, k) for k in keys})


# the UniformRange parameters drawn per particle, in the order of one block of uniform draws
DRAWN = ("lifetime", "size_start", "size_end", "drag", "gravity", "speed", "spread_deg")


class Emitter(GameObject):
    """A particle system that emits continuously; its numbers are UniformRange tables.

    Each particle draws its own values, uniform in [mean - variance, mean + variance], from
    the world's generator; particles are rows of numpy arrays, drawn in one array per texture.
    """

    kind = "emitter"
    max_count = 800  # most of them a level may place: 60 steps of a crowd take under 10 s
    transparent = True
    Params = EmitterParams

    @classmethod
    def memory(cls, params) -> int:
        """The rows of its live particles at most, and what drawing them makes."""
        return cls.memory_bytes + params.max_particles * PARTICLE_BYTES

    def __init__(self, spec: EmitterSpec, position=(0, 0, 0), host=None, offset=(0, 0, 0),
                 name=None):
        super().__init__(position=position, radius=0.0, name=name)
        self.spec = spec
        self.host = host  # the object it rides on, or None
        self.offset = glm.vec3(offset)
        self._direction = glm.vec3(spec.direction)  # in the host's frame when attached
        self.axis = glm.normalize(self._direction)
        self.emitting = True
        self.elapsed = 0.0  # s since it started
        self.carry = 0.0  # particles owed to the next step
        self.pending_burst = int(spec.burst)
        self.particles = Particles(spec.max_particles, DT)
        # set here, not left to getattr's default: a missing attribute goes through
        # __getattr__ and an AttributeError, twice a step
        self.host_name: str | None = None  # the level's attach, found on the first step
        self.on_ground = False  # the level's on_ground, applied on the first step
        self._dt = DT  # s; the step keep and fall were made for
        self._read: tuple = (None,)  # what _numbers read of the spec
        rands = [getattr(spec, k) for k in DRAWN]
        self._mean = np.array([r.mean for r in rands] + list(spec.color_start.mean)
                              + list(spec.color_end.mean))
        self._var = np.array([r.variance for r in rands] + list(spec.color_start.variance)
                             + list(spec.color_end.variance))
        # for _new_rows: the values drawn with no variance are their mean, bit for bit
        # (m + 0 * (2u - 1) is m, as -0.0 is no mean a level writes), colours clipped
        self._fixed = [0.0] * len(self._mean)
        self._life_range = (float(self._mean[0]), float(self._var[0]))  # s: DRAWN[0]
        self._drawn = []  # (index, mean, variance) of the others
        for i, (m, v) in enumerate(zip(self._mean.tolist(), self._var.tolist(), strict=True)):
            if v == 0.0 and math.copysign(1.0, m) > 0.0:
                self._fixed[i] = min(max(m, 0.0), 1.0) if i >= len(DRAWN) else m
            else:
                self._drawn.append((i, m, v))
        # x * (1 - 0 * dt) and x - 0 * dt are x, bit for bit: skip them when nothing drags
        self._dragged = spec.drag.mean != 0.0 or spec.drag.variance != 0.0
        self._falls = spec.gravity.mean != 0.0 or spec.gravity.variance != 0.0
        self.follow_host()

    @property
    def fields(self) -> np.ndarray:
        """(N_FIELDS, n) copy of the live particles, one column each (FIELDS)."""
        return self.particles.columns()

    @property
    def rows(self) -> np.ndarray:
        """(n, WIDTH) copy of the live particles, one row each in COLUMNS' order."""
        return self.fields[ROWS_OF].T

    @classmethod
    def from_params(cls, p: EmitterParams, world):
        em = cls(spec_of(p), p.position, None, p.offset, p.name)
        em.host_name = p.attach
        em.on_ground = p.on_ground  # resolved on the first step: the terrain may come later
        return em

    @classmethod
    def on(cls, host, spec: EmitterSpec, offset=(0.0, 0.0, 0.0)) -> Emitter:
        """Join an emitter riding on ``host`` (in ``host.world``) and return it."""
        em = cls(spec, host.position, host, offset)
        host.world.join(em)
        em.follow_host()
        return em

    @property
    def count(self) -> int:
        """Live particles."""
        return self.particles.live

    # -- where it is -------------------------------------------------------------------
    def follow_host(self) -> None:
        """Put the emitter on its host (if alive) and turn the emission axis with it."""
        h = self.host
        if h is None or not h.alive:
            return
        q = h.orientation
        self.position = h.position + q * self.offset
        self.velocity = glm.vec3(h.velocity)
        self.axis = glm.normalize(q * self._direction)

    def control(self, dt):
        if self.host is None and self.host_name:
            self.host = self.world.find(self.host_name)
            self.host_name = None
        if self.on_ground:
            self.position.z += ground_height(self.world, self.position.x, self.position.y)
            self.on_ground = False
        if self.elapsed == 0.0 and self.emitting and self.spec.prewarm:  # read once
            # as if it had been emitting for prewarm seconds: the steps it would have run
            for _ in range(round(self.spec.prewarm / dt)):
                self.animate(dt)

    # -- the step ----------------------------------------------------------------------
    def _numbers(self) -> tuple:
        """The spec, its duration, rate mean and variance, max_particles, radius and
        inherit, read again only for another spec: a pydantic model's attribute read goes
        through its __getattr__ hook (some 600 instructions, 30 a step of a space level)."""
        s = self.spec
        if self._read[0] is not s:
            self._read = (s, s.duration, s.rate.mean, s.rate.variance, s.max_particles,
                          s.radius, s.inherit)
        return self._read

    def animate(self, dt):
        """Move every particle, drop the dead, emit this step's new ones."""
        if dt != self._dt:  # stepped with another dt than keep and fall were made for
            self.particles.remake_steps(dt)
            self._dt = dt
        if self.particles.live:  # with no drag or gravity at all those parts are no-ops
            self.particles.step(dt, self._dragged, self._falls)
        if self.host is not None and not self.host.alive:
            self.emitting = False
        self.follow_host()
        if self.emitting:
            _, duration, mean, variance, most, _, _ = self._numbers()
            self.elapsed += dt
            if duration and self.elapsed > duration:
                self.emitting = False
        if self.emitting:
            rng = self.world.np_rng
            host = self.host
            throttle = float(getattr(host, "throttle", 1.0)) if host else 1.0
            self.carry += max(0.0, mean + variance * (2.0 * rng.random() - 1.0)) * dt * throttle
            whole = int(self.carry)
            n = whole + self.pending_burst
            self.carry -= whole
            self.pending_burst = 0
            n = min(n, most - self.particles.live)
            if n > 0:
                self.emit(n, rng)
        elif self.count == 0:
            self.kill()

    def emit(self, n: int, rng: np.random.Generator) -> None:
        """Add n particles at the emitter, drawn from its UniformRange parameters.

        One block of uniform draws: a column per UniformRange value (the seed's
        mean + variance * (2 u - 1)) and one for the turn round the cone's axis.
        """
        *_, radius, inherit = self._numbers()
        u = rng.random((n, len(self._mean) + 1))
        if n <= SMALL_EMIT:
            ball = None
            if radius > 0:  # the same draws as below, then the same sums per particle
                ball = []
                for (x, y, z), c in zip(rng.normal(size=(n, 3)).tolist(),
                                        rng.random(n).tolist(), strict=True):
                    f = radius * c ** (1 / 3) / math.sqrt(x * x + y * y + z * z)
                    ball.append((x * f, y * f, z * f))
            draws = u.tolist()
            m, v = self._life_range  # each one's lifetime now (for the count), the rest later
            lives = [x if x > 1e-3 else 1e-3 for x in [m + v * (2.0 * d[0] - 1.0) for d in draws]]
            velocity = tuple(self.velocity) if inherit else None
            self.particles.add_later(lives, partial(self._new_rows, draws, ball, tuple(
                self.position), velocity, glm.vec3(self.axis)))
            return
        vals = self._mean + self._var * (2.0 * u[:, :-1] - 1.0)
        life, size0, size1, drag, grav, speed, spread = (vals[:, k] for k in range(7))
        new = np.empty((n, N_FIELDS))  # a particle a row here; added as columns
        new[:, 0:3] = tuple(self.position)
        if radius > 0:
            ball = rng.normal(size=(n, 3))
            ball *= (radius * rng.random(n) ** (1 / 3) / np.linalg.norm(ball, axis=1))[:, None]
            new[:, 0:3] += ball
        new[:, 3] = 0.0
        dirs = cone(self.axis, np.radians(np.abs(spread)), u[:, -1] * (2.0 * math.pi))
        new[:, 4:7] = dirs * speed[:, None]
        if inherit:
            new[:, 4:7] += inherit * np.array(tuple(self.velocity))
        new[:, 7] = new[:, 11] = 1.0
        new[:, 12] = np.maximum(life, 1e-3)
        new[:, 13] = np.maximum(size0, 0.0)
        new[:, 18] = np.maximum(size1, 0.0)
        colors = np.clip(vals[:, 7:15], 0.0, 1.0)
        new[:, 14:18], new[:, 19:23] = colors[:, 0:4], colors[:, 4:8]
        new[:, 23] = np.maximum(drag, 0.0)
        new[:, 24] = grav
        new[:, 8:11] = (1.0 - new[:, 23] * self._dt)[:, None]
        new[:, 25] = grav * self._dt
        self.particles.add(new.T)

    def _new_rows(self, draws: list, ball, position, velocity, axis) -> list[list[float]]:
        """The particles :meth:`emit` makes from the ``draws`` (rows of its uniform
        block) at the emitter's ``position``, ``velocity`` and ``axis`` of their birth
        (one list of FIELDS each), one particle at a time in Python floats: for the
        usual one or two particles a step, a few dozen numpy calls on length-1 arrays
        cost more than the arithmetic.

        Every value is the same IEEE operation in the same order as the array code
        (numpy's float64 sin and cos are the C library's, as ``math``'s are), so the
        rows are equal bit for bit; tests/test_emitter.py compares the two.
        """
        (ax, ay, az), (bx, by, bz), (cx, cy, cz) = basis(axis)
        px, py, pz = position
        inherit = self.spec.inherit
        if inherit:
            vx, vy, vz = velocity
            vx, vy, vz = inherit * vx, inherit * vy, inherit * vz
        out = []
        two_pi = 2.0 * math.pi
        step = self._dt
        sin, cos = math.sin, math.cos
        for k, draw in enumerate(draws):
            vals = self._fixed.copy()
            for i, m, v in self._drawn:
                x = m + v * (2.0 * draw[i] - 1.0)
                if i >= 7:  # a colour, clipped to 0..1
                    x = 0.0 if x < 0.0 else (1.0 if x > 1.0 else x)
                vals[i] = x
            life, size0, size1, drag, grav, speed, spread = vals[:7]
            spread = math.radians(abs(spread))
            phi = draw[-1] * two_pi
            sn, cs, cp, sp = sin(spread), cos(spread), cos(phi), sin(phi)
            # the direction in the cone, times the speed (the array code's cone())
            dx = (cs * ax + sn * (cp * bx + sp * cx)) * speed
            dy = (cs * ay + sn * (cp * by + sp * cy)) * speed
            dz = (cs * az + sn * (cp * bz + sp * cz)) * speed
            if inherit:
                dx, dy, dz = dx + vx, dy + vy, dz + vz
            colors = vals[7:15]
            if ball is None:
                x, y, z = px, py, pz
            else:
                x, y, z = px + ball[k][0], py + ball[k][1], pz + ball[k][2]
            drag = drag if drag > 0.0 else 0.0
            keep = 1.0 - drag * step
            out.append([x, y, z, 0.0, dx, dy, dz, 1.0, keep, keep, keep, 1.0,
                        life if life > 1e-3 else 1e-3, size0 if size0 > 0.0 else 0.0,
                        *colors[0:4], size1 if size1 > 0.0 else 0.0, *colors[4:8], drag,
                        grav, grav * step])
        return out

    # -- drawing -----------------------------------------------------------------------
    def look(self, alpha: float = 1.0, dt: float = 0.0):
        """(positions, sizes, colours) of the particles now, float32 for the renderer."""
        return self.look_of(self.fields, (1.0 - alpha) * dt)

    @staticmethod
    def look_of(f: np.ndarray, back: float):
        """(positions, sizes, colours), float32, of columns ``f`` (FIELDS), ``back`` s ago."""
        k = f[3] / f[12]  # age / life, clipped to [0, 1] (np.clip's wrappers cost more)
        np.minimum(np.maximum(k, 0.0, out=k), 1.0, out=k)
        # size and colour together: start + (end - start) * k over size0, col0 and size1,
        # col1; the last operations write float32 (float64 sums rounded, as by a cast)
        start = f[LOOK_START]
        end = f[LOOK_END] - start
        end *= k
        look = np.empty((f.shape[1], 5), np.float32)
        np.add(end, start, out=look.T)
        positions = np.empty((f.shape[1], 3), np.float32)
        if back:
            np.subtract(f[0:3], f[4:7] * back, out=positions.T)
        else:
            positions.T[...] = f[0:3]
        return positions, look[:, 0], look[:, 1:5]

    def draw(self, renderer):
        """All live particles in one array draw."""
        if self.count == 0:
            return
        # the GL renderer looks at every emitter's in one go (numpy's price is per call,
        # not per particle): a hook beside the drawing interface; others get the arrays
        back = (1.0 - renderer.alpha) * (self.world.dt if self.world else 0.0)
        tex, blend = self.spec.texture, self.spec.blend
        queue = getattr(renderer, "_particle_columns", None)
        if queue is None:
            return renderer.particles(*self.look_of(self.fields, back), tex, blend)
        queue(self.fields, self.look_of, back, tex, blend)

    def intersect(self, origin, direction):
        return None  # smoke is not solid: rays pass through

    def state(self):
        s = super().state()
        s.update(emitting=self.emitting, elapsed=self.elapsed, carry=self.carry,
                 burst=self.pending_burst, host=self.host, particles=self.rows)
        return s




for _name in COLUMNS:  # em.pos, em.vel, ...: see LiveColumn
    setattr(Emitter, _name, LiveColumn(FIELDS[_name]))
