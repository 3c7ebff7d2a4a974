"""The pictures of ``obs="rgb"``: one offscreen GL context per process, read back as uint8.

The first environment that needs a picture makes the context (SDL's offscreen driver
with EGL, :func:`game.render.use_offscreen`) and a :class:`GLRenderer`; every later
one in the process shares them. A frame is drawn as ``render`` draws one (the
renderer as it is) into the bottom-left ``w x h`` of the surface, read back with
glReadPixels and turned right side up: an ``(h, w, 3)`` uint8 array, row 0 at the top.

Nothing here is imported until a picture is asked for, so ``obs="state"`` never
loads OpenGL.
"""

from __future__ import annotations

import os

import numpy as np

ALPHA = 1.0 - 1e-9  # the frame shows the world as the last step left it

_HOST = None  # the process's FrameHost


class FrameHost:
    """The process's GL context and renderer, as large as the largest frame asked for."""

    def __init__(self, size: tuple[int, int]):
        from game.render import use_offscreen

        use_offscreen()
        from game.render.context import Context
        from game.render.renderer import GLRenderer

        self.pid = os.getpid()
        self.ctx = Context(size, title="retro3d gym", resizable=False)
        self.renderer = GLRenderer(self.ctx.size)
        self.capacity = self.ctx.size

    def fits(self, size) -> bool:
        return size[0] <= self.capacity[0] and size[1] <= self.capacity[1]

    def frame(self, world, size: tuple[int, int], hud: bool = False) -> np.ndarray:
        """Draw ``world`` at ``size`` and return its pixels, (h, w, 3) uint8, top row first."""
        r = self.renderer
        if r.size != tuple(size):
            r.resize(size)
        r.draw_frame(world, ALPHA, hud=hud)
        return r.read_pixels()

    def forget(self) -> None:
        """Free the textures and display lists of the level drawn so far (a new world)."""
        self.renderer.release_level()

    def close(self) -> None:
        self.renderer.close()
        self.ctx.close()


def host(size: tuple[int, int]) -> FrameHost:
    """The process's frame host, made (or made larger) for frames of ``size``."""
    global _HOST
    if _HOST is not None and (_HOST.pid != os.getpid() or not _HOST.fits(size)):
        if _HOST.pid == os.getpid():
            _HOST.close()
            size = (max(size[0], _HOST.capacity[0]), max(size[1], _HOST.capacity[1]))
        _HOST = None  # a forked child cannot use its parent's context: a new one
    if _HOST is None:
        _HOST = FrameHost(size)
    return _HOST
