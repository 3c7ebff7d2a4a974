"""``emitter``: a particle system that emits continuously, the seed's ParticleSystem.

Every step the emitter adds ``rate`` x dt particles (the fraction carries over), each
drawn with the seed's Rand(mean, variance), uniform in [mean - variance, mean +
variance], from ``world.np_rng``: its lifetime, speed, direction inside a cone of
half-angle ``spread_deg`` around ``direction``, gravity, drag, and its colour and
size at birth and at death. A particle then lives in numpy arrays (one row each)::

    velocity += (-gravity * Z - drag * velocity) * dt
    position += velocity * dt
    age += dt                       (gone when age > lifetime)
    colour, size = mix(start, end, age / lifetime)

A negative gravity makes smoke rise. ``burst`` particles leave at once when the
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
from typing import Literal

import numpy as np
from pydantic import BaseModel, Field, model_validator
from pyglm import glm

from game.common.ground import height_at
from game.core.gameobject import GameObject
from game.core.schema import (
    AssetRef,
    Count,
    Direction,
    Finite,
    Model,
    Name,
    NonNegative,
    ObjectParams,
    Seconds,
    Unit,
    Vec3,
)

Z = np.array([0.0, 0.0, 1.0])
MAX_PARTICLES = 20_000  # live particles of one emitter at most


class Rand(Model):
    """The seed's Rand(mean, variance): uniform in [mean - variance, mean + variance]."""

    mean: Finite = Field(description="The middle of the range.", examples=[1.0])
    variance: NonNegative = Field(0.0, description="How far either side of the mean.")

    def draw(self, rng: np.random.Generator, size) -> np.ndarray:
        """``size`` values (an int or a shape) from ``rng``."""
        return self.mean + self.variance * (2.0 * rng.random(size) - 1.0)


class RandColor(Model):
    """A colour drawn per particle: each of r, g, b, a is Rand(mean, variance), clipped to 0..1."""

    mean: tuple[Unit, Unit, Unit, Unit] = Field(description="r, g, b, alpha.",
                                                examples=[(1.0, 1.0, 1.0, 1.0)])
    variance: tuple[Unit, Unit, Unit, Unit] = (0.0, 0.0, 0.0, 0.0)

    def draw(self, rng: np.random.Generator, n: int) -> np.ndarray:
        mean, var = np.array(self.mean), np.array(self.variance)
        return np.clip(mean + var * (2.0 * rng.random((n, 4)) - 1.0), 0.0, 1.0)


def rand(mean: float, variance: float = 0.0) -> Rand:
    return Rand(mean=mean, variance=variance)


def rgba(mean, variance=(0.0, 0.0, 0.0, 0.0)) -> RandColor:
    return RandColor(mean=tuple(mean), variance=tuple(variance))


# (key, lowest value the range may reach, highest): checked against mean -+ variance
RANGES = {"rate": (0.0, 1e5), "lifetime": (1e-3, 600.0), "speed": (0.0, 1e4),
          "spread_deg": (0.0, 180.0), "gravity": (-1e3, 1e3), "drag": (0.0, 100.0),
          "size_start": (0.0, 1e3), "size_end": (0.0, 1e3)}


def _within(key: str) -> str:
    lo, hi = RANGES[key]
    return f" mean - variance to mean + variance within {lo:g} to {hi:g}."


class EmitterSpec(Model):
    """How an emitter emits and how its particles live (the keys of ``emitter``)."""

    rate: Rand = Field(default_factory=lambda: rand(20.0), description="Particles per "
                       "second, drawn each step." + _within("rate"))
    burst: Count = Field(0, le=MAX_PARTICLES, description="Particles emitted at once at the "
                         "start.")
    duration: Seconds = Field(0.0, description="Seconds it emits; 0: for ever.")
    max_particles: Count = Field(2000, ge=1, le=MAX_PARTICLES,
                                 description="Live particles at most; more wait.")
    lifetime: Rand = Field(default_factory=lambda: rand(2.0, 0.5),
                           description="Seconds each particle lives." + _within("lifetime"))
    speed: Rand = Field(default_factory=lambda: rand(2.0, 0.5),
                        description="Start speed, units/s." + _within("speed"))
    direction: Direction = Field((0.0, 0.0, 1.0), description="Axis of the emission cone "
                                 "(in the attached object's frame when attached).")
    spread_deg: Rand = Field(default_factory=lambda: rand(15.0, 5.0),
                             description="Angle from the axis, degrees (180: all round)."
                             + _within("spread_deg"))
    radius: NonNegative = Field(0.0, le=1e4, description="Particles start anywhere in a "
                                "ball this big around the emitter, units.")
    gravity: Rand = Field(default_factory=lambda: rand(0.0), description="Downward "
                          "acceleration, units/s^2; negative rises." + _within("gravity"))
    drag: Rand = Field(default_factory=lambda: rand(0.0), description="Velocity lost per "
                       "second, 1/s." + _within("drag"))
    inherit: Unit = Field(0.0, description="Fraction of the attached object's velocity "
                          "new particles take.")
    size_start: Rand = Field(default_factory=lambda: rand(0.3, 0.1),
                             description="Half-width at birth, units." + _within("size_start"))
    size_end: Rand = Field(default_factory=lambda: rand(1.0, 0.2),
                           description="Half-width at death, units." + _within("size_end"))
    color_start: RandColor = Field(default_factory=lambda: rgba((1.0, 0.8, 0.4, 1.0)),
                                   description="Colour and alpha at birth.")
    color_end: RandColor = Field(default_factory=lambda: rgba((1.0, 0.2, 0.0, 0.0)),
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


def cone(rng: np.random.Generator, axis: np.ndarray, spread_rad: np.ndarray) -> np.ndarray:
    """(n, 3) unit directions at the given angles from ``axis``, all round it."""
    n = len(spread_rad)
    axis = axis / np.linalg.norm(axis)
    helper = np.array([1.0, 0.0, 0.0]) if abs(axis[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = np.cross(axis, helper)
    u /= np.linalg.norm(u)
    v = np.cross(axis, u)
    phi = rng.random(n) * 2.0 * math.pi
    s, c = np.sin(spread_rad), np.cos(spread_rad)
    return (c[:, None] * axis + s[:, None] * (np.cos(phi)[:, None] * u
                                              + np.sin(phi)[:, None] * v))


class Emitter(GameObject):
    """A particle system that emits continuously; its numbers are Rand(mean, variance).

    Each particle draws its own values, uniform in [mean - variance, mean + variance], from
    the world's generator; particles are rows of numpy arrays, drawn in one array per texture.
    """

    kind = "emitter"
    transparent = True
    Params = EmitterParams
    FIELDS = ("pos", "vel", "age", "life", "size0", "size1", "col0", "col1", "drag", "grav")

    def __init__(self, spec: EmitterSpec, position=(0, 0, 0), host=None, offset=(0, 0, 0),
                 name=None):
        super().__init__(position=position, radius=0.0, name=name)
        self.spec = spec
        self.host = host  # the object it rides on, or None
        self.offset = glm.vec3(offset)
        self.axis = glm.normalize(glm.vec3(spec.direction))
        self.emitting = True
        self.elapsed = 0.0  # s since it started
        self.carry = 0.0  # particles owed to the next step
        self.pending_burst = int(spec.burst)
        self.pos = np.zeros((0, 3))
        self.vel = np.zeros((0, 3))
        self.age = np.zeros(0)
        self.life = np.zeros(0)
        self.size0 = np.zeros(0)
        self.size1 = np.zeros(0)
        self.col0 = np.zeros((0, 4))
        self.col1 = np.zeros((0, 4))
        self.drag = np.zeros(0)
        self.grav = np.zeros(0)
        self.follow_host()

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
        return len(self.age)

    # -- where it is -------------------------------------------------------------------
    def follow_host(self) -> None:
        """Put the emitter on its host (if alive) and turn the emission axis with it."""
        h = self.host
        if h is None or not h.alive:
            return
        self.position = h.position + h.orientation * self.offset
        self.velocity = glm.vec3(h.velocity)
        self.axis = glm.normalize(h.orientation * glm.vec3(self.spec.direction))

    def control(self, dt):
        if self.host is None and getattr(self, "host_name", None):
            self.host = self.world.find(self.host_name)
            self.host_name = None
        if getattr(self, "on_ground", False):
            self.position.z += height_at(self.world, self.position.x, self.position.y)
            self.on_ground = False

    # -- the step ----------------------------------------------------------------------
    def animate(self, dt):
        """Move every particle, drop the dead, emit this step's new ones."""
        if self.count:
            self.vel += (-self.grav[:, None] * Z - self.drag[:, None] * self.vel) * dt
            self.pos += self.vel * dt
            self.age += dt
            live = self.age <= self.life
            if not live.all():
                for name in self.FIELDS:
                    setattr(self, name, getattr(self, name)[live])
        if self.host is not None and not self.host.alive:
            self.emitting = False
        self.follow_host()
        if self.emitting:
            self.elapsed += dt
            if self.spec.duration and self.elapsed > self.spec.duration:
                self.emitting = False
        if self.emitting:
            rng = self.world.np_rng
            throttle = float(getattr(self.host, "throttle", 1.0)) if self.host else 1.0
            self.carry += max(0.0, float(self.spec.rate.draw(rng, 1)[0])) * dt * throttle
            n = int(self.carry) + self.pending_burst
            self.carry -= int(self.carry)
            self.pending_burst = 0
            n = min(n, self.spec.max_particles - self.count)
            if n > 0:
                self.emit(n, rng)
        elif self.count == 0:
            self.kill()

    def emit(self, n: int, rng: np.random.Generator) -> None:
        """Add n particles at the emitter, drawn from its Rand parameters."""
        s = self.spec
        where = np.array(tuple(self.position), np.float64)
        pos = np.tile(where, (n, 1))
        if s.radius > 0:
            ball = rng.normal(size=(n, 3))
            ball *= (s.radius * rng.random(n) ** (1 / 3) / np.linalg.norm(ball, axis=1))[:, None]
            pos += ball
        spread = np.radians(np.abs(s.spread_deg.draw(rng, n)))
        dirs = cone(rng, np.array(tuple(self.axis), np.float64), spread)
        vel = dirs * s.speed.draw(rng, n)[:, None]
        if s.inherit:
            vel += s.inherit * np.array(tuple(self.velocity), np.float64)
        new = {
            "pos": pos, "vel": vel, "age": np.zeros(n),
            "life": np.maximum(s.lifetime.draw(rng, n), 1e-3),
            "size0": np.maximum(s.size_start.draw(rng, n), 0.0),
            "size1": np.maximum(s.size_end.draw(rng, n), 0.0),
            "col0": s.color_start.draw(rng, n), "col1": s.color_end.draw(rng, n),
            "drag": np.maximum(s.drag.draw(rng, n), 0.0), "grav": s.gravity.draw(rng, n),
        }
        for name in self.FIELDS:
            setattr(self, name, np.concatenate([getattr(self, name), new[name]]))

    # -- drawing -----------------------------------------------------------------------
    def look(self, alpha: float = 1.0, dt: float = 0.0):
        """(positions, sizes, colours) of the particles now, float32 for the renderer."""
        k = np.clip(self.age / self.life, 0.0, 1.0)
        sizes = self.size0 + (self.size1 - self.size0) * k
        colors = self.col0 + (self.col1 - self.col0) * k[:, None]
        positions = self.pos - self.vel * ((1.0 - alpha) * dt)
        return (positions.astype(np.float32), sizes.astype(np.float32),
                colors.astype(np.float32))

    def draw(self, renderer):
        """All live particles in one array draw."""
        if self.count == 0:
            return
        dt = self.world.dt if self.world else 0.0
        renderer.particles(*self.look(renderer.alpha, dt), self.spec.texture, self.spec.blend)

    def intersect(self, origin, direction):
        return None  # smoke is not solid: rays pass through

    def state(self):
        s = super().state()
        s.update(emitting=self.emitting, elapsed=self.elapsed, carry=self.carry,
                 burst=self.pending_burst, host=self.host,
                 **{name: getattr(self, name) for name in self.FIELDS})
        return s
