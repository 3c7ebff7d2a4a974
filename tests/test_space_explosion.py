"""Explosions: numpy particle arrays with the seed's ranges; the system removes itself."""

import numpy as np
from pyglm import glm

from game.core.draw import RecordingRenderer
from game.core.world import World
from game.space.explosion import SIZE_SCALE, SPEED_SCALE, Explosion


def test_particles_start_in_the_seeds_ranges():
    world = World(seed=5)
    e = world.join(Explosion(glm.vec3(1, 2, 3), world.np_rng, count=500))
    assert e.pos.shape == (500, 3) and e.color.shape == (500, 4)
    assert np.all((e.lifetime >= 1.0) & (e.lifetime <= 3.0))
    assert np.all(np.abs(e.vel) <= 0.4 * SPEED_SCALE)
    assert np.all((e.color[:, 1] >= 0.25) & (e.color[:, 1] <= 0.75))
    final = e.dsize * e.lifetime / SIZE_SCALE  # size grown over a whole life
    assert np.all((final >= 0.25 - 1e-9) & (final <= 0.75 + 1e-9))
    assert e.lifetime.std() > 0.3  # really random, not one value


def test_particle_count_falls_to_zero_and_the_system_leaves_the_world():
    world = World(seed=1)
    e = world.join(Explosion(glm.vec3(0), world.np_rng, count=200))
    counts = []
    for _ in range(60 * 4):
        world.step()
        counts.append(e.count)
        if not e.alive:
            break
    assert counts[0] == 200
    assert all(a >= b for a, b in zip(counts, counts[1:], strict=False))
    assert counts[-1] == 0 and e not in world.objects
    assert 60 * 2.9 < len(counts) <= 60 * 3.0 + 2  # the longest lifetime is at most 3 s
    assert world.objects_of("explosion") == []


def test_colour_fades_and_the_draw_is_one_array_call():
    world = World(seed=2)
    e = world.join(Explosion(glm.vec3(0), world.np_rng, count=50))
    alpha0 = e.color[:, 3].copy()
    for _ in range(30):
        world.step()
    assert np.all(e.color[:, 3] < alpha0[: e.count])
    r = RecordingRenderer(alpha=0.5)
    e.draw(r)
    assert r.calls == [("particles", (e.count, "glow", "add"))]


def test_same_seed_same_particles():
    a, b = World(seed=9), World(seed=9)
    ea = a.join(Explosion(glm.vec3(0), a.np_rng))
    eb = b.join(Explosion(glm.vec3(0), b.np_rng))
    assert np.array_equal(ea.vel, eb.vel) and np.array_equal(ea.lifetime, eb.lifetime)
