"""Spline paths: Kochanek-Bartels, Catmull-Rom or Bezier curves through timed keys.

A path's ``curve`` picks the kind: ``"kochanek-bartels"`` (the default; each key's
tension, continuity and bias shape it), ``"catmull-rom"`` (the same with all three
0, so the keys may not set them) or ``"bezier"`` (the keys are the control points of
one Bezier curve of degree keys - 1, evaluated by de Casteljau's algorithm in
:mod:`game.core.bezier`; it passes through the first and last key only).

Each key ``i`` has a position ``r_i``, a time ``t_i`` and tension ``T``, bias ``B``,
continuity ``C`` (all 0 by default). With the velocities of the neighbouring chords
``d0 = (r_i - r_{i-1}) / (t_i - t_{i-1})`` and ``d1 = (r_{i+1} - r_i) / (t_{i+1} - t_i)``
the key's outgoing and incoming tangents are::

    out_i = (1-T)(1+B)(1+C)/2 * d0 + (1-T)(1-B)(1-C)/2 * d1
    in_i  = (1-T)(1+B)(1-C)/2 * d0 + (1-T)(1-B)(1+C)/2 * d1

With B = C = 0 both are the lecture's ``v_i = (1-T)/2 * (d0 + d1)``; with T = 0 too
and keys one second apart this is Catmull-Rom. Between keys ``i`` and ``i+1``
(``dt = t_{i+1} - t_i``, ``s = t - t_i``) the curve is the cubic Hermite segment::

    r(s) = a0 + a1 s + a2 s^2 + a3 s^3,   a0 = r_i,  a1 = v_i (outgoing),
    a2 = 3(r_{i+1} - r_i)/dt^2 - (v_{i+1} + 2 v_i)/dt,
    a3 = 2(r_i - r_{i+1})/dt^3 + (v_{i+1} + v_i)/dt^2    (v_{i+1} incoming)

At the ends of an open path the missing chord is taken equal to the one that
exists. A looping path closes with a segment from the last key back to the first,
ending at ``period`` after the first key's time.

Orientation along the path (model +X forward, +Z up, as in ``game``): with an
explicit up vector, forward is the tangent and up is the given vector made
perpendicular; without one, the Frenet frame (tangent, normal, binormal), falling
back to world +Z up where the path is straight.

Every curve offers the same questions (:class:`Curve`): ``position``, ``velocity``,
``acceleration``, ``orientation`` at a time, ``sample`` for drawing, ``start``/``end``;
:func:`make_curve` builds the one a level's path asks for.

A kind adopts a path with a key ``path: PathParams | None = Field(None, ...)`` in
its Params, a ``TimedPath(params.path)`` made in ``from_params``, and in
``animate(dt)``, with ``t = (world.tick + 1) * dt``: ``position = timed.position_at(t)``,
``velocity = timed.velocity_at(t)``, ``orientation = timed.orientation_at(t)``.
The pose is a function of time, so it never drifts. (A body with motion of its own
steers toward the path instead: ``game.common.follow.PathSteering``.) The editor draws and edits any
key of type PathParams.
"""

from __future__ import annotations

import math
from typing import Literal

from pydantic import Field, model_validator
from pyglm import glm

from game.core.schema import MAX_SECONDS, Model, Seconds, Signed, Vec3

MAX_KEYS = 1000  # keys per path
MAX_BEZIER_KEYS = 32  # control points of a bezier path: de Casteljau costs keys^2 per point
CURVES = ("kochanek-bartels", "catmull-rom", "bezier")
EPS = 1e-9  # seconds or units; below this a chord or tangent counts as zero


class PathKey(Model):
    """One key of a path: where to be, when, and how the curve bends there."""

    position: Vec3 = Field(description="Where the path passes, units.", examples=[(0, 0, 0)])
    time: Seconds = Field(description="When it passes there, seconds from the start.")
    tension: Signed = Field(0.0, description="1 = tight corner, 0 = Catmull-Rom, -1 = loose.")
    bias: Signed = Field(
        0.0, description="Positive weights the chord from the previous key, negative the next."
    )
    continuity: Signed = Field(0.0, description="Non-zero makes a corner (kinked tangents).")


class PathParams(Model):
    """A spline path through timed keys (a kind uses ``path: PathParams | None``)."""

    keys: list[PathKey] = Field(
        min_length=2,
        max_length=MAX_KEYS,
        description="The keys, in increasing time.",
        examples=[
            [
                {"position": (0, 0, 0), "time": 0},
                {"position": (20, 0, 0), "time": 4},
                {"position": (20, 20, 0), "time": 8},
            ]
        ],
    )
    loop: bool = Field(False, description="After the last key, go back to the first and repeat.")
    period: Seconds | None = Field(
        None, description="Seconds of one lap of a loop; default: last time + first gap."
    )
    up: Vec3 | None = Field(
        None, description="Up vector for orientation; none = the curve's Frenet frame."
    )
    curve: Literal["kochanek-bartels", "catmull-rom", "bezier"] = Field(
        "kochanek-bartels",
        description="kochanek-bartels: through every key, shaped by each key's tension, "
        "continuity and bias; catmull-rom: the same with those all 0; bezier: the keys are "
        f"control points (at most {MAX_BEZIER_KEYS}) of one curve through the first and last "
        "key only, timed from the first key's time to the last's (or the period).",
    )

    @model_validator(mode="after")
    def _times_increase(self):
        if self.curve != "kochanek-bartels":
            for i, k in enumerate(self.keys):
                for name in ("tension", "continuity", "bias"):
                    if getattr(k, name):
                        raise ValueError(f"keys[{i}].{name}: only a kochanek-bartels path "
                                         f"uses {name}; this one is {self.curve}")
        if self.curve == "bezier" and len(self.keys) > MAX_BEZIER_KEYS:
            raise ValueError(f"a bezier path has at most {MAX_BEZIER_KEYS} keys, "
                             f"this one {len(self.keys)}")
        for a, b in zip(self.keys, self.keys[1:], strict=False):
            if b.time <= a.time:
                raise ValueError(f"key times must increase: {b.time:g} follows {a.time:g}")
        if self.loop and self.period is not None:
            span = self.keys[-1].time - self.keys[0].time
            if self.period <= span:
                raise ValueError(f"period {self.period:g} must exceed the keys' span {span:g}")
        if self.up is not None and sum(c * c for c in self.up) < EPS:
            raise ValueError("up must not be the zero vector")
        return self


class Curve:
    """What every path curve answers; subclasses give position, velocity, acceleration.

    Subclasses set ``loop`` and define ``start`` and ``end`` (seconds).
    """

    loop = False

    @property
    def start(self) -> float:
        raise NotImplementedError

    @property
    def end(self) -> float:
        raise NotImplementedError

    def position(self, t: float) -> glm.vec3:
        raise NotImplementedError

    def velocity(self, t: float) -> glm.vec3:
        raise NotImplementedError

    def acceleration(self, t: float) -> glm.vec3:
        raise NotImplementedError

    def sample(self, count: int = 64) -> list[glm.vec3]:
        """``count`` points evenly spaced in time from start to end (for drawing)."""
        count = max(2, int(count))
        t0, t1 = self.start, self.end
        pts = [self.position(t0 + (t1 - t0) * k / (count - 1)) for k in range(count - 1)]
        pts.append(self.position(t1 - EPS if self.loop else t1))
        return pts

    def orientation(self, t: float, up=None) -> glm.quat:
        """Model-to-world rotation at time t: +X along the path, +Z toward ``up``.

        With ``up`` None, the Frenet frame: +Z along the binormal (so a left turn
        keeps +Z up), falling back to world +Z where the curve is straight.
        """
        forward = self.velocity(t)
        if glm.length(forward) < EPS:  # at rest: look along the chord instead
            forward = self.position(min(t + 1e-3, self.end)) - self.position(max(t - 1e-3, 0))
        if glm.length(forward) < EPS:
            return glm.quat()
        x = glm.normalize(forward)
        if up is None:
            b = glm.cross(forward, self.acceleration(t))
            ref = b if glm.length(b) > 1e-6 * max(1.0, glm.length(forward)) ** 2 else None
            ref = ref if ref is not None else glm.vec3(0, 0, 1)
        else:
            ref = glm.vec3(up)
        y = glm.cross(ref, x)
        if glm.length(y) < EPS:  # up is parallel to forward: pick any perpendicular
            y = glm.cross(glm.vec3(0, 1, 0) if abs(x.z) > 0.9 else glm.vec3(0, 0, 1), x)
            y = glm.cross(x, glm.cross(y, x))
        y = glm.normalize(y)
        z = glm.cross(x, y)
        return glm.quat_cast(glm.mat3(x, y, z))


class Spline(Curve):
    """A Kochanek-Bartels spline through ``points`` at ``times`` (glm.vec3, seconds)."""

    def __init__(self, points, times, tension=None, bias=None, continuity=None, loop=False,
                 period=None):
        n = len(points)
        if n < 2 or len(times) != n:
            raise ValueError("a spline needs at least two keys, one time each")
        self.points = [glm.vec3(p) for p in points]
        self.times = [float(t) for t in times]
        if any(b - a <= EPS for a, b in zip(self.times, self.times[1:], strict=False)):
            raise ValueError("key times must increase")
        self.tension = list(tension) if tension is not None else [0.0] * n
        self.bias = list(bias) if bias is not None else [0.0] * n
        self.continuity = list(continuity) if continuity is not None else [0.0] * n
        self.loop = bool(loop)
        span = self.times[-1] - self.times[0]
        if period is None:
            period = span + (self.times[1] - self.times[0])
        self.period = float(period)  # seconds of one lap when looping
        if self.loop and self.period <= span + EPS:
            raise ValueError("period must exceed the keys' time span")
        self._make_segments()

    @classmethod
    def from_params(cls, p: PathParams) -> Spline:
        """The spline a level's path describes (a bezier path: see :func:`make_curve`)."""
        if p.curve == "bezier":
            raise ValueError("a bezier path is not a spline; use make_curve")
        return cls(
            [k.position for k in p.keys],
            [k.time for k in p.keys],
            [k.tension for k in p.keys],
            [k.bias for k in p.keys],
            [k.continuity for k in p.keys],
            loop=p.loop,
            period=p.period,
        )

    @property
    def start(self) -> float:
        return self.times[0]

    @property
    def end(self) -> float:
        """Time of the last point: the last key, or the lap's end when looping."""
        return self.times[0] + self.period if self.loop else self.times[-1]

    # -- construction -------------------------------------------------------------
    def _chord(self, i: int) -> glm.vec3:
        """Velocity of the chord from key i to key i+1 (indices wrap when looping)."""
        n = len(self.points)
        if self.loop:
            a, b = i % n, (i + 1) % n
            dt = self._gap(i)
            return (self.points[b] - self.points[a]) / dt
        return (self.points[i + 1] - self.points[i]) / (self.times[i + 1] - self.times[i])

    def _gap(self, i: int) -> float:
        n = len(self.points)
        i %= n
        if i == n - 1:
            return self.times[0] + self.period - self.times[-1]
        return self.times[i + 1] - self.times[i]

    def _tangents(self, i: int) -> tuple[glm.vec3, glm.vec3]:
        """(incoming, outgoing) tangent at key i."""
        n = len(self.points)
        if self.loop:
            d0, d1 = self._chord(i - 1), self._chord(i)
        else:
            d0 = self._chord(i - 1) if i > 0 else None
            d1 = self._chord(i) if i < n - 1 else None
            d0 = d1 if d0 is None else d0
            d1 = d0 if d1 is None else d1
        t, b, c = self.tension[i], self.bias[i], self.continuity[i]
        out = (1 - t) * (1 + b) * (1 + c) / 2 * d0 + (1 - t) * (1 - b) * (1 - c) / 2 * d1
        inc = (1 - t) * (1 + b) * (1 - c) / 2 * d0 + (1 - t) * (1 - b) * (1 + c) / 2 * d1
        return inc, out

    def _make_segments(self) -> None:
        n = len(self.points)
        tangents = [self._tangents(i) for i in range(n)]
        count = n if self.loop else n - 1
        self.segments = []  # (t0, dt, a0, a1, a2, a3)
        for i in range(count):
            j = (i + 1) % n
            dt = self._gap(i)
            r0, r1 = self.points[i], self.points[j]
            v0, v1 = tangents[i][1], tangents[j][0]
            a2 = 3 * (r1 - r0) / dt**2 - (v1 + 2 * v0) / dt
            a3 = 2 * (r0 - r1) / dt**3 + (v1 + v0) / dt**2
            self.segments.append((self.times[i], dt, glm.vec3(r0), glm.vec3(v0), a2, a3))

    # -- evaluation ---------------------------------------------------------------
    def _locate(self, t: float):
        """(segment, s): which segment time t falls in, and the time into it."""
        t = float(t)
        if self.loop:
            t = self.times[0] + math.fmod(t - self.times[0], self.period)
            if t < self.times[0]:
                t += self.period
        else:
            t = min(max(t, self.times[0]), self.times[-1])
        lo, hi = 0, len(self.segments) - 1
        while lo < hi:  # the last segment whose start is <= t
            mid = (lo + hi + 1) // 2
            if self.segments[mid][0] <= t:
                lo = mid
            else:
                hi = mid - 1
        seg = self.segments[lo]
        return seg, min(max(t - seg[0], 0.0), seg[1])

    def position(self, t: float) -> glm.vec3:
        """The point at time t (clamped to the ends of an open path)."""
        (_, _, a0, a1, a2, a3), s = self._locate(t)
        return a0 + s * (a1 + s * (a2 + s * a3))

    def velocity(self, t: float) -> glm.vec3:
        """First derivative, units per second."""
        (_, _, _, a1, a2, a3), s = self._locate(t)
        return a1 + s * (2 * a2 + s * 3 * a3)

    def acceleration(self, t: float) -> glm.vec3:
        """Second derivative, units per second squared."""
        (_, _, _, _, a2, a3), s = self._locate(t)
        return 2 * a2 + 6 * a3 * s


def make_curve(p: PathParams) -> Curve:
    """The curve a level's path asks for: a Spline, or a Bezier for ``curve = "bezier"``."""
    if p.curve == "bezier":
        from game.core.bezier import Bezier

        return Bezier.from_params(p)
    return Spline.from_params(p)  # catmull-rom's keys are checked to hold T = C = B = 0


class TimedPath:
    """A path against the simulation clock: where it is, and how turned, at time t.

    An object placed on it each step (a camera, a lift) takes ``position_at(t)``
    and ``orientation_at(t)`` and never drifts. ``start`` offsets the path's clock (an
    object joining later starts at its first key); ``speed`` scales it (2 = twice as
    fast). Time t is simulation seconds (``world.time``).
    """

    def __init__(self, path: PathParams, start: float = 0.0, speed: float = 1.0):
        self.params = path
        self.spline = make_curve(path)
        self.up = glm.vec3(path.up) if path.up is not None else None
        self.start = float(start)
        self.speed = float(speed)

    def _local(self, t: float) -> float:
        return self.spline.start + (float(t) - self.start) * self.speed

    def position_at(self, t: float) -> glm.vec3:
        """Where the object is at simulation time t, units."""
        return self.spline.position(self._local(t))

    def velocity_at(self, t: float) -> glm.vec3:
        """Its velocity at time t, units per second."""
        return self.spline.velocity(self._local(t)) * self.speed

    def orientation_at(self, t: float) -> glm.quat:
        """Its orientation at time t: +X along the path."""
        return self.spline.orientation(self._local(t), self.up)

    def finished(self, t: float) -> bool:
        """True once an open path's last key has passed (never for a loop)."""
        return not self.spline.loop and self._local(t) >= self.spline.end


PathFollower = TimedPath  # the old name (game.api warns about it)

__all__ = ["MAX_SECONDS", "Curve", "PathFollower", "PathKey", "PathParams", "Spline",
           "TimedPath", "make_curve"]
