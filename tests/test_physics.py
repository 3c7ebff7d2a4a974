"""Physics helpers against closed-form answers."""

import math

import pytest
from pyglm import glm

from game.core.physics import euler_step, rand, ray_sphere, swept_sphere


def test_ray_sphere_head_on_hits_front_surface():
    t = ray_sphere(glm.vec3(0, 0, 0), glm.vec3(1, 0, 0), glm.vec3(10, 0, 0), 2.0)
    assert t == pytest.approx(8.0)


def test_ray_sphere_direction_length_scales_t():
    t = ray_sphere(glm.vec3(0, 0, 0), glm.vec3(4, 0, 0), glm.vec3(10, 0, 0), 2.0)
    assert t == pytest.approx(2.0)


def test_ray_sphere_offset_ray_matches_pythagoras():
    # Ray along x at height 1 against a sphere of radius 2: chord half-length sqrt(3).
    t = ray_sphere(glm.vec3(0, 1, 0), glm.vec3(1, 0, 0), glm.vec3(10, 0, 0), 2.0)
    assert t == pytest.approx(10 - math.sqrt(3))


def test_ray_sphere_misses_and_behind():
    assert ray_sphere(glm.vec3(0, 3, 0), glm.vec3(1, 0, 0), glm.vec3(10, 0, 0), 2.0) is None
    assert ray_sphere(glm.vec3(20, 0, 0), glm.vec3(1, 0, 0), glm.vec3(10, 0, 0), 2.0) is None


def test_ray_sphere_inside_is_zero():
    assert ray_sphere(glm.vec3(10, 0.5, 0), glm.vec3(1, 0, 0), glm.vec3(10, 0, 0), 2.0) == 0.0


@pytest.mark.parametrize("dt", [1 / 30, 1 / 60, 1 / 120])
def test_swept_sphere_catches_a_fast_bullet(dt):
    # 2000 units/s bullet, target radius 1 at distance 50: it crosses the target in
    # 1 ms, far less than a step, yet the sweep finds the hit at t = 49/2000 s.
    p_bullet, v_bullet = glm.vec3(0, 0, 0), glm.vec3(2000, 0, 0)
    target = glm.vec3(50, 0, 0)
    hit_step = None
    for step in range(10):
        t = swept_sphere(p_bullet, v_bullet, 0.0, target, glm.vec3(0), 1.0, dt)
        if t is not None:
            hit_step = step
            assert step * dt + t == pytest.approx(49 / 2000)
            break
        p_bullet = p_bullet + v_bullet * dt
    assert hit_step is not None


def test_swept_sphere_no_hit_beyond_dt():
    t = swept_sphere(
        glm.vec3(0), glm.vec3(10, 0, 0), 0.5, glm.vec3(100, 0, 0), glm.vec3(0), 0.5, 1 / 60
    )
    assert t is None


def test_swept_sphere_uses_relative_velocity():
    # Both move the same way at the same speed: they never meet.
    v = glm.vec3(500, 0, 0)
    assert swept_sphere(glm.vec3(0), v, 1, glm.vec3(5, 0, 0), v, 1, 1.0) is None
    # Head-on at 10 + 10 units/s from 10 apart with radii 1: contact at t = 8/20.
    t = swept_sphere(
        glm.vec3(0), glm.vec3(10, 0, 0), 1, glm.vec3(10, 0, 0), glm.vec3(-10, 0, 0), 1, 1.0
    )
    assert t == pytest.approx(0.4)


def test_euler_step_matches_closed_form_sums():
    # Constant acceleration a from rest, n steps of dt: semi-implicit Euler gives
    # v_n = a n dt and x_n = a dt^2 n (n + 1) / 2.
    a, dt, n = glm.vec3(0, 0, -9.81), 0.01, 100
    p, v = glm.vec3(0), glm.vec3(0)
    for _ in range(n):
        p, v = euler_step(p, v, a, dt)
    assert v.z == pytest.approx(-9.81 * n * dt)
    assert p.z == pytest.approx(-9.81 * dt * dt * n * (n + 1) / 2)


def test_rand_stays_in_range_and_uses_given_rng():
    import random

    r1, r2 = random.Random(7), random.Random(7)
    xs = [rand(r1, 2.0, 1.0) for _ in range(1000)]
    assert all(1.0 <= x <= 3.0 for x in xs)
    assert xs == [rand(r2, 2.0, 1.0) for _ in range(1000)]
    assert min(xs) < 1.1 and max(xs) > 2.9


def test_swept_sphere_is_the_ray_against_the_summed_sphere_bit_for_bit():
    import random

    rng = random.Random(5)
    hits = 0
    for _ in range(3000):
        p1, v1, p2, v2 = (glm.vec3(*(rng.uniform(-4, 4) for _ in range(3))) for _ in range(4))
        r1, r2, dt = rng.uniform(0, 1), rng.uniform(0, 1), rng.choice([1 / 60, 0.5, 2.0])
        t = ray_sphere(p1 - p2, v1 - v2, glm.vec3(0.0), r1 + r2)
        want = None if t is None or t > dt else t
        assert swept_sphere(p1, v1, r1, p2, v2, r2, dt) == want
        hits += want is not None and want > 0.0
    assert hits > 10  # the cases include hits inside the step, not only misses
