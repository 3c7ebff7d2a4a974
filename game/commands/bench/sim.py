"""The ``sim`` and ``particles`` cases: simulation steps with no drawing.

``sim``: N AI ships of the space game around an idle avatar in open space (no
planets), with the bullets they fire; the avatar is in bench mode (it takes no
damage, so the run never ends). Ships start uniformly in a ball whose volume grows
with N (constant density), outside 30 units of the avatar, heading anywhere at half
their cruise speed. The figure is ms per ``world.step()``.

``particles``: one explosion of N particles, ms per ``Explosion.animate`` step,
against a bare numpy kernel doing the same maths on the same arrays.
"""

from __future__ import annotations

import math

import numpy as np
from pyglm import glm

DENSITY_RADIUS = 40.0  # units; the ships' ball has radius this times cbrt(N)
CLEAR = 30.0  # units kept free around the avatar at the start
SIM_WARMUP = 10  # steps before timing


def ships_world(n: int, seed: int = 0):
    """A space world: an invulnerable idle avatar and ``n`` ships around it."""
    from game.core.world import World
    from game.space.avatar import Avatar
    from game.space.ship import Ship

    class BenchAvatar(Avatar):
        """The avatar in bench mode: endless health, so the ships never win."""

        def __init__(self):
            super().__init__()
            self.health = math.inf

    world = World(seed=seed, game="space")
    avatar = world.join(BenchAvatar())
    world.viewer = avatar
    rng = np.random.default_rng(seed)
    radius = DENSITY_RADIUS * n ** (1.0 / 3.0) + CLEAR
    placed = 0
    while placed < n:
        p = rng.uniform(-radius, radius, 3)
        d = float(np.linalg.norm(p))
        if CLEAR <= d <= radius:
            heading = float(rng.uniform(0.0, 360.0))
            world.join(Ship(position=tuple(p), heading_deg=heading, speed=8.0))
            placed += 1
    return world


def run_sims(sizes: list[int], steps: int, profile=None) -> list[dict]:
    """ms per step of ``ships_world(n)`` for each size, timed in alternating blocks.

    Several sizes in one process alternate every few steps, so that their ratio (the
    scaling the broad phase is for) does not depend on what else the machine does.
    Every size after the first also gets ``ratio``: its median over the first's.
    """
    from game.commands.bench.timing import interleaved, summary

    worlds = [ships_world(n) for n in sizes]
    times = interleaved([w.step for w in worlds], steps, block=5, warmup=SIM_WARMUP,
                        profiles=[profile] * len(worlds))
    results = []
    for n, w, t in zip(sizes, worlds, times, strict=True):
        r = {"case": "sim", "ships": n, "steps": steps}
        r.update(summary(t))
        r["objects_at_end"] = w.counts()
        if results:
            r["ratio"] = round(r["median_ms"] / results[0]["median_ms"], 3)
            r["ratio_to"] = sizes[0]
        results.append(r)
    return results


def kernel_state(explosion) -> dict:
    """Copies of an explosion's arrays, for the bare kernel."""
    names = ("lifetime", "age", "size", "dsize", "pos", "vel", "acc", "color", "dcolor")
    return {k: np.array(getattr(explosion, k)) for k in names}


def kernel_step(s: dict, dt: float) -> None:
    """The explosion's maths as bare numpy on a dict of arrays (the comparison)."""
    s["pos"] += s["vel"] * dt
    s["vel"] += s["acc"] * dt
    s["age"] += dt
    s["size"] += s["dsize"] * dt
    s["color"] += s["dcolor"] * dt
    np.clip(s["color"], 0.0, 1.0, out=s["color"])
    live = s["age"] <= s["lifetime"]
    if not live.all():
        for k in s:
            s[k] = s[k][live]


def run_particles(count: int, steps: int, profile=None) -> dict:
    """ms per update of an explosion of ``count`` particles, and of the bare kernel."""
    from game.commands.bench.timing import interleaved, summary
    from game.space.explosion import Explosion

    dt = 1.0 / 60.0
    boom = Explosion(glm.vec3(0.0), np.random.default_rng(1), count=count)
    state = kernel_state(boom)

    def mine():
        boom.animate(dt)

    def bare():
        kernel_step(state, dt)

    # centre the timed window on 1 s, where the first particles die (lifetimes are 1
    # to 3 s), so the dropping of dead rows is timed as well as the plain update
    warm = max(3, math.ceil(1.0 / dt) - steps // 2)
    a, b = interleaved([mine, bare], steps, block=5, warmup=warm, profiles=[profile, None])
    result = {"case": "particles", "count": count, "steps": steps}
    result.update(summary(a))
    result["kernel"] = summary(b)
    result["ratio"] = round(result["median_ms"] / result["kernel"]["median_ms"], 3)
    result["alive_at_end"] = int(boom.count)
    return result
