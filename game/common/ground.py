"""The ground under a point, for kinds both games place (figures, emitters).

A troll level's ``terrain`` answers ``height(x, y)``; a level without one (a space
level) has no ground, and a kind then uses a plane of its own.
"""

from __future__ import annotations


def ground_of(world):
    """The terrain object (anything of kind "terrain" with ``height(x, y)``), or None."""
    if world is None:
        return None
    for obj in world.objects_of("terrain"):
        if hasattr(obj, "height"):
            return obj
    return None


def height_at(world, x: float, y: float, default: float = 0.0) -> float:
    """The terrain's height at (x, y), or ``default`` where there is no terrain."""
    terrain = ground_of(world)
    return terrain.height(x, y) if terrain is not None else default
