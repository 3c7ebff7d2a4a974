"""The figure's primitives, the villager and particles on the offscreen GL context."""

from __future__ import annotations

import numpy as np
import pytest
from pyglm import glm

from tests.render_util import SIZE, lum, offscreen_renderer, scene, sun_from

W, H = SIZE
ALPHA = 1.0 - 1e-9


@pytest.fixture(scope="module")
def r():
    yield from offscreen_renderer(SIZE)


def frame(r, world):
    r.draw_frame(world, ALPHA, hud=False)
    return r.read_pixels()


def test_a_box_is_lit_per_face_and_scaled_to_its_extents(r):
    # eye on -Y, light from -Y and a little +X: the front face (toward the eye) is bright
    world = scene(lambda g: g.box((2.0, 1.0, 1.0), (1, 0.2, 0.2, 1)),
                  lights=[sun_from((0.3, -1, 0))], ambient=(0.05,) * 3)
    img = frame(r, world)
    red = (img[..., 0] > 150) & (img[..., 1] < 0.6 * img[..., 0])
    cols = np.where(red.any(axis=0))[0]
    rows = np.where(red.any(axis=1))[0]
    assert red[H // 2, W // 2]
    assert (cols[-1] - cols[0]) > 1.7 * (rows[-1] - rows[0])  # twice as wide as tall
    world.settings.lights = [sun_from((0, 1, 0))]  # from behind: the face is dark
    assert lum(frame(r, world))[H // 2, W // 2] < 25


def test_a_cylinder_stands_along_z_and_is_shaded_round(r):
    world = scene(lambda g: g.cylinder(0.6, 3.0, (0.9, 0.9, 0.9, 1)),
                  lights=[sun_from((1, 0, 0))], ambient=(0.05,) * 3)
    img = lum(frame(r, world))
    lit = img > 20
    cols = np.where(lit.any(axis=0))[0]
    rows = np.where(lit.any(axis=1))[0]
    assert (rows[-1] - rows[0]) > 3 * (cols[-1] - cols[0])  # tall and thin
    row = img[H // 2, cols[0]: cols[-1] + 1]
    assert row[-4:].mean() > 2 * row[:4].mean() + 10  # brighter toward the light (+X)


def test_the_villager_is_drawn_upright_with_its_hat_on_top(r):
    from game.core.level import parse_level

    text = """[level]
game = "troll"
[[objects]]
kind = "avatar"
position = [-30.0, 0.0]
[[objects]]
kind = "troll"
position = [30.0, 30.0]
[[objects]]
kind = "figure"
name = "villager"
wave_dist = 0.0
palette = { chest = [1.0, 0.0, 0.0], crown = [0.0, 0.0, 1.0], l_foot = [0.0, 1.0, 0.0] }
"""
    world = parse_level(text, "v.toml").build()
    world.step()
    from game.core.draw import RenderSettings, View

    world.viewer = View(glm.vec3(4.0, -0.5, 1.0), glm.vec3(0, 0, 1.0), fov_deg=40, near=0.1,
                        far=100)
    world.settings = RenderSettings(clear_color=(0, 0, 0), ambient=(0.2, 0.2, 0.2),
                                    lights=[sun_from((1, -0.2, 0.5))])
    img = frame(r, world).astype(int)

    def rows_of(mask):
        return np.where(mask.any(axis=1))[0]

    red = (img[..., 0] > 90) & (img[..., 1] < 40) & (img[..., 2] < 40)
    blue = (img[..., 2] > 90) & (img[..., 0] < 40) & (img[..., 1] < 40)
    green = (img[..., 1] > 90) & (img[..., 0] < 40) & (img[..., 2] < 40)
    assert red.sum() > 100 and blue.sum() > 10 and green.sum() > 5
    # image rows grow downward: hat above chest above foot
    assert rows_of(blue).max() < rows_of(red).min()
    assert rows_of(red).max() < rows_of(green).min()


def test_alpha_particles_darken_what_is_behind_and_additive_ones_brighten_it(r):
    pos = np.zeros((3, 3), np.float32)
    pos[:, 1] = [-1.0, 0.0, 1.0]  # one behind another along the view
    sizes = np.full(3, 1.5, np.float32)
    dark = np.tile(np.array([0.1, 0.1, 0.1, 0.9], np.float32), (3, 1))

    def smoke(g):
        g.particles(pos, sizes, dark, "puff", "alpha")

    def glow(g):
        g.particles(pos, sizes, dark, "glow", "add")

    grey = (0.7, 0.7, 0.7)
    behind = lum(frame(r, scene(transparent=True, clear_color=grey)))[H // 2, W // 2]
    covered = lum(frame(r, scene(smoke, transparent=True, clear_color=grey)))[H // 2, W // 2]
    lit = lum(frame(r, scene(glow, transparent=True, clear_color=grey)))[H // 2, W // 2]
    assert covered < behind - 60  # dark smoke hides the grey behind it
    assert lit > behind + 20  # a glow only ever adds light


def test_an_emitter_draws_its_particles_where_it_is(r):
    from game.common.emitter import Emitter, EmitterSpec, rand, rgba

    spec = EmitterSpec(rate=rand(0.0), burst=200, lifetime=rand(5.0), speed=rand(0.5, 0.2),
                       spread_deg=rand(180.0), size_start=rand(0.3), size_end=rand(0.3),
                       color_start=rgba((1.0, 0.2, 0.1, 1.0)),
                       color_end=rgba((1.0, 0.2, 0.1, 1.0)))
    world = scene(clear_color=(0, 0, 0))
    world.join(Emitter(spec, (1.5, 0.0, 0.0)))  # right of the centre, seen from -Y
    world.step()
    img = frame(r, world).astype(int)
    red = img[..., 0] > 60
    cols = np.where(red.any(axis=0))[0]
    assert red.sum() > 50 and cols.min() > W // 2  # all on the right half
