"""Headless: the offscreen SDL driver and PyOpenGL's EGL platform, before anything imports GL.

The same settings as retro3d's own tests; set here too so this folder runs alone
(``python -m pytest examples/marble/tests``).
"""

import os

os.environ.update(
    SDL_VIDEODRIVER="offscreen",
    PYOPENGL_PLATFORM="egl",
    SDL_AUDIODRIVER="dummy",
    PYGAME_HIDE_SUPPORT_PROMPT="1",
)
