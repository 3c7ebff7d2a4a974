"""The troll hunt's ready-made emitters: a dying troll's smoke, a landing stone's dust.

Each :class:`~game.api.EmitterSpec` holds the same keys a level's ``emitter`` has; each
number is a UniformRange (the seed's Rand(mean, variance)).
"""

from __future__ import annotations

from game.api import EmitterSpec, UniformColor, UniformRange


def _r(mean: float, variance: float = 0.0) -> UniformRange:
    return UniformRange(mean=mean, variance=variance)


# A dying troll: grey smoke rising off it for a few seconds.
SMOKE = EmitterSpec(
    rate=_r(22.0, 6.0), duration=3.0, lifetime=_r(2.2, 0.6), speed=_r(0.6, 0.3),
    direction=(0.0, 0.0, 1.0), spread_deg=_r(25.0, 15.0), radius=0.35,
    gravity=_r(-0.8, 0.3), drag=_r(0.6, 0.2),
    size_start=_r(0.3, 0.1), size_end=_r(1.3, 0.3),
    color_start=UniformColor(mean=(0.45, 0.43, 0.4, 0.55), variance=(0.05, 0.05, 0.05, 0.1)),
    color_end=UniformColor(mean=(0.3, 0.3, 0.3, 0.0)), max_particles=300, texture="puff",
    blend="alpha",
)

# Where a stone lands: a puff of brown dust thrown up and out, falling back.
DUST = EmitterSpec(
    rate=_r(0.0), burst=28, duration=0.05, lifetime=_r(0.9, 0.3), speed=_r(2.2, 0.8),
    direction=(0.0, 0.0, 1.0), spread_deg=_r(55.0, 20.0), gravity=_r(4.0, 1.0),
    drag=_r(2.5, 0.5), size_start=_r(0.12, 0.04), size_end=_r(0.55, 0.15),
    color_start=UniformColor(mean=(0.55, 0.45, 0.3, 0.8), variance=(0.05, 0.05, 0.05, 0.1)),
    color_end=UniformColor(mean=(0.5, 0.42, 0.3, 0.0)), max_particles=60, texture="puff",
    blend="alpha",
)
