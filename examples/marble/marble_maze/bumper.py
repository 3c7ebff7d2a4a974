"""``bumper``: a round post that kicks the marble away, like a pinball bumper.

The marble bounces off it as off a wall and then gains ``kick`` m/s along the line
from the post's centre through the marble. Each kick is an event ``bumped`` and
lights the post for ``FLASH`` seconds.
"""

from __future__ import annotations

from pydantic import Field
from pyglm import glm

from game.api import Coord, GameObject, ObjectParams, Positive

FLASH = 0.25  # s, how long a kicked bumper glows


class BumperParams(ObjectParams):
    """Level keys of a bumper."""

    kind: str = "bumper"
    position: tuple[Coord, Coord] = Field((0.0, 0.0), description="Centre on the board, m.")
    radius: Positive = Field(0.5, le=10, description="Radius of the post, m.")
    kick: float = Field(4.0, ge=0, le=30, description="Speed added to the marble, m/s.")


class Bumper(GameObject):
    """A round post that kicks the marble away."""

    kind = "bumper"
    Params = BumperParams

    def __init__(self, p: BumperParams):
        super().__init__(position=(*p.position, 0.0), radius=p.radius, name=p.name)
        self.kick = float(p.kick)  # m/s
        self.glow = 0.0  # s of glow left

    @classmethod
    def from_params(cls, p: BumperParams, world):
        return cls(p)

    def contact(self, center, radius: float):
        """How a disc at ``center`` overlaps the post: (outward unit normal, depth) or None."""
        dx, dy = center.x - self.position.x, center.y - self.position.y
        reach = radius + self.radius
        d2 = dx * dx + dy * dy
        if d2 >= reach * reach:
            return None
        d = d2 ** 0.5
        if d < 1e-9:  # dead centre: out along +x, any way out is as good
            return glm.vec3(1, 0, 0), reach
        return glm.vec3(dx / d, dy / d, 0.0), reach - d

    def bounce(self, marble, normal, speed: float) -> None:
        """The marble touched the post: kick it away and light up."""
        marble.velocity += normal * self.kick
        self.glow = FLASH
        self.world.emit("bumped", by=self.name or self.kind, speed=round(speed, 3))

    def animate(self, dt):
        self.glow = max(0.0, self.glow - dt)

    def draw(self, renderer):
        """The ``post`` mesh, as wide as the bumper and half a metre tall; white when kicked."""
        lit = 1.0 + self.glow / FLASH  # above 1: lit faces wash out to white
        renderer.push()
        renderer.translate(self.position)
        renderer.scale(glm.vec3(self.radius, self.radius, 0.5))
        renderer.mesh("post", (lit, lit, lit, 1.0))
        renderer.pop()

    def state(self):
        s = super().state()
        s["glow"] = self.glow
        return s
