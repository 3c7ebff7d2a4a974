"""Keyframe animation as data, in the manner of Quake 2's monster move tables.

A :class:`Move` is (first frame, last frame, per-frame callbacks, on_end), like
Quake 2's ``mmove_t``. Callbacks are method names of the animated object, so move
tables are plain data a level could override. An :class:`Animator` plays one move:
setting ``animator.move = SOME_MOVE`` is the whole state change.

Timing: the animator advances ``phase`` by ``dt * fps`` each step (Quake 2 played
models at 10 frames per second); each time the phase passes 1 it enters the next
frame and runs that frame's callback. Leaving the last frame runs ``on_end`` and
then loops to the first frame, or holds the last one for a move with ``loop=False``.
Drawing blends frame ``frame`` toward ``next_frame`` by ``phase``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

DEFAULT_FPS = 10.0  # frames per second, as Quake 2 played its models


@dataclass(frozen=True)
class Move:
    """A clip with callbacks: ``events`` maps a frame offset (0 = first) to a method name."""

    name: str
    first: int
    last: int
    events: Mapping[int, str] = field(default_factory=dict)
    on_end: str | None = None
    loop: bool = True
    fps: float = DEFAULT_FPS

    def __post_init__(self):
        if not 0 <= self.first <= self.last:
            raise ValueError(f"move {self.name!r}: frames {self.first}..{self.last}")
        if self.fps <= 0:
            raise ValueError(f"move {self.name!r}: fps must be positive")
        for offset in self.events:
            if not 0 <= offset <= self.last - self.first:
                raise ValueError(f"move {self.name!r}: event at frame offset {offset}")

    @property
    def length(self) -> int:
        return self.last - self.first + 1

    @classmethod
    def from_clip(cls, clips: Mapping[str, tuple[int, int]], clip: str, **kw) -> Move:
        """A move over a model's named clip (``Md2Model.clips``)."""
        first, last = clips[clip]
        return cls(kw.pop("name", clip), first, last, **kw)


class Animator:
    """Plays one move for an owner whose methods the move's callbacks name."""

    def __init__(self, owner, move: Move):
        self.owner = owner
        self._move = move
        self.frame = move.first
        self.phase = 0.0  # [0, 1): progress from ``frame`` toward ``next_frame``
        self.finished = False  # a non-looping move reached its end
        self._fire(0)

    @property
    def move(self) -> Move:
        return self._move

    @move.setter
    def move(self, move: Move) -> None:
        """Start ``move`` from its first frame (its frame-0 callback runs now)."""
        self._move = move
        self.frame = move.first
        self.phase = 0.0
        self.finished = False
        self._fire(0)

    @property
    def next_frame(self) -> int:
        m = self._move
        if self.frame < m.last:
            return self.frame + 1
        return m.first if m.loop else m.last

    def blend(self) -> tuple[int, int, float]:
        """(frame_a, frame_b, t) to draw this step."""
        if self.finished:
            return self.frame, self.frame, 0.0
        return self.frame, self.next_frame, self.phase

    def advance(self, dt: float) -> None:
        """Move time on by dt seconds, running callbacks of every frame entered."""
        if self.finished:
            return
        self.phase += dt * self._move.fps
        while self.phase >= 1.0 and not self.finished:
            self.phase -= 1.0
            move = self._move
            if self.frame < move.last:
                self.frame += 1
                self._fire(self.frame - move.first)
            else:
                if not move.loop:
                    self.finished, self.phase = True, 0.0
                if move.on_end:
                    getattr(self.owner, move.on_end)()
                if self._move is not move:  # on_end started another move
                    continue
                if move.loop:
                    self.frame = move.first
                    self._fire(0)

    def _fire(self, offset: int) -> None:
        name = self._move.events.get(offset)
        if name:
            getattr(self.owner, name)()

    def state(self) -> dict:
        """What the state hash covers."""
        return {"move": self._move.name, "frame": self.frame, "phase": self.phase,
                "finished": self.finished}
