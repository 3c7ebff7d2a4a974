"""Bezier curves of any degree, evaluated by de Casteljau's algorithm.

A Bezier curve of degree n has n + 1 control points P_0 .. P_n and is the Bernstein
blend ``r(u) = sum_i C(n, i) u^i (1 - u)^(n - i) P_i`` for u in [0, 1]. De Casteljau
computes the same point by repeated linear interpolation, which is numerically stable
at any degree::

    P_i^0 = P_i,   P_i^k = (1 - u) P_i^(k-1) + u P_(i+1)^(k-1),   r(u) = P_0^n

The intermediate points also split the curve at u: ``P_0^0, P_0^1, .., P_0^n``
control the part on [0, u] and ``P_0^n, P_1^(n-1), .., P_n^0`` the part on [u, 1]
(subdivision). The derivative is a Bezier curve of degree n - 1 with control points
``n (P_(i+1) - P_i)``, so the curve leaves P_0 along P_1 - P_0 and arrives at P_n
along P_n - P_(n-1).

A path with ``curve = "bezier"`` uses its keys as control points, with u running
uniformly from the first key's time to the last key's (the other keys' times are
ignored but must still increase). A looping one appends the first key again as the
last control point and takes ``period`` seconds per lap; it closes in position, not
in tangent (a corner where it comes round, unless the control points are placed for it).
"""

from __future__ import annotations

import math

from pyglm import glm

from game.core.spline import EPS, Curve, PathParams


def de_casteljau(points, u: float) -> glm.vec3:
    """The point at parameter u of the Bezier curve with these control points."""
    pts = [glm.vec3(p) for p in points]
    for k in range(1, len(pts)):
        for i in range(len(pts) - k):
            pts[i] = pts[i] + (pts[i + 1] - pts[i]) * u
    return pts[0]


def split(points, u: float) -> tuple[list[glm.vec3], list[glm.vec3]]:
    """Control points of the two halves of the curve, cut at parameter u."""
    pts = [glm.vec3(p) for p in points]
    left, right = [pts[0]], [pts[-1]]
    for _ in range(1, len(pts)):
        pts = [pts[i] + (pts[i + 1] - pts[i]) * u for i in range(len(pts) - 1)]
        left.append(pts[0])
        right.append(pts[-1])
    return left, right[::-1]


def derivative(points) -> list[glm.vec3]:
    """Control points of the curve's derivative d r / d u (degree one lower)."""
    n = len(points) - 1
    return [(glm.vec3(points[i + 1]) - glm.vec3(points[i])) * n for i in range(n)]


def bernstein(points, u: float) -> glm.vec3:
    """The same point from the Bernstein weights (for checking; de Casteljau is stabler)."""
    n = len(points) - 1
    out = glm.vec3(0.0)
    for i, p in enumerate(points):
        out += glm.vec3(p) * (math.comb(n, i) * u**i * (1.0 - u) ** (n - i))
    return out


class Bezier(Curve):
    """One Bezier curve over the time span [start, start + duration]."""

    def __init__(self, points, start: float, duration: float, loop: bool = False):
        if len(points) < 2:
            raise ValueError("a bezier curve needs at least two control points")
        if duration <= EPS:
            raise ValueError("a bezier curve needs a positive duration")
        self.points = [glm.vec3(p) for p in points]
        if loop:
            self.points.append(glm.vec3(self.points[0]))
        self.loop = bool(loop)
        self._start, self.duration = float(start), float(duration)
        self.d1 = derivative(self.points)  # control points of dr/du
        self.d2 = derivative(self.d1) if len(self.d1) > 1 else [glm.vec3(0.0)]

    @classmethod
    def from_params(cls, p: PathParams) -> Bezier:
        """The curve of a path with ``curve = "bezier"``."""
        t0, t1 = p.keys[0].time, p.keys[-1].time
        duration = (p.period if p.period is not None else (t1 - t0) + (p.keys[1].time - t0)) \
            if p.loop else t1 - t0
        return cls([k.position for k in p.keys], t0, duration, loop=p.loop)

    @property
    def start(self) -> float:
        return self._start

    @property
    def end(self) -> float:
        return self._start + self.duration

    def param(self, t: float) -> float:
        """The curve parameter u in [0, 1] at time t (wrapped when looping, else clamped)."""
        u = (float(t) - self._start) / self.duration
        if self.loop:
            return u - math.floor(u)
        return min(max(u, 0.0), 1.0)

    def position(self, t: float) -> glm.vec3:
        return de_casteljau(self.points, self.param(t))

    def velocity(self, t: float) -> glm.vec3:
        """d r / d t = (d r / d u) / duration, units per second."""
        return de_casteljau(self.d1, self.param(t)) / self.duration

    def acceleration(self, t: float) -> glm.vec3:
        return de_casteljau(self.d2, self.param(t)) / self.duration**2
