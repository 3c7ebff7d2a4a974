"""The troll drawn by the GL renderer on the offscreen EGL context: size, skin, winding."""

from __future__ import annotations

import numpy as np
import pytest
from pyglm import glm

from game.core.draw import Light, RenderSettings
from game.core.level import parse_level
from tests.render_util import offscreen_renderer

SIZE = (160, 120)  # pixels
LEVEL = """
[level]
game = "troll"
[[objects]]
kind = "avatar"
position = [0.0, 0.0]
[[objects]]
kind = "troll"
position = [4.0, 0.0]
yaw_deg = 180.0
ai = { notice_dist = 1.0 }
"""


@pytest.fixture(scope="module")
def r():
    yield from offscreen_renderer(SIZE)


def troll_frame(r, sun_direction):
    world = parse_level(LEVEL, "render.toml").build()
    world.settings = RenderSettings(
        clear_color=(0, 0, 0), ambient=(0.05, 0.05, 0.05),
        lights=[Light(glm.vec3(sun_direction), (1, 1, 1), directional=True)])
    world.step()
    r.draw_frame(world, 1.0 - 1e-9, hud=False)
    return r.read_pixels().astype(np.float64)


def test_the_troll_stands_lit_in_its_skin_and_faces_outward(r):
    front = troll_frame(r, (-1.0, 0.0, 0.3))  # the sun behind the camera lights its face
    back = troll_frame(r, (1.0, 0.0, 0.3))  # the sun behind the troll
    mask = front.mean(axis=-1) > 8
    ys, xs = np.nonzero(mask)
    # at 4 m with a 70 degree view, 2.3 m of troll is about 50 of 120 pixels tall
    assert 35 <= ys.max() - ys.min() <= 70
    assert abs(xs.mean() - SIZE[0] / 2) < 12
    r_, g, b = (front[..., k][mask].mean() for k in range(3))
    assert g > r_ and g > b  # its green skin, not an untextured white
    assert front[mask].mean() > 2.0 * back[mask].mean()  # lit from the side it faces
    # its yellow eyes show: with the wrong winding GL would cull the face and show the
    # inside of the back of the head instead
    eyes = (front[..., 0] > 100) & (front[..., 1] > 90) & (front[..., 2] < 0.5 * front[..., 1])
    assert eyes.sum() >= 2
