"""A height field in chunks, each drawn at the detail its distance asks for.

The field is cut into square chunks of :data:`TERRAIN_CHUNK` cells, each compiled
into display lists and culled as a box. Chunks are drawn from every second, fourth
or eighth sample once that changes the picture by little (geomipmapping, after de
Boer): a software rasteriser pays about as much per triangle as for a thousand
pixels, and a rolling hill seen from 100 m needs few of them. Each level of a chunk
knows how far, in height, its surface strays from the full one; a chunk is drawn
at the coarsest level whose stray, seen from the chunk's nearest point, is at most
:data:`LOD_ERROR_PX` pixels on screen.

Where a fine chunk meets a coarse one, the fine edge has samples the coarse edge
skips, and slivers of sky would show through. Each chunk hangs a skirt from its
inner edges, a strip straight down as deep as the coarse edges stray from the fine
ones, drawn from both sides; it lies under the ground wherever there is no gap.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

TERRAIN_CHUNK = 32  # cells per side of one chunk (a multiple of every step)
LOD_STEPS = (1, 2, 4, 8)  # samples per cell of each level, finest first
LOD_ERROR_PX = 1.5  # px, how far a coarse level's surface may look off the full one
SKIRT_MARGIN = 0.05  # m, added below the deepest gap a skirt must cover


def terrain_arrays(field):
    """Grid vertices, normals, texture coordinates and triangles of a height field."""
    h = np.asarray(field.heights, np.float32)
    ny, nx = h.shape
    x0, y0 = field.origin
    cell = float(field.cell)
    ii, jj = np.meshgrid(np.arange(nx, dtype=np.float32), np.arange(ny, dtype=np.float32))
    verts = np.stack([x0 + ii * cell, y0 + jj * cell, h], axis=-1).reshape(-1, 3)
    normals = np.asarray(field.normals(), np.float32).reshape(-1, 3)
    rep = float(getattr(field, "texture_repeat", 1.0)) or 1.0
    uvs = np.stack([ii / rep, jj / rep], axis=-1).reshape(-1, 2)
    return verts, normals, uvs, grid_faces(ny, nx)


def grid_faces(rows: int, cols: int) -> np.ndarray:
    """Two triangles per cell of a rows x cols sample grid, counter-clockwise from +Z."""
    a = (np.arange(rows - 1)[:, None] * cols + np.arange(cols - 1)[None, :]).ravel()
    b, c, d = a + 1, a + cols + 1, a + cols
    return np.stack([np.stack([a, b, c], 1), np.stack([a, c, d], 1)], 1).reshape(
        -1, 3).astype(np.uint32)


def samples(count: int, step: int) -> np.ndarray:
    """Every ``step``-th of ``count`` sample indices, the last one always included."""
    idx = list(range(0, count, step))
    if idx[-1] != count - 1:
        idx.append(count - 1)
    return np.array(idx)


@dataclass
class Chunk:
    """One chunk: its box (field space) and, per step of :data:`LOD_STEPS`, the
    arrays of its surface, of its skirt (None where it needs none) and how far (m)
    its surface strays from the full one in height."""

    lo: np.ndarray
    hi: np.ndarray
    surfaces: list
    skirts: list
    errors: list


def terrain_chunks(field, cells: int = TERRAIN_CHUNK) -> list[Chunk]:
    """The height field cut into chunks of ``cells`` cells a side, every level built."""
    verts, normals, uvs, _ = terrain_arrays(field)
    ny, nx = np.asarray(field.heights).shape
    grid = np.arange(ny * nx).reshape(ny, nx)
    out = []
    for j0 in range(0, ny - 1, cells):
        for i0 in range(0, nx - 1, cells):
            ids = grid[j0:j0 + cells + 1, i0:i0 + cells + 1]
            inner = (j0 > 0, i0 + cells < nx - 1, j0 + cells < ny - 1, i0 > 0)  # S E N W
            v = verts[ids.ravel()]
            subs = [ids[np.ix_(samples(ids.shape[0], s), samples(ids.shape[1], s))]
                    for s in LOD_STEPS]
            levels = [_level(sub, verts, normals, uvs) for sub in subs]
            errors = [level_error(verts[ids, 2], s) for s in LOD_STEPS]
            depth = 2.0 * max(_stray(ids, verts, s) for s in LOD_STEPS) + SKIRT_MARGIN
            skirts = [_skirt(sub, verts, normals, uvs, inner, depth) for sub in subs]
            out.append(Chunk(v.min(axis=0), v.max(axis=0), levels, skirts, errors))
    return out


def level_error(heights: np.ndarray, step: int) -> float:
    """The largest height difference (m) between a chunk's full surface and the one
    triangulated from every ``step``-th sample (with the same diagonal per cell)."""
    rows, cols = heights.shape
    ky, kx = samples(rows, step), samples(cols, step)
    coarse = heights[np.ix_(ky, kx)]
    # each full sample's coarse cell and where it lies in it, (u, v) in [0, 1]
    ci = np.clip(np.searchsorted(kx, np.arange(cols), side="right") - 1, 0, len(kx) - 2)
    cj = np.clip(np.searchsorted(ky, np.arange(rows), side="right") - 1, 0, len(ky) - 2)
    u = ((np.arange(cols) - kx[ci]) / (kx[ci + 1] - kx[ci]))[None, :]
    v = ((np.arange(rows) - ky[cj]) / (ky[cj + 1] - ky[cj]))[:, None]
    ha = coarse[np.ix_(cj, ci)]
    hb = coarse[np.ix_(cj, ci + 1)]
    hc = coarse[np.ix_(cj + 1, ci + 1)]
    hd = coarse[np.ix_(cj + 1, ci)]
    lower = ha + (hb - ha) * u + (hc - hb) * v  # triangle a b c, where u >= v
    upper = ha + (hc - hd) * u + (hd - ha) * v  # triangle a c d
    approx = np.where(u >= v, lower, upper)
    return float(np.abs(approx - heights).max())


def _level(sub: np.ndarray, verts, normals, uvs):
    flat = sub.ravel()
    return verts[flat], normals[flat], uvs[flat], grid_faces(*sub.shape)


def _edges(ids: np.ndarray) -> list[np.ndarray]:
    """The sample ids along the S, E, N and W edges of a chunk, in order."""
    return [ids[0, :], ids[:, -1], ids[-1, :], ids[:, 0]]


def _stray(ids: np.ndarray, verts, step: int) -> float:
    """How far (m, in height) the edges of the ``step`` level stray from the fine ones."""
    worst = 0.0
    for edge in _edges(ids):
        keep = samples(len(edge), step)
        h = verts[edge, 2]
        coarse = np.interp(np.arange(len(edge)), keep, h[keep])
        worst = max(worst, float(np.abs(coarse - h).max()))
    return worst


def _skirt(sub: np.ndarray, verts, normals, uvs, inner, depth: float):
    """A strip ``depth`` deep under each inner edge of a level's sample grid."""
    if depth <= SKIRT_MARGIN:
        return None  # a flat chunk: no level strays, so no gap can open
    parts = []
    for edge, wanted in zip(_edges(sub), inner, strict=True):
        if not wanted:
            continue  # the field's own border: nothing beyond it to meet
        top = verts[edge]
        bottom = top.copy()
        bottom[:, 2] -= depth
        n = len(edge)
        parts.append((np.concatenate([top, bottom]), np.concatenate([normals[edge]] * 2),
                      np.concatenate([uvs[edge]] * 2), n))
    if not parts:
        return None
    vs, ns, ts, faces, base = [], [], [], [], 0
    for v, nrm, uv, n in parts:
        a = np.arange(n - 1) + base
        faces.append(np.stack([np.stack([a, a + 1, a + n + 1], 1),
                               np.stack([a, a + n + 1, a + n], 1)], 1).reshape(-1, 3))
        vs.append(v)
        ns.append(nrm)
        ts.append(uv)
        base += 2 * n
    return (np.concatenate(vs), np.concatenate(ns), np.concatenate(ts),
            np.concatenate(faces).astype(np.uint32))


def lod_index(errors, distance: float, pixels_per_radian: float) -> int:
    """The index into :data:`LOD_STEPS` of the coarsest level whose ``errors`` entry
    (m), seen from ``distance`` (m, to the chunk's nearest point), is at most
    :data:`LOD_ERROR_PX` on screen."""
    best = 0
    for k, err in enumerate(errors):
        if err * pixels_per_radian <= LOD_ERROR_PX * max(distance, 1e-6):
            best = k
    return best


def nearest_distances(eye, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Distance from a point to each box (C, 3) lo/hi corners; 0 inside."""
    e = np.asarray(eye, np.float64)
    gap = np.maximum(np.maximum(lo - e, e - hi), 0.0)
    return np.sqrt((gap * gap).sum(axis=1))


def pixels_per_radian(proj, height: int) -> float:
    """Screen pixels per radian of view at the centre, from a perspective matrix."""
    return height / 2.0 * float(proj[1][1])
