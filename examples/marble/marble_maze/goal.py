"""``goal``: the ring the marble must reach; it opens once every gem is collected.

A closed goal is red and lets the marble roll through; an open one is green, and
the marble rolling into it wins the level (event ``reached``).
"""

from __future__ import annotations

from pydantic import Field
from pyglm import glm

from game.api import Coord, GameObject, ObjectParams

OPEN = (0.3, 1.0, 0.4, 1.0)  # colour of an open goal
CLOSED = (1.0, 0.3, 0.25, 1.0)  # colour of a closed goal
SPIN = 0.8  # rad/s, how fast the ring turns


class GoalParams(ObjectParams):
    """Level keys of the goal."""

    kind: str = "goal"
    position: tuple[Coord, Coord] = Field((0.0, 0.0), description="Centre on the board, m.")
    radius: float = Field(0.7, gt=0.1, le=20, description="Radius of the ring, m.")


class Goal(GameObject):
    """The glowing ring to reach once every gem is collected."""

    kind = "goal"
    interacts_with = ("marble",)
    transparent = True
    Params = GoalParams

    def __init__(self, p: GoalParams):
        super().__init__(position=(*p.position, 0.0), radius=p.radius, name=p.name)
        self.reached = False

    @classmethod
    def from_params(cls, p: GoalParams, world):
        return cls(p)

    @property
    def open(self) -> bool:
        """True once no gem is left."""
        return not self.world.objects_of("gem")

    def interact(self, marble):
        """Reached when the rolling marble's centre is inside an open ring."""
        if (not self.reached and self.open and marble.rolling
                and glm.distance(marble.position.xy, self.position.xy) < self.radius):
            self.reached = True
            self.world.emit("reached", goal=self.name or self.kind)

    def draw(self, renderer):
        """A turning ``ring`` mesh and a glow over it, green when open."""
        t = (self.world.tick + renderer.alpha) * self.world.dt  # s
        color = OPEN if self.open else CLOSED
        renderer.push()
        renderer.translate(self.position + glm.vec3(0, 0, 0.15))
        renderer.rotate(SPIN * t, (0, 0, 1))
        renderer.scale(self.radius)
        renderer.mesh("ring", color)
        renderer.pop()
        renderer.billboard(self.position + glm.vec3(0, 0, 0.4), self.radius * 1.2, "glow",
                           (color[0] * 0.6, color[1] * 0.6, color[2] * 0.6, 1.0))

    def state(self):
        s = super().state()
        s["reached"] = self.reached
        return s
