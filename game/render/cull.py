"""View-frustum culling: skip what lies wholly outside the camera's view.

Drawing a mesh or an MD2 model costs its vertex work on a software rasteriser even
when none of it lands on screen; a bounding-sphere or bounding-box test per draw is
much cheaper. The tests are conservative (a thing touching the frustum is drawn), so
culling never changes a pixel.

Planes come from the projection-view matrix (Gribb and Hartmann): each is (a, b, c, d)
with the inside where a x + b y + c z + d >= 0, (a, b, c) a unit normal.
"""

from __future__ import annotations

import math

import numpy as np
from pyglm import glm


def frustum_planes(proj: glm.mat4, view: glm.mat4) -> list[tuple[float, float, float, float]]:
    """The six world-space planes (left, right, bottom, top, near, far) of a camera."""
    m = proj * view
    rows = [glm.vec4(m[0][i], m[1][i], m[2][i], m[3][i]) for i in range(4)]
    out = []
    for k in range(3):
        for sign in (1.0, -1.0):
            p = rows[3] + rows[k] * sign
            n = math.sqrt(p.x * p.x + p.y * p.y + p.z * p.z) or 1.0
            out.append((p.x / n, p.y / n, p.z / n, p.w / n))
    return out


def sphere_outside(planes, model: glm.mat4, center, radius: float) -> bool:
    """Whether a sphere given in model space lies wholly outside the frustum."""
    c = model * glm.vec4(center[0], center[1], center[2], 1.0)
    scale = max(glm.length(glm.vec3(model[0])), glm.length(glm.vec3(model[1])),
                glm.length(glm.vec3(model[2])))
    r = radius * scale
    for a, b, cc, d in planes:
        if a * c.x + b * c.y + cc * c.z + d < -r:
            return True
    return False


def boxes_visible(planes, model: glm.mat4, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Which of the boxes (lo, hi corners, (C, 3) in model space) may touch the frustum."""
    p = np.array(planes, np.float64) @ np.asarray(model, np.float64).T  # to model space
    n, d = p[:, :3], p[:, 3]
    # the corner of each box farthest along each plane's normal
    far = np.where(n[None, :, :] > 0, hi[:, None, :], lo[:, None, :])
    return ((far * n[None]).sum(-1) + d[None] >= 0).all(axis=1)
