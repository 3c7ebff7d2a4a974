"""A height field in chunks, each drawn at the detail its distance asks for.

The field is cut into square chunks of :data:`TERRAIN_CHUNK` cells, each built
once at every level and culled as a box. Chunks are drawn from every second, fourth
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

A frame draws the ground in two array draws (:class:`TerrainMesh`): the seen chunks'
surfaces at their levels, nearest first, then their skirts, each from one vertex
array of those chunks made when the set of chunks and levels changes. A draw call
costs Mesa tens of thousands of instructions however few its triangles, and a
chunk's triangles cost their vertex work even off screen, so the chunks drawn at
the finest levels (the one under the eye has 2,048 triangles) are culled in tiles
of :data:`TILE` cells, keeping the rest of their triangles in their order: the
same triangles that reach the screen, in the same order, hence the same picture.
(Smaller chunks, or skirts only between chunks of different levels, were tried for
gym's small frames: fewer triangles, but more chunks cost more Python and numpy a
frame than the triangles saved; see docs/architecture.md, round 3.)
"""

from __future__ import annotations

import ctypes
from dataclasses import dataclass

import numpy as np

from game.render.cull import boxes_touch, corner_boxes, corner_weights

TERRAIN_CHUNK = 32  # cells per side of one chunk (a multiple of every step)
LOD_STEPS = (1, 2, 4, 8)  # samples per cell of each level, finest first
LOD_ERROR_PX = 1.5  # px, how far a coarse level's surface may look off the full one
SKIRT_MARGIN = 0.05  # m, added below the deepest gap a skirt must cover
TILE = 8  # cells per side of the tiles a fine chunk is culled in (a multiple of every step)
TILE_LEVELS = 2  # how many of the finest levels are culled tile by tile (coarser: few
#                  triangles a tile, less vertex work saved than the culling costs)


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
    its surface strays from the full one in height; the boxes of its tiles (their
    skirts included) and, per level, the tiles of its surface's and its skirt's
    triangles (:class:`TileRuns`)."""

    lo: np.ndarray
    hi: np.ndarray
    surfaces: list
    skirts: list
    errors: list
    tile_lo: np.ndarray
    tile_hi: np.ndarray
    surface_tiles: list
    skirt_tiles: list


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
            tile_lo, tile_hi = _tile_boxes(verts[ids], 0.0 if skirts[0] is None else depth)
            tiles = [_tile_ids(ids.shape, s, inner) for s in LOD_STEPS]
            out.append(Chunk(v.min(axis=0), v.max(axis=0), levels, skirts, errors,
                             tile_lo, tile_hi, [TileRuns(t[0]) for t in tiles],
                             [TileRuns(t[1]) for t in tiles]))
    return out


class TileRuns:
    """Which tile each corner of a list of triangles lies in, as runs of one tile, so
    that a frame keeps the corners of the tiles it sees, in their order, with a few
    numpy calls (the runs of a whole chunk are of one length: rows of it a tile wide)."""

    def __init__(self, corner_tiles: np.ndarray):
        change = np.flatnonzero(np.diff(corner_tiles)) + 1
        starts = np.concatenate([[0], change])
        lengths = np.diff(np.concatenate([starts, [len(corner_tiles)]]))
        self.corners = corner_tiles
        self.tiles = corner_tiles[starts] if len(corner_tiles) else corner_tiles
        self.length = int(lengths[0]) if len(set(lengths.tolist())) == 1 else None

    def keep(self, corners: np.ndarray, shown: np.ndarray) -> np.ndarray:
        """The ``corners`` (indices, one per corner) in the tiles ``shown`` (bool per tile)."""
        if self.length is None:
            return corners[shown[self.corners]]
        return corners.reshape(-1, self.length)[shown[self.tiles]].ravel()


def _tile_boxes(grid: np.ndarray, depth: float) -> tuple[np.ndarray, np.ndarray]:
    """The (T, 3) lo and hi corners of the :data:`TILE`-cell tiles of a chunk's
    (rows, cols, 3) samples, row by row, reaching ``depth`` (m) below for its skirts."""
    rows, cols = grid.shape[:2]
    lo, hi = [], []
    for r0 in range(0, rows - 1, TILE):
        for c0 in range(0, cols - 1, TILE):
            v = grid[r0:r0 + TILE + 1, c0:c0 + TILE + 1].reshape(-1, 3)
            lo.append(v.min(axis=0) - (0.0, 0.0, depth))
            hi.append(v.max(axis=0))
    return np.array(lo), np.array(hi)


def _tile_ids(shape, step: int, inner) -> tuple[np.ndarray, np.ndarray]:
    """The tile of each triangle corner of a chunk's level (samples ``shape``, every
    ``step``-th), in the order of its surface's faces and of its skirt's."""
    rows, cols = shape
    across = len(range(0, cols - 1, TILE))  # tiles per row
    ky, kx = samples(rows, step)[:-1] // TILE, samples(cols, step)[:-1] // TILE
    cells = (ky[:, None] * across + kx[None, :]).ravel()  # a coarse cell's tile
    surface = np.repeat(cells, 6)  # two triangles a cell, three corners each
    last = len(range(0, rows - 1, TILE)) - 1
    edges = [kx, ky * across + across - 1, last * across + kx, ky * across]  # S E N W
    skirt = [np.repeat(e, 6) for e, wanted in zip(edges, inner, strict=True) if wanted]
    return surface, np.concatenate(skirt) if skirt else np.zeros(0, int)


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
    best, bound = 0, LOD_ERROR_PX * (distance if distance > 1e-6 else 1e-6)
    for k, err in enumerate(errors):
        if err * pixels_per_radian <= bound:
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


class TerrainMesh:
    """A field's chunks, and what a frame draws of them: :meth:`frame`."""

    CACHE = 8  # arrangements of chunks and levels whose vertex arrays are kept

    def __init__(self, field, cells: int = TERRAIN_CHUNK):
        self.chunks = chunks = terrain_chunks(field, cells)
        self.lo = np.array([c.lo for c in chunks], np.float64)
        self.hi = np.array([c.hi for c in chunks], np.float64)
        self.boxes = corner_boxes(self.lo, self.hi)
        self.tiles = [corner_boxes(c.tile_lo, c.tile_hi) for c in chunks]
        # the levels are chosen in Python floats: for a few dozen chunks that costs
        # less than numpy's calls would
        self.errors = [[float(e) for e in c.errors] for c in chunks]
        self._drawn: dict[tuple, tuple] = {}  # (chunk, level) pairs -> their arrays
        self._last = None  # (key, indices, their addresses) of the last frame

    def frame(self, planes, eye, pixels_per_radian: float):
        """What to draw: (vertices, normals, uvs, surface indices, skirt indices,
        pointers) of the chunks that may touch the frustum of ``planes``
        (:func:`planes_in`, model space), at their levels seen from ``eye`` (model
        space), nearest first; None if none is seen. ``pointers`` are the five arrays'
        addresses (``c_void_p``), taken when the arrays were made: ``arr.ctypes.data``
        costs about 11,000 instructions, a PyOpenGL pointer call about 20,000 against
        3,000 raw. They hold while the arrays do, which this mesh keeps (its caches)
        and the caller holds through the call. (``lod_index`` is looked up at each
        call: tests replace it.)"""
        weights = corner_weights(planes)
        seen = np.flatnonzero(boxes_touch(self.boxes, weights)).tolist()
        if not seen:
            return None
        dist = nearest_distances(eye, self.lo, self.hi).tolist()  # all: no gather of the seen
        errors = self.errors
        levels = {k: lod_index(errors[k], dist[k], pixels_per_radian) for k in seen}
        # nearest first, ties in chunk order (a stable sort)
        drawn = tuple((k, levels[k]) for k in sorted(seen, key=dist.__getitem__))
        arrays = self._arrays(drawn)
        fine = [(i, boxes_touch(self.tiles[k], weights)) for i, (k, lod) in enumerate(drawn)
                if lod < TILE_LEVELS]
        key = (drawn, *(tiles.tobytes() for _, tiles in fine))
        if self._last is not None and self._last[0] == key:
            return (*arrays[:3], *self._last[1], arrays[5] + self._last[2])
        surfaces, skirts = list(arrays[3]), list(arrays[4])
        for i, tiles in fine:  # their triangles in tiles off screen left out, in order
            if not tiles.all():
                k, lod = drawn[i]
                chunk = self.chunks[k]
                surfaces[i] = chunk.surface_tiles[lod].keep(surfaces[i], tiles)
                if skirts[i] is not None:
                    skirts[i] = chunk.skirt_tiles[lod].keep(skirts[i], tiles)
        indices = (np.concatenate(surfaces),
                   np.concatenate([s for s in skirts if s is not None] or
                                  [np.zeros(0, np.uint32)]))
        pointers = tuple(ctypes.c_void_p(a.ctypes.data) for a in indices)
        self._last = (key, indices, pointers)
        return (*arrays[:3], *indices, arrays[5] + pointers)

    def _arrays(self, drawn: tuple) -> tuple:
        """The vertices, normals and uvs of the ``drawn`` (chunk, level) pairs in one
        array each, per pair its surface's and its skirt's indices into them, and the
        three arrays' addresses."""
        found = self._drawn.get(drawn)
        if found is not None:
            return found
        vs, ns, ts, surfaces, skirts, base = [], [], [], [], [], 0
        for k, lod in drawn:
            chunk = self.chunks[k]
            parts = [chunk.surfaces[lod], chunk.skirts[lod]]
            for part, out in zip(parts, (surfaces, skirts), strict=True):
                if part is None:
                    out.append(None)
                    continue
                v, n, t, faces = part
                vs.append(v)
                ns.append(n)
                ts.append(t)
                out.append((faces.ravel() + base).astype(np.uint32))
                base += len(v)
        joined = tuple(np.ascontiguousarray(np.concatenate(p), np.float32) for p in (vs, ns, ts))
        found = (*joined, surfaces, skirts,
                 tuple(ctypes.c_void_p(a.ctypes.data) for a in joined))
        if len(self._drawn) >= self.CACHE:
            self._drawn.pop(next(iter(self._drawn)))
        self._drawn[drawn] = found
        return found
