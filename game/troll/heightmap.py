"""Height samples for the terrain: fractal value noise and Gaussian hills.

A terrain may also read its heights from a grayscale PNG (``heightmap = "..."``),
decoded by the engine (``game.api.read_heightmap``).
"""

from __future__ import annotations

import numpy as np


def value_noise(shape, cell: float, wavelength: float, octaves: int, persistence: float,
                seed: int) -> np.ndarray:
    """(ny, nx) fractal value noise in about [-1, 1]: smoothstep-blended random lattices.

    Octave k has wavelength ``wavelength / 2**k`` (metres) and weight
    ``persistence**k``; the sum is divided by the total weight.
    """
    rng = np.random.default_rng(seed)
    ny, nx = shape
    ys, xs = np.mgrid[0:ny, 0:nx].astype(np.float64) * cell
    total = np.zeros(shape)
    weight_sum = 0.0
    for k in range(octaves):
        wl = wavelength / 2**k
        gx, gy = xs / wl, ys / wl
        lattice = rng.uniform(-1.0, 1.0, (int(gy.max()) + 2, int(gx.max()) + 2))
        i, j = gx.astype(int), gy.astype(int)
        fx, fy = gx - i, gy - j
        fx, fy = fx * fx * (3 - 2 * fx), fy * fy * (3 - 2 * fy)
        top = lattice[j, i] * (1 - fx) + lattice[j, i + 1] * fx
        bottom = lattice[j + 1, i] * (1 - fx) + lattice[j + 1, i + 1] * fx
        w = persistence**k
        total += w * (top * (1 - fy) + bottom * fy)
        weight_sum += w
    return total / weight_sum


def hills(xs: np.ndarray, ys: np.ndarray, specs) -> np.ndarray:
    """Sum of Gaussian hills h * exp(-d^2 / (2 r^2)); ``specs`` have x, y, height, radius."""
    out = np.zeros(np.broadcast(xs, ys).shape)
    for s in specs:
        d2 = (xs - s.x) ** 2 + (ys - s.y) ** 2
        out += s.height * np.exp(-d2 / (2.0 * s.radius**2))
    return out
