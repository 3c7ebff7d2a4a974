"""The waving flag drawn by the GL renderer on the offscreen EGL context, pixels read back."""

from __future__ import annotations

import numpy as np
import pytest
from pyglm import glm

from game.api import RenderSettings, View, World
from game.troll.flag import Flag, FlagParams
from tests.render_util import lum, offscreen_renderer, sun_from

SIZE = (160, 120)  # pixels
FOV = 40.0  # degrees, vertical
DIST = 8.0  # m from the cloth's plane to the eye
FOCAL = SIZE[1] / 2 / np.tan(np.radians(FOV / 2))  # pixels per unit at distance 1
WIDTH, HEIGHT, POLE = 2.4, 1.3, 5.0  # m, the cloth and the pole (the kind's defaults)
MIDDLE = glm.vec3(WIDTH / 2, 0.0, POLE - HEIGHT / 2)  # the cloth's middle


@pytest.fixture(scope="module")
def r():
    yield from offscreen_renderer(SIZE)


def frame(r, ticks: int, side: float, sun_side: float) -> np.ndarray:
    """The flag after ``ticks`` steps seen from y = side * DIST, lit from y = sun_side."""
    world = World(seed=0)
    world.join(Flag.from_params(FlagParams(), world))
    for _ in range(ticks):
        world.step()
    world.viewer = View(MIDDLE + glm.vec3(0.0, side * DIST, 0.0), MIDDLE, fov_deg=FOV,
                        near=0.1, far=100.0)
    world.settings = RenderSettings(clear_color=(0, 0, 0), ambient=(0.15, 0.15, 0.15),
                                    lights=[sun_from((0.0, sun_side, 0.35))])
    r.draw_frame(world, 1.0 - 1e-9, hud=False)
    return r.read_pixels().astype(np.float64)


def cloth(img: np.ndarray) -> np.ndarray:
    """Where the crimson field shows."""
    red, green, blue = img[..., 0], img[..., 1], img[..., 2]
    return (red > 40) & (red > 1.8 * green) & (red > 1.5 * blue)


def pole_x(img: np.ndarray) -> float:
    """Where the pole crosses a row below the cloth (the only thing drawn there), pixels."""
    row = img[int(SIZE[1] / 2 + HEIGHT * FOCAL / DIST), :, :]
    xs = np.nonzero(row.sum(axis=-1) > 20)[0]
    assert 0 < len(xs) < 6  # a thin line
    return float(xs.mean())


def test_the_cloth_hangs_from_the_pole_where_its_surface_puts_it(r):
    img = frame(r, 30, -1.0, -1.0)  # the front, lit
    mask = cloth(img)
    ys, xs = np.nonzero(mask)
    half = WIDTH / 2 * FOCAL / DIST  # pixels from the middle to the pole or the free edge
    assert mask.sum() > 0.5 * (2 * half) * (HEIGHT * FOCAL / DIST)  # most of its area
    assert abs(xs.mean() - SIZE[0] / 2) < 8 and abs(ys.mean() - SIZE[1] / 2) < 8
    assert xs.min() > SIZE[0] / 2 - half - 4 and xs.max() < SIZE[0] / 2 + half + 6
    assert abs(pole_x(img) - (SIZE[0] / 2 - half)) < 3  # the pole left of it, from the front


def test_it_is_right_way_up_and_the_sleeve_is_at_the_pole(r):
    img = frame(r, 30, -1.0, -1.0)
    ys, xs = np.nonzero(cloth(img))
    red, green, blue = img[..., 0], img[..., 1], img[..., 2]
    gold = (red > 110) & (green > 80) & (blue < 0.6 * green)
    top, bottom, mid = ys.min(), ys.max(), (ys.min() + ys.max()) // 2
    inner = slice(top + 3, bottom - 2)  # inside the hem, which is gold all round
    upper = gold[top + 3: mid, xs.min() + 4: xs.max() - 2].sum()
    lower = gold[mid: bottom - 2, xs.min() + 4: xs.max() - 2].sum()
    assert lower > 2 * upper > 0  # the mountain below, the small sun above: not upside down
    cream = (red > 140) & (green > 120) & (blue > 100) & (np.abs(red - green) < 50)
    cy, cx = np.nonzero(cream[inner])
    assert len(cx) and cx.mean() < xs.min() + 6  # the hoist's sleeve beside the pole


def test_the_cloth_waves_from_tick_to_tick(r):
    a, b = frame(r, 30, -1.0, -1.0), frame(r, 45, -1.0, -1.0)
    both = cloth(a) | cloth(b)
    assert (cloth(a) != cloth(b)).sum() > 10  # its outline moved
    assert np.abs(lum(a) - lum(b))[both].mean() > 4  # and its shading
    np.testing.assert_array_equal(frame(r, 30, -1.0, -1.0), a)  # a tick draws one picture


@pytest.mark.parametrize("side", [-1.0, 1.0], ids=["front", "back"])
def test_each_side_shows_and_is_lit_by_a_sun_on_its_own_side(r, side):
    lit, unlit = frame(r, 30, side, side), frame(r, 30, side, -side)
    mask = cloth(lit)
    assert mask.sum() > 300  # seen from behind the cloth is drawn too, not culled away
    assert lum(lit)[mask].mean() > 1.6 * lum(unlit)[mask].mean()
    # the pole: left of the cloth from the front, right of it from the back
    assert abs(pole_x(lit) - (SIZE[0] / 2 + side * WIDTH / 2 * FOCAL / DIST)) < 3
