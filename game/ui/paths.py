"""The user folders: config (options) and data (best scores), overridable for tests.

``RETRO3D_CONFIG_DIR`` and ``RETRO3D_DATA_DIR`` name the folders outright (tests and
CI set them so nothing is written into the real home); otherwise platformdirs gives
the platform's user folders (``~/.config/retro3d``, ``~/.local/share/retro3d`` on
Linux).
"""

from __future__ import annotations

import os
from pathlib import Path

APP = "retro3d"


def config_dir() -> Path:
    """Where ``settings.toml`` lives."""
    env = os.environ.get("RETRO3D_CONFIG_DIR")
    if env:
        return Path(env)
    import platformdirs

    return Path(platformdirs.user_config_dir(APP, appauthor=False))


def data_dir() -> Path:
    """Where ``progress.json`` lives."""
    env = os.environ.get("RETRO3D_DATA_DIR")
    if env:
        return Path(env)
    import platformdirs

    return Path(platformdirs.user_data_dir(APP, appauthor=False))
