"""The GL context: a resizable pygame window or an offscreen SDL + EGL surface.

Both are made by ``pygame.display.set_mode`` with OPENGL | DOUBLEBUF; offscreen only
differs in the environment chosen by :func:`game.render.use_offscreen` beforehand,
so the same drawing code runs in both.
"""

from __future__ import annotations

import os
import sys

from game.core.errors import UserError
from game.quiet import c_stderr_captured
from game.render import load_pygame

pygame = load_pygame()

DEFAULT_SIZE = (960, 540)  # pixels
MAX_SIZE = 8192  # pixels per side
FRAME_BYTES_PER_PIXEL = 24  # the driver's colour and depth, the read-back, its flip, PNG rows
MAX_FRAME_PIXELS = 8 * 1024 * 1024  # pixels; 24 B each is 192 MB, the level budget (3840x2160)
# ``bench startup`` sets this to N: the process exits right after presenting N frames
EXIT_AFTER_FRAMES = "RETRO3D_EXIT_AFTER_FRAMES"


def parse_size(text: str) -> tuple[int, int]:
    """``"WxH"`` -> (w, h); a bad one raises UserError naming --size."""
    try:
        w, h = (int(p) for p in text.lower().split("x"))
    except ValueError:
        raise UserError(f"--size: expected WIDTHxHEIGHT such as 960x540, got {text!r}") from None
    if not (1 <= w <= MAX_SIZE and 1 <= h <= MAX_SIZE):
        raise UserError(f"--size: each side must be 1 to {MAX_SIZE} pixels, got {text!r}")
    if w * h > MAX_FRAME_PIXELS:  # its buffers would take more memory than a level may
        raise UserError(f"--size: {w}x{h} is {w * h} pixels, at most {MAX_FRAME_PIXELS} "
                        f"(3840x2160 fits; each pixel takes {FRAME_BYTES_PER_PIXEL} bytes "
                        "of buffers)")
    return w, h


def match_sdl_to_pyopengl(environ) -> None:
    """A window with ``PYOPENGL_PLATFORM=egl`` (left set from headless work): make SDL
    create an EGL context on X11 too, or PyOpenGL finds no context and play crashes."""
    if environ.get("PYOPENGL_PLATFORM", "").lower() == "egl":
        environ.setdefault("SDL_VIDEO_X11_FORCE_EGL", "1")


HEADLESS_HINT = "`render` works headless"


def choose_window_driver(environ, platform: str = sys.platform, hint=HEADLESS_HINT) -> None:
    """Before SDL starts a window on Linux: refuse when there is no display at all,
    and go straight to X11 when only DISPLAY is set.

    Left to itself SDL probes X11, then Wayland, and its Wayland probe prints
    "XDG_RUNTIME_DIR is invalid or not set" to stderr before our message.
    """
    if not platform.startswith("linux") or environ.get("SDL_VIDEODRIVER"):
        return  # the player chose a driver, or another OS has its own display
    if environ.get("WAYLAND_DISPLAY"):
        return
    if not environ.get("DISPLAY"):
        raise UserError("no display to open a window on (neither DISPLAY nor WAYLAND_DISPLAY "
                        f"is set); {hint}")
    environ["SDL_VIDEODRIVER"] = "x11"


def display_failure(environ, exc, hint: str = HEADLESS_HINT) -> str:
    """Our one line for SDL refusing to start the display."""
    display = environ.get("DISPLAY")
    if environ.get("SDL_VIDEODRIVER") == "x11" and display:
        return f"cannot reach the X display {display!r} (DISPLAY is set, but no X server " \
               f"answers there); {hint}"
    return f"cannot open a display ({exc}); {hint}"


def name_the_window(environ, argv0: str | None = None) -> None:
    """Make the window's class ``retro3d`` (X11 WM_CLASS, Wayland app id), whatever the
    program is called, before the display starts.

    pygame's import sets ``SDL_VIDEO_X11_WMCLASS`` to the program's file name when it
    is unset: ``__main__.py`` under ``python -m game``. That value is replaced; a class
    the player chose in the environment is kept.
    """
    argv0 = sys.argv[0] if argv0 is None and sys.argv else argv0 or ""
    if environ.get("SDL_VIDEO_X11_WMCLASS", os.path.basename(argv0)) == os.path.basename(argv0):
        environ["SDL_VIDEO_X11_WMCLASS"] = "retro3d"
    environ.setdefault("SDL_VIDEO_WAYLAND_WMCLASS", "retro3d")


def start_display(hint: str = HEADLESS_HINT) -> bool:
    """Start SDL's display for a window: True if offscreen (``SDL_VIDEODRIVER=offscreen``).

    No display, one nobody answers on, or SDL falling back to no screen at all (a
    window nobody would see) is a UserError of one line ending in ``hint``, the way
    to work without a display; SDL's own lines on stderr are kept off the terminal.
    ``play`` and ``edit`` both start their windows here, so they fail alike.
    """
    offscreen = os.environ.get("SDL_VIDEODRIVER") == "offscreen"
    name_the_window(os.environ)
    if not offscreen:
        match_sdl_to_pyopengl(os.environ)
        choose_window_driver(os.environ, hint=hint)
    try:
        with c_stderr_captured():  # SDL's own lines; ours says what went wrong
            pygame.display.init()
    except pygame.error as exc:
        raise UserError(display_failure(os.environ, exc, hint)) from None
    if not offscreen and pygame.display.get_driver() in ("offscreen", "dummy"):
        pygame.display.quit()  # SDL fell back to no screen: a window nobody sees
        raise UserError(f"no display to open a window on; {hint}")
    return offscreen


class Context:
    """Owns the pygame display surface that carries the GL context."""

    def __init__(self, size=DEFAULT_SIZE, title="retro3d", fullscreen=False, resizable=True):
        self.offscreen = start_display()
        pygame.display.gl_set_attribute(pygame.GL_DEPTH_SIZE, 24)
        pygame.display.gl_set_attribute(pygame.GL_DOUBLEBUFFER, 1)
        self.flags = pygame.OPENGL | pygame.DOUBLEBUF
        if resizable and not self.offscreen:
            self.flags |= pygame.RESIZABLE
        if fullscreen and not self.offscreen:
            self.flags |= pygame.FULLSCREEN
            size = (0, 0)  # the desktop resolution
        try:
            self.surface = pygame.display.set_mode(tuple(size), self.flags)
        except pygame.error as exc:
            raise UserError(f"cannot create an OpenGL context ({exc})") from None
        pygame.display.set_caption(title)
        self.size = self.surface.get_size()
        self.presented = 0  # frames swapped to the screen
        value = os.environ.get(EXIT_AFTER_FRAMES, "")
        self.exit_after = int(value) if value.isdigit() else 0

    def drawable_size(self) -> tuple[int, int] | None:
        """The window's real size in pixels as the X server has it (XGetGeometry); None
        when that cannot be asked (offscreen, Wayland, another platform).

        SDL's own idea of the size can be wrong: without a window manager a fullscreen
        switch tells SDL 1280x800 while the X window stays 960x540.
        """
        x11 = None if self.offscreen else self.x11()
        if x11 is None:
            return None
        return x11.size(self.x_window)

    def x11(self):
        """This window's connection to the X server (opened once, with the window's X id
        taken once: asking pygame for it again and again has crashed), or None."""
        if getattr(self, "_x11", False) is False:
            self._x11 = None
            if pygame.display.get_driver() == "x11":
                self.x_window = pygame.display.get_wm_info().get("window") or 0
                self._x11 = Xlib.open() if self.x_window else None
        return self._x11

    def sdl_window(self):
        """pygame's Window object of this display (kept as long as the window: SDL holds
        a pointer to it, and one freed while the window lives crashes the event pump), or
        None where pygame._sdl2 is not there."""
        if getattr(self, "_sdl_window", None) is None and not self.offscreen:
            try:
                from pygame._sdl2.video import Window

                self._sdl_window = Window.from_display_module()
            except Exception:  # noqa: BLE001  (pygame._sdl2's errors are its own class)
                self._sdl_window = None
        return getattr(self, "_sdl_window", None)

    def remember_window(self) -> None:
        """Note the window's place and size before a fullscreen switch."""
        self.windowed = None
        if self.offscreen:
            return
        window = self.sdl_window()
        if window is not None:
            self.windowed = (tuple(window.position), tuple(window.size))

    def restore_window(self) -> None:
        """Back from fullscreen: the window's place and size from before, when SDL kept
        the fullscreen size (with no window manager, nobody restores it)."""
        saved, self.windowed = getattr(self, "windowed", None), None
        if saved is None or tuple(pygame.display.get_window_size()) == saved[1]:
            return
        window = self.sdl_window()
        if window is not None:
            window.size, window.position = saved[1], saved[0]

    def place_window(self) -> None:
        """On X11, give the window the size and place SDL gave it when nothing else did.

        A fullscreen switch asks the window manager; with none (a kiosk, Xvfb) SDL
        believes the change while the X window keeps its old size. Then the window is
        moved and resized through Xlib, the way a window manager would.
        """
        want = tuple(pygame.display.get_window_size())
        x11 = None if self.offscreen else self.x11()
        if x11 is None or x11.size(self.x_window) in (None, want):
            return
        sdl = self.sdl_window()
        x, y = sdl.position if sdl is not None else (0, 0)
        x11.place(self.x_window, int(x), int(y), *want)

    def resize(self, size) -> tuple[int, int]:
        """Follow a window resize (a VIDEORESIZE event); returns the new size."""
        self.size = (max(1, int(size[0])), max(1, int(size[1])))
        return self.size

    def swap(self) -> None:
        """Present the frame. Offscreen, flush it too: a pbuffer's swap is no flush, so
        Mesa queued every frame's drawing (about 0.8 MB a frame in a level) until the
        context closed, which then took seconds to rasterise them all at once."""
        if self.offscreen:
            from OpenGL import GL

            GL.glFlush()
        pygame.display.flip()
        self.presented += 1
        if self.exit_after and self.presented >= self.exit_after:
            sys.stdout.flush()
            os._exit(0)  # the startup bench times up to here; nothing else is wanted

    def close(self) -> None:
        x11 = getattr(self, "_x11", None)
        if x11:
            x11.close()
        self._x11 = None
        pygame.display.quit()
        self._sdl_window = None  # after the window: SDL's pointer to it goes with it


class Xlib:
    """The few Xlib calls a window needs when no window manager serves it (ctypes)."""

    def __init__(self, lib, display):
        self.lib, self.display = lib, display

    @classmethod
    def open(cls) -> Xlib | None:
        import ctypes
        import ctypes.util

        name = ctypes.util.find_library("X11")
        if not name:
            return None
        try:
            lib = ctypes.CDLL(name)
        except OSError:
            return None
        c = ctypes
        lib.XOpenDisplay.restype, lib.XOpenDisplay.argtypes = c.c_void_p, [c.c_char_p]
        lib.XGetGeometry.argtypes = [c.c_void_p, c.c_ulong, c.POINTER(c.c_ulong)] + \
            [c.POINTER(c.c_int)] * 2 + [c.POINTER(c.c_uint)] * 4
        lib.XMoveResizeWindow.argtypes = [c.c_void_p, c.c_ulong, c.c_int, c.c_int, c.c_uint,
                                          c.c_uint]
        lib.XSync.argtypes = [c.c_void_p, c.c_int]
        lib.XCloseDisplay.argtypes = [c.c_void_p]
        display = lib.XOpenDisplay(None)
        return cls(lib, display) if display else None

    def size(self, window) -> tuple[int, int] | None:
        """The window's size in pixels, or None (no such window)."""
        import ctypes as c

        if not window or not self.display:
            return None
        root, x, y = c.c_ulong(), c.c_int(), c.c_int()
        w, h, border, depth = c.c_uint(), c.c_uint(), c.c_uint(), c.c_uint()
        if not self.lib.XGetGeometry(self.display, window, c.byref(root), c.byref(x),
                                     c.byref(y), c.byref(w), c.byref(h), c.byref(border),
                                     c.byref(depth)):
            return None
        return (int(w.value), int(h.value)) if w.value and h.value else None

    def place(self, window, x: int, y: int, w: int, h: int) -> None:
        self.lib.XMoveResizeWindow(self.display, window, x, y, w, h)
        self.lib.XSync(self.display, 0)

    def close(self) -> None:
        if self.display:
            self.lib.XCloseDisplay(self.display)
        self.display = None
