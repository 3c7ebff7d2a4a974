"""Render tests on the offscreen EGL context: draw, read the pixels back, check facts."""

from __future__ import annotations

import numpy as np
import pygame
import pytest
from pyglm import glm

from game.core.draw import Fog, SkySphere
from game.core.errors import UserError
from tests.render_util import SIZE, lum, offscreen_renderer, scene, sun_from

W, H = SIZE
ALPHA = 1.0 - 1e-9


@pytest.fixture(scope="module")
def r():
    yield from offscreen_renderer(SIZE)


def frame(r, world):
    r.draw_frame(world, ALPHA, hud=True)
    return r.read_pixels()


def test_the_offscreen_context_uses_pyopengl_egl(r):
    import OpenGL.platform
    from OpenGL import GL

    from game.render import platform_serves_egl

    assert platform_serves_egl()
    # The platform really sees the context pygame made (PyOpenGL 3.1 and 4.0 alike).
    assert OpenGL.platform.PLATFORM.GetCurrentContext()
    assert b"Compatibility" in GL.glGetString(GL.GL_VERSION)


def test_the_frame_sets_alpha_and_the_eye_the_objects_read(r):
    seen = []
    world = scene(lambda g: seen.append((g.alpha, glm.vec3(g.eye))), eye=(1, -7, 2))
    r.draw_frame(world, 0.25)
    assert seen == [(0.25, glm.vec3(1, -7, 2))]


def test_a_lit_sphere_is_brighter_on_its_lit_side(r):
    # eye on -Y looking at +Y with Z up: +X is screen right
    world = scene(lambda g: g.sphere(1.5), lights=[sun_from((1, 0, 0))], ambient=(0.05,) * 3)
    img = lum(frame(r, world))
    row = img[H // 2]
    left, right = row[W // 2 - 25: W // 2 - 5].mean(), row[W // 2 + 5: W // 2 + 25].mean()
    assert right > 100 and right > 3 * left
    # the same sphere lit from the other side flips the result
    world.settings.lights = [sun_from((-1, 0, 0))]
    row = lum(frame(r, world))[H // 2]
    assert row[W // 2 - 25: W // 2 - 5].mean() > 3 * row[W // 2 + 5: W // 2 + 25].mean()


def test_a_textured_quad_shows_the_right_texel_at_its_centre_and_stays_upright(r, tmp_path):
    from game.assetgen.textures import write_png

    # a 3x3 image, row 0 at the top as image files are: top row red, centre magenta-ish
    img = np.zeros((3, 3, 3), np.uint8)
    img[0] = (250, 0, 0)
    img[1] = (0, 0, 250)
    img[1, 1] = (200, 40, 90)
    img[2] = (0, 250, 0)
    write_png(tmp_path / "tile.png", img)
    name = str(tmp_path / "tile.png")
    # looking along +X at the skybox's +X face (a textured quad) with Z up
    world = scene(eye=(0, 0, 0), target=(1, 0, 0), skybox=name, skybox_size=10.0)
    px = frame(r, world).astype(int)
    assert np.abs(px[H // 2, W // 2] - (200, 40, 90)).max() <= 8
    assert px[2, W // 2].argmax() == 0  # top of the screen: the image's top row (red)
    assert px[H - 3, W // 2].argmax() == 1  # bottom: green


def test_the_depth_test_hides_the_far_object(r):
    def near(g):
        g.sphere(0.8, color=(0, 0, 0, 1), emission=(1, 0, 0))

    def far(g):  # drawn after the near one: only the depth test can hide it
        g.push()
        g.translate((0, 10, 0))
        g.sphere(4.0, color=(0, 0, 0, 1), emission=(0, 1, 0))
        g.pop()

    px = frame(r, scene(near, far)).astype(int)
    assert tuple(px[H // 2, W // 2]) == (255, 0, 0)
    assert px[H // 2, W // 2 + 20][1] > 200  # the far sphere shows beside the near one


def register_white(r):
    r.textures.add_array("white", np.full((4, 4, 4), 255, np.uint8))


@pytest.mark.parametrize(
    "eye", [(0, -6, 0), (6, 0, 0), (3, 3, 3), (0, 0.001, 6), (-4, -2, -3)]
)
def test_a_billboard_faces_the_camera_from_any_viewpoint(r, eye):
    register_white(r)
    world = scene(lambda g: g.billboard((0, 0, 0), 0.5, "white"), eye=eye, transparent=True)
    img = lum(frame(r, world))
    lit = img > 128
    d = glm.length(glm.vec3(eye))
    px_per_unit = H / (2 * d * np.tan(np.radians(30)))
    expected = (2 * 0.5 * px_per_unit) ** 2  # a square of side 2*size, seen face on
    assert lit.sum() == pytest.approx(expected, rel=0.15)
    ys, xs = np.nonzero(lit)
    assert abs(xs.mean() - W / 2) < 2 and abs(ys.mean() - H / 2) < 2


def test_additive_blending_adds(r):
    register_white(r)
    grey = (0.3, 0.3, 0.3, 1.0)
    one = frame(r, scene(lambda g: g.billboard((0, 0, 0), 1, "white", grey), transparent=True))
    two = frame(r, scene(lambda g: [g.billboard((0, 0, 0), 1, "white", grey),
                                    g.billboard((0, -0.5, 0), 1, "white", grey)],
                         transparent=True))
    a, b = int(one[H // 2, W // 2, 0]), int(two[H // 2, W // 2, 0])
    assert a == pytest.approx(0.3 * 255, abs=3)
    assert b == pytest.approx(2 * a, abs=3)


def test_billboards_and_particles_share_one_array_draw(r, monkeypatch):
    from OpenGL import GL

    from game.render import billboards

    register_white(r)
    calls = []
    arrays, elements = GL.glDrawArrays, GL.glDrawElements
    monkeypatch.setattr(GL, "glDrawArrays", lambda *a: (calls.append(a[:1]), arrays(*a)))
    monkeypatch.setattr(GL, "glDrawElements",
                        lambda *a: (calls.append(a[:2]), elements(*a)))
    raw = billboards._draw_elements  # the batch draws through the raw entry point
    monkeypatch.setattr(billboards, "_draw_elements",
                        lambda *a: (calls.append(a[:2]), raw(*a)))
    monkeypatch.setattr(GL, "glBegin", lambda *a: calls.append(("glBegin",)))
    n = 300
    pos = np.random.default_rng(1).uniform(-1, 1, (n, 3)).astype(np.float32)

    def draw(g):
        g.particles(pos, np.full(n, 0.05, np.float32), np.ones((n, 4), np.float32), "white")
        for p in pos[:40]:
            g.billboard(p, 0.05, "white")

    img = frame(r, scene(draw, transparent=True))
    assert calls == [(GL.GL_QUADS, 4 * (n + 40))]  # one indexed draw of every quad
    assert (lum(img) > 50).sum() > 100


def test_the_batch_keeps_its_arrays_per_count_and_skips_pyopengls_array_calls(r, monkeypatch):
    from OpenGL import GL

    from game.render import billboards

    rng = np.random.default_rng(2)
    pos = rng.uniform(-1, 1, (5, 3)).astype(np.float32)
    colors = rng.uniform(0, 1, (5, 4)).astype(np.float32)
    cache = {}
    verts, cols, tex, indices, _ = billboards.billboard_quads((0, -6, 0), pos, np.full(5, 0.1),
                                                              colors, cache)
    assert verts.shape == (4, 5, 3) and cols.shape == (4, 5, 4) and tex.shape == (4, 5, 2)
    assert np.array_equal(tex, np.repeat(billboards.CORNERS_UV[:, None], 5, 1))
    assert np.array_equal(cols, np.broadcast_to(colors, (4, 5, 4)))
    assert np.allclose(verts.mean(axis=0), pos, atol=1e-6)  # centred on each
    assert list(indices[:4]) == [0, 5, 10, 15]
    again = billboards.billboard_quads((0, -6, 0), pos, np.full(5, 0.1), colors, cache)
    assert again[0] is verts  # kept for the count: only positions and colours rewritten
    register_white(r)
    used = []
    for name in ("glVertexPointer", "glTexCoordPointer", "glColorPointer", "glDrawElements"):
        monkeypatch.setattr(GL, name, lambda *a, name=name: used.append(name))
    img = frame(r, scene(lambda g: g.particles(pos, np.full(5, 0.2), np.ones((5, 4)), "white"),
                         transparent=True))
    assert used == [] and (lum(img) > 50).sum() > 20


def test_particle_columns_queued_together_are_looked_at_in_one_call(r):
    from game.common.emitter import Emitter

    register_white(r)
    rng = np.random.default_rng(4)
    parts = []
    for n in (30, 50):
        f = np.zeros((26, n))
        f[0:3] = rng.uniform(-1, 1, (3, n))
        f[4:7] = rng.uniform(-1, 1, (3, n))
        f[3], f[12] = rng.uniform(0, 1, n), 1.0  # age, life
        f[13], f[18] = 0.05, 0.1  # sizes
        f[14:18], f[19:23] = 1.0, 0.2  # colours
        parts.append(f)
    seen = []

    def look(columns, back):
        seen.append(columns.shape[1])
        return Emitter.look_of(columns, back)

    def draw(g):
        for f in parts:
            g._particle_columns(f, look, 0.01, "white")

    img = frame(r, scene(draw, transparent=True))
    assert seen == [80]  # both emitters' in one go
    eager = frame(r, scene(lambda g: [g.particles(*Emitter.look_of(f, 0.01), "white")
                                      for f in parts], transparent=True))
    assert np.array_equal(img, eager) and (lum(img) > 20).sum() > 50


def test_a_batch_holds_a_bounded_number_of_particle_columns_and_looks_the_same():
    """Full emitters' float64 columns are looked at once too many wait, not at the flush
    (a level of 800 full emitters held every particle's columns at once: 80 MB more)."""
    from game.common.emitter import Emitter
    from game.render.billboards import JOINED_PARTICLES, BillboardBatch

    rng = np.random.default_rng(5)
    batch, parts = BillboardBatch(), []
    for n in (3000, 1500, 2500, 100, 4000):
        f = rng.uniform(0.1, 1.0, (26, n))
        parts.append(f)
        batch.add_columns("glow", f, Emitter.look_of, 0.01)
        waiting = [i[0].shape[1] for i in batch._arrays[("glow", "add")] if len(i) == 4]
        assert sum(waiting) <= JOINED_PARTICLES
    got = batch.take()[("glow", "add")]
    eager = [Emitter.look_of(f, 0.01) for f in parts]
    for k in range(3):
        assert np.array_equal(got[k], np.concatenate([e[k] for e in eager]))


def test_a_frame_sets_its_state_through_the_raw_entry_points(r, monkeypatch):
    from OpenGL import GL

    from game.render import rawgl

    register_white(r)

    def draw(g):
        g.material(specular=(0.5, 0.5, 0.5), shininess=40.0, emission=(0.1, 0, 0))
        g.sphere(1.0, "white", (0.2, 0.8, 0.4, 1.0))
        g.billboard((0, -2, 0), 0.3, "white")

    world = scene(draw, lights=[sun_from((1, 0, 0))])
    reference = frame(r, world)
    used = []
    for name in rawgl.__all__:
        monkeypatch.setattr(GL, name, lambda *a, name=name: used.append(name))
    again = frame(r, world)
    assert used == [] and np.array_equal(again, reference)
    assert lum(again).max() > 100


def test_raw_entry_points_are_plain_ctypes_functions_and_a_frame_leaves_no_gl_error(r):
    """rawgl's functions skip PyOpenGL's objects and its glGetError after each call
    (OpenGL.raw's functions still do both), so a frame is checked as a whole here."""
    import ctypes

    from OpenGL import GL

    from game.render import rawgl

    for name in rawgl.__all__:
        assert isinstance(getattr(rawgl, name), ctypes._CFuncPtr), name
    register_white(r)

    def draw(g):
        g.material(specular=(0.5, 0.5, 0.5), shininess=40.0, emission=(0.1, 0, 0))
        g.sphere(1.0, "white", (0.2, 0.8, 0.4, 1.0))
        g.billboard((0, -2, 0), 0.3, "white")

    GL.glGetError()
    img = frame(r, scene(draw, lights=[sun_from((1, 0, 0)), sun_from((0, 1, 0))]))
    assert GL.glGetError() == GL.GL_NO_ERROR and lum(img).max() > 100


def test_the_saved_png_is_not_upside_down(r, tmp_path):
    # a bright sphere above the view axis only: the top half of the picture
    world = scene(lambda g: [g.translate((0, 0, 1.2)), g.sphere(0.8, emission=(1, 1, 1))])
    r.draw_frame(world, ALPHA)
    path = r.screenshot(tmp_path / "shot.png")
    surf = pygame.image.load(str(path))
    assert surf.get_size() == SIZE
    img = np.frombuffer(pygame.image.tobytes(surf, "RGB"), np.uint8).reshape(H, W, 3)
    top, bottom = lum(img[: H // 2]).mean(), lum(img[H // 2:]).mean()
    assert top > 5 and bottom < 1


def test_pixels_are_read_through_the_raw_entry_point_into_a_kept_buffer(r, monkeypatch):
    from OpenGL import GL

    world = scene(lambda g: [g.translate((0, 0, 1.2)), g.sphere(0.8, emission=(1, 1, 1))])
    monkeypatch.setattr(GL, "glReadPixels", lambda *a: pytest.fail("PyOpenGL's read"))
    first = frame(r, world)
    kept = r._pixels[0]
    again = frame(r, world)
    assert r._pixels[0] is kept and again is not first and np.array_equal(again, first)
    assert lum(first[: H // 2]).mean() > 5 and lum(first[H // 2:]).mean() < 1  # upright


def test_hud_text_lands_at_its_pixel_position_from_the_top_left(r):
    world = scene(lambda g: g.hud_text(10, 8, "HUD", size=24))
    world.viewer.eye = glm.vec3(0, -6, 0)
    img = lum(frame(r, world))
    ys, xs = np.nonzero(img > 100)
    assert len(xs) > 20
    assert xs.min() >= 10 and ys.min() >= 8 and ys.max() < 8 + 24 and xs.max() < 10 + 60


def test_hud_marker_brackets_a_visible_point_and_points_at_a_hidden_one(r):
    world = scene(lambda g: None)
    frame(r, world)
    x, y, on = r.project((0, 0, 0))
    assert on and x == pytest.approx(W / 2) and y == pytest.approx(H / 2)
    x, y, on = r.project((100, 0, 0))  # far right of the view
    assert not on and x > 0.99
    x, y, on = r.project((2, -20, 0))  # behind the eye, to the right
    assert not on and x > 0.9
    x, y, on = r.project((0, 0, 50))  # far above: the arrow points up (y down is +)
    assert not on and y < -0.99
    img = lum(frame(r, scene(lambda g: g.hud_marker((0, 0, 0), (1, 1, 1, 1)))))
    ys, xs = np.nonzero(img > 100)
    assert abs(xs.mean() - W / 2) < 2 and abs(ys.mean() - H / 2) < 2
    img = lum(frame(r, scene(lambda g: g.hud_marker((100, 0, 0), (1, 1, 1, 1)))))
    ys, xs = np.nonzero(img > 100)
    assert xs.min() > W * 0.7  # an arrow at the right edge


def test_model_space_billboards_follow_the_matrix_stack(r):
    register_white(r)

    def draw(g):
        g.push()
        g.translate((1.5, 0, 0))
        g.billboard((0, 0, 0), 0.3, "white")
        g.pop()

    ys, xs = np.nonzero(lum(frame(r, scene(draw, transparent=True))) > 128)
    assert xs.mean() > W / 2 + 20  # to the right of centre, where +X lies


class Field:
    """A stand-in height field following game.core.draw's terrain protocol."""

    def __init__(self, texture):
        n = 9
        self.heights = np.zeros((n, n), np.float32)
        self.origin = (-4.0, -4.0)
        self.cell = 1.0
        self.texture = texture
        self.texture_repeat = 4.0

    def normals(self):
        out = np.zeros(self.heights.shape + (3,), np.float32)
        out[..., 2] = 1.0
        return out


def test_terrain_is_drawn_textured_and_lit_from_above(r):
    r.textures.add_array("rgb", np.tile(np.array([40, 200, 60], np.uint8), (4, 4, 1)))
    field = Field("rgb")
    world = scene(lambda g: g.terrain(field), eye=(0, -0.01, 8), lights=[sun_from((0, 0, 1))])
    px = frame(r, world).astype(int)
    centre = px[H // 2, W // 2]
    assert np.abs(centre - (40, 200, 60)).max() <= 8  # white light straight down
    world.settings.lights = [sun_from((0, 0, -1))]  # light from below: the top is dark
    assert frame(r, world)[H // 2, W // 2].max() < 10


class Model:
    """A stand-in MD2 model following game.core.draw's md2 protocol: one triangle."""

    skin = "white"
    texcoords = np.array([[0, 0], [1, 0], [0.5, 1]], np.float32)

    def morph(self, a, b, t):
        tri = np.array([[-0.5, 0, -0.5], [0.5, 0, -0.5], [0, 0, 0.5]], np.float32)
        shift = np.array([[-1.5, 0, 0], [1.5, 0, 0]], np.float32)  # frame 0 left, 1 right
        v = tri + shift[a] * (1 - t) + shift[b] * t
        n = np.tile(np.array([0, -1, 0], np.float32), (3, 1))
        return v, n


def test_md2_models_are_morphed_between_frames(r):
    register_white(r)
    model = Model()
    for t, side in ((0.0, -1), (1.0, 1), (0.5, 0)):
        world = scene(lambda g, t=t: g.md2(model, 0, 1, t), lights=[sun_from((0, -1, 0))])
        ys, xs = np.nonzero(lum(frame(r, world)) > 100)
        assert len(xs) > 50
        expected = W / 2 + side * 1.5 * H / (2 * 6 * np.tan(np.radians(30)))
        assert xs.mean() == pytest.approx(expected, abs=3)


def test_the_ship_mesh_draws_nose_along_plus_x(r):
    # seen from above (+Z) with +Y up on screen: +X is to the right
    world = scene(lambda g: g.mesh("ship", (1, 1, 1, 1)), eye=(0, 0, 5), up=(0, 1, 0),
                  lights=[sun_from((0.2, 0.1, 1))], ambient=(0.3,) * 3)
    lit = lum(frame(r, world)) > 20
    ys, xs = np.nonzero(lit)
    assert len(xs) > 500
    # the wings sit behind the middle: more pixels left of the centre than right
    assert (xs < W / 2).sum() > 1.5 * (xs > W / 2).sum()


def test_a_missing_or_broken_texture_names_the_file(r, tmp_path):
    world = scene(lambda g: g.sphere(1, texture="no_such_texture"))
    with pytest.raises(UserError, match=r"no texture is named .no_such_texture. "
                                        r"\(looked for no_such_texture.png in assets/\)"):
        frame(r, world)
    bad = tmp_path / "broken.png"
    bad.write_bytes(b"\x89PNG not really")
    world = scene(lambda g: g.sphere(1, texture=str(bad)))
    with pytest.raises(UserError, match="broken.png: not a readable image"):
        frame(r, world)
    r.release_level()


def test_a_huge_sky_is_still_drawn_inside_the_far_plane(r):
    r.textures.add_array("blue", np.tile(np.array([0, 0, 200], np.uint8), (4, 4, 1)))
    for sky in ({"skybox": "blue", "skybox_size": 5000.0},
                {"sky_sphere": SkySphere("blue", 5000.0)}):
        px = frame(r, scene(**sky)).astype(int)  # the camera's far plane is 100
        assert np.abs(px[H // 2, W // 2] - (0, 0, 200)).max() <= 4
        assert np.abs(px[5, 5] - (0, 0, 200)).max() <= 4


def test_linear_fog_fades_far_things_to_the_fog_colour(r):
    def spheres(g):
        g.sphere(0.5, color=(0, 0, 0, 1), emission=(1, 1, 1))  # 6 units away
        g.translate((8, 33, 0))
        g.sphere(3.0, color=(0, 0, 0, 1), emission=(1, 1, 1))  # about 40 units away

    world = scene(spheres, clear_color=(0.2, 0.4, 0.2),
                  fog=Fog((0.2, 0.4, 0.2), 10.0, 40.0))
    px = frame(r, world).astype(int)
    assert px[H // 2, W // 2].min() > 240  # near: untouched
    far_x = W // 2 + int(8 / 39 * H / (2 * np.tan(np.radians(30))))
    # far (its front at about 36 units): mostly the fog colour (51, 102, 51), not white
    assert np.abs(px[H // 2, far_x] - (51, 102, 51)).max() <= 40


def test_a_point_light_lights_the_side_that_faces_it(r):
    from game.core.draw import Light

    lamp = Light(glm.vec3(0, 0, 0), (1, 1, 1))  # between the two spheres

    def two(g):
        for x in (-2.5, 2.5):
            g.push()
            g.translate((x, 0, 0))
            g.sphere(1.0)
            g.pop()

    row = lum(frame(r, scene(two, eye=(0, -9, 0), lights=[lamp])))[H // 2]
    scale = H / (2 * 9 * np.tan(np.radians(30)))  # pixels per unit at the spheres
    left_inner = row[int(W / 2 - 1.9 * scale)]  # left sphere, the side facing the lamp
    left_outer = row[int(W / 2 - 3.1 * scale)]
    right_inner = row[int(W / 2 + 1.9 * scale)]
    right_outer = row[int(W / 2 + 3.1 * scale)]
    assert left_inner > 2 * left_outer + 20 and right_inner > 2 * right_outer + 20


def test_a_missing_or_broken_mesh_names_the_file(r, tmp_path):
    with pytest.raises(UserError, match=r"no mesh is named .no_such_mesh. "
                                        r"\(looked for no_such_mesh.obj in assets/\)"):
        frame(r, scene(lambda g: g.mesh("no_such_mesh")))
    r.release_level()


def test_the_sky_sphere_is_not_mirrored_from_inside(r):
    # A panorama whose red channel ramps with u: looking around from inside, u must grow
    # toward the right of the screen, as it does on the image (turning right = reading on).
    ramp = np.zeros((8, 256, 3), np.uint8)
    ramp[:, :, 0] = np.arange(256, dtype=np.uint8)[None, :]
    r.textures.add_array("ramp", ramp)
    seamless = 0
    for target in ((1, 0, 0), (0, 1, 0), (-1, 0, 0), (0, -1, 0)):
        world = scene(eye=(0, 0, 0), target=target, sky_sphere=SkySphere("ramp", 50))
        row = frame(r, world)[H // 2, W // 8 : W - W // 8, 0].astype(int)
        steps = np.diff(row)
        if np.abs(steps).max() > 30:  # the seam (u = 1 meets u = 0, filtered) is in view
            continue
        seamless += 1
        assert row[-1] - row[0] > 20, f"looking at {target}: u falls left to right"
    assert seamless >= 3


def test_hud_text_has_a_dark_shadow_so_it_reads_on_a_white_sky(r):
    world = scene(lambda g: g.hud_text(10, 8, "HUD", (1.0, 1.0, 0.6, 1.0), size=24),
                  clear_color=(1.0, 1.0, 1.0))
    img = lum(frame(r, world))
    box = img[4:40, 6:80]
    assert img[100:, :].min() > 250  # the sky itself is white
    assert (box < 80).sum() > 20  # the shadow: dark pixels around the letters
