"""Kochanek-Bartels splines: Catmull-Rom known values, tension/bias/continuity, frames."""

import math

import pytest
from pyglm import glm

from game.core.spline import PathFollower, PathParams, Spline
from tests.fakegame import fake_game  # noqa: F401  (a fixture)


def catmull_rom(p0, p1, p2, p3, u):
    """The textbook uniform Catmull-Rom matrix form, independent of the code under test."""
    return 0.5 * (
        2 * p1
        + (-p0 + p2) * u
        + (2 * p0 - 5 * p1 + 4 * p2 - p3) * u * u
        + (-p0 + 3 * p1 - 3 * p2 + p3) * u * u * u
    )


POINTS = [(0.0, 0.0, 0.0), (1.0, 2.0, 0.5), (3.0, 3.0, -1.0), (4.0, 0.0, 2.0), (6.0, 1.0, 0.0)]


def test_tension_zero_is_catmull_rom_at_known_values():
    s = Spline(POINTS, [0, 1, 2, 3, 4])
    for seg in (1, 2):
        p = [glm.vec3(POINTS[seg + k]) for k in (-1, 0, 1, 2)]
        for u in (0.0, 0.25, 0.5, 0.75, 1.0):
            got = s.position(seg + u)
            want = catmull_rom(*p, u)
            assert glm.distance(got, want) < 1e-5, (seg, u, got, want)
    # Catmull-Rom reproduces a parabola on uniform keys: x^2 sampled at 0..3, read at 1.5
    parabola = Spline([(x, x * x, 0) for x in range(4)], [0, 1, 2, 3])
    assert parabola.position(1.5).y == pytest.approx(2.25)
    assert parabola.velocity(1.0).y == pytest.approx((4 - 0) / 2)


def test_keys_are_passed_and_tangents_follow_the_lecture_formula_for_uneven_times():
    times = [0.0, 0.5, 2.0, 2.5, 4.0]
    tension = [0.0, 0.3, -0.4, 0.8, 0.0]
    s = Spline(POINTS, times, tension=tension)
    r = [glm.vec3(p) for p in POINTS]
    for i, t in enumerate(times):
        assert glm.distance(s.position(t), r[i]) < 1e-5
    for i in (1, 2, 3):
        d0 = (r[i] - r[i - 1]) / (times[i] - times[i - 1])
        d1 = (r[i + 1] - r[i]) / (times[i + 1] - times[i])
        v = (1 - tension[i]) / 2 * (d0 + d1)
        assert glm.distance(s.velocity(times[i] + 1e-9), v) < 1e-4
        assert glm.distance(s.velocity(times[i] - 1e-9), v) < 1e-4  # C1 without continuity


def test_tension_one_stops_at_each_key_and_continuity_makes_a_corner():
    tight = Spline(POINTS, [0, 1, 2, 3, 4], tension=[1.0] * 5)
    assert glm.length(tight.velocity(2.0)) < 1e-6
    corner = Spline(POINTS, [0, 1, 2, 3, 4], continuity=[0, 0, 0.8, 0, 0])
    before, after = corner.velocity(2.0 - 1e-9), corner.velocity(2.0 + 1e-9)
    assert glm.distance(before, after) > 0.5
    leaning = Spline(POINTS, [0, 1, 2, 3, 4], bias=[0, 0, 1.0, 0, 0])
    d0 = glm.vec3(POINTS[2]) - glm.vec3(POINTS[1])
    assert glm.distance(leaning.velocity(2.0), d0) < 1e-5  # bias 1: all from the chord before


def test_a_loop_closes_smoothly_and_repeats_with_its_period():
    square = [(10, 0, 0), (0, 10, 0), (-10, 0, 0), (0, -10, 0)]
    s = Spline(square, [0, 1, 2, 3], loop=True, period=4.0)
    assert glm.distance(s.position(4.0), glm.vec3(10, 0, 0)) < 1e-5
    assert glm.distance(s.position(3.999999), s.position(0.0)) < 1e-3
    assert glm.distance(s.velocity(3.999999), s.velocity(0.0)) < 1e-3
    assert glm.distance(s.position(5.3), s.position(1.3)) < 1e-5
    assert glm.distance(s.position(-0.7), s.position(3.3)) < 1e-5
    assert len(s.sample(33)) == 33


def test_orientation_faces_along_the_path_with_up_or_the_frenet_frame():
    left_turn = Spline([(0, 0, 0), (10, 0, 0), (10, 10, 0)], [0, 1, 2])
    q = left_turn.orientation(1.0)
    forward = q * glm.vec3(1, 0, 0)
    assert glm.distance(forward, glm.normalize(left_turn.velocity(1.0))) < 1e-5
    assert (q * glm.vec3(0, 0, 1)).z == pytest.approx(1.0, abs=1e-5)  # binormal is +Z
    right_turn = Spline([(0, 0, 0), (10, 0, 0), (10, -10, 0)], [0, 1, 2])
    assert (right_turn.orientation(1.0) * glm.vec3(0, 0, 1)).z == pytest.approx(-1, abs=1e-5)
    q_up = right_turn.orientation(1.0, up=(0, 0, 1))
    assert (q_up * glm.vec3(0, 0, 1)).z == pytest.approx(1.0, abs=1e-5)
    straight = Spline([(0, 0, 0), (0, 10, 0)], [0, 1])
    q = straight.orientation(0.5)
    assert glm.distance(q * glm.vec3(1, 0, 0), glm.vec3(0, 1, 0)) < 1e-5
    assert glm.distance(q * glm.vec3(0, 0, 1), glm.vec3(0, 0, 1)) < 1e-5
    climb = Spline([(0, 0, 0), (10, 0, 10)], [0, 1])
    z = climb.orientation(0.5, up=(0, 0, 1)) * glm.vec3(0, 0, 1)
    assert glm.dot(z, glm.normalize(glm.vec3(10, 0, 10))) == pytest.approx(0, abs=1e-5)
    assert z.z > 0


def test_a_follower_reads_a_level_path_with_its_own_clock():
    path = PathParams.model_validate(
        {"keys": [{"position": [0, 0, 0], "time": 0}, {"position": [10, 0, 0], "time": 2}],
         "up": [0, 0, 1]}
    )
    f = PathFollower(path, start=5.0, speed=2.0)
    assert f.position_at(5.0) == glm.vec3(0, 0, 0)
    assert f.position_at(5.5).x == pytest.approx(5.0)
    assert f.velocity_at(5.5).x == pytest.approx(10.0)  # 5 units/s on the path, run twice as fast
    assert not f.finished(5.9) and f.finished(6.0)
    assert math.isclose(glm.length(f.orientation_at(5.5) * glm.vec3(1, 0, 0)), 1.0, rel_tol=1e-6)


def test_bad_paths_are_refused():
    with pytest.raises(ValueError):
        Spline([(0, 0, 0)], [0])
    with pytest.raises(ValueError):
        Spline([(0, 0, 0), (1, 0, 0)], [1, 1])
    with pytest.raises(ValueError, match="period"):
        PathParams.model_validate(
            {"keys": [{"position": [0, 0, 0], "time": 0}, {"position": [1, 0, 0], "time": 3}],
             "loop": True, "period": 2}
        )


@pytest.mark.usefixtures("fake_game")
def test_a_kind_with_a_path_key_follows_it_through_the_simulation():
    from game.core.level import parse_level
    from game.sim import run

    text = (
        '[level]\ngame = "fake"\n\n[[objects]]\nkind = "marker"\n\n[objects.path]\n'
        "keys = [{position = [0, 0, 0], time = 0}, {position = [10, 0, 0], time = 1},\n"
        "        {position = [10, 10, 0], time = 2}]\n"
    )
    world = parse_level(text, "p.toml").build()
    run(world, 60)  # one second at 60 ticks per second
    marker = world.level_objects[0]
    assert glm.distance(marker.position, glm.vec3(10, 0, 0)) < 1e-4
    assert (marker.orientation * glm.vec3(1, 0, 0)).y > 0.5  # turning toward the third key
