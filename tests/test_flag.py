"""The waving flag without GL: its surface, its normals, what it draws, where it stands."""

from __future__ import annotations

import math

import numpy as np
import pytest
from pyglm import glm

from game.api import DT, UserError, World
from game.api.tools import RecordingRenderer, load_level, parse_level
from game.core.paths import LEVELS_DIR
from game.troll.flag import Cloth, ClothGrid, Flag, FlagParams, grid

CLOTH = Cloth(width=2.4, height=1.3, top=5.0, amplitude=0.3, wavelength=1.6, speed=2.4,
              droop=0.15)
RNG = np.random.default_rng(3)
U, V = RNG.random(40), RNG.random(40)  # sample points of the surface
TIMES = (0.0, 0.37, 2.0, 123.456)  # s


def numeric_partials(cloth, u, v, t, h=1e-6):
    """Central differences of r(u, v, t): what the analytic partials must agree with."""
    du = (cloth.position(u + h, v, t) - cloth.position(u - h, v, t)) / (2 * h)
    dv = (cloth.position(u, v + h, t) - cloth.position(u, v - h, t)) / (2 * h)
    return du, dv


@pytest.mark.parametrize("t", TIMES)
def test_the_analytic_partials_are_the_derivatives_of_the_surface(t):
    du, dv = CLOTH.partials(U, V, t)
    ndu, ndv = numeric_partials(CLOTH, U, V, t)
    np.testing.assert_allclose(du, ndu, atol=1e-5)
    np.testing.assert_allclose(dv, ndv, atol=1e-5)


@pytest.mark.parametrize("t", TIMES)
def test_normals_are_the_normalised_cross_product_of_the_partials_and_unit(t):
    n = CLOTH.normals(U, V, t)
    du, dv = numeric_partials(CLOTH, U, V, t)
    for k in range(len(U)):  # one point at a time, with glm: independent of numpy's cross
        want = glm.normalize(glm.cross(glm.dvec3(*du[k]), glm.dvec3(*dv[k])))
        np.testing.assert_allclose(n[k], tuple(want), atol=1e-6)
    np.testing.assert_allclose(np.linalg.norm(n, axis=-1), 1.0, atol=1e-12)


@pytest.mark.parametrize("t", TIMES)
def test_the_per_frame_sampler_gives_the_surface_and_its_normals_on_both_sides(t):
    verts, normals = np.zeros((2 * len(U), 3), np.float32), np.zeros((2 * len(U), 3), np.float32)
    ClothGrid(CLOTH, U, V).fill(t, verts, normals)
    n = len(U)
    np.testing.assert_allclose(verts[:n], CLOTH.position(U, V, t), atol=2e-6)
    np.testing.assert_allclose(normals[:n], CLOTH.normals(U, V, t), atol=1e-6)
    np.testing.assert_array_equal(verts[n:], verts[:n])
    np.testing.assert_array_equal(normals[n:], -normals[:n])


def test_a_still_flat_cloth_faces_minus_y_and_hangs_from_the_top_of_the_pole():
    flat = Cloth(2.0, 1.0, 4.0, amplitude=0.0, wavelength=1.0, speed=1.0, droop=0.0)
    u, v = np.array([0.0, 1.0, 1.0, 0.0]), np.array([0.0, 0.0, 1.0, 1.0])
    np.testing.assert_allclose(flat.position(u, v, 5.0),
                               [(0, 0, 3), (2, 0, 3), (2, 0, 4), (0, 0, 4)])
    np.testing.assert_allclose(flat.normals(u, v, 5.0), [(0, -1, 0)] * 4, atol=1e-12)


def test_the_wave_grows_from_the_pole_and_travels_to_the_free_edge():
    t = np.linspace(0.0, 3.0, 200)
    at_pole = CLOTH.position(np.zeros_like(t), 0.5, t)
    at_edge = CLOTH.position(np.ones_like(t), 0.5, t)
    assert np.abs(at_pole[:, 1]).max() == 0.0  # tied to the pole
    assert np.abs(at_edge[:, 1]).max() == pytest.approx(CLOTH.amplitude, rel=0.01)
    # the phase a point has now, a point further out has dt later: a wave running outward
    dt = 0.1
    du = CLOTH.speed * dt / CLOTH.width
    assert CLOTH.phase(0.3 + du, 0.5, 1.0 + dt) == pytest.approx(CLOTH.phase(0.3, 0.5, 1.0))
    assert CLOTH.phase(0.3, 0.5, 1.0 + dt) != pytest.approx(CLOTH.phase(0.3, 0.5, 1.0))
    # the free edge droops below the pole's end
    assert at_edge[:, 2].max() < at_pole[:, 2].min()


def test_the_grid_quads_wind_counter_clockwise_about_the_normal():
    u, v, quads = grid(6, 3)
    assert len(u) == 7 * 4 and quads.shape == (18, 4)
    pos = CLOTH.position(u, v, 0.8)
    normals = CLOTH.normals(u, v, 0.8)
    for q in quads:
        a, b, c = pos[q[0]], pos[q[1]], pos[q[2]]
        face = np.cross(b - a, c - a)
        assert np.dot(face, normals[q].mean(axis=0)) > 0


# -- the kind ---------------------------------------------------------------------------
class ArrayRecorder(RecordingRenderer):
    """A recording renderer that keeps copies of the arrays ``quads`` is given."""

    def quads(self, vertices, normals=None, texcoords=None, colors=None, texture=None,
              color=(1.0, 1.0, 1.0, 1.0), indices=None, static: bool = False) -> None:
        super().quads(vertices, normals, texcoords, colors, texture, color, indices, static)
        self.arrays = (np.array(vertices), np.array(normals), np.array(texcoords),
                       np.array(indices), tuple(color))


def flag_world(**keys) -> tuple[World, Flag]:
    world = World(seed=0)
    flag = world.join(Flag.from_params(FlagParams(position=(3.0, -2.0), **keys), world))
    return world, flag


def test_it_draws_a_pole_and_both_sides_of_the_cloth_in_one_lit_textured_quads_call():
    world, flag = flag_world(yaw_deg=90.0, columns=10, rows=4, color=(1.0, 0.5, 0.5))
    for _ in range(30):
        world.step()
    r = ArrayRecorder(alpha=0.25)
    flag.draw(r)
    names = r.names()
    assert names.count("push") == names.count("pop")
    assert {"cylinder", "sphere", "material", "quads"} <= set(names)
    assert names.count("quads") == 1
    assert ("translate", (glm.vec3(3.0, -2.0, 0.0),)) in r.calls  # no terrain: z = 0
    assert ("rotate", (pytest.approx(math.pi / 2), glm.vec3(0, 0, 1))) in r.calls
    quads = next(c for c in r.calls if c[0] == "quads")
    n = 11 * 5
    assert quads[1] == (2 * n, "banner", False)
    verts, normals, uvs, indices, color = r.arrays
    assert color == (1.0, 0.5, 0.5, 1.0)
    assert indices.shape == (2 * 10 * 4, 4)
    # the drawn cloth is r(u, v, t) with t between the last two ticks by alpha
    t = (world.tick - 1 + 0.25) * DT
    u, v, front = grid(10, 4)
    np.testing.assert_allclose(verts[:n], flag.cloth.position(u, v, t), atol=1e-5)
    np.testing.assert_allclose(normals[:n], flag.cloth.normals(u, v, t), atol=1e-6)
    # the back: the same corners, the normals negated, each quad in the other order
    np.testing.assert_array_equal(verts[n:], verts[:n])
    np.testing.assert_array_equal(normals[n:], -normals[:n])
    np.testing.assert_array_equal(indices[:len(front)], front)
    np.testing.assert_array_equal(indices[len(front):], front[:, ::-1] + n)
    np.testing.assert_allclose(uvs[:n], np.stack([u, v], axis=-1), atol=1e-7)
    np.testing.assert_array_equal(uvs[n:], uvs[:n])
    assert uvs.min() == 0.0 and uvs.max() == 1.0


def test_the_wave_follows_simulated_time_only():
    a_world, a = flag_world()
    b_world, b = flag_world()
    for _ in range(40):
        a_world.step()
        b_world.step()
    draws = []
    for flag, alpha in ((a, 0.5), (b, 0.5), (a, 0.9)):
        r = ArrayRecorder(alpha=alpha)
        flag.draw(r)
        draws.append(r.arrays[0])
    np.testing.assert_array_equal(draws[0], draws[1])  # the same tick and alpha: the same
    assert np.abs(draws[0] - draws[2]).max() > 1e-3  # later in the step: moved on
    a_world.step()
    r = ArrayRecorder(alpha=0.5 - 1.0)  # alpha - 1 one tick on is the same moment
    a.draw(r)
    np.testing.assert_allclose(r.arrays[0], draws[0], atol=1e-6)


def test_a_cloth_longer_than_its_pole_is_refused_in_one_line():
    text = """[level]
game = "troll"
[[objects]]
kind = "avatar"
[[objects]]
kind = "troll"
position = [5.0, 0.0]
[[objects]]
kind = "flag"
pole_height = 2.0
height = 1.95
"""
    with pytest.raises(UserError, match=r"bad\.toml: objects\[2\]: height \+ droop \(2\.07\) "
                                        r"must be at most pole_height \(2\) \(line 8\)"):
        parse_level(text, "bad.toml")


def test_troll_level1_plants_its_flag_at_the_camp_in_the_start_view():
    world = load_level(LEVELS_DIR / "troll" / "level1.toml").build()
    flag = world.objects_of("flag")[0]
    fire = world.find("fire")
    assert glm.distance(flag.position.xy, fire.position.xy) < 6.0  # beside the camp fire
    terrain = world.objects_of("terrain")[0]
    assert flag.position.z == pytest.approx(terrain.height(flag.position.x, flag.position.y))
    view = world.viewer.view(1.0)
    w, h = 800, 450
    proj = glm.perspective(math.radians(view.fov_deg), w / h, view.near, view.far)
    look = glm.lookAt(view.eye, view.target, view.up)
    pos = flag.cloth.position(*grid(4, 2)[:2], 0.0)
    for x, y, z in pos:  # every corner of the cloth lies on the screen at the start
        world_point = flag.position + glm.angleAxis(flag.yaw, glm.vec3(0, 0, 1)) * glm.vec3(
            x, y, z)
        s = glm.project(world_point, look, proj, glm.vec4(0, 0, w, h))
        assert 0 < s.x < w and 0 < s.y < h and 0 < s.z < 1
