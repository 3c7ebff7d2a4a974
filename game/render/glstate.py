"""What the renderer last told GL, so that repeating a value costs no GL call.

Objects draw one after another with mostly the same texture, material and switches:
a hundred spheres of one kind set the same material a hundred times, and a
``glMaterialfv`` from Python costs several microseconds (more than drawing a small
mesh's list takes to queue). :class:`GLState` remembers the last texture binding,
the texture, lighting and blending switches, the blend function, the material and
the current colour, and issues a GL call only when a value changes.

The memory is only right while every change goes through it. Code that changes GL
state behind its back (``glPushAttrib``/``glPopAttrib``, the HUD and sky, which
bind their own textures, uploads, display-list compiles, colour arrays) calls
:meth:`GLState.forget` afterwards; every frame starts with it too.
"""

from __future__ import annotations

import numpy as np
from OpenGL import GL
from OpenGL.raw.GL.VERSION.GL_1_0 import glLoadMatrixf as _load
from OpenGL.raw.GL.VERSION.GL_1_0 import glMultMatrixf as _mult
from pyglm import glm

BLEND_FUNCS = {  # the transparent pass's modes (see RecordingRenderer.blend)
    "add": (GL.GL_SRC_ALPHA, GL.GL_ONE),
    "alpha": (GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA),
}


def as4(c, a=1.0) -> tuple:
    """A colour as an (r, g, b, a) tuple; (r, g, b) gets alpha ``a``."""
    if type(c) is tuple and len(c) == 4:
        return c
    c = tuple(float(x) for x in c)
    return c if len(c) == 4 else (*c[:3], a)


def load_matrix(m: glm.mat4) -> None:
    """glLoadMatrixf of a glm matrix: its memory is GL's column-major order already, so
    it goes as a pointer (a numpy copy and PyOpenGL's array checks cost more than
    the call)."""
    _load(glm.value_ptr(m))


def mult_matrix(m: glm.mat4) -> None:
    """glMultMatrixf of a glm matrix (see :func:`load_matrix`)."""
    _mult(glm.value_ptr(m))


def floats4(c, a=1.0) -> np.ndarray:
    """A colour as a float32 (r, g, b, a) array: PyOpenGL takes one in a fraction of
    the time it spends turning a tuple into one (about 3 against 13 microseconds)."""
    return np.array(as4(c, a), np.float32)


class GLState:
    """The cached switches, binding, blend function, material and colour."""

    def __init__(self):
        self.forget()

    def forget(self) -> None:
        """Assume nothing about GL's state: the next setting of each value is issued."""
        self.texture = None  # bound GL texture name, 0 for "texturing off"
        self.lighting = None
        self.blending = None
        self.blend_func = None
        self.surface = None  # the last material key
        self.color = None
        self.line_width = None

    def bind(self, name: int) -> None:
        """Texture ``name`` bound and texturing on; 0: texturing off."""
        if name == self.texture:
            return
        if name:
            if not self.texture:
                GL.glEnable(GL.GL_TEXTURE_2D)
            GL.glBindTexture(GL.GL_TEXTURE_2D, name)
        else:
            GL.glDisable(GL.GL_TEXTURE_2D)
        self.texture = name

    def set_lighting(self, on: bool) -> None:
        if on is not self.lighting:
            (GL.glEnable if on else GL.glDisable)(GL.GL_LIGHTING)
            self.lighting = on

    def set_blend(self, mode: str | None) -> None:
        """Blending off (None), or on with a mode of :data:`BLEND_FUNCS`."""
        on = mode is not None
        if on is not self.blending:
            (GL.glEnable if on else GL.glDisable)(GL.GL_BLEND)
            self.blending = on
        if on:
            func = BLEND_FUNCS[mode]
            if func != self.blend_func:
                GL.glBlendFunc(*func)
                self.blend_func = func

    def set_color(self, c: tuple) -> None:
        if c != self.color:
            GL.glColor4f(*c)
            self.color = c

    def set_line_width(self, width: float) -> None:
        if width != self.line_width:
            GL.glLineWidth(width)
            self.line_width = width

    def set_surface(self, color, emission, specular, shininess) -> None:
        """glMaterial for both faces: ambient and diffuse from ``color``; and glColor."""
        key = (color, emission, specular, shininess)
        if key == self.surface:
            return
        c = as4(color)
        last = self.surface
        if last is None or last[0] != color:
            GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT_AND_DIFFUSE,
                            np.array(c, np.float32))
        if last is None or last[2] != specular:
            GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR,
                            np.array(as4(specular), np.float32))
        if last is None or last[3] != shininess:
            GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, float(shininess))
        if last is None or last[1] != emission:
            GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_EMISSION,
                            np.array(as4(emission), np.float32))
        self.surface = key
        self.set_color(c)
