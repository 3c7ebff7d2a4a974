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


SIMPLE_OBJ_SKIP = ("#", "o", "g", "s")  # statements the simple reader may ignore


def read_simple_obj(text: str):
    """The arrays of an OBJ in the form the project writes, else None.

    That form (game/assetgen/meshes.py) is ``v``, ``vt`` and ``vn`` lines of equal
    count and triangles ``f a/a/a b/b/b c/c/c`` whose three indices agree. Read here it
    gives exactly the arrays trimesh gives, without importing trimesh (about 0.1 s of
    the game's start); any other OBJ goes to trimesh.
    """
    v, vt, vn, faces = [], [], [], []
    try:
        for line in text.splitlines():
            parts = line.split()
            if not parts or parts[0].startswith("#") or parts[0] in SIMPLE_OBJ_SKIP:
                continue
            tag = parts[0]
            if tag == "v" and len(parts) == 4:
                v.append(parts[1:])
            elif tag == "vt" and len(parts) == 3:
                vt.append(parts[1:])
            elif tag == "vn" and len(parts) == 4:
                vn.append(parts[1:])
            elif tag == "f" and len(parts) == 4:
                corner = []
                for c in parts[1:]:
                    a, b, n = c.split("/")
                    if not a == b == n:
                        return None
                    corner.append(int(a) - 1)
                faces.append(corner)
            else:
                return None
        if not faces or not len(v) == len(vt) == len(vn):
            return None
        faces = np.array(faces, np.int64)
        if faces.min() < 0 or faces.max() >= len(v):
            return None
        return (np.array(v, np.float32), np.array(vn, np.float32),
                np.array(vt, np.float32), faces.astype(np.uint32))
    except ValueError:  # a number that is not one: let trimesh say what is wrong
        return None


def load_obj(path: Path):
    """Read an OBJ: (vertices, normals, uvs or None, faces) as numpy arrays.

    The project's own simple form is read directly; anything else with trimesh.
    """
    try:
        with open(path, "rb") as f:
            data = f.read()
    except FileNotFoundError:
        raise UserError(f"{path}: mesh file not found") from None
    except OSError as exc:
        raise UserError(f"{path}: cannot read the mesh ({exc.strerror})") from None
    try:
        simple = read_simple_obj(data.decode("utf-8"))
    except UnicodeDecodeError:
        simple = None
    if simple is not None:
        return simple
    import io

    import trimesh

    try:
        mesh = trimesh.load(io.BytesIO(data), file_type="obj", process=False,
                            maintain_order=True, skip_materials=True)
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
