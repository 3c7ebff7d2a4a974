"""An MD2 model ready to draw: unrolled triangle corners per frame, in engine space.

The one place where Quake's conventions become the engine's:

* Axes: Quake is Z-up with models facing +X, exactly as the engine (game/__init__.py),
  so positions keep their axes. Quake units are multiplied by ``scale`` (metres per
  file unit; 1.0 keeps file units).
* Winding: Quake triangles are clockwise seen from outside; the engine (and GL's
  default front face) wants counter-clockwise, so each triangle's corners are taken
  in the order (0, 2, 1).
* Texture coordinates: MD2 st are skin pixels with t growing down the image; the
  renderer uploads images bottom row first (GL's convention), so a corner gets
  (s / skinwidth, 1 - t / skinheight). Dividing by the header's size (not the
  image's) keeps the mapping right when the skin image has another size.

Normals are computed from the geometry of each frame (area-weighted vertex normals),
not taken from Quake's 162-entry table.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from game.md2.clips import clips_from_names
from game.md2.format import Md2, read_md2

CCW = (0, 2, 1)  # corner order that turns a clockwise Quake triangle counter-clockwise


class Md2Model:
    """Frames of unrolled corners (K = 3 * triangles) with texcoords and clips.

    ``texcoords`` (K, 2) float32; ``morph(a, b, t)`` -> (vertices, normals), each
    (K, 3) float32; ``skin`` a texture name; ``clips`` name -> (first, last).
    """

    def __init__(self, md2: Md2, skin: str | None = None, scale: float = 1.0, name="<md2>"):
        self.name = name
        self.md2 = md2
        self.scale = float(scale)
        corners_xyz = md2.tri_xyz[:, CCW].reshape(-1).astype(np.intp)
        corners_st = md2.tri_st[:, CCW].reshape(-1).astype(np.intp)
        st = md2.st[corners_st].astype(np.float32)
        self.texcoords = np.empty((len(st), 2), np.float32)
        self.texcoords[:, 0] = st[:, 0] / np.float32(md2.skin_width)
        self.texcoords[:, 1] = 1.0 - st[:, 1] / np.float32(md2.skin_height)
        tris = md2.tri_xyz[:, CCW].astype(np.intp)
        pos = np.stack([f.positions() for f in md2.frames]) * np.float32(self.scale)
        self.frame_vertices = pos  # (F, N, 3) float32, per file vertex
        self.vertices = np.ascontiguousarray(pos[:, corners_xyz])  # (F, K, 3)
        self.normals = np.ascontiguousarray(vertex_normals(pos, tris)[:, corners_xyz])
        self.frame_names = [f.name for f in md2.frames]
        self.clips = clips_from_names(self.frame_names)
        if skin is None and md2.skins:
            skin = Path(md2.skins[0].replace("\\", "/")).stem
        self.skin = skin

    @classmethod
    def load(cls, path: str | os.PathLike, skin: str | None = None, scale: float = 1.0):
        """Read, validate and convert an MD2 file."""
        return cls(read_md2(path), skin=skin, scale=scale, name=str(path))

    @property
    def num_frames(self) -> int:
        return len(self.vertices)

    def morph(self, a: int, b: int, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Corners and normals between frames a and b, linear in t in [0, 1]."""
        va, vb = self.vertices[a], self.vertices[b]
        if t <= 0.0 or a == b:
            return va, self.normals[a]
        if t >= 1.0:
            return vb, self.normals[b]
        tt = np.float32(t)
        verts = va + (vb - va) * tt
        n = self.normals[a] + (self.normals[b] - self.normals[a]) * tt
        length = np.linalg.norm(n, axis=1, keepdims=True)
        n /= np.where(length > 0, length, np.float32(1.0))
        return verts, n

    def bbox(self, frame: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """(min, max) corners of one frame in engine space (after ``scale``)."""
        v = self.frame_vertices[frame]
        return v.min(axis=0), v.max(axis=0)


def vertex_normals(positions: np.ndarray, tris: np.ndarray) -> np.ndarray:
    """(F, N, 3) unit vertex normals from (F, N, 3) positions and CCW (T, 3) triangles.

    The cross product's length is twice the triangle's area, so the sum weights each
    face by its area. A vertex no triangle uses gets (0, 0, 1).
    """
    p0, p1, p2 = (positions[:, tris[:, k]] for k in range(3))
    face = np.cross(p1 - p0, p2 - p0)  # (F, T, 3)
    frames, n = positions.shape[:2]
    out = np.zeros_like(positions)
    flat = out.reshape(-1, 3)
    base = (np.arange(frames) * n)[:, None]
    for k in range(3):
        np.add.at(flat, (base + tris[None, :, k]).ravel(), face.reshape(-1, 3))
    length = np.linalg.norm(out, axis=2, keepdims=True)
    up = np.zeros_like(out)
    up[..., 2] = 1.0
    return np.where(length > 1e-20, out / np.where(length > 0, length, 1.0), up).astype(
        np.float32
    )
