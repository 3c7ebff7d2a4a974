"""Choose the offscreen SDL driver and PyOpenGL's EGL platform before anything imports OpenGL."""

import os

os.environ.update(
    SDL_VIDEODRIVER="offscreen",
    PYOPENGL_PLATFORM="egl",
    SDL_AUDIODRIVER="dummy",
    PYGAME_HIDE_SUPPORT_PROMPT="1",
)
