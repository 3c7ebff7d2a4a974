"""Static geometry compiled once into display lists: OBJ meshes, spheres, terrain.

The vertex data is handed to GL through client arrays while the list compiles:
``glDrawElements`` inside ``glNewList`` copies the data into the list, so drawing
it later is one ``glCallList`` with no Python per vertex.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from OpenGL import GL, GLU

from game.core.errors import UserError


class ListCache:
    """Display-list names by key; ``release()`` frees them all (a level unload)."""

    def __init__(self):
        self.names: dict = {}
        self.keep: dict = {}  # objects keyed by id() stay referenced so ids stay unique

    def get(self, key, compile_fn, keep=None) -> int:
        """The list for ``key``, compiling it with ``compile_fn()`` on first use."""
        lst = self.names.get(key)
        if lst is None:
            lst = int(GL.glGenLists(1))
            GL.glNewList(lst, GL.GL_COMPILE)
            try:
                compile_fn()
            finally:
                GL.glEndList()
            self.names[key] = lst
            if keep is not None:
                self.keep[key] = keep
        return lst

    def release(self) -> None:
        for lst in self.names.values():
            GL.glDeleteLists(lst, 1)
        self.names, self.keep = {}, {}


def load_obj(path: Path):
    """Read an OBJ with trimesh: (vertices, normals, uvs or None, faces) as numpy arrays."""
    import trimesh

    try:
        with open(path, "rb") as f:
            mesh = trimesh.load(
                f, file_type="obj", process=False, maintain_order=True, skip_materials=True
            )
    except FileNotFoundError:
        raise UserError(f"{path}: mesh file not found") from None
    except Exception as exc:  # trimesh raises many kinds on a broken file
        raise UserError(f"{path}: not a readable OBJ mesh ({type(exc).__name__})") from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise UserError(f"{path}: OBJ file holds no triangle mesh")
    uv = getattr(mesh.visual, "uv", None)
    uv = None if uv is None or len(uv) != len(mesh.vertices) else np.asarray(uv, np.float32)
    vertices, faces = np.asarray(mesh.vertices, np.float32), np.asarray(mesh.faces, np.intp)
    if not np.isfinite(vertices).all():
        raise UserError(f"{path}: OBJ vertex coordinates must be finite numbers")
    with open(path, "rb") as f:
        has_normals = b"\nvn " in b"\n" + f.read()
    if has_normals:  # the file's own normals
        normals = np.asarray(mesh.vertex_normals, np.float32)
    else:  # trimesh would need scipy here, print a traceback and then loop in Python
        from game.md2.model import vertex_normals

        normals = vertex_normals(vertices[None], faces)[0]
    return vertices, normals, uv, faces.astype(np.uint32)


def draw_arrays_indexed(vertices, normals, uvs, faces) -> None:
    """Draw (or compile, inside glNewList) an indexed triangle mesh from numpy arrays."""
    vertices = np.ascontiguousarray(vertices, np.float32)
    normals = np.ascontiguousarray(normals, np.float32)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, vertices)
    GL.glNormalPointer(GL.GL_FLOAT, 0, normals)
    if uvs is not None:
        uvs = np.ascontiguousarray(uvs, np.float32)
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, uvs)
    idx = np.ascontiguousarray(faces, np.uint32).ravel()
    GL.glDrawElements(GL.GL_TRIANGLES, len(idx), GL.GL_UNSIGNED_INT, idx)
    GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)
    GL.glDisableClientState(GL.GL_NORMAL_ARRAY)
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)


def unit_sphere(quadric, slices: int, stacks: int, inside: bool) -> None:
    """A GLU sphere of radius 1 with normals and texture coordinates."""
    GLU.gluQuadricOrientation(quadric, GLU.GLU_INSIDE if inside else GLU.GLU_OUTSIDE)
    GLU.gluSphere(quadric, 1.0, slices, stacks)
    GLU.gluQuadricOrientation(quadric, GLU.GLU_OUTSIDE)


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
    a = (np.arange(ny - 1)[:, None] * nx + np.arange(nx - 1)[None, :]).ravel()
    b, c, d = a + 1, a + nx + 1, a + nx  # counter-clockwise seen from above (+Z)
    faces = np.stack([np.stack([a, b, c], 1), np.stack([a, c, d], 1)], 1).reshape(-1, 3)
    return verts, normals, uvs, faces.astype(np.uint32)
