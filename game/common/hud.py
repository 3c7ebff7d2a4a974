"""HUD helpers a game's ``hud(world, renderer)`` may use: small, drawing-only, no state.

They read the world and call the :class:`~game.core.draw.Renderer` HUD methods, as
any HUD does; nothing here changes the simulation.
"""

from __future__ import annotations

HURT_TICKS = 30  # steps the hurt flash fades over (half a second)


def hurt_flash(world, renderer, obj, ticks: int = HURT_TICKS) -> bool:
    """The hurt flash for ``obj``'s last damage, if it landed within ``ticks`` steps.

    ``world.damage`` records when (``obj.hurt_tick``) and from where
    (``obj.hurt_from``); the flash fades from full to nothing over ``ticks`` steps,
    with a wedge toward the source (none without one). True if it drew. Draw it
    first, so the HUD's text stays on top of it.
    """
    if obj is None or obj.hurt_tick < 0:
        return False
    age = world.tick - obj.hurt_tick
    if not 0 <= age < ticks:
        return False
    renderer.hud_hurt(obj.hurt_from, 1.0 - age / ticks)
    return True
