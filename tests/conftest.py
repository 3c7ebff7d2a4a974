"""Choose the offscreen SDL driver and PyOpenGL's EGL platform before anything imports OpenGL."""

import os
import tempfile

# the options and best scores of test runs go into a throwaway folder, never the home
_USER = tempfile.mkdtemp(prefix="retro3d-test-user-")
os.environ.setdefault("RETRO3D_CONFIG_DIR", os.path.join(_USER, "config"))
os.environ.setdefault("RETRO3D_DATA_DIR", os.path.join(_USER, "data"))

os.environ.update(
    SDL_VIDEODRIVER="offscreen",
    PYOPENGL_PLATFORM="egl",
    SDL_AUDIODRIVER="dummy",
    PYGAME_HIDE_SUPPORT_PROMPT="1",
)
