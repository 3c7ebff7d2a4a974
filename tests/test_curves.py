"""Bezier curves by de Casteljau and the path's curve choice, checked against the formulas."""

import math
import random

import pytest
from pyglm import glm

from game.core.bezier import Bezier, bernstein, de_casteljau, derivative, split
from game.core.spline import PathParams, Spline, make_curve
from tests.fakegame import fake_game  # noqa: F401  (a fixture)

CONTROL = [(0.0, 0.0, 0.0), (1.0, 3.0, 0.0), (4.0, 3.5, 1.0), (6.0, -1.0, 2.0),
           (8.0, 0.5, -1.0), (9.0, 2.0, 0.0)]


def close(a, b, eps=1e-5):
    return glm.distance(glm.vec3(a), glm.vec3(b)) < eps


def path(keys, **kw):
    return PathParams.model_validate(
        {"keys": [{"position": list(p), "time": float(t)} for p, t in keys], **kw})


@pytest.mark.parametrize("degree", [1, 2, 3, 5])
def test_a_bezier_starts_and_ends_at_its_end_points_and_matches_the_bernstein_sum(degree):
    pts = CONTROL[: degree + 1]
    assert close(de_casteljau(pts, 0.0), pts[0]) and close(de_casteljau(pts, 1.0), pts[-1])
    rng = random.Random(degree)
    for _ in range(20):
        u = rng.random()
        assert close(de_casteljau(pts, u), bernstein(pts, u))


def test_the_quadratic_is_the_textbook_formula():
    p0, p1, p2 = (glm.vec3(p) for p in CONTROL[:3])
    for u in (0.1, 0.5, 0.8):
        want = (1 - u) ** 2 * p0 + 2 * u * (1 - u) * p1 + u * u * p2
        assert close(de_casteljau([p0, p1, p2], u), want)


def test_end_tangents_are_degree_times_the_end_chords_and_match_finite_differences():
    curve = Bezier(CONTROL, start=2.0, duration=4.0)
    n = len(CONTROL) - 1
    p = [glm.vec3(c) for c in CONTROL]
    assert close(curve.velocity(2.0), n * (p[1] - p[0]) / 4.0)
    assert close(curve.velocity(6.0), n * (p[n] - p[n - 1]) / 4.0)
    assert close(curve.acceleration(2.0), n * (n - 1) * (p[2] - 2 * p[1] + p[0]) / 16.0)
    h = 5e-3  # s; glm is single precision, so not much smaller
    for t in (2.7, 4.0, 5.3):
        numeric = (curve.position(t + h) - curve.position(t - h)) / (2 * h)
        assert close(curve.velocity(t), numeric, 2e-3)
        numeric2 = (curve.velocity(t + h) - curve.velocity(t - h)) / (2 * h)
        assert close(curve.acceleration(t), numeric2, 2e-3)
    assert len(derivative(CONTROL)) == n


def test_subdivision_reproduces_the_curve_on_both_halves():
    for u in (0.3, 0.5, 0.85):
        left, right = split(CONTROL, u)
        assert len(left) == len(right) == len(CONTROL)
        assert close(left[-1], de_casteljau(CONTROL, u)) and close(right[0], left[-1])
        assert close(left[0], CONTROL[0]) and close(right[-1], CONTROL[-1])
        for s in (0.0, 0.2, 0.6, 1.0):
            assert close(de_casteljau(left, s), de_casteljau(CONTROL, u * s))
            assert close(de_casteljau(right, s), de_casteljau(CONTROL, u + (1 - u) * s))


def test_a_bezier_path_runs_from_its_first_to_its_last_key_in_their_times():
    keys = list(zip(CONTROL, [1, 2, 3, 4, 5, 7], strict=True))
    c = make_curve(path(keys, curve="bezier"))
    assert isinstance(c, Bezier) and (c.start, c.end) == (1.0, 7.0)
    assert close(c.position(1.0), CONTROL[0]) and close(c.position(7.0), CONTROL[-1])
    assert close(c.position(0.0), CONTROL[0]) and close(c.position(99.0), CONTROL[-1])  # held
    assert close(c.position(4.0), de_casteljau(CONTROL, 0.5))  # uniform in time
    assert not close(c.position(3.0), CONTROL[2], 0.1)  # inner keys pull, they are not passed


def test_a_looping_bezier_closes_on_its_first_key_and_repeats_with_the_period():
    square = [(0, 0, 0), (10, 0, 0), (10, 10, 0), (0, 10, 0)]
    c = make_curve(path(list(zip(square, [0, 1, 2, 3], strict=True)), curve="bezier",
                        loop=True, period=8.0))
    assert close(c.position(0.0), square[0]) and close(c.position(8.0 - 1e-9), square[0], 1e-4)
    for t in (1.3, 5.1):
        assert close(c.position(t), c.position(t + 8.0))
        assert close(c.position(t), c.position(t - 16))
    assert close(c.position(4.0), de_casteljau(square + [square[0]], 0.5))
    pts = c.sample(33)
    assert close(pts[0], pts[-1], 1e-3)


def test_catmull_rom_is_the_textbook_uniform_curve_and_kochanek_bartels_its_generalisation():
    pts = [(0, 0, 0), (1, 2, 0), (3, 3, -1), (4, 0, 2), (6, 1, 0)]
    keys = list(zip(pts, [0, 1, 2, 3, 4], strict=True))
    cr = make_curve(path(keys, curve="catmull-rom"))
    p = [glm.vec3(q) for q in pts]
    for i in (1, 2, 3):  # uniform Catmull-Rom: the tangent is half the chord over two keys
        assert close(cr.velocity(i + 1e-9), (p[i + 1] - p[i - 1]) / 2, 1e-4)
    for u in (0.25, 0.5):  # the matrix form between keys 1 and 2
        want = 0.5 * (2 * p[1] + (-p[0] + p[2]) * u + (2 * p[0] - 5 * p[1] + 4 * p[2] - p[3])
                      * u * u + (-p[0] + 3 * p[1] - 3 * p[2] + p[3]) * u**3)
        assert close(cr.position(1 + u), want)
    # Kochanek-Bartels with bias and continuity: the outgoing and incoming tangents
    kb = PathParams.model_validate({"keys": [
        {"position": list(q), "time": float(t), "tension": 0.2 if t == 2 else 0.0,
         "bias": 0.5 if t == 2 else 0.0, "continuity": -0.3 if t == 2 else 0.0}
        for q, t in keys]})
    s = make_curve(kb)
    assert isinstance(s, Spline)
    d0, d1 = p[2] - p[1], p[3] - p[2]
    tt, b, cc = 0.2, 0.5, -0.3
    out = (1 - tt) * (1 + b) * (1 + cc) / 2 * d0 + (1 - tt) * (1 - b) * (1 - cc) / 2 * d1
    inc = (1 - tt) * (1 + b) * (1 - cc) / 2 * d0 + (1 - tt) * (1 - b) * (1 + cc) / 2 * d1
    assert close(s.velocity(2 + 1e-9), out, 1e-4) and close(s.velocity(2 - 1e-9), inc, 1e-4)


def test_curve_kinds_refuse_keys_they_do_not_use():
    keys = [{"position": [0, 0, 0], "time": 0}, {"position": [1, 0, 0], "time": 1, "tension": 0.5}]
    for curve in ("catmull-rom", "bezier"):
        with pytest.raises(ValueError, match="only a kochanek-bartels path uses tension"):
            PathParams.model_validate({"keys": keys, "curve": curve})
    many = [{"position": [i, 0, 0], "time": i} for i in range(33)]
    with pytest.raises(ValueError, match="at most 32 keys"):
        PathParams.model_validate({"keys": many, "curve": "bezier"})
    with pytest.raises(ValueError):
        PathParams.model_validate({"keys": keys[:1] + keys[:1], "curve": "hermite"})
    with pytest.raises(ValueError, match="make_curve"):
        Spline.from_params(PathParams.model_validate({"keys": keys[:1] + [
            {"position": [1, 0, 0], "time": 1}], "curve": "bezier"}))


@pytest.mark.usefixtures("fake_game")
def test_a_level_object_follows_a_bezier_path_and_the_validator_names_the_line():
    from game.core.level import check_text, parse_level
    from game.sim import run

    text = (
        '[level]\ngame = "fake"\n\n[[objects]]\nkind = "marker"\n\n[objects.path]\n'
        'curve = "bezier"\n'
        "keys = [{position = [0, 0, 0], time = 0}, {position = [10, 10, 0], time = 1},\n"
        "        {position = [20, 0, 0], time = 2}]\n"
    )
    world = parse_level(text, "p.toml").build()
    run(world, 60)  # one second: the middle of the curve
    marker = world.level_objects[0]
    assert close(marker.position, (10.0, 5.0, 0.0), 1e-4)  # (P0 + 2 P1 + P2) / 4
    assert (marker.orientation * glm.vec3(1, 0, 0)).x > 0.99  # level at the apex
    bad = text.replace('curve = "bezier"', 'curve = "bezeir"')
    level, issues = check_text(bad, "p.toml")
    assert level is None and issues[0].loc == "objects[0].path.curve" and issues[0].line == 8
    assert "bezier" in issues[0].message


@pytest.mark.usefixtures("fake_game")
def test_the_editor_draws_a_bezier_and_its_control_polygon_as_keys_move(tmp_path):
    from game.editor.model import EditorModel

    level = tmp_path / "b.toml"
    level.write_text(
        '[level]\ngame = "fake"\n\n[[objects]]\nkind = "marker"\n\n[objects.path]\n'
        'curve = "bezier"\nloop = true\n'
        "keys = [{position = [0, 0, 0], time = 0}, {position = [10, 0, 0], time = 1},\n"
        "        {position = [10, 10, 0], time = 2}]\n")
    model = EditorModel(level)
    pts = model.path_points(0, "path", 41)
    assert pts[0] == pytest.approx((0.0, 0.0)) and pts[-1] == pytest.approx((0.0, 0.0), abs=1e-3)
    assert model.control_polygon(0, "path") == [(0, 0), (10, 0), (10, 10), (0, 0)]
    model.move_path_key(0, "path", 2, 10.0, 30.0)
    moved = model.path_points(0, "path", 41)
    assert max(y for _, y in moved) > max(y for _, y in pts) + 4  # the curve follows the key
    assert model.control_polygon(0, "path")[2] == (10.0, 30.0)
    assert math.isclose(moved[20][1], de_casteljau(
        [(0, 0, 0), (10, 0, 0), (10, 30, 0), (0, 0, 0)], 0.5).y, abs_tol=1e-6)
