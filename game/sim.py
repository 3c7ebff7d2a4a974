"""Headless simulation: load a level, step it with scripted input, summarise it.

This is what ``python -m game simulate`` runs; tests use it too. It imports neither
OpenGL nor pygame.
"""

from __future__ import annotations

import json

from game.core.clock import MAX_TICKS
from game.core.inputs import InputScript, recording_ticks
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


def summary_line(summary: dict) -> str:
    """The line ``simulate`` prints for a :func:`summary` (``play --replay FILE
    --exit-at-end`` prints it too, so the two compare byte for byte)."""
    return json.dumps(summary, sort_keys=False)


def simulate(level_path: str, ticks: int | None, seed: int | None = None,
             inputs: str | None = None, bot: str | None = None, record: str | None = None):
    """Load, run and summarise; raises UserError on bad input.

    ``ticks`` None: as many as the input file covers (what ``play --replay`` shows).
    With ``bot`` the game's bot of that name plays (seeded with the run's seed) instead
    of an input file; ``record`` then saves what it pressed as an input file.
    """
    level = load_level(level_path)
    if bot is not None:
        from game.core.bots import BotDriver, make_bot
        from game.core.clock import TICK_RATE
        from game.core.inputs import InputRecorder, level_hash, recorded_name

        world = level.build(seed)
        policy = make_bot(level.spec, bot, world.seed)
        recorder = (InputRecorder(TICK_RATE, world.seed, recorded_name(level.path),
                                  level_hash(level.path)) if record else None)
        BotDriver(world, policy, recorder, bot).run(ticks, stop_at_end=False)
        if recorder is not None:
            recorder.save(record, end_tick=world.tick)
        return {**summary(world, str(level_path), ticks), "bot": bot}
    script = InputScript.load(inputs) if inputs else InputScript()
    if inputs:
        from game.core.errors import warn
        from game.core.inputs import level_mismatch

        mismatch = level_mismatch(script, str(level_path), level.path, str(inputs))
        if mismatch:
            warn(mismatch)
    if ticks is None:
        ticks = recording_ticks(script)
    world = level.build(script.seed if seed is None else seed)
    run(world, ticks, script)
    return summary(world, str(level_path), ticks)
