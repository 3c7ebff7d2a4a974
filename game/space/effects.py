"""The space shooter's ready-made emitter: a ship's engine exhaust.

An :class:`~game.api.EmitterSpec` holds the same keys a level's ``emitter`` has; each
number is a UniformRange (the seed's Rand(mean, variance)).
"""

from __future__ import annotations

from game.api import EmitterSpec, UniformColor, UniformRange


def _r(mean: float, variance: float = 0.0) -> UniformRange:
    return UniformRange(mean=mean, variance=variance)


# A ship's engine: a short hot plume out of the tail (-X), scaled by the throttle.
EXHAUST = EmitterSpec(
    rate=_r(100.0, 15.0), lifetime=_r(0.45, 0.15), speed=_r(8.0, 2.0),
    direction=(-1.0, 0.0, 0.0), spread_deg=_r(6.0, 4.0), drag=_r(2.0, 0.5), inherit=1.0,
    size_start=_r(0.55, 0.15), size_end=_r(0.1, 0.05),
    color_start=UniformColor(mean=(0.55, 0.8, 1.0, 0.9), variance=(0.1, 0.1, 0.0, 0.1)),
    color_end=UniformColor(mean=(0.9, 0.3, 0.1, 0.0)), max_particles=200, texture="glow",
)
