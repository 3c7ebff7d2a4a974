"""Batched billboards and particles: queued during the frame, one array draw per texture.

Each quad faces the eye as the seed builds it: w = eye - p, r = w x up, u = r x w,
both scaled to the size (the half-width); corners p -r -u, p +r -u, p +r +u, p -r +u.
Drawn unlit with depth writes off: additively (GL_SRC_ALPHA, GL_ONE) by default, or
alpha-blended (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) when queued under
``blend("alpha")``; alpha groups are drawn first, each sorted back to front, then the
additive ones, whose order does not change the sum.
"""

from __future__ import annotations

import itertools

import numpy as np
from OpenGL import GL

from game.render.glstate import BLEND_FUNCS, load_matrix

UP = np.array([0.0, 0.0, 1.0], np.float32)  # world up for billboards (+Z)
ALT_UP = np.array([0.0, 1.0, 0.0], np.float32)  # used when looking straight up or down
CORNERS_UV = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], np.float32)


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product of (N, 3) arrays (np.cross is several times slower)."""
    out = np.empty_like(a)
    out[:, 0] = a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1]
    out[:, 1] = a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2]
    out[:, 2] = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return out


def _unit_times(v: np.ndarray, sizes: np.ndarray) -> np.ndarray:
    length = np.sqrt(np.einsum("ij,ij->i", v, v))
    v *= (sizes / np.maximum(length, 1e-12))[:, None]
    return v


def billboard_quads(eye, pos, sizes, colors, uv_cache: dict | None = None):
    """Vertices (4N, 3), texcoords (4N, 2) and colours (4N, 4) of camera-facing quads."""
    eye = np.asarray(eye, np.float32)
    pos = np.asarray(pos, np.float32)
    sizes = np.asarray(sizes, np.float32)
    n = len(pos)
    w = eye - pos
    r = np.empty_like(w)  # w x (0, 0, 1)
    r[:, 0], r[:, 1], r[:, 2] = w[:, 1], -w[:, 0], 0.0
    rl = np.sqrt(r[:, 0] ** 2 + r[:, 1] ** 2)
    bad = rl < 1e-6 * (np.sqrt(np.einsum("ij,ij->i", w, w)) + 1e-12)
    if bad.any():  # looking along the up axis: any perpendicular will do
        r[bad] = np.cross(w[bad], ALT_UP)
    r = _unit_times(r, sizes)
    u = _unit_times(_cross(r, w), sizes)
    verts = np.empty((n, 4, 3), np.float32)
    np.subtract(pos, r, out=verts[:, 0])
    verts[:, 0] -= u
    np.add(pos, r, out=verts[:, 1])
    verts[:, 1] -= u
    np.add(pos, r, out=verts[:, 2])
    verts[:, 2] += u
    np.subtract(pos, r, out=verts[:, 3])
    verts[:, 3] += u
    tex = uv_cache.get(n) if uv_cache is not None else None
    if tex is None:
        tex = np.tile(CORNERS_UV, (n, 1))
        if uv_cache is not None:
            uv_cache.clear()  # keep one: the count rarely changes between frames
            uv_cache[n] = tex
    cols = np.repeat(np.asarray(colors, np.float32), 4, axis=0)
    return verts.reshape(-1, 3), tex, cols


class BillboardBatch:
    """The billboards and particles queued this frame, grouped by texture and blend mode."""

    def __init__(self):
        self._single: dict[tuple, tuple] = {}  # (texture, blend) -> (positions, sizes, colours)
        self._arrays: dict[tuple, list] = {}  # (texture, blend) -> [(pos, sizes, colors)]
        self._uv: dict[int, np.ndarray] = {}

    def add(self, texture: str, position, size: float, color, blend: str = "add") -> None:
        """Queue one billboard at a world position; ``color`` is an (r, g, b, a) tuple."""
        group = self._single.get((texture, blend))
        if group is None:
            group = self._single[(texture, blend)] = ([], [], [])
        group[0].append(position)
        group[1].append(size)
        group[2].append(color)

    def add_many(self, texture: str, positions, sizes, colors, blend: str = "add") -> None:
        """Queue N billboards from world-space arrays (N,3), (N,) or scalar, (N,4) or (4,)."""
        n = len(positions)
        sizes = np.asarray(sizes, np.float32)
        if sizes.shape != (n,):
            sizes = np.broadcast_to(sizes, (n,))
        colors = np.asarray(colors, np.float32)
        if colors.shape != (n, 4):
            colors = np.broadcast_to(colors, (n, 4))
        self._arrays.setdefault((texture, blend), []).append((positions, sizes, colors))

    def take(self) -> dict[tuple, tuple]:
        """Empty the queue; return (texture, blend) -> (positions, sizes, colors) arrays."""
        groups: dict[tuple, list] = {}
        chain = itertools.chain.from_iterable
        for key, (ps, ss, cs) in self._single.items():
            n = len(ps)
            groups.setdefault(key, []).append((
                np.fromiter(chain(ps), np.float32, 3 * n).reshape(n, 3),
                np.array(ss, np.float32),
                np.fromiter(chain(cs), np.float32, 4 * n).reshape(n, 4)))
        for key, items in self._arrays.items():
            groups.setdefault(key, []).extend(items)
        self._single, self._arrays = {}, {}
        out = {}
        for key, parts in groups.items():
            if len(parts) == 1:
                out[key] = parts[0]
            else:
                out[key] = tuple(np.concatenate([p[i] for p in parts]) for i in range(3))
        return out

    def flush(self, renderer) -> None:
        """Draw everything queued in world space: alpha groups sorted, then additive ones."""
        groups = self.take()
        if not groups:
            return
        eye = np.array(tuple(renderer.eye), np.float32)
        GL.glPushAttrib(GL.GL_ENABLE_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_COLOR_BUFFER_BIT)
        GL.glDisable(GL.GL_LIGHTING)
        GL.glDisable(GL.GL_CULL_FACE)
        GL.glDepthMask(GL.GL_FALSE)
        GL.glEnable(GL.GL_BLEND)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glPushMatrix()
        load_matrix(renderer.view)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glEnableClientState(GL.GL_COLOR_ARRAY)
        renderer.state.forget()
        renderer.state.lighting = False
        order = sorted(groups, key=lambda k: k[1] != "alpha")  # alpha first, then additive
        for tex, blend in order:
            pos, sizes, colors = groups[(tex, blend)]
            if blend == "alpha":  # back to front
                d = pos - eye
                far_first = np.argsort(-np.einsum("ij,ij->i", d, d), kind="stable")
                pos, sizes, colors = pos[far_first], sizes[far_first], colors[far_first]
            verts, tc, cols = billboard_quads(eye, pos, sizes, colors, self._uv)
            GL.glBlendFunc(*BLEND_FUNCS[blend])
            renderer.bind(tex, "clamp")
            GL.glVertexPointer(3, GL.GL_FLOAT, 0, verts)
            GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, tc)
            GL.glColorPointer(4, GL.GL_FLOAT, 0, cols)
            GL.glDrawArrays(GL.GL_QUADS, 0, len(verts))
        GL.glDisableClientState(GL.GL_COLOR_ARRAY)
        GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
        GL.glPopMatrix()
        GL.glPopAttrib()
        renderer.state.forget()
