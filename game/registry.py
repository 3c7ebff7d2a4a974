"""Where ``GameSpec`` and ``games()`` used to live; kept so older imports keep working.

The registry is :mod:`game.core.registry` (games found through the entry-point group
``retro3d.games``); a game's author imports from :mod:`game.api`.
"""

from game.core.registry import games
from game.core.spec import GameSpec

__all__ = ["GameSpec", "games"]
