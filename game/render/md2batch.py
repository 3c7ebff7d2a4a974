"""MD2 models of the opaque pass, queued and drawn as one array per model and skin.

A crowd of keyframe characters costs little GL work each (a troll is 408 corners)
but the same fixed price per draw: the Python glue, the client-array set-up, GL's
validation. Here every ``renderer.md2`` call of the opaque pass in the default
style is queued with its frames, blend factor and model matrix; at the end of the
pass (before the sky, or at ``finish``/``read_pixels``) each model's instances are
morphed and moved into world space together in numpy and drawn with one
``glDrawElements``, under the view matrix alone. A model with fewer than
:data:`MIN_BATCH` instances is drawn one by one there instead: numpy's fixed price
per call is then the larger one (measured: a loss of 0.5 ms with 3 trolls, even
with 10, a gain of 1.2 ms with 50).

The picture is the one of drawing them one by one: the same corners blended by the
same factor, the normals carried by the inverse transpose of each model matrix
(GL_NORMALIZE makes them unit, as before), the same material, texture, lighting and
fog. Opaque depth-tested surfaces do not depend on the order they are drawn in.
"""

from __future__ import annotations

import numpy as np
from OpenGL import GL

from game.render import rawgl
from game.render.geometry import gl_rows
from game.render.glstate import load_matrix

CACHE = 4  # instance counts whose tiled indices and texture coordinates are kept per model
MIN_BATCH = 8  # instances of a model below which drawing them one by one costs less
_NEXT, _AFTER = np.array([1, 2, 0]), np.array([2, 0, 1])  # i + 1 and i + 2, mod 3


def normal_rows(lin: np.ndarray) -> np.ndarray:
    """What carries normals (rows) for each (k, 3, 3) ``lin`` carrying points: the
    inverse transpose up to a positive factor, which GL_NORMALIZE takes out again.

    It is the cofactor matrix (rows: cross products of the other two rows), turned
    round for a mirroring matrix; unlike the inverse it is defined for every matrix
    (a model scaled to nothing gets zero normals, as it has no surface to light).
    """
    # row i is row i+1 x row i+2 (indices mod 3), all rows at once: the products
    # np.cross forms, with a few whole-array operations instead of its per-call set-up
    a, b = lin[:, _NEXT], lin[:, _AFTER]
    cof = a[:, :, _NEXT] * b[:, :, _AFTER]
    cof -= a[:, :, _AFTER] * b[:, :, _NEXT]
    det = np.einsum("ij,ij->i", lin[:, 0], cof[:, 0])
    cof[det < 0.0] *= -1.0
    return np.ascontiguousarray(cof)


class Md2Batch:
    """Queued MD2 instances by (mesh, texture name, lit), drawn by :meth:`flush`."""

    def __init__(self):
        self.groups: dict[tuple, list] = {}
        self._tiled: dict[tuple, tuple[np.ndarray, np.ndarray]] = {}
        self._buffers: dict[tuple, list[np.ndarray]] = {}

    def add(self, mesh, texture: int, lit: bool, frame_a: int, frame_b: int, t: float,
            model) -> None:
        """Queue one instance: ``model`` is the glm model matrix it is drawn under."""
        key = (id(mesh), texture, lit)
        group = self.groups.get(key)
        if group is None:
            group = self.groups[key] = [mesh, [], [], [], []]
        group[1].append(frame_a)
        group[2].append(frame_b)
        group[3].append(t)
        group[4].append(model)

    def tiled(self, mesh, k: int) -> tuple[np.ndarray, np.ndarray]:
        """(indices, texture coordinates) of ``k`` copies of the mesh, one after another."""
        key = (id(mesh), k)
        hit = self._tiled.get(key)
        if hit is None:
            n = len(mesh.texcoords)
            idx = (mesh.indices[None, :] + (np.arange(k, dtype=np.uint32) * n)[:, None]).ravel()
            hit = (np.ascontiguousarray(idx), np.ascontiguousarray(np.tile(mesh.texcoords,
                                                                           (k, 1))))
            if len(self._tiled) >= CACHE:
                self._tiled.pop(next(iter(self._tiled)))
            self._tiled[key] = hit
        return hit

    def buffers(self, mesh, k: int) -> list[np.ndarray]:
        """Five (k, n, 3) float32 work arrays for ``k`` instances of the mesh, kept:
        fresh arrays this size would be fresh pages from the system every frame."""
        key = (id(mesh), k)
        hit = self._buffers.get(key)
        if hit is None:
            n = mesh.vertices.shape[1]
            hit = [np.empty((k, n, 3), np.float32) for _ in range(5)]
            if len(self._buffers) >= CACHE:
                self._buffers.pop(next(iter(self._buffers)))
            self._buffers[key] = hit
        return hit

    def morphed(self, group, eye=None) -> tuple[np.ndarray, np.ndarray]:
        """World-space corners and normals (k*n, 3) of a group's instances, the one
        nearest ``eye`` first when it is given (a crowd then hides its own back rows
        from the depth test before they are textured).

        The blend is KeyframeMesh.morph's: frame a where t <= 0 or a == b, frame b
        where t >= 1, a + (b - a) * t between. (The 3x3 products are numpy matmuls
        of k small matrices, too small for OpenBLAS to start its threads.)
        """
        mesh, fa, fb, ts, mats = group
        a = np.asarray(fa, np.intp)
        b = np.asarray(fb, np.intp)
        t = np.asarray(ts, np.float32)
        m = np.stack([gl_rows(model) for model in mats])
        if eye is not None and len(a) > 1:
            d = m[:, 3, :3] - np.asarray(eye, np.float32)
            near_first = np.argsort(np.einsum("ij,ij->i", d, d), kind="stable")
            a, b, t, m = a[near_first], b[near_first], t[near_first], m[near_first]
        t = np.where(a != b, np.clip(t, 0.0, 1.0), 0.0).astype(np.float32)[:, None, None]
        whole = t[:, 0, 0] >= 1.0
        lin = np.ascontiguousarray(m[:, :3, :3])
        normal_lin = normal_rows(lin)
        va, vb, mix, verts, normals = self.buffers(mesh, len(a))
        for frames, mat, moved in ((mesh.vertices, lin, verts),
                                   (mesh.normals, normal_lin, normals)):
            np.take(frames, a, axis=0, out=va)
            np.take(frames, b, axis=0, out=vb)
            np.subtract(vb, va, out=mix)
            mix *= t
            mix += va
            if whole.any():
                mix[whole] = vb[whole]
            np.matmul(mix, mat, out=moved)
        verts += np.ascontiguousarray(m[:, 3, :3])[:, None, :]
        return verts.reshape(-1, 3), normals.reshape(-1, 3)  # (GL copies them at the draw)

    def flush(self, renderer, material: tuple) -> None:
        """Draw every queued instance, one array draw per group, and empty the queue.

        ``material`` is the ``GLState.set_surface`` arguments of the default style,
        the one the queued instances were drawn in."""
        if not self.groups:
            return
        groups, self.groups = self.groups, {}
        st = renderer.state
        lit_before = st.lighting
        st.set_blend(None)  # the opaque pass's
        rawgl.glMatrixMode(GL.GL_MODELVIEW)
        rawgl.glPushMatrix()
        rawgl.glEnableClientState(GL.GL_VERTEX_ARRAY)
        rawgl.glEnableClientState(GL.GL_NORMAL_ARRAY)
        rawgl.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        few = {key: g for key, g in groups.items() if len(g[1]) < MIN_BATCH}
        for (_, texture, lit), (mesh, fa, fb, ts, models) in few.items():
            st.set_lighting(lit)
            st.bind(texture)
            st.set_surface(*material)
            # KeyframeMesh.draw's draw, with the arrays switched on once for them all
            # and the texture coordinates, the same for every instance, pointed at once
            # (raw calls on addresses the mesh keeps: a PyOpenGL pointer or draw call
            # costs about 20,000 instructions, a raw one 3,000; GL reads the client
            # arrays at the draw, before the next instance's blend overwrites them)
            rawgl.glTexCoordPointer(2, GL.GL_FLOAT, 0, mesh.texcoords_p)
            count = len(mesh.indices)
            for a, b, t, model in zip(fa, fb, ts, models, strict=True):
                load_matrix(renderer.view * model)
                verts, normals = mesh.morph_pointers(a, b, t)
                rawgl.glVertexPointer(3, GL.GL_FLOAT, 0, verts)
                rawgl.glNormalPointer(GL.GL_FLOAT, 0, normals)
                rawgl.glDrawElements(GL.GL_TRIANGLES, count, GL.GL_UNSIGNED_INT,
                                     mesh.indices_p)
        load_matrix(renderer.view)
        for (_, texture, lit), group in groups.items():
            if len(group[1]) < MIN_BATCH:
                continue
            verts, normals = self.morphed(group, tuple(renderer.eye))
            idx, tex = self.tiled(group[0], len(group[1]))
            st.set_lighting(lit)
            st.bind(texture)
            st.set_surface(*material)
            GL.glVertexPointer(3, GL.GL_FLOAT, 0, verts)
            GL.glNormalPointer(GL.GL_FLOAT, 0, normals)
            GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, tex)
            GL.glDrawElements(GL.GL_TRIANGLES, len(idx), GL.GL_UNSIGNED_INT, idx)
        rawgl.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        rawgl.glDisableClientState(GL.GL_NORMAL_ARRAY)
        rawgl.glDisableClientState(GL.GL_VERTEX_ARRAY)
        rawgl.glPopMatrix()
        if lit_before is not None:
            st.set_lighting(lit_before)
