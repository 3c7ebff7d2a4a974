"""Batched billboards and particles: queued during the frame, one array draw per texture.

Each quad faces the eye as the seed builds it: w = eye - p, r = w x up, u = r x w,
both scaled to the size (the half-width); corners p -r -u, p +r -u, p +r +u, p -r +u.
Drawn additively (GL_SRC_ALPHA, GL_ONE) with depth writes off, unlit; a batch made
with ``blend="alpha"`` draws over what is behind (GL_ONE_MINUS_SRC_ALPHA) instead,
each texture's quads sorted back to front (smoke and dust, which must darken).
"""

from __future__ import annotations

import numpy as np
from OpenGL import GL

UP = np.array([0.0, 0.0, 1.0], np.float32)  # world up for billboards (+Z)
ALT_UP = np.array([0.0, 1.0, 0.0], np.float32)  # used when looking straight up or down
CORNERS_UV = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], np.float32)


def billboard_quads(eye, pos, sizes, colors):
    """Vertices (4N, 3), texcoords (4N, 2) and colours (4N, 4) of camera-facing quads."""
    eye = np.asarray(eye, np.float32)
    w = eye - pos
    r = np.cross(w, UP)
    rl = np.linalg.norm(r, axis=1, keepdims=True)
    bad = rl[:, 0] < 1e-6 * (np.linalg.norm(w, axis=1) + 1e-12)
    if bad.any():  # looking along the up axis: any perpendicular will do
        r[bad] = np.cross(w[bad], ALT_UP)
        rl[bad] = np.linalg.norm(r[bad], axis=1, keepdims=True)
    r = r / np.maximum(rl, 1e-12) * sizes[:, None]
    u = np.cross(r, w)
    u = u / np.maximum(np.linalg.norm(u, axis=1, keepdims=True), 1e-12) * sizes[:, None]
    verts = np.stack([pos - r - u, pos + r - u, pos + r + u, pos - r + u], axis=1)
    tex = np.tile(CORNERS_UV, (len(pos), 1))
    cols = np.repeat(colors, 4, axis=0)
    return verts.reshape(-1, 3).astype(np.float32), tex, cols.astype(np.float32)


class BillboardBatch:
    """The billboards and particles queued this frame, grouped by texture."""

    def __init__(self, blend: str = "add"):
        self.blend = blend  # "add" or "alpha"
        self._single: dict[str, list] = {}  # texture -> [(x, y, z, size, r, g, b, a)]
        self._arrays: dict[str, list] = {}  # texture -> [(pos, sizes, colors)]

    def add(self, texture: str, position, size: float, color) -> None:
        """Queue one billboard at a world position."""
        self._single.setdefault(texture, []).append((*position, float(size), *color))

    def add_many(self, texture: str, positions, sizes, colors) -> None:
        """Queue N billboards from world-space arrays (N,3), (N,) or scalar, (N,4) or (4,)."""
        n = len(positions)
        sizes = np.broadcast_to(np.asarray(sizes, np.float32), (n,))
        colors = np.broadcast_to(np.asarray(colors, np.float32), (n, 4))
        self._arrays.setdefault(texture, []).append((positions, sizes, colors))

    def take(self) -> dict[str, tuple]:
        """Empty the queue; return texture -> (positions, sizes, colors) arrays."""
        groups: dict[str, list] = {}
        for tex, items in self._single.items():
            a = np.array(items, np.float32)
            groups.setdefault(tex, []).append((a[:, :3], a[:, 3], a[:, 4:8]))
        for tex, items in self._arrays.items():
            groups.setdefault(tex, []).extend(items)
        self._single, self._arrays = {}, {}
        return {
            tex: tuple(np.concatenate([p[i] for p in parts]).astype(np.float32) for i in range(3))
            for tex, parts in groups.items()
        }

    def flush(self, renderer) -> None:
        """Draw everything queued: one glDrawArrays per texture, in world space."""
        groups = self.take()
        if not groups:
            return
        GL.glPushAttrib(GL.GL_ENABLE_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_COLOR_BUFFER_BIT)
        GL.glDisable(GL.GL_LIGHTING)
        GL.glDisable(GL.GL_CULL_FACE)
        GL.glDepthMask(GL.GL_FALSE)
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_SRC_ALPHA,
                       GL.GL_ONE if self.blend == "add" else GL.GL_ONE_MINUS_SRC_ALPHA)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glPushMatrix()
        GL.glLoadMatrixf(np.asarray(renderer.view, np.float32).T)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glEnableClientState(GL.GL_COLOR_ARRAY)
        for tex, (pos, sizes, colors) in groups.items():
            if self.blend != "add":  # over-blending needs the farthest drawn first
                order = np.argsort(-((pos - np.asarray(renderer.eye, np.float32)) ** 2).sum(1),
                                   kind="stable")
                pos, sizes, colors = pos[order], sizes[order], colors[order]
            verts, tc, cols = billboard_quads(renderer.eye, pos, sizes, colors)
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
