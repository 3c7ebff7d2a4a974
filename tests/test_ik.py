"""Inverse kinematics and quaternion keyframes, against the formulas they come from."""

import math
import random

import pytest
from pyglm import glm

from game.core import ik
from game.core.keyframes import Clip, Track, angle_of, blend, euler_deg, slerp_short

X, Y, Z = glm.vec3(1, 0, 0), glm.vec3(0, 1, 0), glm.vec3(0, 0, 1)


def close(a, b, eps=1e-4):
    return glm.distance(glm.vec3(a), glm.vec3(b)) < eps


def test_two_bone_angles_put_the_end_where_the_seeds_leg_formulas_say():
    assert ik.two_bone_angles(1.0, 1.0, 1.0, 1.0) == pytest.approx((0.0, math.pi / 2))
    rng = random.Random(3)
    for _ in range(50):
        l1, l2 = rng.uniform(0.3, 1.0), rng.uniform(0.3, 1.0)
        d = rng.uniform(abs(l1 - l2) + 0.01, l1 + l2 - 0.01)
        a = rng.uniform(-math.pi, math.pi)
        fwd, up = d * math.cos(a), d * math.sin(a)
        phi, theta = ik.two_bone_angles(l1, l2, fwd, up)
        assert l1 * math.cos(phi) + l2 * math.cos(phi + theta) == pytest.approx(fwd, abs=1e-9)
        assert l1 * math.sin(phi) + l2 * math.sin(phi + theta) == pytest.approx(up, abs=1e-9)
        # the knee angle is the law of cosines' one
        assert math.cos(theta) == pytest.approx((d * d - l1 * l1 - l2 * l2) / (2 * l1 * l2))
    # out of reach: straight at the target
    phi, theta = ik.two_bone_angles(1.0, 0.5, 3.0, 3.0)
    assert theta == pytest.approx(0.0, abs=1e-6) and phi == pytest.approx(math.pi / 4)


def test_two_bone_reaches_keeps_lengths_and_bends_toward_the_pole():
    hip, knee, ankle = glm.vec3(0, 0, 1), glm.vec3(0, 0, 0.55), glm.vec3(0, 0, 0.1)
    target = glm.vec3(0.2, 0.1, 0.3)
    root, mid, end = ik.two_bone(hip, knee, ankle, target, pole=X)
    assert close(root, hip) and close(end, target)
    assert glm.distance(root, mid) == pytest.approx(0.45, abs=1e-5)
    assert glm.distance(mid, end) == pytest.approx(0.45, abs=1e-5)
    axis = glm.normalize(target - hip)
    off = (mid - hip) - axis * glm.dot(mid - hip, axis)
    assert glm.dot(off, X) > 0.1  # the knee went forward
    # the knee's interior angle is the triangle's
    inner = math.acos(glm.dot(glm.normalize(root - mid), glm.normalize(end - mid)))
    d = glm.distance(hip, target)
    assert math.cos(inner) == pytest.approx((2 * 0.45**2 - d * d) / (2 * 0.45**2), abs=1e-4)
    # out of reach: a straight leg pointing at the target
    far = glm.vec3(3, 0, 1)
    _, mid, end = ik.two_bone(hip, knee, ankle, far, pole=X)
    assert close(end, hip + glm.normalize(far - hip) * 0.9)
    assert close(mid, hip + glm.normalize(far - hip) * 0.45)


def test_ccd_reaches_with_a_long_chain_keeps_bone_lengths_and_respects_limits():
    chain = [glm.vec3(0, 0, 0), glm.vec3(0, 0, 0.5), glm.vec3(0, 0, 1.0), glm.vec3(0, 0, 1.4),
             glm.vec3(0, 0, 1.7)]
    lengths = ik.chain_lengths(chain)
    target = glm.vec3(0.8, 0.4, 0.9)
    out = ik.ccd(chain, target, iterations=40, tolerance=1e-4)
    assert close(out[0], chain[0]) and close(out[-1], target, 1e-3)
    assert ik.chain_lengths(out) == pytest.approx(lengths, abs=1e-5)
    limited = ik.ccd(chain, target, iterations=40, tolerance=1e-4,
                     limits=[math.radians(10), None, None, None])
    first = glm.normalize(limited[1] - limited[0])
    assert math.degrees(math.acos(min(1.0, glm.dot(first, Z)))) <= 10.0 + 1e-3
    assert close(limited[-1], target, 1e-2)
    # out of reach: stretched toward it
    far = glm.vec3(5, 0, 0)
    out = ik.ccd(chain, far, iterations=60)
    assert glm.distance(out[-1], far) == pytest.approx(5 - 1.7, abs=0.02)


def test_rotation_between_turns_one_direction_onto_another_even_opposite():
    rng = random.Random(5)
    for _ in range(20):
        a = glm.normalize(glm.vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)))
        b = glm.normalize(glm.vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)))
        assert close(ik.rotation_between(a, b) * a, b, 1e-5)
    assert close(ik.rotation_between(X, -X) * X, -X, 1e-5)
    assert close(ik.rotation_between(Z, Z) * Y, Y)


def test_euler_keys_turn_about_x_then_y_then_z():
    assert close(euler_deg((0, 90, 0)) * X, -Z, 1e-6)  # pitch: the nose goes down
    assert close(euler_deg((0, 0, 90)) * X, Y, 1e-6)  # yaw: to the left
    assert close(euler_deg((90, 0, 90)) * Y, Z, 1e-6)  # x first (Y -> Z), then z keeps Z


def test_tracks_slerp_at_a_constant_rate_the_short_way_and_loops_wrap_to_the_first_key():
    tr = Track([0.0, 1.0], [euler_deg((0, 0, 0)), euler_deg((0, 60, 0))])
    assert math.degrees(angle_of(tr.sample(0.5))) == pytest.approx(30.0, abs=1e-3)
    assert math.degrees(angle_of(tr.sample(0.25))) == pytest.approx(15.0, abs=1e-3)
    assert close(tr.sample(-1.0) * X, X) and close(tr.sample(5.0) * X, euler_deg((0, 60, 0)) * X)
    short = Track([0.0, 1.0], [euler_deg((0, 0, 170)), euler_deg((0, 0, -170))])
    assert close(short.sample(0.5) * X, -X, 1e-5)  # through 180, not back through 0
    loop = Track([0.0, 1.0], [euler_deg((0, 0, 0)), euler_deg((0, 0, 40))])
    assert math.degrees(angle_of(loop.sample(1.5, duration=2.0))) == pytest.approx(20.0, abs=1e-3)
    assert close(loop.sample(2.0, duration=2.0) * X, X, 1e-6)  # back at the first key
    assert close(loop.sample(3.25, duration=2.0) * X, loop.sample(1.25, duration=2.0) * X, 1e-6)
    clip = Clip("wave", 2.0, {"arm": loop}, loop=True)
    assert close(clip.sample(3.5)["arm"] * X, loop.sample(1.5, 2.0) * X, 1e-6)
    mixed = blend({"arm": euler_deg((0, 0, 0))}, {"arm": euler_deg((0, 0, 80))}, 0.25)
    assert math.degrees(angle_of(mixed["arm"])) == pytest.approx(20.0, abs=1e-3)
    assert close(slerp_short(euler_deg((0, 0, 10)), -euler_deg((0, 0, 30)), 0.5) * X,
                 euler_deg((0, 0, 20)) * X, 1e-5)
