"""The pictures of ``obs="rgb"``: one offscreen GL context per process, read back as uint8.

The first environment that needs a picture makes the context (SDL's offscreen driver
with EGL, :func:`game.render.use_offscreen`) and a :class:`GLRenderer`; every later
one in the process shares them. Frames up to :data:`SMALL_FRAME_PX` are rasterised in
the calling thread (``LP_NUM_THREADS=0`` while the context is made, unless the
environment sets it): the same pixels, and at 80x60 on 2 loaded cores 1.1 to 2x the
steps per second of handing each frame to llvmpipe's worker threads.

The surface is always the size of the frame asked for (another size makes the context
again: the rasteriser's results depend a little on the surface's size, and a frame
must depend only on the world and its size), so keep to one size per process. A frame
is drawn as ``render`` draws one (the renderer as it is), read back with glReadPixels
and turned right side up: an ``(h, w, 3)`` uint8 array, row 0 at the top.

Nothing here is imported until a picture is asked for, so ``obs="state"`` never
loads OpenGL.
"""

from __future__ import annotations

import os

import numpy as np

ALPHA = 1.0 - 1e-9  # the frame shows the world as the last step left it
SMALL_FRAME_PX = 128 * 128  # pixels: frames up to this size rasterise in the calling thread

_HOST = None  # the process's FrameHost
_USERS: set[int] = set()  # ids of the environments drawing with it


class FrameHost:
    """The process's GL context and renderer, for frames of one size."""

    def __init__(self, size: tuple[int, int]):
        from game.render import use_offscreen

        # a small frame is rasterised in the calling thread (the same pixels): handing it
        # to llvmpipe's workers and waiting for them costs more than drawing it, the
        # more so with other work on the cores; LP_NUM_THREADS, when set, decides
        small = size[0] * size[1] <= SMALL_FRAME_PX and "LP_NUM_THREADS" not in os.environ
        use_offscreen(0 if small else None)
        from game.render.context import Context
        from game.render.renderer import GLRenderer

        self.pid = os.getpid()
        try:
            self.ctx = Context(size, title="retro3d gym", resizable=False)
        finally:
            if small:  # read when the context is made: later contexts keep the default
                os.environ.pop("LP_NUM_THREADS", None)
        self.renderer = GLRenderer(self.ctx.size)
        self.size = self.ctx.size

    def current(self) -> bool:
        """Whether its context is still the process's display (other code in the process,
        a test's own render, may have closed it or made another)."""
        from game.render import load_pygame

        display = load_pygame().display
        return (self.pid == os.getpid() and display.get_init()
                and display.get_surface() is self.ctx.surface)

    def frame(self, world, size: tuple[int, int], hud: bool = False,
              sphere_error_px: float | None = None) -> np.ndarray:
        """Draw ``world`` at ``size`` and return its pixels, (h, w, 3) uint8, top row first
        (small spheres coarser within ``sphere_error_px``, GLRenderer's option)."""
        r = self.renderer
        r.sphere_error_px = sphere_error_px
        r.draw_frame(world, ALPHA, hud=hud)
        return r.read_pixels()

    def forget(self) -> None:
        """Free the textures and display lists of the level drawn so far (a new world)."""
        self.renderer.release_level()

    def close(self) -> None:
        self.renderer.close()
        self.ctx.close()


def host(size: tuple[int, int], user: object = None) -> FrameHost:
    """The process's frame host, made (again) for frames of ``size``; ``user`` (an
    environment) keeps it open until it calls :func:`release`."""
    global _HOST
    if user is not None:
        _USERS.add(id(user))
    if _HOST is not None and not _HOST.current():
        _HOST = None  # gone (or a forked child's copy of its parent's): a new one
    if _HOST is not None and _HOST.size != tuple(size):
        _HOST.close()
        _HOST = None
    if _HOST is None:
        _HOST = FrameHost(size)
    return _HOST


def release(user: object) -> None:
    """``user`` draws no more; the last one closes the context (its GL names go too)."""
    _USERS.discard(id(user))
    if not _USERS:
        close()


def close() -> None:
    """Close the process's context now, if it has one."""
    global _HOST
    if _HOST is not None and _HOST.current():
        _HOST.close()
    _HOST = None
