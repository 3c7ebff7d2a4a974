"""Ready-made emitters the games attach to their objects: exhaust, smoke and dust.

Each is an :class:`~game.common.emitter.EmitterSpec`, the same keys a level's
``emitter`` has; the numbers are Rand(mean, variance) as the seed writes them.
"""

from __future__ import annotations

from game.common.emitter import EmitterSpec, rand, rgba

# A ship's engine: a short hot plume out of the tail (-X), scaled by the throttle.
EXHAUST = EmitterSpec(
    rate=rand(100.0, 15.0), lifetime=rand(0.45, 0.15), speed=rand(8.0, 2.0),
    direction=(-1.0, 0.0, 0.0), spread_deg=rand(6.0, 4.0), drag=rand(2.0, 0.5), inherit=1.0,
    size_start=rand(0.55, 0.15), size_end=rand(0.1, 0.05),
    color_start=rgba((0.55, 0.8, 1.0, 0.9), (0.1, 0.1, 0.0, 0.1)),
    color_end=rgba((0.9, 0.3, 0.1, 0.0)), max_particles=200, texture="glow",
)

# A dying troll: grey smoke rising off it for a few seconds.
SMOKE = EmitterSpec(
    rate=rand(22.0, 6.0), duration=3.0, lifetime=rand(2.2, 0.6), speed=rand(0.6, 0.3),
    direction=(0.0, 0.0, 1.0), spread_deg=rand(25.0, 15.0), radius=0.35,
    gravity=rand(-0.8, 0.3), drag=rand(0.6, 0.2),
    size_start=rand(0.3, 0.1), size_end=rand(1.3, 0.3),
    color_start=rgba((0.45, 0.43, 0.4, 0.55), (0.05, 0.05, 0.05, 0.1)),
    color_end=rgba((0.3, 0.3, 0.3, 0.0)), max_particles=300, texture="puff", blend="alpha",
)

# Where a stone lands: a puff of brown dust thrown up and out, falling back.
DUST = EmitterSpec(
    rate=rand(0.0), burst=28, duration=0.05, lifetime=rand(0.9, 0.3), speed=rand(2.2, 0.8),
    direction=(0.0, 0.0, 1.0), spread_deg=rand(55.0, 20.0), gravity=rand(4.0, 1.0),
    drag=rand(2.5, 0.5), size_start=rand(0.12, 0.04), size_end=rand(0.55, 0.15),
    color_start=rgba((0.55, 0.45, 0.3, 0.8), (0.05, 0.05, 0.05, 0.1)),
    color_end=rgba((0.5, 0.42, 0.3, 0.0)), max_particles=60, texture="puff", blend="alpha",
)
