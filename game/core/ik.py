"""Inverse kinematics: the analytic two-bone solution and CCD for longer chains.

A chain is a list of joint positions ``p_0 .. p_n`` (world space, glm.vec3); bone j
runs from p_j to p_(j+1) and p_n is the end effector. Solvers keep p_0 and every bone
length and return new positions; turning those into joint rotations is the
skeleton's job (:func:`rotation_between` of each bone's old and new direction).

Two bones (a leg: hip, knee, ankle; an arm: shoulder, elbow, wrist), as the seed
writes the leg: with the thigh at angle phi and the knee at theta in the leg's plane,
the ankle is at::

    forward(phi) = l1 cos(phi) + l2 cos(phi + theta)
    up(phi)      = l1 sin(phi) + l2 sin(phi + theta)

so for a target at distance d = sqrt(forward^2 + up^2) the law of cosines gives
``cos(theta) = (d^2 - l1^2 - l2^2) / (2 l1 l2)`` and
``phi = atan2(up, forward) - atan2(l2 sin(theta), l1 + l2 cos(theta))``
(:func:`two_bone_angles`). In 3D the plane is the one through the root, the target
and a *pole* direction that says where the middle joint goes (a knee forward, an
elbow back and down). A target out of reach straightens the chain toward it; one
closer than |l1 - l2| folds it as far as it goes.

Longer chains use cyclic coordinate descent (CCD): from the last joint to the first,
turn each joint so the effector points at the target, and repeat until it is within
``tolerance`` or ``iterations`` sweeps have run. ``limits`` bound how far each bone
may turn away from its starting direction (radians), so a spine in an arm's chain
only leans.
"""

from __future__ import annotations

import math

from pyglm import glm

EPS = 1e-9  # units; shorter vectors have no direction


def rotation_between(a: glm.vec3, b: glm.vec3) -> glm.quat:
    """The shortest rotation that turns direction ``a`` onto direction ``b``."""
    la, lb = glm.length(a), glm.length(b)
    if la < EPS or lb < EPS:
        return glm.quat()
    a, b = a / la, b / lb
    c = max(-1.0, min(1.0, glm.dot(a, b)))
    axis = glm.cross(a, b)
    if glm.length(axis) < 1e-7:
        if c > 0.0:
            return glm.quat()
        # opposite: any axis perpendicular to a
        axis = glm.cross(a, glm.vec3(1, 0, 0) if abs(a.x) < 0.9 else glm.vec3(0, 1, 0))
    return glm.angleAxis(math.acos(c), glm.normalize(axis))


def two_bone_angles(l1: float, l2: float, forward: float, up: float) -> tuple[float, float]:
    """(phi, theta) in radians that put the end of a two-bone chain at (forward, up).

    phi is the first bone's angle from the forward axis, theta the second bone's angle
    relative to the first (positive bends toward +up). Out of reach, the chain points
    straight at the target (theta = 0); too close, it folds to |l1 - l2|.
    """
    d = math.hypot(forward, up)
    d = min(max(d, abs(l1 - l2) + EPS), l1 + l2)
    c = (d * d - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)
    theta = math.acos(max(-1.0, min(1.0, c)))
    phi = math.atan2(up, forward) - math.atan2(l2 * math.sin(theta), l1 + l2 * math.cos(theta))
    return phi, theta


def two_bone(p0, p1, p2, target, pole) -> list[glm.vec3]:
    """New (root, middle, end) positions of a two-bone chain reaching for ``target``.

    The middle joint goes to the ``pole`` side of the root-target line.
    """
    p0, p1, p2 = glm.vec3(p0), glm.vec3(p1), glm.vec3(p2)
    l1, l2 = glm.distance(p0, p1), glm.distance(p1, p2)
    to = glm.vec3(target) - p0
    d = glm.length(to)
    if l1 < EPS or l2 < EPS:
        return [p0, p1, p2]
    axis = to / d if d > EPS else glm.normalize(p2 - p0) if glm.distance(p2, p0) > EPS else \
        glm.vec3(0, 0, -1)
    side = glm.vec3(pole) - axis * glm.dot(glm.vec3(pole), axis)  # pole, square to the axis
    if glm.length(side) < 1e-6:  # pole along the axis: keep the bend the chain has now
        side = (p1 - p0) - axis * glm.dot(p1 - p0, axis)
    if glm.length(side) < 1e-6:
        side = glm.cross(axis, glm.vec3(0, 0, 1) if abs(axis.z) < 0.9 else glm.vec3(1, 0, 0))
    side = glm.normalize(side)
    # in the plane (axis, side): the middle joint makes angle -phi with the axis
    phi, theta = two_bone_angles(l1, l2, min(d, l1 + l2), 0.0)
    middle = p0 + (axis * math.cos(phi) - side * math.sin(phi)) * l1
    end_dir = axis * math.cos(phi + theta) - side * math.sin(phi + theta)
    return [p0, middle, middle + end_dir * l2]


def ccd(points, target, iterations: int = 16, tolerance: float = 1e-3,
        limits=None) -> list[glm.vec3]:
    """New joint positions of a chain whose end reaches for ``target`` (CCD).

    ``limits[j]`` (radians, or None) caps the angle between bone j's new direction
    and its starting one.
    """
    pts = [glm.vec3(p) for p in points]
    target = glm.vec3(target)
    n = len(pts) - 1
    if n < 1:
        return pts
    start_dirs = [pts[j + 1] - pts[j] for j in range(n)]
    for _ in range(iterations):
        if glm.distance(pts[-1], target) <= tolerance:
            break
        for j in range(n - 1, -1, -1):
            turn = rotation_between(pts[-1] - pts[j], target - pts[j])
            _turn_from(pts, j, turn)
            if limits is not None and limits[j] is not None:
                _limit(pts, j, start_dirs[j], limits[j])
    return pts


def _turn_from(pts: list[glm.vec3], j: int, q: glm.quat) -> None:
    """Rotate every joint after j about joint j by q."""
    pivot = pts[j]
    for k in range(j + 1, len(pts)):
        pts[k] = pivot + q * (pts[k] - pivot)


def _limit(pts: list[glm.vec3], j: int, start: glm.vec3, limit: float) -> None:
    """Turn bone j back inside the cone of half-angle ``limit`` around ``start``."""
    now = pts[j + 1] - pts[j]
    c = glm.dot(glm.normalize(now), glm.normalize(start))
    angle = math.acos(max(-1.0, min(1.0, c)))
    if angle <= limit:
        return
    axis = glm.cross(now, start)
    if glm.length(axis) < 1e-9:  # straight back: any axis across it
        axis = glm.cross(now, glm.vec3(1, 0, 0) if abs(now.x) < 0.9 * glm.length(now)
                         else glm.vec3(0, 1, 0))
    _turn_from(pts, j, glm.angleAxis(angle - limit, glm.normalize(axis)))


def chain_lengths(points) -> list[float]:
    """The bone lengths of a chain (units)."""
    return [glm.distance(glm.vec3(a), glm.vec3(b)) for a, b in zip(points, points[1:],
                                                                   strict=False)]
