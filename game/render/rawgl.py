"""Raw GL entry points for the calls a frame makes by the dozen.

PyOpenGL's wrapped functions convert their arguments in Python and ask GL for an
error after each call (a second call into the driver): several thousand
instructions a call, where the ctypes function alone costs a fraction of it, and a
frame at 80x60 makes about a hundred such calls. The ones here take enums, numbers
and names the renderer made itself, where an error can only be a bug of the
renderer's (the render tests would see its picture); calls that take arrays, or
whose arguments come from a level, stay on PyOpenGL's checked functions.
"""

from __future__ import annotations

from OpenGL.raw.GL.VERSION.GL_1_0 import (
    glBlendFunc,
    glCallList,
    glClear,
    glClearColor,
    glColor4f,
    glDepthMask,
    glDepthRange,
    glDisable,
    glEnable,
    glFogf,
    glFogi,
    glLightModeli,
    glLineWidth,
    glLoadIdentity,
    glMaterialf,
    glMaterialfv,
    glMatrixMode,
    glPopAttrib,
    glPopMatrix,
    glPushAttrib,
    glPushMatrix,
    glViewport,
)
from OpenGL.raw.GL.VERSION.GL_1_1 import (
    glBindTexture,
    glDisableClientState,
    glEnableClientState,
)

__all__ = ["glBindTexture", "glBlendFunc", "glCallList", "glClear", "glClearColor",
           "glColor4f", "glDepthMask", "glDepthRange", "glDisable", "glDisableClientState",
           "glEnable", "glEnableClientState", "glFogf", "glFogi", "glLightModeli",
           "glLineWidth", "glLoadIdentity", "glMaterialf", "glMaterialfv", "glMatrixMode",
           "glPopAttrib", "glPopMatrix", "glPushAttrib", "glPushMatrix", "glViewport"]
