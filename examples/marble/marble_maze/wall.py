"""``wall``: an axis-aligned block on the board that the marble bounces off.

A wall is a box: ``position`` is its centre on the board, ``size`` its extent along
x and y, ``height`` how tall it is drawn (the marble rolls on the floor plane, so
any wall taller than the marble stops it). Walls never move.
"""

from __future__ import annotations

from typing import Annotated

from pydantic import Field
from pyglm import glm

from game.api import Coord, GameObject, ObjectParams

Side = Annotated[float, Field(gt=0, le=500)]  # m, one side of a wall


class WallParams(ObjectParams):
    """Level keys of a wall."""

    kind: str = "wall"
    position: tuple[Coord, Coord] = Field((0.0, 0.0), description="Centre on the board, m.")
    size: tuple[Side, Side] = Field((1.0, 0.25), description="Extent along x and y, m.")
    height: float = Field(0.6, gt=0, le=20, description="Drawn height above the floor, m.")


class Wall(GameObject):
    """An axis-aligned block the marble bounces off."""

    kind = "wall"
    Params = WallParams

    def __init__(self, p: WallParams):
        x, y = p.position
        sx, sy = p.size
        super().__init__(position=(x, y, 0.0), radius=0.5 * (sx * sx + sy * sy) ** 0.5,
                         name=p.name)
        self.params = p
        self.lo = (x - 0.5 * sx, y - 0.5 * sy)  # m, the south-west corner
        self.hi = (x + 0.5 * sx, y + 0.5 * sy)  # m, the north-east corner

    @classmethod
    def from_params(cls, p: WallParams, world):
        return cls(p)

    def contact(self, center, radius: float):
        """How a disc at ``center`` overlaps the box: (outward unit normal, depth) or None.

        The normal points from the box's nearest point to the centre; a centre inside
        the box leaves through the nearest side.
        """
        (x0, y0), (x1, y1) = self.lo, self.hi
        nx, ny = min(max(center.x, x0), x1), min(max(center.y, y0), y1)
        dx, dy = center.x - nx, center.y - ny
        d2 = dx * dx + dy * dy
        if d2 >= radius * radius:
            return None
        if d2 > 1e-18:
            d = d2 ** 0.5
            return glm.vec3(dx / d, dy / d, 0.0), radius - d
        # the centre is inside: out through the side it is closest to
        exits = [(center.x - x0, glm.vec3(-1, 0, 0)), (x1 - center.x, glm.vec3(1, 0, 0)),
                 (center.y - y0, glm.vec3(0, -1, 0)), (y1 - center.y, glm.vec3(0, 1, 0))]
        gap, normal = min(exits, key=lambda e: e[0])
        return normal, gap + radius

    def bounce(self, marble, normal, speed: float) -> None:
        """The marble touched the wall (it has already bounced off): nothing more."""

    def draw(self, renderer):
        """The unit ``block`` mesh, stretched to the wall's box."""
        sx, sy = self.params.size
        renderer.push()
        renderer.translate(self.position)
        renderer.scale(glm.vec3(sx, sy, self.params.height))
        renderer.mesh("block")
        renderer.pop()
