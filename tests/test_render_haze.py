"""A fogged level's sky thins into the fog at the horizon instead of staying clear."""

from __future__ import annotations

import numpy as np
import pytest

from game.core.draw import Fog, SkySphere
from game.render.haze import haze_alpha
from tests.render_util import offscreen_renderer, scene

FOG = Fog((0.55, 0.58, 0.62), 20.0, 110.0)


@pytest.fixture(scope="module")
def r():
    yield from offscreen_renderer((160, 120))


def sky_frame(r, fog):
    settings = {"sky_sphere": SkySphere("sky", 90.0)}
    if fog:
        settings["fog"] = fog
    world = scene(eye=(0, 0, 1.7), target=(10, 0, 3.5), **settings)
    r.draw_frame(world, 0.5, hud=False)
    return r.read_pixels().astype(float) / 255.0


def test_haze_is_full_at_the_horizon_and_thin_overhead():
    assert haze_alpha(0.0, 20, 110) == 1.0 and haze_alpha(-30, 20, 110) == 1.0
    assert haze_alpha(90.0, 20, 110) < haze_alpha(30.0, 20, 110) < 1.0
    assert haze_alpha(90.0, 40, 1000) == 0.0  # a thin fog leaves the zenith clear


def test_the_sky_fades_into_the_fog_colour_toward_the_horizon(r):
    clear, misty = sky_frame(r, None), sky_frame(r, FOG)
    fog = np.array(FOG.color)

    def distance(img, rows):
        return np.abs(img[rows].reshape(-1, 3) - fog).mean()

    horizon = slice(70, 80)  # the eye looks a little up: the horizon sits below the middle
    top = slice(0, 10)
    assert distance(misty, horizon) < 0.03  # at the horizon: fog colour
    assert distance(misty, horizon) < 0.3 * distance(clear, horizon)
    assert distance(misty, top) < distance(clear, top)  # overhead: hazier than clear sky
    assert distance(misty, top) > distance(misty, horizon)  # but still more sky than there
