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


def planes_in(planes, model: glm.mat4, identity: bool = False) -> list[tuple]:
    """The planes in the space of ``model`` (where its boxes are given): a point y of
    that space is M y in the world, and p . (M y) = (p M) . y, so each plane is the
    row vector p times M (in float64); ``identity`` says M is the identity."""
    if identity:
        return planes
    m = glm.dmat4(model)
    return [tuple(glm.dvec4(p) * m) for p in planes]


def corner_boxes(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Boxes as :func:`boxes_touch` takes them: (6, N), the hi then the lo corner's
    coordinates (by rows, so that the test's minimum over planes runs along rows)."""
    return np.ascontiguousarray(np.concatenate([hi, lo], axis=1).T, np.float64)


def corner_weights(planes) -> np.ndarray:
    """The planes (:func:`planes_in`) as :func:`boxes_touch` takes them: (6, 7), each
    normal's positive parts, then its negative parts, then its offset."""
    p = np.array(planes, np.float64)
    n = p[:, :3]
    return np.concatenate((np.maximum(n, 0.0), np.minimum(n, 0.0), p[:, 3:]), axis=1)


def boxes_touch(boxes: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """Which ``boxes`` (:func:`corner_boxes`) may touch the frustum of the planes of
    ``weights`` (:func:`corner_weights`, in the boxes' space): for each plane, the
    corner farthest along its normal (hi where the normal is positive, lo where
    negative) is inside. One product for all boxes and planes: numpy's price per
    call, not the arithmetic, is what a few hundred boxes cost."""
    far = weights[:, :6] @ boxes
    far += weights[:, 6:]
    return far.min(axis=0) >= 0.0


def boxes_visible(planes, model: glm.mat4, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Which of the boxes (lo, hi corners, (C, 3) in model space) may touch the frustum."""
    return boxes_touch(corner_boxes(lo, hi), corner_weights(planes_in(planes, model)))
