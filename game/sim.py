"""Headless simulation: load a level, step it with scripted input, summarise it.

This is what ``python -m game simulate`` runs; tests use it too. It imports neither
OpenGL nor pygame.
"""

from __future__ import annotations

from game.core.clock import MAX_TICKS
from game.core.inputs import InputScript
from game.core.level import load_level
from game.core.statehash import state_hash
from game.core.world import World

__all__ = ["MAX_TICKS", "run", "simulate", "summary"]


def run(world: World, ticks: int, script: InputScript | None = None, stop_on_end=False) -> World:
    """Step ``world`` ``ticks`` times, feeding it the script's snapshots."""
    script = script or InputScript()
    for _ in range(ticks):
        world.step(script.snapshot(world.tick))
        if stop_on_end and world.outcome != "running":
            break
    return world


def summary(world: World, level: str, ticks: int) -> dict:
    """The JSON object ``simulate`` prints."""
    return {
        "level": level,
        "seed": world.seed,
        "ticks": ticks,
        "sim_time": round(world.tick * world.dt, 6),
        "objects": world.counts(),
        "events": dict(sorted(world.event_counts.items())),
        "outcome": world.outcome,
        "state_hash": state_hash(world),
    }


def simulate(level_path: str, ticks: int, seed: int | None = None, inputs: str | None = None):
    """Load, run and summarise; raises UserError on bad input."""
    level = load_level(level_path)
    script = InputScript.load(inputs) if inputs else InputScript()
    if inputs:
        from game.core.errors import warn
        from game.core.inputs import level_mismatch

        mismatch = level_mismatch(script, str(level_path), level.path, str(inputs))
        if mismatch:
            warn(mismatch)
    world = level.build(script.seed if seed is None else seed)
    run(world, ticks, script)
    return summary(world, str(level_path), ticks)
