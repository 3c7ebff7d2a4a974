"""``hole``: a pit in the board; a marble whose centre passes over it drops in.

The marble then falls (event ``fell``), loses a life and starts again where the
level put it. A hole is drawn as a dark disc just above the floor.
"""

from __future__ import annotations

from pydantic import Field
from pyglm import glm

from game.api import Coord, GameObject, ObjectParams

LIFT = 0.004  # m, drawn this far above the floor so the disc wins the depth test


class HoleParams(ObjectParams):
    """Level keys of a hole."""

    kind: str = "hole"
    position: tuple[Coord, Coord] = Field((0.0, 0.0), description="Centre on the board, m.")
    radius: float = Field(0.6, gt=0.05, le=20, description="Radius of the pit, m.")


class Hole(GameObject):
    """A pit: the marble falls in and loses a life."""

    kind = "hole"
    interacts_with = ("marble",)
    Params = HoleParams

    def __init__(self, p: HoleParams):
        super().__init__(position=(*p.position, 0.0), radius=p.radius, name=p.name)

    @classmethod
    def from_params(cls, p: HoleParams, world):
        return cls(p)

    def interact(self, marble):
        """Swallow the marble once its centre is over the pit."""
        if marble.rolling and glm.distance(marble.position.xy, self.position.xy) < self.radius:
            marble.fall(into=self)

    def draw(self, renderer):
        """The ``hole`` disc mesh (radius 1), scaled to the pit."""
        renderer.push()
        renderer.translate(glm.vec3(self.position.x, self.position.y, LIFT))
        renderer.scale(glm.vec3(self.radius, self.radius, 1.0))
        renderer.mesh("hole")
        renderer.pop()
