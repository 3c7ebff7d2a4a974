"""The one explicit registry: game name -> its object kinds (level key -> class)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field


@dataclass(frozen=True)
class GameSpec:
    """What a game contributes: kinds, a settings model, and a setup hook.

    ``setup(world, settings, by_name)`` runs after all objects joined: it installs
    ``world.rules`` and ``world.camera`` and copies settings into the world.
    ``hud(world, renderer)`` draws the game's overlay (optional).
    ``sounds`` maps event kinds to sound names (``assets/sounds/<name>.wav``) that
    the play loop plays when such an event is emitted.
    """

    name: str
    kinds: dict[str, type]
    settings: type
    setup: Callable
    hud: Callable | None = None
    sounds: dict[str, str] = field(default_factory=dict)


def games() -> dict[str, GameSpec]:
    """All games, by the name level files use in ``level.game``."""
    from game import space, troll

    return {"space": space.SPEC, "troll": troll.SPEC}
