"""OBJ meshes read into numpy arrays, for the level check and the renderer alike.

:func:`read_obj` is the one reader: the asset check (``game.core.assetcheck``) calls
it on every mesh a level names, and the renderer compiles what it returns, so a
mesh that validates is a mesh that draws. The project's own simple form
(``game/assetgen/meshes.py``) is read here directly; any other OBJ by trimesh.
Coordinates must be finite and fit a float32 (what GL is given): 1e39 is refused.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from game.core.assetcheck import quiet_stderr

FLOAT32_MAX = float(np.finfo(np.float32).max)  # the largest coordinate GL can be given


def _float32(values, what: str) -> np.ndarray:
    """Numbers (text or float64) as float32; ValueError if one is not finite or too big."""
    a = np.asarray(values, np.float64)
    if not np.isfinite(a).all():
        raise ValueError(f"OBJ {what} coordinates must be finite numbers (found nan or inf)")
    if a.size and np.abs(a).max() > FLOAT32_MAX:
        raise ValueError(f"OBJ {what} coordinate {np.abs(a).max():g} does not fit a 32-bit "
                         f"float (at most {FLOAT32_MAX:.4g})")
    return a.astype(np.float32)


def decoded_bytes(arrays) -> int:
    """Bytes of a mesh's arrays (the display list made from them holds as much)."""
    return sum(int(a.nbytes) for a in arrays if a is not None)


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
        return (_float32(v, "vertex"), _float32(vn, "normal"), _float32(vt, "texture"),
                faces.astype(np.uint32))
    except ValueError:  # a number that is not one: let trimesh say what is wrong
        return None


def read_obj(path: Path):
    """Read an OBJ: (vertices, normals or None, uvs or None, faces) as numpy arrays.

    The project's own simple form is read directly; anything else with trimesh.
    ValueError says what is wrong with the file (OSError: it cannot be read).
    """
    with open(path, "rb") as f:
        data = f.read()
    try:
        simple = read_simple_obj(data.decode("utf-8"))
    except UnicodeDecodeError:
        simple = None
    if simple is not None:
        return simple
    import io
    import logging

    import trimesh

    log = logging.getLogger("trimesh")
    disabled, log.disabled = log.disabled, True  # its warnings carry tracebacks
    try:
        with quiet_stderr():
            mesh = trimesh.load(io.BytesIO(data), file_type="obj", process=False,
                                maintain_order=True, skip_materials=True)
    except Exception as exc:  # trimesh raises many kinds on a broken file
        raise ValueError(f"not a readable OBJ mesh ({type(exc).__name__})") from None
    finally:
        log.disabled = disabled
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise ValueError("OBJ file holds no triangle mesh")
    faces = np.asarray(mesh.faces, np.intp)
    if faces.min() < 0 or faces.max() >= len(mesh.vertices):
        raise ValueError("OBJ face refers to a vertex that does not exist")
    vertices = _float32(np.asarray(mesh.vertices, np.float64), "vertex")
    uv = getattr(mesh.visual, "uv", None)
    uv = None if uv is None or len(uv) != len(mesh.vertices) else _float32(uv, "texture")
    normals = None  # none in the file: trimesh would need scipy, print a traceback and
    if b"\nvn " in b"\n" + data:  # loop in Python; the renderer makes them instead
        normals = _float32(np.asarray(mesh.vertex_normals, np.float64), "normal")
    return vertices, normals, uv, faces.astype(np.uint32)


