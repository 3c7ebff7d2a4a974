"""Open geometry: triangles and quads from numpy arrays, drawn through client arrays.

``GLRenderer.triangles`` and ``quads`` come here. Arrays are checked once per call
(shapes must match the vertex count; a mistake is a ValueError naming the array),
converted to contiguous float32 and handed to GL; with ``static`` the same draw is
compiled into a display list the first time and replayed from then on.
"""

from __future__ import annotations

import ctypes

import numpy as np
from OpenGL import GL

from game.render import rawgl

MODES = {3: GL.GL_TRIANGLES, 4: GL.GL_QUADS}


def _array(a, name: str, n: int | None, widths: tuple[int, ...]) -> np.ndarray | None:
    if a is None:
        return None
    a = np.ascontiguousarray(a, np.float32)
    if a.ndim != 2 or a.shape[1] not in widths or (n is not None and len(a) != n):
        want = "|".join(str(w) for w in widths)
        rows = "N" if n is None else str(n)
        raise ValueError(f"{name}: expected a ({rows}, {want}) array, got shape {a.shape}")
    return a


def checked_arrays(corners: int, vertices, normals, texcoords, colors, indices):
    """The arrays as contiguous float32 (indices uint32), shapes checked."""
    verts = _array(vertices, "vertices", None, (3,))
    n = len(verts)
    normals = _array(normals, "normals", n, (3,))
    texcoords = _array(texcoords, "texcoords", n, (2,))
    colors = _array(colors, "colors", n, (3, 4))
    if indices is not None:
        idx = np.asarray(indices)
        if idx.ndim != 2 or idx.shape[1] != corners:
            raise ValueError(f"indices: expected an (M, {corners}) array, got shape {idx.shape}")
        if idx.size and (idx.min() < 0 or idx.max() >= n):
            raise ValueError(f"indices: must lie in 0..{n - 1}")
        indices = np.ascontiguousarray(idx, np.uint32).ravel()
    elif n % corners:
        raise ValueError(f"vertices: {n} is not a multiple of {corners}")
    return verts, normals, texcoords, colors, indices


def draw_arrays(corners: int, verts, normals, texcoords, colors, indices) -> None:
    """One draw call (or its compilation, inside glNewList) from checked arrays."""
    arrays = [(GL.GL_VERTEX_ARRAY, verts, lambda a: GL.glVertexPointer(3, GL.GL_FLOAT, 0, a))]
    if normals is not None:
        arrays.append((GL.GL_NORMAL_ARRAY, normals,
                       lambda a: GL.glNormalPointer(GL.GL_FLOAT, 0, a)))
    if texcoords is not None:
        arrays.append((GL.GL_TEXTURE_COORD_ARRAY, texcoords,
                       lambda a: GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, a)))
    if colors is not None:
        arrays.append((GL.GL_COLOR_ARRAY, colors,
                       lambda a: GL.glColorPointer(a.shape[1], GL.GL_FLOAT, 0, a)))
    for kind, data, pointer in arrays:
        rawgl.glEnableClientState(kind)
        pointer(data)
    if indices is not None:
        GL.glDrawElements(MODES[corners], len(indices), GL.GL_UNSIGNED_INT, indices)
    else:
        GL.glDrawArrays(MODES[corners], 0, len(verts))
    for kind, _, _ in arrays:
        rawgl.glDisableClientState(kind)


class KeyframeMesh:
    """An MD2 model's frames reduced to their distinct corners, drawn indexed.

    An MD2 model unrolls every triangle's corners (``model.vertices``, ``normals``:
    (F, K, 3)), so a vertex shared by six triangles is morphed and lit six times.
    Corners equal in every frame (position, normal and texture coordinate) are kept
    once here and the triangles index them: the same maths on fewer rows (a third
    fewer for the troll), hence the same picture for less work.
    """

    def __init__(self, model):
        verts = np.asarray(model.vertices, np.float32)
        normals = np.asarray(model.normals, np.float32)
        tex = np.asarray(model.texcoords, np.float32)
        frames, k, _ = verts.shape
        rows = np.concatenate([verts.transpose(1, 0, 2).reshape(k, -1),
                               normals.transpose(1, 0, 2).reshape(k, -1), tex], axis=1)
        _, first, inverse = np.unique(rows, axis=0, return_index=True, return_inverse=True)
        self.model = model  # held, so that the id this is cached under stays its own
        self.vertices = np.ascontiguousarray(verts[:, first])
        self.normals = np.ascontiguousarray(normals[:, first])
        self.texcoords = np.ascontiguousarray(tex[first])
        self.indices = np.ascontiguousarray(inverse.ravel(), np.uint32)
        # For the MD2 batch's raw calls (:meth:`morph_pointers`): addresses taken once,
        # as ``arr.ctypes.data`` costs about 11,000 instructions, of arrays this mesh
        # holds for its life, and two arrays a blend is written into.
        self._blend = (np.empty_like(self.vertices[0]), np.empty_like(self.normals[0]))
        self._blend_p = tuple(ctypes.c_void_p(x.ctypes.data) for x in self._blend)
        self._frames_at = (self.vertices.ctypes.data, self.normals.ctypes.data)
        self._frame_bytes = (self.vertices.strides[0], self.normals.strides[0])
        self.texcoords_p = ctypes.c_void_p(self.texcoords.ctypes.data)
        self.indices_p = ctypes.c_void_p(self.indices.ctypes.data)

    def morph(self, a: int, b: int, t: float):
        """Distinct corners and normals between frames a and b (Md2Model.morph's maths).

        The blended normals are left unnormalised: the renderer keeps GL_NORMALIZE
        on (objects scale their models), so GL makes them unit after the transform
        anyway, and the square root per corner would be done twice.
        """
        va, vb = self.vertices[a], self.vertices[b]
        if t <= 0.0 or a == b:
            return va, self.normals[a]
        if t >= 1.0:
            return vb, self.normals[b]
        tt = np.float32(t)
        verts = vb - va
        verts *= tt
        verts += va
        na = self.normals[a]
        n = self.normals[b] - na
        n *= tt
        n += na
        return verts, n

    def morph_pointers(self, a: int, b: int, t: float) -> tuple:
        """:meth:`morph`'s corners and normals (the same values, by the same maths) as
        two addresses for a draw made before the next call: a frame's rows of this
        mesh's arrays, or the blend written into its blend arrays."""
        frames = range(len(self.vertices))
        a, b = frames[a], frames[b]  # morph's indexing: from the end, or IndexError
        if t <= 0.0 or a == b or t >= 1.0:
            k = a if t <= 0.0 or a == b else b
            (v0, n0), (dv, dn) = self._frames_at, self._frame_bytes
            return v0 + k * dv, n0 + k * dn
        verts, n = self._blend
        tt = np.float32(t)
        for frames_of, out in ((self.vertices, verts), (self.normals, n)):
            np.subtract(frames_of[b], frames_of[a], out=out)
            out *= tt
            out += frames_of[a]
        return self._blend_p

    def draw(self, a: int, b: int, t: float) -> None:
        verts, normals = self.morph(a, b, t)
        draw_arrays(3, verts, normals, self.texcoords, None, self.indices)


def gl_rows(m) -> np.ndarray:
    """A glm matrix as numpy with rows = its columns (GL's order): ``v @ a`` applies it
    to row vectors v, and row 3 of a mat4 is the translation. (``np.asarray`` of a glm
    matrix is the matrix as written, row by row.)"""
    return np.asarray(m, np.float32).T


def transform_rows(v: np.ndarray, a: np.ndarray, offset=None) -> np.ndarray:
    """``v @ a[:3, :3] (+ offset)`` for (N, 3) rows, without a BLAS call (numpy hands
    float32 matmuls to OpenBLAS, whose idle threads then spin beside the rasteriser)."""
    out = v[:, 0:1] * a[0, :3]
    out += v[:, 1:2] * a[1, :3]
    out += v[:, 2:3] * a[2, :3]
    if offset is not None:
        out += offset
    return out
