"""Headless: the offscreen SDL driver and PyOpenGL's EGL platform, before anything imports GL.

The same settings as retro3d's own tests; set here too so this folder runs alone
(``python -m pytest examples/marble/tests``).
"""

import os
import tempfile

# play's options and best scores go into a throwaway folder, never the real home
_USER = tempfile.mkdtemp(prefix="retro3d-marble-test-user-")
os.environ.setdefault("RETRO3D_CONFIG_DIR", os.path.join(_USER, "config"))
os.environ.setdefault("RETRO3D_DATA_DIR", os.path.join(_USER, "data"))

os.environ.update(
    SDL_VIDEODRIVER="offscreen",
    PYOPENGL_PLATFORM="egl",
    SDL_AUDIODRIVER="dummy",
    PYGAME_HIDE_SUPPORT_PROMPT="1",
)
