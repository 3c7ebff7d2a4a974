"""The numbers an emitter draws per particle: :class:`UniformRange` and
:class:`UniformColor` (the seed's Rand), and their shorthands :func:`rand` and :func:`rgba`.

Their own module so that game.common.emitter stays within the lint test's 500 lines;
game.common.emitter (and game.api) still export them.
"""

from __future__ import annotations

import numpy as np
from pydantic import Field

from game.core.schema import Finite, Fraction, Model, NonNegative


class UniformRange(Model):
    """A number drawn per particle, uniform in [mean - variance, mean + variance].

    The seed's Rand(mean, variance); ``variance`` is the half-width of the range (the
    level keys keep the seed's names). ``UniformRange(mean=2.0, variance=0.5)``.
    """

    mean: Finite = Field(description="The middle of the range.", examples=[1.0])
    variance: NonNegative = Field(0.0, description="How far either side of the mean.")

    def draw(self, rng: np.random.Generator, size) -> np.ndarray:
        """``size`` values (an int or a shape) from ``rng``."""
        return self.mean + self.variance * (2.0 * rng.random(size) - 1.0)


class UniformColor(Model):
    """A colour drawn per particle: each of r, g, b, a is a UniformRange, clipped to 0..1."""

    mean: tuple[Fraction, Fraction, Fraction, Fraction] = Field(
        description="r, g, b, alpha.", examples=[(1.0, 1.0, 1.0, 1.0)])
    variance: tuple[Fraction, Fraction, Fraction, Fraction] = (0.0, 0.0, 0.0, 0.0)

    def draw(self, rng: np.random.Generator, n: int) -> np.ndarray:
        mean, var = np.array(self.mean), np.array(self.variance)
        return np.clip(mean + var * (2.0 * rng.random((n, 4)) - 1.0), 0.0, 1.0)


def rand(mean: float, variance: float = 0.0) -> UniformRange:
    """Shorthand for ``UniformRange(mean=mean, variance=variance)``."""
    return UniformRange(mean=mean, variance=variance)


def rgba(mean, variance=(0.0, 0.0, 0.0, 0.0)) -> UniformColor:
    """Shorthand for ``UniformColor(mean=mean, variance=variance)``."""
    return UniformColor(mean=tuple(mean), variance=tuple(variance))


Rand, RandColor = UniformRange, UniformColor  # the old names (game.api warns about Rand)
