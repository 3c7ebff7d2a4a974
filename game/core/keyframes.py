"""Keyframe clips of joint rotations, interpolated with quaternions.

A clip is a set of tracks, one per joint; a track is a list of (time, rotation) keys.
Between two keys the rotation is the spherical linear interpolation (slerp) of the
two quaternions, along the shorter arc, so a joint turns at a constant rate about one
axis and never takes the long way round or passes through a gimbal lock as Euler
angles would. Before the first key a track holds the first rotation; after the last,
an open clip holds the last one, and a looping clip interpolates from the last key
back to the first, which it reaches at the clip's ``duration``.

Key rotations are written as Euler angles in degrees, ``(x, y, z)``: the joint
turns about its own x axis, then y, then z (``q = qz * qy * qx``). With the project's
conventions (model faces +X, +Z up) y is pitch, x roll and z yaw.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field

from pyglm import glm

X = glm.vec3(1.0, 0.0, 0.0)
Y = glm.vec3(0.0, 1.0, 0.0)
Z = glm.vec3(0.0, 0.0, 1.0)


def euler_deg(angles) -> glm.quat:
    """The rotation of Euler angles ``(x, y, z)`` in degrees: about x, then y, then z."""
    ax, ay, az = (math.radians(float(a)) for a in angles)
    return glm.angleAxis(az, Z) * glm.angleAxis(ay, Y) * glm.angleAxis(ax, X)


def slerp_short(a: glm.quat, b: glm.quat, t: float) -> glm.quat:
    """Slerp from ``a`` to ``b`` along the shorter arc (q and -q are the same rotation)."""
    if glm.dot(a, b) < 0.0:
        b = -b
    return glm.normalize(glm.slerp(a, b, float(t)))


def angle_of(q: glm.quat) -> float:
    """The rotation angle of a unit quaternion, radians in [0, pi]."""
    w = min(1.0, abs(float(q.w)))
    return 2.0 * math.acos(w)


class Track:
    """The keys of one joint: increasing times (s) and a quaternion each."""

    def __init__(self, times, rotations):
        if not times or len(times) != len(rotations):
            raise ValueError("a track needs one rotation per key time, and at least one")
        self.times = [float(t) for t in times]
        if any(b <= a for a, b in zip(self.times, self.times[1:], strict=False)):
            raise ValueError("key times must increase")
        self.rotations = [glm.normalize(glm.quat(q)) for q in rotations]

    def sample(self, t: float, duration: float | None = None) -> glm.quat:
        """The rotation at time t; ``duration`` set: looping, t wraps into [0, duration)."""
        times, rots = self.times, self.rotations
        if duration is not None:
            t = math.fmod(t, duration)
            t = t + duration if t < 0 else t
        i = bisect.bisect_right(times, t)  # keys[i - 1] <= t < keys[i]
        if i == 0:
            if duration is None or len(times) == 1:
                return glm.quat(rots[0])
            # before the first key of a loop: still on the way from the last key round
            gap = times[0] + duration - times[-1]
            return slerp_short(rots[-1], rots[0], (t + duration - times[-1]) / gap)
        if i == len(times):
            if duration is None or len(times) == 1:
                return glm.quat(rots[-1])
            gap = times[0] + duration - times[-1]
            return slerp_short(rots[-1], rots[0], (t - times[-1]) / gap)
        a, b = times[i - 1], times[i]
        return slerp_short(rots[i - 1], rots[i], (t - a) / (b - a))


@dataclass
class Clip:
    """A named motion: a track per joint, a duration (s), looping or not.

    ``speed`` is the ground speed the clip is made for (m/s, a walk's stride per
    cycle over its duration); a walker plays it faster or slower to match its own.
    """

    name: str
    duration: float
    tracks: dict[str, Track] = field(default_factory=dict)
    loop: bool = True
    speed: float = 0.0

    def sample(self, t: float) -> dict[str, glm.quat]:
        """Joint name -> rotation at time t (s into the clip)."""
        span = self.duration if self.loop else None
        if not self.loop:
            t = min(max(t, 0.0), self.duration)
        return {joint: track.sample(t, span) for joint, track in self.tracks.items()}


def blend(a: dict[str, glm.quat], b: dict[str, glm.quat], w: float) -> dict[str, glm.quat]:
    """Per joint, slerp from pose ``a`` to pose ``b`` by weight w (a joint in one only: it)."""
    out = dict(a)
    for joint, qb in b.items():
        qa = a.get(joint)
        out[joint] = qb if qa is None else slerp_short(qa, qb, w)
    return out
