"""The fixed-step game loop, separate from any window so tests can drive it."""

from __future__ import annotations

from game.core.clock import FixedClock
from game.core.world import World


class GameLoop:
    """Runs the world's steps that a clock says are due, with input per tick.

    ``input_source`` has ``snapshot(tick) -> InputState`` (``LiveInput`` in play,
    ``InputScript`` in replays). ``frame()`` returns the draw's interpolation alpha.
    """

    def __init__(self, world: World, clock: FixedClock, input_source):
        self.world = world
        self.clock = clock
        self.input_source = input_source
        self.paused = False

    def frame(self) -> float:
        """Run the due steps; return alpha in [0, 1) for drawing."""
        steps, alpha = self.clock.advance()
        if self.paused:
            return 1.0 - 1e-9
        for _ in range(steps):
            self.world.step(self.input_source.snapshot(self.world.tick))
        return alpha
