"""Height maps for troll terrains: grey PNGs, black low and white high.

``highlands``: a grassy basin in the middle of a ring of ridges, a saddle pass to the
north-east and a stream bed winding out to the south; fractal noise roughens it all.
Row 0 of the image is the north (+Y) edge, as ``game.troll.terrain`` reads it. The
arrays are made from seeded noise only, so every run writes the same bytes.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from game.assetgen.textures import tile_noise, write_png

SIZE = 257  # pixels a side: 256 cells, a power of two plus the closing sample


def highlands() -> np.ndarray:
    """(SIZE, SIZE) uint8 heights of the highlands."""
    c = np.linspace(-1.0, 1.0, SIZE)
    x, y = np.meshgrid(c, -c)  # row 0 at the top is +y, the north
    r = np.hypot(x, y)
    ring = np.exp(-((r - 0.72) / 0.16) ** 2)  # the ridges round the basin
    angle = np.arctan2(y, x)
    ring *= 1.0 - 0.75 * np.exp(-((angle - np.pi / 4) / 0.28) ** 2)  # the pass, north-east
    stream = np.exp(-((x - 0.18 * np.sin(5.0 * y)) / 0.07) ** 2) * (y < 0.05)
    basin = 0.12 * np.exp(-(r / 0.45) ** 2)  # a gentle rise in the middle
    noise = tile_noise(SIZE - 1, 77, cells=6, octaves=4)
    noise = np.pad(noise, ((0, 1), (0, 1)), mode="wrap")
    h = 0.18 + 0.62 * ring + basin - 0.06 * stream + 0.1 * (noise - 0.5) * (0.4 + ring)
    h = (h - h.min()) / (h.max() - h.min())
    return np.round(h * 255).astype(np.uint8)


def images() -> dict[str, np.ndarray]:
    """Every height map by name."""
    return {"highlands": highlands()}


def generate(assets_dir: Path) -> list[Path]:
    """Write ``assets_dir/heightmaps/<name>.png`` for every height map."""
    folder = Path(assets_dir) / "heightmaps"
    return [write_png(folder / f"{name}.png", img) for name, img in images().items()]
