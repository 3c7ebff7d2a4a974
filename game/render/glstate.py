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
from pyglm import glm

from game.render import rawgl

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
    it goes as its bytes to the raw entry point (``glm.value_ptr``, a numpy copy and
    PyOpenGL's array checks each cost more than the call)."""
    rawgl.glLoadMatrixf(m.to_bytes())


def mult_matrix(m: glm.mat4) -> None:
    """glMultMatrixf of a glm matrix (see :func:`load_matrix`)."""
    rawgl.glMultMatrixf(m.to_bytes())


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
                rawgl.glEnable(GL.GL_TEXTURE_2D)
            rawgl.glBindTexture(GL.GL_TEXTURE_2D, name)
        else:
            rawgl.glDisable(GL.GL_TEXTURE_2D)
        self.texture = name

    def set_lighting(self, on: bool) -> None:
        if on is not self.lighting:
            (rawgl.glEnable if on else rawgl.glDisable)(GL.GL_LIGHTING)
            self.lighting = on

    def set_blend(self, mode: str | None) -> None:
        """Blending off (None), or on with a mode of :data:`BLEND_FUNCS`."""
        on = mode is not None
        if on is not self.blending:
            (rawgl.glEnable if on else rawgl.glDisable)(GL.GL_BLEND)
            self.blending = on
        if on:
            func = BLEND_FUNCS[mode]
            if func != self.blend_func:
                rawgl.glBlendFunc(*func)
                self.blend_func = func

    def set_color(self, c: tuple) -> None:
        if c != self.color:
            rawgl.glColor4f(*c)
            self.color = c

    def set_line_width(self, width: float) -> None:
        if width != self.line_width:
            rawgl.glLineWidth(width)
            self.line_width = width

    def set_surface(self, color, emission, specular, shininess) -> None:
        """glMaterial for both faces: ambient and diffuse from ``color``; and glColor."""
        key = (color, emission, specular, shininess)
        if key == self.surface:
            return
        c = as4(color)
        last = self.surface
        # raw glMaterialfv with the bytes of PyGLM vectors (see game.render.rawgl)
        face = GL.GL_FRONT_AND_BACK
        if last is None or last[0] != color:
            rawgl.glMaterialfv(face, GL.GL_AMBIENT_AND_DIFFUSE, glm.vec4(*c).to_bytes())
        if last is None or last[2] != specular:
            rawgl.glMaterialfv(face, GL.GL_SPECULAR, glm.vec4(*as4(specular)).to_bytes())
        if last is None or last[3] != shininess:
            rawgl.glMaterialf(face, GL.GL_SHININESS, float(shininess))
        if last is None or last[1] != emission:
            rawgl.glMaterialfv(face, GL.GL_EMISSION, glm.vec4(*as4(emission)).to_bytes())
        self.surface = key
        self.set_color(c)
