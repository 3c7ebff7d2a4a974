"""Physics helpers shared by the games: rays, swept spheres, the seed's Euler step.

All functions take and return PyGLM vectors; none keeps state.
"""

from __future__ import annotations

import math

from pyglm import glm

EPSILON = 1e-12  # dimensionless; below this a quadratic's leading term counts as zero


def ray_sphere(origin: glm.vec3, direction: glm.vec3, center: glm.vec3, radius: float):
    """Smallest t >= 0 with |origin + t*direction - center| = radius, or None.

    ``direction`` need not be unit length: t is measured in multiples of it. A ray
    that starts inside the sphere returns 0 (it is already touching).
    """
    oc = origin - center
    c = glm.dot(oc, oc) - radius * radius
    if c <= 0.0:
        return 0.0
    a = glm.dot(direction, direction)
    if a < EPSILON:
        return None
    b = glm.dot(oc, direction)
    if b >= 0.0:  # moving away from the centre and outside: no hit ahead
        return None
    disc = b * b - a * c
    if disc < 0.0:
        return None
    return (-b - math.sqrt(disc)) / a


def swept_sphere(
    p1: glm.vec3, v1: glm.vec3, r1: float, p2: glm.vec3, v2: glm.vec3, r2: float, dt: float
):
    """Time in [0, dt] at which two moving spheres first touch during a step, or None.

    The seed's method: the relative position p1 - p2 moving with the relative
    velocity v1 - v2 is a ray against a sphere of radius r1 + r2 at the origin; it is
    a collision when the ray's t is below dt. No speed tunnels through a target.
    """
    # ray_sphere(p1 - p2, v1 - v2, origin, r1 + r2) written out: the same operations in
    # the same order (x - 0 is x), without a call and two vectors per pair of objects
    # (a bullet sweeps against every target, every step)
    oc = p1 - p2
    radius = r1 + r2
    c = glm.dot(oc, oc) - radius * radius
    if c <= 0.0:
        return 0.0
    d = v1 - v2
    a = glm.dot(d, d)
    if a < EPSILON:
        return None
    b = glm.dot(oc, d)
    if b >= 0.0:
        return None
    disc = b * b - a * c
    if disc < 0.0:
        return None
    t = (-b - math.sqrt(disc)) / a
    return None if t > dt else t


def euler_step(position: glm.vec3, velocity: glm.vec3, acceleration: glm.vec3, dt: float):
    """One explicit Euler step in the seed's order; returns (position, velocity).

    velocity += acceleration * dt; position += velocity * dt (the new velocity, as
    the seed's Ship::AnimateIt writes it; this is semi-implicit Euler, which keeps
    orbits and springs from gaining energy).
    """
    velocity = velocity + acceleration * dt
    position = position + velocity * dt
    return position, velocity


def uniform_about(rng, mean: float, spread: float) -> float:
    """One draw uniform in [mean - spread, mean + spread] from ``rng`` (``world.rng``).

    The seed's Rand(mean, var), whose "var" is this half-width, not a variance.
    """
    return mean + spread * (2.0 * rng.random() - 1.0)


rand = uniform_about  # the old name (game.api warns about it)
