"""What near particles cost is capped by their size on screen (issue 22): far particles
are drawn as they are, near ones at most NEAR_CAP of the screen with their brightness
kept, ones that would cover the screen become one tint (game.render.billboards)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from pyglm import glm

from game.render import billboards as bb

W, H = 960, 540
EYE = np.zeros(3, np.float32)
FORWARD = np.array([1.0, 0.0, 0.0], np.float32)
RIGHT = np.array([0.0, -1.0, 0.0], np.float32)
UP = np.array([0.0, 0.0, 1.0], np.float32)
FOCAL = (H / 2) / math.tan(math.radians(30.0))  # pixels per unit at depth 1 (60 degrees)
AXES = (FORWARD, RIGHT, UP, FOCAL, W, H, 0.5)


def cloud(depths, sizes, alpha=0.8):
    n = len(depths)
    pos = np.zeros((n, 3), np.float32)
    pos[:, 0] = depths
    colors = np.tile(np.array([1.0, 0.5, 0.0, alpha], np.float32), (n, 1))
    return pos, np.asarray(sizes, np.float32), colors


def test_far_particles_are_drawn_exactly_as_they_are():
    rng = np.random.default_rng(3)
    pos, sizes, colors = cloud(rng.uniform(40, 120, 300), rng.uniform(0.2, 2.0, 300))
    pos[:, 1:] = rng.uniform(-20, 20, (300, 2))
    out = bb.limit_near(pos, sizes, colors, EYE, *AXES)
    assert out[0] is pos and out[1] is sizes and out[2] is colors and out[3] is None


def test_near_particles_are_capped_and_one_that_covers_the_screen_is_a_tint():
    # at depth 6 a half-width of 2.5 is 195 px; at depth 1, 5 units cover the screen
    pos, sizes, colors = cloud([6.0, 1.0, 60.0], [2.5, 5.0, 0.5], alpha=0.3)
    p, s, c, tint = bb.limit_near(pos, sizes, colors, EYE, *AXES)
    px = s * FOCAL / p[:, 0]
    assert len(p) == 2 and px.max() <= bb.NEAR_CAP * H + 1e-3  # the covering one is gone
    cap, full = bb.NEAR_CAP * H, bb.NEAR_FULL * H
    share = (2.5 * FOCAL / 6.0 - cap) / (full - cap)  # of it that went into the tint
    assert 0.2 < share < 0.8
    assert c[0, 3] > 0.3 * (1.0 - share) * 1.5  # capped: brighter by the area it lost
    assert np.array_equal(p[1], pos[2]) and s[1] == sizes[2] and c[1, 3] == 0.3  # far: as is
    assert tint is not None and 0.2 < tint[3] <= 0.3 + 0.3 * share
    assert tint[1] == pytest.approx(tint[0] / 2)  # the particles' colour


def test_behind_the_eye_and_inside_the_near_plane_nothing_is_drawn():
    pos, sizes, colors = cloud([-3.0, 0.2, 0.4], [2.0, 2.0, 2.0])
    p, _, _, tint = bb.limit_near(pos, sizes, colors, EYE, *AXES)
    assert len(p) == 0 and tint is None  # GL clips them whole: no tint from them either


def test_the_capped_quads_of_a_group_cover_at_most_the_budget():
    rng = np.random.default_rng(4)
    n = 600
    pos, sizes, colors = cloud(rng.uniform(4.0, 6.0, n), np.full(n, 2.0))
    pos[:, 1:] = rng.uniform(-1.5, 1.5, (n, 2))
    p, s, _, _ = bb.limit_near(pos, sizes, colors, EYE, *AXES)
    px = s * FOCAL / p[:, 0]
    uncapped = (sizes * FOCAL / pos[:, 0]) ** 2 * 4
    assert uncapped.sum() > 4 * bb.FILL_BUDGET * W * H  # it would have covered far more
    assert (4 * px ** 2).sum() <= bb.FILL_BUDGET * W * H * 1.01


def test_many_middling_sprites_none_above_the_cap_are_lowered_to_the_budget_too():
    # the eye inside a cloud: 300 sprites of 40 to 120 px half-width, each under the cap,
    # together about 12 screens; one level for all brings them under the budget
    rng = np.random.default_rng(5)
    n = 300
    depth = rng.uniform(8.0, 12.0, n)
    want_px = rng.uniform(40.0, 120.0, n)
    pos, sizes, colors = cloud(depth, want_px * depth / FOCAL)
    pos[:, 1:] = rng.uniform(-2.0, 2.0, (n, 2))
    assert (want_px < bb.NEAR_CAP * H).all()
    assert (4 * want_px ** 2).sum() > 10 * W * H
    p, s, c, tint = bb.limit_near(pos, sizes, colors, EYE, *AXES)
    px = s * FOCAL / p[:, 0]
    assert (4 * px ** 2).sum() == pytest.approx(bb.FILL_BUDGET * W * H, rel=0.01)
    assert px.max() - px.min() < 1e-3 * px.max()  # all of them held at the one level
    # the light is kept (alpha times the glow's pixels on screen): what the lowered
    # sprites lost is in their raised alpha and in the tint
    def light(p, px, alpha):
        x = p @ RIGHT * FOCAL / p[:, 0] + W / 2
        y = H / 2 - p @ UP * FOCAL / p[:, 0]
        return float((alpha * bb._coverage(x, px, W) * bb._coverage(y, px, H)).sum())

    before = light(pos, want_px, colors[:, 3])
    after = light(p, px, c[:, 3]) + float(tint[3]) * W * H
    assert after == pytest.approx(before, rel=1e-3)
    assert (c[:, 3] > colors[0, 3]).all()  # each sprite brighter, up to alpha 1


def test_the_fill_level_keeps_sprites_below_it_whole():
    px = np.array([10.0, 20.0, 200.0, 300.0])
    budget = 4 * (10.0 ** 2 + 20.0 ** 2 + 2 * 50.0 ** 2)  # the two big ones at 50 px
    assert bb.fill_cap(px, 135.0, budget) == pytest.approx(50.0)
    assert bb.fill_cap(px, 135.0, 1e12) == 135.0  # within the budget: the plain cap
    assert bb.fill_cap(px[:0], 135.0, 1.0) == 135.0


@pytest.fixture(scope="module")
def renderer():
    from tests.render_util import offscreen_renderer

    yield from offscreen_renderer((W // 4, H // 4))


@pytest.mark.parametrize("age", [10, 60])
def test_the_frame_inside_an_explosion_keeps_its_look(renderer, age):
    """The eye inside a ship's explosion (the bench's scene): the capped frame is about as
    bright and as orange as the frame drawn without the cap, and the explosion shows."""
    from game.commands.bench.explosion import blast

    world, boom = blast(age=age)
    frames = {}
    for name, cap in (("capped", True), ("uncapped", False), ("none", None)):
        renderer.batch.near_cap = cap is not False
        if cap is None:
            boom.draw = lambda r: None
        renderer.draw_frame(world, 1.0, hud=False)
        frames[name] = renderer.read_pixels().astype(float).mean(axis=(0, 1))
    renderer.batch.near_cap = True
    capped, uncapped, none = frames["capped"], frames["uncapped"], frames["none"]
    assert capped[0] > none[0] + 40  # the explosion is there
    assert 0.55 < capped[0] / uncapped[0] < 1.35 and 0.5 < capped[1] / uncapped[1] < 1.5
    assert capped[0] > capped[1] > capped[2]  # fire: red over green over blue


def test_view_limits_read_the_frames_matrices():
    class View:
        size = (W, H)
        view = glm.lookAt(glm.vec3(0.0), glm.vec3(1, 0, 0), glm.vec3(0, 0, 1))
        proj = glm.perspective(math.radians(60.0), W / H, 0.5, 3000.0)

    forward, right, up, focal, w, h, near = bb.BillboardBatch.view_limits(View())
    assert np.allclose(forward, FORWARD) and np.allclose(right, RIGHT) and np.allclose(up, UP)
    assert focal == pytest.approx(FOCAL, rel=1e-5) and (w, h) == (W, H)
    assert near == pytest.approx(0.5, rel=1e-4)
