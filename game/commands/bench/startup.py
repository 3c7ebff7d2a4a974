"""The ``startup`` case: seconds from process start to the first presented frame of play.

Each run is a fresh ``python -m game play LEVEL`` in a subprocess on the offscreen
context, with ``RETRO3D_EXIT_AFTER_FRAMES=1`` (read by ``game.render.context``): the
child exits the moment its first frame is swapped to the screen. The figure is the
wall time from before the child is spawned until it has exited, so it includes the
interpreter's own start. One untimed run first fills the bytecode caches: the child
writes them even where the environment says PYTHONDONTWRITEBYTECODE (as some CI and
sandbox shells do), because an installed game starts from its caches, and compiling
the project's modules again at every start costs about 0.1 s.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time

EXIT_AFTER = "RETRO3D_EXIT_AFTER_FRAMES"  # env var: present N frames, then exit
TIMEOUT = 120.0  # s for one run before the bench gives up
STARTUP_LEVEL = "space/level1"  # the shipped level timed when --level names none

def one_run(level: str, size: str) -> float:
    """Seconds of one child play until its first presented frame."""
    from game.core.errors import UserError
    from game.render import OFFSCREEN_ENV

    env = {**os.environ, **OFFSCREEN_ENV, EXIT_AFTER: "1", "PYGAME_HIDE_SUPPORT_PROMPT": "1"}
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "game", "play", level, "--size", size],
                          env=env, capture_output=True, text=True, timeout=TIMEOUT)
    elapsed = time.perf_counter() - start
    if proc.returncode != 0:
        last = (proc.stderr.strip().splitlines() or ["no message"])[-1]
        raise UserError(f"startup: play {level} exited with {proc.returncode}: {last}")
    return elapsed


def run_startup(level: str, size: str, runs: int) -> dict:
    """Median seconds to the first presented frame over ``runs`` fresh processes."""
    from game.commands.bench.timing import summary

    one_run(level, size)  # untimed: compiles bytecode, warms the file cache
    times = [one_run(level, size) for _ in range(runs)]
    result = {"case": "startup", "level": level, "size": size}
    result.update(summary(times, "s"))
    return result
