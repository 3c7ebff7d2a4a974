"""``gem``: a spinning crystal the marble collects by rolling through it.

Collecting one is an event ``collected`` and adds ``value`` to the marble's score.
The goal opens once every gem of the level is collected.
"""

from __future__ import annotations

import math

from pydantic import Field
from pyglm import glm

from game.api import Color, Coord, GameObject, ObjectParams

SPIN = 1.5  # rad/s, how fast a gem turns
BOB = 0.08  # m, how far it floats up and down
HOVER = 0.45  # m, the height of its centre above the floor


class GemParams(ObjectParams):
    """Level keys of a gem."""

    kind: str = "gem"
    position: tuple[Coord, Coord] = Field((0.0, 0.0), description="Where it hovers, m.")
    value: int = Field(10, ge=0, le=10_000, description="Score it is worth.")
    color: Color = Field((0.3, 1.0, 0.5), description="Tint of the crystal.")


class Gem(GameObject):
    """A spinning crystal to collect; collecting every one opens the goal."""

    kind = "gem"
    interacts_with = ("marble",)
    Params = GemParams

    def __init__(self, p: GemParams):
        super().__init__(position=(*p.position, HOVER), radius=0.3, name=p.name)
        self.value = int(p.value)
        self.color = (*p.color, 1.0)

    @classmethod
    def from_params(cls, p: GemParams, world):
        return cls(p)

    def interact(self, marble):
        """Collected when the rolling marble touches it."""
        if marble.rolling and glm.distance(marble.position, self.position) < (
                marble.radius + self.radius):
            marble.score += self.value
            self.world.emit("collected", gem=self.name or self.kind, value=self.value)
            self.kill()

    def draw(self, renderer):
        """The ``gem`` mesh, turning and bobbing with the world's clock."""
        t = (self.world.tick + renderer.alpha) * self.world.dt  # s, smooth between steps
        renderer.push()
        renderer.translate(self.position + glm.vec3(0, 0, BOB * math.sin(2.0 * t)))
        renderer.rotate(SPIN * t, (0, 0, 1))
        renderer.scale(0.55)
        renderer.mesh("gem", self.color)
        renderer.pop()
