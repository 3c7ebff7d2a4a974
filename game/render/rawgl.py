"""Raw GL entry points for the calls a frame makes by the dozen.

PyOpenGL's wrapped functions convert their arguments in Python and ask GL for an
error after each call (a second call into the driver). Its "raw" functions
(``OpenGL.raw.GL``) still do both: each is a Python object whose ``__call__`` is
the ctypes function, with PyOpenGL's array types as argument types and
``glGetError`` as its ``errcheck``. The functions here are plain ctypes
prototypes of the same symbols in the library PyOpenGL loaded, with ctypes' own
argument types: about 3,500 instructions a ``glEnable`` against 5,300 through
``OpenGL.raw``, and a matrix given as ``mat.to_bytes()`` 3,200 against 15,900 for
``glm.value_ptr`` (whose ``ctypes.cast`` is itself a foreign call).

They take enums, numbers, names and pointers the renderer made itself, where an
error can only be a bug of the renderer's: nothing asks GL for errors after them
(PyOpenGL's checked calls later in a frame still report what is pending, and the
render tests look for none after a frame). Calls whose arguments come from a level
stay on PyOpenGL's checked functions. Pointer arguments are ``c_void_p``: bytes
(a PyGLM value's ``to_bytes()``, read during the call), an address, or a ctypes
pointer kept alive by the caller.
"""

from __future__ import annotations

import ctypes

from OpenGL import platform as _platform

_DLL = _platform.PLATFORM.GL  # the library PyOpenGL's own GL functions come from
_FUNCTION = _platform.PLATFORM.functionTypeFor(_DLL)  # its calling convention

_enum = _uint = _bits = ctypes.c_uint
_int = ctypes.c_int
_float = ctypes.c_float
_double = ctypes.c_double
_bool = ctypes.c_ubyte
_ptr = ctypes.c_void_p


def _entry(name: str, *argtypes):
    """The ctypes function ``name`` of PyOpenGL's GL library, returning nothing."""
    return _FUNCTION(None, *argtypes)((name, _DLL))


glBindTexture = _entry("glBindTexture", _enum, _uint)
glBlendFunc = _entry("glBlendFunc", _enum, _enum)
glCallList = _entry("glCallList", _uint)
glClear = _entry("glClear", _bits)
glClearColor = _entry("glClearColor", _float, _float, _float, _float)
glColor4f = _entry("glColor4f", _float, _float, _float, _float)
glColorPointer = _entry("glColorPointer", _int, _enum, _int, _ptr)
glDepthMask = _entry("glDepthMask", _bool)
glDepthRange = _entry("glDepthRange", _double, _double)
glDisable = _entry("glDisable", _enum)
glDisableClientState = _entry("glDisableClientState", _enum)
glDrawElements = _entry("glDrawElements", _enum, _int, _enum, _ptr)
glEnable = _entry("glEnable", _enum)
glEnableClientState = _entry("glEnableClientState", _enum)
glFogf = _entry("glFogf", _enum, _float)
glFogfv = _entry("glFogfv", _enum, _ptr)
glFogi = _entry("glFogi", _enum, _int)
glLightModelfv = _entry("glLightModelfv", _enum, _ptr)
glLightModeli = _entry("glLightModeli", _enum, _int)
glLightfv = _entry("glLightfv", _enum, _enum, _ptr)
glLineWidth = _entry("glLineWidth", _float)
glLoadIdentity = _entry("glLoadIdentity")
glLoadMatrixf = _entry("glLoadMatrixf", _ptr)
glMaterialf = _entry("glMaterialf", _enum, _enum, _float)
glMaterialfv = _entry("glMaterialfv", _enum, _enum, _ptr)
glMatrixMode = _entry("glMatrixMode", _enum)
glMultMatrixf = _entry("glMultMatrixf", _ptr)
glNormalPointer = _entry("glNormalPointer", _enum, _int, _ptr)
glPixelStorei = _entry("glPixelStorei", _enum, _int)
glPopAttrib = _entry("glPopAttrib")
glPopMatrix = _entry("glPopMatrix")
glPushAttrib = _entry("glPushAttrib", _bits)
glPushMatrix = _entry("glPushMatrix")
glReadPixels = _entry("glReadPixels", _int, _int, _int, _int, _enum, _enum, _ptr)
glTexCoordPointer = _entry("glTexCoordPointer", _int, _enum, _int, _ptr)
glVertexPointer = _entry("glVertexPointer", _int, _enum, _int, _ptr)
glViewport = _entry("glViewport", _int, _int, _int, _int)

__all__ = ["glBindTexture", "glBlendFunc", "glCallList", "glClear", "glClearColor",
           "glColor4f", "glColorPointer", "glDepthMask", "glDepthRange", "glDisable",
           "glDisableClientState", "glDrawElements", "glEnable", "glEnableClientState",
           "glFogf", "glFogfv", "glFogi", "glLightModelfv", "glLightModeli", "glLightfv",
           "glLineWidth", "glLoadIdentity", "glLoadMatrixf", "glMaterialf", "glMaterialfv",
           "glMatrixMode", "glMultMatrixf", "glNormalPointer", "glPixelStorei",
           "glPopAttrib", "glPopMatrix", "glPushAttrib", "glPushMatrix", "glReadPixels",
           "glTexCoordPointer", "glVertexPointer", "glViewport"]
