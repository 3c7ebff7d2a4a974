"""Fixed-step clock: turns a time source into whole simulation ticks plus an alpha.

Why DT = 1/60 s: it matches the refresh rate of most displays, so a frame usually
holds exactly one step; it is small enough that explicit Euler stays stable for the
games' forces, and swept collisions (not the step size) stop fast bullets tunnelling.

The accumulator is kept as "ticks due minus ticks done", where ticks due is
``floor((now - origin) * TICK_RATE + TICK_EPSILON)``. Computing it from the absolute time (rather
than summing float frame lengths) means the same total time gives the same number of
ticks however it was split into frames. A long frame (a breakpoint, a dragged
window) is clamped to ``max_steps``: the backlog is dropped by moving the origin
forward, so the loop never falls into a spiral of death.
"""

from __future__ import annotations

import math
from collections.abc import Callable

TICK_RATE = 60  # ticks per second (Hz)
DT = 1.0 / TICK_RATE  # s, the fixed simulation step
MAX_TICKS = 10_000_000  # ticks a run or a recording may last; about 46 hours of game time
MAX_STEPS_PER_FRAME = 15  # ticks; 0.25 s of game time at most per drawn frame
# ticks; a time this close below a tick boundary counts as reaching it, so that float
# rounding in a summed time source (180 frames of 1/180 s) cannot lose a tick
TICK_EPSILON = 1e-6


class FixedClock:
    """Counts simulation ticks from a time source given as a parameter.

    ``time_source`` returns seconds as a float (``time.perf_counter`` in play; a
    fake in tests, so tests step time themselves and never sleep).
    """

    def __init__(
        self,
        time_source: Callable[[], float],
        tick_rate: int = TICK_RATE,
        max_steps: int = MAX_STEPS_PER_FRAME,
    ):
        if tick_rate <= 0 or max_steps <= 0:
            raise ValueError("tick_rate and max_steps must be positive")
        self.time_source = time_source
        self.tick_rate = tick_rate
        self.dt = 1.0 / tick_rate
        self.max_steps = max_steps
        self.origin = time_source()
        self.ticks_done = 0
        self.dropped_ticks = 0  # ticks skipped by clamping, for the HUD and tests

    def _due(self, now: float) -> float:
        return (now - self.origin) * self.tick_rate

    def advance(self) -> tuple[int, float]:
        """Read the time source; return (steps to run now, interpolation alpha).

        The caller must run exactly ``steps`` simulation steps. ``alpha`` in [0, 1)
        is how far the present lies between the last step and the next one, for
        drawing interpolated positions.
        """
        due = self._due(self.time_source())
        steps = math.floor(due + TICK_EPSILON) - self.ticks_done
        if steps < 0:  # a time source that went backwards: wait, never un-step
            steps = 0
        if steps > self.max_steps:
            drop = steps - self.max_steps
            self.origin += drop / self.tick_rate
            self.dropped_ticks += drop
            steps = self.max_steps
            due -= drop  # the same instant, seen from the moved origin
        self.ticks_done += steps
        alpha = min(max(due - self.ticks_done, 0.0), 1.0 - 1e-9)
        return steps, alpha
