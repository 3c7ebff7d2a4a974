"""``terrain``: a height field from noise parameters, hills or a grayscale PNG.

The terrain is a square grid of height samples centred on the origin: sample
[j, i] lies at (x0 + i*cell, y0 + j*cell) with height ``heights[j, i]`` (metres).
``height(x, y)`` interpolates bilinearly and clamps outside the grid, so walkers and
bullets read a continuous surface; ``normal(x, y)`` is the gradient's normal.

The object itself is what ``renderer.terrain(field)`` takes (``game.api.Renderer``):
``heights``, ``origin``, ``cell``, ``normals()``, ``texture``, ``texture_repeat``.
A PNG height map is read with the pure-Python decoder in ``heightmap.py``; the
asset resolver (``world.assets``, :class:`game.api.Assets`) finds it in the level's folder, then in
``assets/`` (a bare name in ``assets/heightmaps``); row 0 of the image is the north
(+Y) edge, black is ``base`` and white ``base + png_height``; ``size`` is the side of
the square it covers.
"""

from __future__ import annotations

import math

import numpy as np
from pydantic import Field
from pyglm import glm

from game.api import (
    Finite,
    GameObject,
    HeightmapRef,
    Model,
    NonNegative,
    ObjectParams,
    Positive,
    TextureRef,
    ground_height,
    ground_of,
)
from game.troll.heightmap import hills, read_gray_png, value_noise

MAX_CELLS = 512  # cells per side; 513^2 samples is a 1 MB display list at most
MAX_SIZE = 10_000.0  # m, side of the terrain square
MAX_LATTICE = 2048  # noise lattice points per side in the finest octave (32 MB of floats)


class HillParams(Model):
    """One Gaussian hill added to the surface."""

    x: Finite = 0.0
    y: Finite = 0.0
    height: float = Field(5.0, ge=-1000, le=1000, description="Peak height, m (negative: a pit).")
    radius: Positive = Field(10.0, description="Standard deviation of the bump, m.")


class TerrainParams(ObjectParams):
    """Level keys of the terrain."""

    kind: str = "terrain"
    size: float = Field(200.0, gt=1, le=MAX_SIZE, description="Side of the square, m.")
    cells: int = Field(128, ge=2, le=MAX_CELLS, description="Grid cells per side.")
    base: Finite = Field(0.0, description="Height added everywhere, m.")
    amplitude: NonNegative = Field(6.0, le=1000, description="Noise amplitude, m.")
    wavelength: Positive = Field(60.0, description="Largest noise feature, m; size / "
                                 "(wavelength / 2^(octaves-1)) may be at most 2048.")
    octaves: int = Field(4, ge=1, le=8, description="Noise octaves.")
    persistence: float = Field(0.5, gt=0, le=1, description="Weight ratio of octaves.")
    noise_seed: int = Field(1, ge=0, le=2**32 - 1, description="Seed of the noise lattice.")
    hills: list[HillParams] = Field(default_factory=list, max_length=64)
    heightmap: HeightmapRef | None = Field(None, description="Grayscale PNG height map.")
    png_height: float = Field(20.0, ge=0, le=1000, description="Height of white, m.")
    texture: TextureRef = Field("grass", description="Ground texture name.")
    texture_repeat: Positive = Field(4.0, description="Cells one texture tile spans.")


class Terrain(GameObject):
    """A static height field; walkers stand on it, bullets hit it."""

    kind = "terrain"
    Params = TerrainParams

    def __init__(self, heights: np.ndarray, cell: float, origin=None, texture="grass",
                 texture_repeat=4.0, name=None):
        super().__init__(radius=0.0, name=name)
        self.heights = np.ascontiguousarray(heights, np.float32)
        ny, nx = self.heights.shape
        if nx < 2 or ny < 2:
            raise ValueError("a height field needs at least 2x2 samples")
        self.cell = float(cell)
        if origin is None:
            origin = (-(nx - 1) * self.cell / 2.0, -(ny - 1) * self.cell / 2.0)
        self.origin = (float(origin[0]), float(origin[1]))
        self.texture = texture
        self.texture_repeat = float(texture_repeat)
        self._h = self.heights.astype(np.float64)
        self._normals = None

    @classmethod
    def from_params(cls, p: TerrainParams, world):
        if p.heightmap:
            img = read_gray_png(world.assets.path(p.heightmap, "heightmaps"))[::-1]  # top = +y
            ny, nx = img.shape
            cell = p.size / (max(nx, ny) - 1)
            heights = p.base + p.png_height * img
        else:
            n = p.cells + 1
            cell = p.size / p.cells
            heights = np.full((n, n), p.base)
            side = p.size * 2 ** (p.octaves - 1) / p.wavelength  # finest lattice: (side + 2)^2
            if p.amplitude and side > MAX_LATTICE:
                raise ValueError(
                    f"wavelength: size / the finest octave (wavelength / 2^{p.octaves - 1}) "
                    f"is {side:.4g}, at most {MAX_LATTICE}; raise wavelength or lower octaves")
            if p.amplitude:
                heights += p.amplitude * value_noise(
                    (n, n), cell, p.wavelength, p.octaves, p.persistence, p.noise_seed)
        ny, nx = heights.shape
        x0, y0 = -(nx - 1) * cell / 2.0, -(ny - 1) * cell / 2.0
        xs = x0 + np.arange(nx) * cell
        ys = y0 + np.arange(ny) * cell
        heights = heights + hills(xs[None, :], ys[:, None], p.hills)
        return cls(heights, cell, (x0, y0), p.texture, p.texture_repeat, name=p.name)

    # -- queries -------------------------------------------------------------------
    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """(x min, y min, x max, y max) of the grid, m."""
        ny, nx = self.heights.shape
        x0, y0 = self.origin
        return x0, y0, x0 + (nx - 1) * self.cell, y0 + (ny - 1) * self.cell

    def clamp(self, x: float, y: float, margin: float = 0.0) -> tuple[float, float]:
        """The nearest point inside the grid, at least ``margin`` from its edge."""
        x0, y0, x1, y1 = self.bounds
        return min(max(x, x0 + margin), x1 - margin), min(max(y, y0 + margin), y1 - margin)

    def height(self, x: float, y: float) -> float:
        """Bilinear height at (x, y), m; clamped to the edge samples outside the grid."""
        ny, nx = self._h.shape
        fx = min(max((x - self.origin[0]) / self.cell, 0.0), nx - 1.0)
        fy = min(max((y - self.origin[1]) / self.cell, 0.0), ny - 1.0)
        i, j = min(int(fx), nx - 2), min(int(fy), ny - 2)
        tx, ty = fx - i, fy - j
        h = self._h
        top = h[j, i] + (h[j, i + 1] - h[j, i]) * tx
        bottom = h[j + 1, i] + (h[j + 1, i + 1] - h[j + 1, i]) * tx
        return float(top + (bottom - top) * ty)

    def normal(self, x: float, y: float) -> glm.vec3:
        """Unit surface normal at (x, y) from central differences of ``height``."""
        e = self.cell * 0.5
        dx = (self.height(x + e, y) - self.height(x - e, y)) / (2 * e)
        dy = (self.height(x, y + e) - self.height(x, y - e)) / (2 * e)
        return glm.normalize(glm.vec3(-dx, -dy, 1.0))

    def normals(self) -> np.ndarray:
        """(ny, nx, 3) float32 unit normals of the samples (for lighting)."""
        if self._normals is None:
            gy, gx = np.gradient(self._h, self.cell)
            n = np.stack([-gx, -gy, np.ones_like(gx)], axis=-1)
            n /= np.linalg.norm(n, axis=-1, keepdims=True)
            self._normals = n.astype(np.float32)
        return self._normals

    def slope_deg(self, x: float, y: float) -> float:
        """Angle of the surface from horizontal, degrees."""
        return math.degrees(math.acos(min(1.0, self.normal(x, y).z)))

    # -- phases ----------------------------------------------------------------------
    def intersect(self, origin, direction):
        return None  # the ground is tested by height, not as a sphere

    def draw(self, renderer):
        renderer.terrain(self)

    def state(self):
        s = super().state()
        s.update(cell=self.cell, origin=list(self.origin), shape=list(self.heights.shape),
                 checksum=float(self._h.sum()))
        return s


# The ground of a troll level is the engine's (game.api): its walkers and stones ask
# ground_height(world, x, y) and ground_of(world); the names stay importable from here.
__all__ = ["MAX_CELLS", "MAX_LATTICE", "MAX_SIZE", "HillParams", "Terrain", "TerrainParams",
           "ground_height", "ground_of"]
