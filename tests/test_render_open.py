"""The open drawing interface on the offscreen context, checked by reading pixels back:
triangles and quads from arrays (static or not), alpha blending beside additive, sorted
back to front, materials, nearest-neighbour filtering and line width.

The camera looks from -Y at the origin with +Z up, so the XZ plane faces it: screen
right is +X, screen up is +Z, and one unit at the origin is about 17 pixels.
"""

from __future__ import annotations

import numpy as np
import pytest

from game.core.draw import RecordingRenderer
from game.core.gameobject import GameObject
from game.core.world import World
from tests.render_util import SIZE, Drawer, lum, offscreen_renderer, scene, sun_from

W, H = SIZE
ALPHA = 1.0 - 1e-9
C = (H // 2, W // 2)  # the centre pixel (row, column)
# a quad of side 2 in the XZ plane, counter-clockwise seen from the camera (-Y)
QUAD = np.array([[-1, 0, -1], [1, 0, -1], [1, 0, 1], [-1, 0, 1]], np.float32)
FACING = np.tile(np.array([[0, -1, 0]], np.float32), (4, 1))  # normals toward the eye


@pytest.fixture(scope="module")
def r():
    yield from offscreen_renderer(SIZE)


def frame(r, world):
    r.draw_frame(world, ALPHA, hud=False)
    return r.read_pixels().astype(int)


def near(px, rgb, tol=6):
    return np.abs(np.asarray(px) - np.asarray(rgb)).max() <= tol


def test_an_unlit_triangle_is_drawn_in_its_colour_and_nowhere_else(r):
    tri = np.array([[-1, 0, -1], [1, 0, -1], [0, 0, 1]], np.float32)
    img = frame(r, scene(lambda g: g.triangles(tri, color=(1.0, 0.2, 0.0, 1.0))))
    assert near(img[C], (255, 51, 0))
    assert near(img[H // 2, 5], (0, 0, 0))  # left of the triangle: the black clear colour
    assert near(img[H // 2 - 14, W // 2 - 14], (0, 0, 0))  # outside its slanted left edge
    # seen from behind (back faces are culled) it is not drawn at all
    img = frame(r, scene(lambda g: g.triangles(tri[::-1].copy(), color=(1, 0.2, 0, 1))))
    assert img.max() == 0


def test_normals_light_triangles_and_quads_from_the_light_side(r):
    def draw(g):
        g.translate((-1.1, 0, 0))
        g.quads(QUAD, normals=FACING)  # left: faces the eye, lit from straight ahead
        g.translate((2.2, 0, 0))
        g.quads(QUAD, normals=-FACING)  # right: its normals point away from the light

    world = scene(draw, lights=[sun_from((0, -1, 0))], ambient=(0.1, 0.1, 0.1))
    img = lum(frame(r, world))
    left, right = img[H // 2, W // 2 - 19], img[H // 2, W // 2 + 19]
    assert left > 200 and 20 < right < 40  # only the ambient 0.1 reaches the right one


def test_per_vertex_colours_are_interpolated_across_a_quad(r):
    colors = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]], np.float32)
    img = frame(r, scene(lambda g: [g.scale(1.5), g.quads(QUAD, colors=colors)]))
    u = int(1.5 * 17.3 * 0.9)  # just inside each corner
    assert img[H // 2 + u, W // 2 - u].argmax() == 0  # bottom left: red
    assert img[H // 2 + u, W // 2 + u].argmax() == 1  # bottom right: green
    assert img[H // 2 - u, W // 2 + u].argmax() == 2  # top right: blue
    assert img[H // 2 - u, W // 2 - u].min() > 200  # top left: white
    # the middle lies on the diagonal GL splits the quad along: half red, half blue
    assert 100 < img[C][0] < 155 and 100 < img[C][2] < 155 and img[C][1] < 10


def test_lit_per_vertex_colours_drive_the_diffuse_colour(r):
    colors = np.tile(np.array([[0.0, 1.0, 0.0, 1.0]], np.float32), (4, 1))
    world = scene(lambda g: [g.material(specular=(0, 0, 0)),  # no white highlight
                             g.quads(QUAD, normals=FACING, colors=colors)],
                  lights=[sun_from((0, -1, 0))])
    px = frame(r, world)[C]
    assert px[1] > 200 and px[0] < 10 and px[2] < 10
    # and the next primitive's material is its own again: a white lit quad is white
    world = scene(lambda g: [g.quads(QUAD, normals=FACING, colors=colors),
                             g.translate((0, -1, 0)), g.scale(0.3),
                             g.quads(QUAD, normals=FACING)], lights=[sun_from((0, -1, 0))])
    assert frame(r, world)[C].min() > 200


def test_indices_pick_the_corners(r):
    idx = np.array([[0, 1, 2], [0, 2, 3]], np.int64)  # the quad as two triangles
    a = frame(r, scene(lambda g: g.triangles(QUAD, indices=idx, color=(0, 1, 1, 1))))
    b = frame(r, scene(lambda g: g.quads(QUAD, indices=np.array([[0, 1, 2, 3]]),
                                         color=(0, 1, 1, 1))))
    assert (lum(a) > 100).sum() == pytest.approx((2 * 17.3) ** 2, rel=0.15)
    assert np.array_equal(a, b)


def test_texcoords_map_the_image_upright_and_nearest_keeps_texels_sharp(r):
    # a 2x2 texture, row 0 at the bottom as GL wants: bottom red, green; top blue, white
    tex = np.array([[[255, 0, 0], [0, 255, 0]], [[0, 0, 255], [255, 255, 255]]], np.uint8)
    uv = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], np.float32)
    r.textures.add_array("tiny2x2", tex)

    def draw(g):
        g.scale(1.5)
        g.quads(QUAD, texcoords=uv, texture="tiny2x2")

    smooth = frame(r, scene(draw))
    r.texture_filter("tiny2x2", "nearest")
    sharp = frame(r, scene(draw))
    r.texture_filter("tiny2x2", "mipmap")
    u = 15
    assert sharp[H // 2 + u, W // 2 - u].argmax() == 0  # bottom left: red
    assert sharp[H // 2 - u, W // 2 - u].argmax() == 2  # top left: blue
    # at the centre four texels meet: nearest gives one texel's pure colour, the
    # default filter a blend of all four
    x = sharp[H // 2 + 2, W // 2 - 2]
    assert sorted(x.tolist()) in ([0, 0, 255], [0, 255, 255], [255, 255, 255])
    assert 60 < smooth[H // 2 + 2, W // 2 - 2].min() and smooth[C].max() < 230
    # a step of two pixels across the middle changes colour all at once with nearest
    row = sharp[H // 2 + 8, W // 2 - 6: W // 2 + 6]
    assert len({tuple(p) for p in row}) == 2


def test_a_static_draw_is_compiled_once_and_replayed(r):
    verts = QUAD.copy()
    world = scene(lambda g: g.quads(verts, color=(1, 1, 0, 1), static=True))
    before = len(r.lists.names)
    first = frame(r, world)
    assert len(r.lists.names) == before + 1
    verts[:] *= 0.2  # a static draw does not follow edits: it replays its list
    again = frame(r, world)
    assert len(r.lists.names) == before + 1
    assert np.array_equal(first, again)
    moving = frame(r, scene(lambda g: g.quads(verts, color=(1, 1, 0, 1))))
    assert (lum(moving) > 100).sum() < (lum(first) > 100).sum() / 10


class Pane(GameObject):
    """A transparent coloured square at a given depth, alpha-blended or added."""

    kind = "pane"
    transparent = True

    def __init__(self, y, color, mode="alpha", size=1.0):
        super().__init__(position=(0.0, y, 0.0))
        self.color, self.mode, self.size = color, mode, size

    def draw(self, g):
        g.push()
        g.blend(self.mode)
        g.translate(self.position)
        g.scale(self.size)
        g.quads(QUAD, color=self.color)
        g.pop()


def pane_world(*panes, backdrop=None):
    world = scene()
    if backdrop is not None:  # an opaque square behind everything
        world.join(Drawer(lambda g: [g.translate((0, 3, 0)), g.scale(3),
                                     g.quads(QUAD, color=backdrop)]))
    for p in panes:
        world.join(p)
    return world


def test_alpha_blending_mixes_and_additive_blending_adds(r):
    blue = (0.0, 0.0, 1.0, 1.0)
    half_red = (1.0, 0.0, 0.0, 0.5)
    mixed = frame(r, pane_world(Pane(0, half_red, "alpha"), backdrop=blue))[C]
    added = frame(r, pane_world(Pane(0, half_red, "add"), backdrop=blue))[C]
    assert near(mixed, (128, 0, 128), 3)
    assert near(added, (128, 0, 255), 3)


def test_alpha_panes_are_drawn_back_to_front_whatever_order_they_joined_in(r):
    green, red = (0.0, 1.0, 0.0, 0.5), (1.0, 0.0, 0.0, 0.5)
    # far green first, then near red over it: red 128 + green 64
    near_first = frame(r, pane_world(Pane(-1, red), Pane(1, green)))[C]
    far_first = frame(r, pane_world(Pane(1, green), Pane(-1, red)))[C]
    assert near(near_first, (128, 64, 0), 3) and near(far_first, (128, 64, 0), 3)


def test_alpha_billboards_are_sorted_back_to_front_in_their_batch(r):
    r.textures.add_array("white", np.full((4, 4, 4), 255, np.uint8))

    def draw(g):
        g.blend("alpha")
        g.billboard((0, -1, 0), 1.0, "white", (1.0, 0.0, 0.0, 0.5))  # near, queued first
        g.billboard((0, 1, 0), 1.0, "white", (0.0, 1.0, 0.0, 0.5))

    assert near(frame(r, scene(draw, transparent=True))[C], (128, 64, 0), 3)


def test_specular_and_shininess_make_a_highlight_and_emission_glows(r):
    def sphere(**material):
        def draw(g):
            if material:
                g.material(**material)
            g.sphere(1.5, color=(0.4, 0.4, 0.4, 1.0))
        return scene(draw, lights=[sun_from((0, -1, 0.3))], ambient=(0, 0, 0))

    dull = lum(frame(r, sphere(specular=(0, 0, 0))))
    shiny = lum(frame(r, sphere(specular=(1, 1, 1), shininess=60)))
    default = lum(frame(r, sphere()))
    assert shiny.max() > 240 and dull.max() < 130  # 0.4 grey at most, without highlight
    assert dull.max() < default.max() < shiny.max()  # the default is a little shiny
    glow = frame(r, scene(lambda g: [g.material(emission=(0, 1, 0)),
                                     g.sphere(1.5, color=(0, 0, 0, 1))]))  # no lights at all
    assert near(glow[C], (0, 255, 0), 2)


def test_push_and_pop_scope_the_style(r):
    def draw(g):
        g.push()
        g.material(emission=(1, 0, 0))
        g.translate((-1.2, 0, 0))
        g.sphere(0.8, color=(0, 0, 0, 1))
        g.pop()
        g.translate((1.2, 0, 0))
        g.sphere(0.8, color=(0, 0, 0, 1))  # back to the default material: black, unlit

    img = frame(r, scene(draw))
    assert near(img[H // 2, W // 2 - 21], (255, 0, 0), 2)
    assert img[H // 2, W // 2 + 21].max() <= 2


@pytest.mark.parametrize("width", [1, 3, 7])
def test_line_width_is_in_pixels(r, width):
    line = np.array([[-2, 0, 0], [2, 0, 0]], np.float32)

    def draw(g):
        g.line_width(width)
        g.lines(line, (1, 1, 1, 1))

    img = lum(frame(r, scene(draw)))
    rows = (img[:, W // 2] > 128).sum()
    assert rows == width


def test_bad_arguments_are_value_errors_naming_the_argument(r):
    with pytest.raises(ValueError, match="blend"):
        r.blend("multiply")
    with pytest.raises(ValueError, match="texture_filter"):
        r.texture_filter("x", "cubic")
    with pytest.raises(ValueError, match="line_width"):
        r.line_width(0)
    with pytest.raises(ValueError, match="normals"):
        r.triangles(QUAD[:3], normals=FACING)  # 4 normals for 3 corners
    with pytest.raises(ValueError, match="multiple of 3"):
        r.triangles(QUAD)
    with pytest.raises(ValueError, match="indices"):
        r.quads(QUAD, indices=np.array([[0, 1, 2, 9]]))


def test_the_recording_renderer_records_the_open_interface():
    rec = RecordingRenderer()
    world = World()
    world.join(Drawer(lambda g: [g.material(specular=(1, 1, 1), shininess=10), g.blend("alpha"),
                                 g.texture_filter("grass"), g.line_width(2),
                                 g.triangles(QUAD[:3]), g.quads(QUAD, static=True)]))
    world.draw(rec)
    assert rec.calls[:6] == [
        ("material", ((1, 1, 1), 10.0, (0.0, 0.0, 0.0))), ("blend", ("alpha",)),
        ("texture_filter", ("grass", "nearest")), ("line_width", (2.0,)),
        ("triangles", (3, None, False)), ("quads", (4, None, True))]


def test_cached_state_survives_other_gl_code_between_frames(r):
    """The renderer drops repeated state changes; GL changed behind its back between
    frames (another texture bound, culling and texturing off) must not leak in."""
    from OpenGL import GL

    r.textures.add_array("red", np.full((4, 4, 3), (255, 0, 0), np.uint8))
    world = scene(lambda g: [g.sphere(1.5, "red", emission=(1, 1, 1))])
    first = frame(r, world)
    assert near(first[C], (255, 0, 0), 2)  # white glow times the red texture
    GL.glBindTexture(GL.GL_TEXTURE_2D, 0)
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glDisable(GL.GL_CULL_FACE)
    GL.glColor4f(0, 0, 0, 1)
    assert np.array_equal(frame(r, world), first)


def test_alternating_materials_and_textures_reach_every_object(r):
    r.textures.add_array("red", np.full((4, 4, 3), (255, 0, 0), np.uint8))
    r.textures.add_array("blue", np.full((4, 4, 3), (0, 0, 255), np.uint8))

    def draw(g):
        for k, (tex, x) in enumerate((("red", -1.6), ("blue", 0.0), ("red", 1.6))):
            g.push()
            g.translate((x, 0, 0))
            g.sphere(0.6, tex, emission=(1, 1, 1) if k != 1 else (0.5, 0.5, 0.5))
            g.pop()

    img = frame(r, scene(draw))
    left, mid, right = (img[H // 2, W // 2 + int(x * 17.3)] for x in (-1.6, 0.0, 1.6))
    assert near(left, (255, 0, 0), 2) and near(right, (255, 0, 0), 2)
    assert near(mid, (0, 0, 128), 2)


def test_particles_in_model_space_follow_translate_and_rotate(r):
    import math

    r.textures.add_array("white", np.full((4, 4, 4), 255, np.uint8))

    def draw(g):
        g.translate((0, 0, 0.5))
        g.rotate(math.pi / 2, (0, 1, 0))  # model +X turns to world -Z
        g.particles(np.array([[1.5, 0, 0]], np.float32), np.full(1, 0.2, np.float32),
                    np.ones((1, 4), np.float32), "white")

    ys, xs = np.nonzero(lum(frame(r, scene(draw, transparent=True))) > 128)
    assert len(ys) and abs(xs.mean() - W / 2) < 2
    assert ys.mean() == pytest.approx(H / 2 + 17.3, abs=3)  # world z = -1: below centre
