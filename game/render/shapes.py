"""Solid primitives for hierarchical figures: a box and a capped cylinder.

Each is a unit shape compiled once into a display list and scaled on the matrix
stack (GL_NORMALIZE keeps the lighting right under non-uniform scales). A mixin of
:class:`game.render.renderer.GLRenderer`, which provides ``lists``, ``quadric``,
``bind`` and ``_surface``.
"""

from __future__ import annotations

import numpy as np
from OpenGL import GL, GLU
from pyglm import glm

from game.render.meshes import draw_arrays_indexed

# each face: outward normal, then two edge directions whose cross product is the normal
_FACES = [((1, 0, 0), (0, 1, 0), (0, 0, 1)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
          ((0, 1, 0), (0, 0, 1), (1, 0, 0)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
          ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (0, 1, 0), (1, 0, 0))]


def unit_box_arrays():
    """(vertices, normals, uvs, faces) of a cube of side 1 centred on the origin."""
    verts, norms, uvs, tris = [], [], [], []
    for n, a, b in _FACES:
        n, a, b = np.array(n, float), np.array(a, float), np.array(b, float)
        base = len(verts)
        for u, v in ((0, 0), (1, 0), (1, 1), (0, 1)):
            verts.append(n * 0.5 + a * (u - 0.5) + b * (v - 0.5))
            norms.append(n)
            uvs.append((u, v))
        tris += [(base, base + 1, base + 2), (base, base + 2, base + 3)]
    return (np.array(verts, np.float32), np.array(norms, np.float32),
            np.array(uvs, np.float32), np.array(tris, np.uint32))


def unit_cylinder(quadric, slices: int) -> None:
    """A cylinder of radius 1 and length 1 along z, centred, with both ends closed."""
    GL.glPushMatrix()
    GL.glTranslatef(0.0, 0.0, -0.5)
    GLU.gluCylinder(quadric, 1.0, 1.0, 1.0, slices, 1)
    GL.glPushMatrix()
    GL.glRotatef(180.0, 1.0, 0.0, 0.0)  # the bottom cap faces down
    GLU.gluDisk(quadric, 0.0, 1.0, slices, 1)
    GL.glPopMatrix()
    GL.glTranslatef(0.0, 0.0, 1.0)
    GLU.gluDisk(quadric, 0.0, 1.0, slices, 1)
    GL.glPopMatrix()


class ShapeMixin:
    """``box`` and ``cylinder`` of the drawing interface."""

    def box(self, size, color=(1.0, 1.0, 1.0, 1.0)) -> None:
        """A lit box centred on the origin; ``size`` its extents (a number or x, y, z), units."""
        s = glm.vec3(size)
        lst = self.lists.names.get(("box",))
        if lst is None:
            lst = self.lists.get(("box",), lambda: draw_arrays_indexed(*unit_box_arrays()))
        self.bind(None)
        self._surface(color)
        GL.glPushMatrix()
        GL.glScalef(s.x, s.y, s.z)
        GL.glCallList(lst)
        GL.glPopMatrix()

    def cylinder(self, radius: float, length: float, color=(1.0, 1.0, 1.0, 1.0),
                 slices: int = 16) -> None:
        """A lit, capped cylinder along z, centred on the origin, units."""
        key = ("cylinder", int(slices))
        lst = self.lists.names.get(key)
        if lst is None:
            lst = self.lists.get(key, lambda: unit_cylinder(self.quadric, int(slices)))
        self.bind(None)
        self._surface(color)
        GL.glPushMatrix()
        GL.glScalef(float(radius), float(radius), float(length))
        GL.glCallList(lst)
        GL.glPopMatrix()
