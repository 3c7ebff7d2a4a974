"""The play loop's game time (runs only while the level does) and its input source.

:class:`GameTime` is the time source the level's FixedClock reads: it stands still in
menus, in the ready moment and without focus, and runs at a replay's speed.
:class:`MouseInput` is the GameLoop's input source in play: LiveInput plus mouse
motion handed to the simulation as one-step axes, so it is recorded and replayed.
"""

from __future__ import annotations


class GameTime:
    """A time source that runs only while told to, at a speed (replays: x0.5, x2)."""

    def __init__(self, source):
        self.source = source
        self.last = source()
        self.now = 0.0  # s of game time
        self.running = False
        self.speed = 1.0

    def update(self, running: bool) -> None:
        """Move on to the source's present; the time since the last update counts only
        when the game ran at both ends of it (a pause or a resume this frame: not)."""
        t = self.source()
        if self.running and running:
            self.now += max(0.0, t - self.last) * self.speed
        self.running = running
        self.last = t

    def __call__(self) -> float:
        return self.now


class MouseInput:
    """The input source of a level: LiveInput, plus mouse motion as one-step axes.

    Motion gathered between steps is handed to the next step as ``mouse_x``/``mouse_y``
    (capped at 1, the rest carried to the following steps) and set back to 0 the step
    after, so each movement turns the view once and a recording replays it.
    """

    def __init__(self, live):
        self.live = live
        self.pending = [0.0, 0.0]
        self.sent = False

    def add(self, dx: float, dy: float) -> None:
        self.pending[0] += dx
        self.pending[1] += dy

    def snapshot(self, tick: int):
        if self.pending[0] or self.pending[1]:
            x, y = (max(-1.0, min(1.0, v)) for v in self.pending)
            self.pending = [self.pending[0] - x, self.pending[1] - y]
            if abs(self.pending[0]) < 1e-4 and abs(self.pending[1]) < 1e-4:
                self.pending = [0.0, 0.0]
            self.live.set_axes({"mouse_x": x, "mouse_y": y})
            self.sent = True
        elif self.sent:
            self.live.set_axes({"mouse_x": 0.0, "mouse_y": 0.0})
            self.sent = False
        return self.live.snapshot(tick)
