"""The OpenGL renderer: the only package that imports OpenGL (and, with play, pygame).

Importing this package imports neither: call :func:`use_offscreen` first when there
is no display (tests, ``render``, ``bench``), because PyOpenGL picks its platform at
its first import and SDL picks its video driver when the display starts.

* ``game.render.context``: the window or offscreen GL context.
* ``game.render.renderer``: :class:`GLRenderer` (the drawing interface of
  ``game.core.draw`` on fixed-function GL) and :func:`draw_frame`.
* ``game.render.textures``, ``game.render.meshes``: the GL name caches.
"""

from __future__ import annotations

import logging
import os
import sys

from game.core.paths import ASSETS_DIR

os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")  # no banner on stdout
# PyOpenGL 4.0 beside accelerate 3.1 logs "Incompatible version of OpenGL_accelerate"
# on every import and runs unaccelerated; pyproject's bounds keep the two on one major,
# and a stray mismatched install must not add a line to every message we print.
logging.getLogger("OpenGL.acceleratesupport").setLevel(logging.ERROR)

ASSETS = ASSETS_DIR  # the shipped assets folder (checkout or wheel)

OFFSCREEN_ENV = {
    "SDL_VIDEODRIVER": "offscreen",
    "PYOPENGL_PLATFORM": "egl",
    "SDL_AUDIODRIVER": "dummy",
}


def load_pygame():
    """Import pygame, without the 0.1 s that ``pkg_resources`` costs at start-up.

    ``pygame/__init__`` imports ``pygame.pkgdata``, which imports setuptools'
    ``pkg_resources`` only to look its own default font up; without it pkgdata opens
    the font from pygame's folder instead (the same file). So pkg_resources is made
    unimportable for the duration of that one import, and only if nothing imported it
    before; everything else still gets it normally afterwards.
    """
    if "pygame" in sys.modules:
        return sys.modules["pygame"]
    block = "pkg_resources" not in sys.modules
    if block:
        sys.modules["pkg_resources"] = None  # an import of it raises ImportError
    try:
        import pygame
    finally:
        if block and "pkg_resources" in sys.modules and sys.modules["pkg_resources"] is None:
            del sys.modules["pkg_resources"]
    return pygame


def use_offscreen(raster_threads: int | None = None) -> None:
    """Select SDL's offscreen driver and PyOpenGL's EGL platform (no display needed).

    Must run before the first ``import OpenGL`` in the process; raises RuntimeError
    when OpenGL was already imported on a platform that cannot reach an EGL context,
    because drawing with client arrays would then fail far from the cause.

    ``raster_threads`` sets the software rasteriser's worker threads (Mesa llvmpipe's
    ``LP_NUM_THREADS``, read when the first context is made): 0 rasterises in the
    calling thread, the same pixels without handing each frame to workers and waiting
    for them, which pays for small frames (80x60 observations) and for one process
    per core; None leaves the driver's default (a thread per core).
    """
    os.environ.update(OFFSCREEN_ENV)
    if raster_threads is not None:
        os.environ["LP_NUM_THREADS"] = str(max(0, int(raster_threads)))
    if "OpenGL" in sys.modules:
        import OpenGL.platform

        if not platform_serves_egl():
            name = type(OpenGL.platform.PLATFORM).__name__
            raise RuntimeError(f"OpenGL was imported before use_offscreen() (platform {name})")


def platform_serves_egl() -> bool:
    """Whether PyOpenGL's platform can find a current EGL context.

    Asked by behaviour, not by class name: PyOpenGL 3.1 has an ``EGLPlatform``
    class, 4.0 one ``LinuxPlatform`` that asks EGL and GLX at run time; both carry
    a loaded ``EGL`` library, and GLX or OSMesa platforms carry none.
    """
    import OpenGL.platform

    return getattr(OpenGL.platform.PLATFORM, "EGL", None) is not None


def platform_name() -> str:
    """The class name of the PyOpenGL platform in use (for messages)."""
    import OpenGL.platform

    return type(OpenGL.platform.PLATFORM).__name__
