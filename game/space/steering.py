"""Turning a ship's nose toward its velocity without flips (the ship and its tests use it)."""

from __future__ import annotations

import math

from pyglm import glm

X = glm.vec3(1.0, 0.0, 0.0)
Z = glm.vec3(0.0, 0.0, 1.0)


def turn_toward(q: glm.quat, direction: glm.vec3, max_angle: float) -> glm.quat:
    """``q`` turned so its nose (+X) moves toward unit ``direction`` by <= max_angle.

    A slerp toward the shortest-arc target; in the antiparallel case the arc is taken
    about the model's own up axis, so a 180-degree reversal is a smooth yaw.
    """
    nose = q * X
    cos_a = max(-1.0, min(1.0, glm.dot(nose, direction)))
    angle = math.acos(cos_a)
    if angle < 1e-5:
        return q
    axis = glm.cross(nose, direction)
    if glm.length(axis) < 1e-4:  # antiparallel: no unique shortest arc
        axis = q * Z
    target = glm.angleAxis(angle, glm.normalize(axis)) * q
    return glm.normalize(glm.slerp(q, target, min(1.0, max_angle / angle)))
