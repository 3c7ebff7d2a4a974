"""``floor``: a flat rectangle of board the marble rolls on; off every floor it falls.

A level builds its board from one or more floors (they may overlap, and gaps between
them are drops). The top is the plane z = 0. It is drawn as a flat height field
through ``renderer.terrain`` (so the checker texture tiles in metres, not stretched)
on a dark block that gives the board its thickness.
"""

from __future__ import annotations

from typing import Annotated

import numpy as np
from pydantic import Field, field_validator
from pyglm import glm

from game.api import AssetRef, Coord, GameObject, ObjectParams

CELL = 0.5  # m, grid spacing of the drawn surface; floor sides are multiples of it
THICKNESS = 0.4  # m, how deep the board is drawn below its top
TILE = 2.0  # m, one texture tile (2x2 checker squares of 1 m)


Side = Annotated[float, Field(ge=CELL, le=500)]  # m, one side of a floor


class FloorParams(ObjectParams):
    """Level keys of a floor."""

    kind: str = "floor"
    position: tuple[Coord, Coord] = Field((0.0, 0.0), description="Centre, m.")
    # new-level's template puts one object of each kind 40 m apart along +X: its
    # example floor is a strip long enough to lie under all of them
    size: tuple[Side, Side] = Field(
        (10.0, 10.0), examples=[(480.0, 20.0)],
        description=f"Extent along x and y, m; multiples of {CELL} m, at most 500.")
    texture: AssetRef = Field("floor", description="Surface texture, tiled every 2 m.")

    @field_validator("size")
    @classmethod
    def _whole_cells(cls, size):
        for side in size:
            if abs(side / CELL - round(side / CELL)) > 1e-9:
                raise ValueError(f"each side must be a multiple of {CELL} m")
        return size


class Floor(GameObject):
    """A flat rectangle of board the marble rolls on (and the height field it is drawn as)."""

    kind = "floor"
    Params = FloorParams

    def __init__(self, p: FloorParams):
        x, y = p.position
        sx, sy = p.size
        super().__init__(position=(x, y, 0.0), radius=0.5 * float(np.hypot(sx, sy)), name=p.name)
        self.size = (float(sx), float(sy))  # m
        self.lo = (x - 0.5 * sx, y - 0.5 * sy)  # m, the south-west corner
        self.hi = (x + 0.5 * sx, y + 0.5 * sy)  # m, the north-east corner
        # what renderer.terrain reads: a flat grid of samples, CELL apart
        nx, ny = round(sx / CELL) + 1, round(sy / CELL) + 1
        self.heights = np.zeros((ny, nx), np.float32)  # m
        self.origin = self.lo
        self.cell = CELL
        self.texture = p.texture
        self.texture_repeat = TILE / CELL  # cells per texture tile

    @classmethod
    def from_params(cls, p: FloorParams, world):
        return cls(p)

    def normals(self) -> np.ndarray:
        """Every sample's normal: straight up."""
        n = np.zeros((*self.heights.shape, 3), np.float32)
        n[..., 2] = 1.0
        return n

    def under(self, x: float, y: float) -> bool:
        """Whether the point (x, y) is on this floor (edges included)."""
        return self.lo[0] <= x <= self.hi[0] and self.lo[1] <= y <= self.hi[1]

    def draw(self, renderer):
        """The tiled top, then the block under it (darker: it is the board's side)."""
        renderer.terrain(self)
        renderer.push()
        renderer.translate(glm.vec3(self.position.x, self.position.y, -THICKNESS - 0.002))
        renderer.scale(glm.vec3(self.size[0], self.size[1], THICKNESS))
        renderer.mesh("block", (0.45, 0.4, 0.38, 1.0))
        renderer.pop()
