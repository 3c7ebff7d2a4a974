"""The ground under a point: the world's terrain, for kinds that stand or land on it.

A level's ``terrain`` object (any object of kind ``"terrain"`` with ``height(x, y)``,
in metres) is the ground; a level without one (a space level) has none, and a kind
then uses a plane of its own (``default``). Figures, emitters and the troll game's
walkers and stones all ask here, through ``game.api``.
"""

from __future__ import annotations


def ground_of(world):
    """The terrain object (the first of kind "terrain" with ``height(x, y)``), or None."""
    if world is None:
        return None
    for obj in world.objects_of("terrain"):
        if hasattr(obj, "height"):
            return obj
    return None


def ground_height(world, x: float, y: float, default: float = 0.0) -> float:
    """The terrain's height at (x, y), units; ``default`` where there is no terrain."""
    terrain = ground_of(world)
    return terrain.height(x, y) if terrain is not None else default


height_at = ground_height  # the old name
