"""Directions round an axis: an orthonormal basis of it and unit vectors in a cone.

An emitter sends its particles out in a cone round its axis; the basis is made in
PyGLM for one particle at a time and turned to numpy for a block of them.
"""

from __future__ import annotations

import numpy as np
from pyglm import glm


def basis(axis: glm.vec3) -> tuple[glm.vec3, glm.vec3, glm.vec3]:
    """(axis, u, v): the unit axis and two unit vectors square to it and each other."""
    a = glm.normalize(axis)
    helper = glm.vec3(1.0, 0.0, 0.0) if abs(a.x) < 0.9 else glm.vec3(0.0, 1.0, 0.0)
    u = glm.normalize(glm.cross(a, helper))
    return a, u, glm.cross(a, u)


def cone(axis: glm.vec3, spread_rad: np.ndarray, phi: np.ndarray) -> np.ndarray:
    """(n, 3) unit directions at angles ``spread_rad`` from ``axis``, turned ``phi`` round it."""
    a, u, v = (np.array(tuple(w)) for w in basis(axis))
    s, c = np.sin(spread_rad)[:, None], np.cos(spread_rad)[:, None]
    return c * a + s * (np.cos(phi)[:, None] * u + np.sin(phi)[:, None] * v)
