"""Unit solids as numpy arrays: a box, and spheres, cylinders and disks laid out as GLU's.

The figures' parts are boxes, capped cylinders and spheres; GLU draws the latter two
vertex by vertex (``gluSphere``, ``gluCylinder``, ``gluDisk``), which only a display
list can replay and only one at a time. These are the same surfaces as arrays (the
same vertices, normals and texture coordinates, in GLU's order: x = r sin(a),
y = r cos(a) for the angle a round z, quad strips split into triangles), so that
many parts can be moved on the CPU and drawn together
(:mod:`game.render.shapebatch`) with the picture GLU's lists give.

Each function returns ``(vertices, normals, texcoords, triangles)``: float32 (N, 3),
(N, 3), (N, 2) and uint32 (M, 3), counter-clockwise seen from outside.
"""

from __future__ import annotations

import functools
import math

import numpy as np

# each face: outward normal, then two edge directions whose cross product is the normal
_FACES = [((1, 0, 0), (0, 1, 0), (0, 0, 1)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
          ((0, 1, 0), (0, 0, 1), (1, 0, 0)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
          ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (0, 1, 0), (1, 0, 0))]


def _frozen(*arrays):
    for a in arrays:
        a.setflags(write=False)  # cached and shared: nobody may change them
    return arrays


@functools.cache
def unit_box():
    """A cube of side 1 centred on the origin, four corners and two triangles a face."""
    verts, norms, uvs, tris = [], [], [], []
    for n, a, b in _FACES:
        n, a, b = np.array(n, float), np.array(a, float), np.array(b, float)
        base = len(verts)
        for u, v in ((0, 0), (1, 0), (1, 1), (0, 1)):
            verts.append(n * 0.5 + a * (u - 0.5) + b * (v - 0.5))
            norms.append(n)
            uvs.append((u, v))
        tris += [(base, base + 1, base + 2), (base, base + 2, base + 3)]
    return _frozen(np.array(verts, np.float32), np.array(norms, np.float32),
                   np.array(uvs, np.float32), np.array(tris, np.uint32))


def _round(slices: int) -> tuple[np.ndarray, np.ndarray]:
    """GLU's sine and cosine caches round z: float32, ``slices + 1`` long (the last the first)."""
    angle = (2.0 * math.pi * np.arange(slices) / slices).astype(np.float32)
    s = np.sin(angle.astype(np.float64)).astype(np.float32)
    c = np.cos(angle.astype(np.float64)).astype(np.float32)
    return np.append(s, s[0]), np.append(c, c[0])


def strip_triangles(rows: int, cols: int) -> np.ndarray:
    """Triangles of ``rows`` quad strips over a grid of rows x cols (+1 each) vertices
    laid out strip by strip as (first, second) pairs, each quad a b c d split as Mesa
    splits GLU's quad strips (a b c, a c d: the same interpolation, so the same picture)."""
    per = 2 * (cols + 1)
    base = (np.arange(rows)[:, None] * per + 2 * np.arange(cols)[None, :]).ravel()
    a, b, c, d = base, base + 1, base + 3, base + 2  # the quad a b c d of the strip
    return np.stack([np.stack([a, b, c], 1), np.stack([a, c, d], 1)], 1).reshape(
        -1, 3).astype(np.uint32)


@functools.cache
def unit_sphere(slices: int, stacks: int, inside: bool = False):
    """``gluSphere(1, slices, stacks)`` with smooth normals and texture coordinates.

    Stack j runs from the +z pole (j = 0) to the -z one; each is a quad strip of
    (ring j + 1, ring j) pairs seen from outside (the other way round inside, with
    the normals turned in). t is 1 at +z, s is 1 - i / slices.
    """
    sa, ca = _round(slices)
    polar = (math.pi * np.arange(stacks + 1) / stacks).astype(np.float32).astype(np.float64)
    sb, cb = np.sin(polar).astype(np.float32), np.cos(polar).astype(np.float32)
    ring_r = sb.copy()
    ring_r[0] = ring_r[stacks] = 0.0  # it comes to a point
    sign = np.float32(-1.0 if inside else 1.0)
    ns, nc = sb * sign, cb * sign
    i = np.arange(slices + 1)
    s = (1.0 - i.astype(np.float32) / np.float32(slices)).astype(np.float32)
    one = np.ones(slices + 1, np.float32)
    verts, norms, uvs = [], [], []
    for j in range(stacks):
        for k in ((j, j + 1) if inside else (j + 1, j)):  # the strip's pairs, in GLU's order
            verts.append(np.stack([ring_r[k] * sa, ring_r[k] * ca, cb[k] * one], -1))
            norms.append(np.stack([sa * ns[k], ca * ns[k], nc[k] * one], -1))
            t = np.float32(1.0) - np.float32(k) / np.float32(stacks)
            uvs.append(np.stack([s, t * one], -1))
    # interleave each stack's two rings: pair i is (first ring i, second ring i)
    verts, norms, uvs = (np.stack([np.stack(a[0::2]), np.stack(a[1::2])], 2).reshape(
        -1, a[0].shape[1]) for a in (verts, norms, uvs))
    return _frozen(verts.astype(np.float32), norms.astype(np.float32), uvs.astype(np.float32),
                   strip_triangles(stacks, slices))


def _disk(slices: int, z: float, up: bool):
    """``gluDisk(0, 1, slices, 1)`` at height z: a fan round the centre, facing +z
    (``up``) or, turned half round x as the cylinder's bottom cap is, -z."""
    sa, ca = _round(slices)
    order = np.arange(slices, -1, -1)  # GLU walks the rim backwards (counter-clockwise)
    x, y = sa[order], ca[order]
    tex = np.stack([np.float32(0.5) * x + np.float32(0.5),
                    np.float32(0.5) * y + np.float32(0.5)], -1)
    if not up:
        y = -y
    rim = np.stack([x, y, np.full(slices + 1, z, np.float32)], -1)
    verts = np.concatenate([np.array([[0.0, 0.0, z]], np.float32), rim])
    norms = np.tile(np.array([0.0, 0.0, 1.0 if up else -1.0], np.float32), (slices + 2, 1))
    uvs = np.concatenate([np.array([[0.5, 0.5]], np.float32), tex])
    k = np.arange(1, slices + 1)
    fan = np.stack([np.zeros(slices, int), k, k + 1], 1)
    return verts, norms, uvs.astype(np.float32), fan


@functools.cache
def unit_cylinder(slices: int):
    """A capped cylinder of radius 1 and length 1 along z, centred: ``gluCylinder(1, 1,
    1, slices, 1)`` from z = -0.5 with a ``gluDisk`` at each end."""
    sa, ca = _round(slices)
    low = np.stack([sa, ca, np.full(slices + 1, -0.5, np.float32)], -1)
    high = np.stack([sa, ca, np.full(slices + 1, 0.5, np.float32)], -1)
    side_v = np.stack([low, high], 1).reshape(-1, 3)
    n = np.stack([sa, ca, np.zeros(slices + 1, np.float32)], -1)
    side_n = np.repeat(n, 2, axis=0)
    s = (1.0 - np.arange(slices + 1, dtype=np.float32) / np.float32(slices)).astype(np.float32)
    side_t = np.stack([np.repeat(s, 2), np.tile(np.array([0.0, 1.0], np.float32), slices + 1)],
                      -1)
    # the strip's pairs are (low, high): the quad low_i, high_i, high_i+1, low_i+1
    side_f = strip_triangles(1, slices)
    parts = [(side_v, side_n, side_t, side_f), _disk(slices, -0.5, False), _disk(slices, 0.5, True)]
    verts, norms, uvs, faces, base = [], [], [], [], 0
    for v, nn, t, f in parts:
        verts.append(v)
        norms.append(nn)
        uvs.append(t)
        faces.append(np.asarray(f) + base)
        base += len(v)
    return _frozen(np.concatenate(verts).astype(np.float32),
                   np.concatenate(norms).astype(np.float32),
                   np.concatenate(uvs).astype(np.float32),
                   np.concatenate(faces).astype(np.uint32))
