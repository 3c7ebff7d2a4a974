"""retro3d: a small retro 3D game framework on the fixed-function OpenGL pipeline.

Conventions, stated once for the whole code base:

* World space is right-handed with **+Z up**. Ground is the XY plane; height is z.
* Models face **+X** (nose, eyes) with +Z up, as Quake models do.
* Units are metres (or "units" in space) and seconds. Angles in level files are
  degrees; inside the code they are radians unless a name ends in ``_deg``.
* Yaw is a rotation about +Z, counter-clockwise seen from above, 0 along +X.
* Time is an integer tick count times the fixed step ``game.core.clock.DT``.

The simulation (``game.core`` and the game-object kinds in ``game.space`` and
``game.troll``) never imports OpenGL or ``pygame``; only ``game.render`` does.
"""

import os as _os

__version__ = "0.1.0"  # the one version number (pyproject.toml reads it from here)

_os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")  # pygame's banner is not our output
