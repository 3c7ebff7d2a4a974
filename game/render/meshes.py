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
from game.core.objmesh import read_obj, read_simple_obj

__all__ = ["ListCache", "draw_arrays_indexed", "load_obj", "read_simple_obj", "unit_sphere"]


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
    """Read an OBJ: (vertices, normals, uvs or None, faces) as numpy arrays; UserError
    naming the file when the level check (the same reader) would have refused it."""
    try:
        vertices, normals, uvs, faces = read_obj(path)
    except FileNotFoundError:
        raise UserError(f"{path}: mesh file not found") from None
    except OSError as exc:
        raise UserError(f"{path}: cannot read the mesh ({exc.strerror})") from None
    except ValueError as exc:
        raise UserError(f"{path}: {exc}") from None
    if normals is None:  # the file has none: by area-weighted face normals
        from game.md2.model import vertex_normals

        normals = vertex_normals(vertices[None], faces.astype(np.intp))[0]
    return vertices, normals, uvs, faces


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
