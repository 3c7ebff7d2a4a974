"""Solid primitives for hierarchical figures: a box and a capped cylinder.

In the opaque pass each is queued in the shape batch (:mod:`game.render.shapebatch`)
and drawn with every other part of its style in one array draw at the pass's end.
In the transparent pass (or with the renderer's ``batch_md2`` off) each is a unit
shape compiled once into a display list and scaled by its matrix (GL_NORMALIZE
keeps the lighting right under non-uniform scales), with as many slices as its size
on screen needs (:mod:`game.render.detail`). A mixin of
:class:`game.render.renderer.GLRenderer`, which provides ``lists``, ``quadric``,
``bind``, ``_surface``, ``load_model`` and the batch.
"""

from __future__ import annotations

from OpenGL import GL, GLU
from pyglm import glm

from game.render.detail import round_detail
from game.render.glstate import as4
from game.render.meshes import draw_arrays_indexed
from game.render.solids import unit_box

NO_GLOW = (0.0, 0.0, 0.0)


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

    def queue_shape(self, kind: str, detail: tuple, m: glm.mat4, color, emission=NO_GLOW) -> bool:
        """Queue an untextured solid in the shape batch, if the opaque pass batches;
        whether it did (else the caller draws it at once)."""
        if not self.batch_md2 or self._transparent:
            return False
        spec, shininess, glow = self._style[:3]
        if emission != NO_GLOW:
            glow = tuple(a + b for a, b in zip(glow, emission, strict=False))
        self.shapes.add(kind, detail, m, as4(color),
                        (glow, spec, shininess, self.state.lighting is not False))
        return True

    def box(self, size, color=(1.0, 1.0, 1.0, 1.0)) -> None:
        """A lit box centred on the origin; ``size`` its extents (a number or x, y, z), units."""
        m = glm.scale(self.model, size if type(size) is glm.vec3 else glm.vec3(size))
        if self.queue_shape("box", (), m, color):
            return
        lst = self.lists.names.get(("box",))
        if lst is None:
            lst = self.lists.get(("box",), lambda: draw_arrays_indexed(*unit_box()))
        self.bind(None)
        self._surface(color)
        self.load_model(m)
        GL.glCallList(lst)

    def cylinder(self, radius: float, length: float, color=(1.0, 1.0, 1.0, 1.0),
                 slices: int = 16) -> None:
        """A lit, capped cylinder along z, centred on the origin, units."""
        m = glm.scale(self.model, glm.vec3(float(radius), float(radius), float(length)))
        slices = int(slices)
        if self.queue_shape("cylinder", (slices,), m, color):
            return
        slices = round_detail(slices, self._radius_px(1.0, m), self.sphere_error_px)
        key = ("cylinder", slices)
        lst = self.lists.names.get(key)
        if lst is None:
            lst = self.lists.get(key, lambda: unit_cylinder(self.quadric, slices))
        self.bind(None)
        self._surface(color)
        self.load_model(m)
        GL.glCallList(lst)
