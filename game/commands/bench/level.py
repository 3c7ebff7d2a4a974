"""``bench LEVEL`` and the frame loop the ``trolls`` case shares with it.

A timed frame is what the play loop does at 60 Hz with no input: one simulation
step, then one drawn frame at 800x600 (``draw_frame`` and ``glFinish``). The step
and the drawing are reported apart as well; ``--steps`` more steps are timed on
their own first (the simulation with nothing drawn).
"""

from __future__ import annotations

import time

SIM_WARMUP = 10  # steps before timing
FRAME_WARMUP = 5  # frames before timing


def run_frames(level, frames: int, size, profile=None, steps: int = 0) -> dict:
    """Frame figures of a loaded level: ``median_ms`` per frame, ``step`` and ``draw``."""
    from game.commands.bench.timing import sample, summary
    from game.render.context import Context
    from game.render.renderer import GLRenderer

    world = level.build()
    result = {}
    if steps:
        result["sim"] = summary(sample(world.step, steps, SIM_WARMUP, profile))
    ctx = Context(size, resizable=False)
    parts: tuple[list[float], list[float]] = ([], [])
    clock = time.perf_counter
    try:
        r = GLRenderer(ctx.size)  # assets resolve through world.assets

        def frame():
            t0 = clock()
            world.step()
            t1 = clock()
            r.draw_frame(world, 0.5)
            r.finish()  # count the GPU work, not just the queueing
            parts[0].append((t1 - t0) * 1000.0)
            parts[1].append((clock() - t1) * 1000.0)

        times = sample(frame, frames, FRAME_WARMUP, profile)
        r.close()
    finally:
        ctx.close()
    result.update(summary(times))
    result["fps"] = round(1000.0 / result["median_ms"], 1)
    result["step"] = summary(parts[0][FRAME_WARMUP:])
    result["draw"] = summary(parts[1][FRAME_WARMUP:])
    result["size"] = f"{ctx.size[0]}x{ctx.size[1]}"
    result["objects"] = world.counts()
    return result


def run_level(path: str, steps: int, frames: int, size, profile=None) -> dict:
    """The figures of one level file."""
    from game.core.level import load_level

    result = {"case": "level", "level": str(path)}
    result.update(run_frames(load_level(path), frames, size, profile, steps))
    return result
