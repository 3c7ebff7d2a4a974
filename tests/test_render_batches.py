"""The frame's shortcuts draw the picture of the plain way: MD2 models batched into
one array draw, the haze mixed into the sky, the terrain's levels of detail."""

from __future__ import annotations

import math

import numpy as np
import pytest

from game.core.draw import Fog, SkySphere
from game.core.paths import ASSETS_DIR
from game.md2.model import Md2Model
from game.render import sky as skymod
from game.render import terrain as terr
from tests.render_util import offscreen_renderer, scene, sun_from

SIZE = (200, 150)


@pytest.fixture(scope="module")
def r():
    yield from offscreen_renderer(SIZE)


@pytest.fixture(scope="module")
def troll():
    return Md2Model.load(ASSETS_DIR / "models" / "troll.md2", skin="troll_skin")


def queued_and_at_once(r, world) -> list[np.ndarray]:
    """The frame drawn with the opaque pass's queues, then with everything at its call."""
    pictures = []
    for batched in (True, False):
        r.batch_md2 = batched
        r.draw_frame(world, 0.5, hud=False)
        pictures.append(r.read_pixels().astype(int))
    r.batch_md2 = True
    return pictures


def count_morphs(monkeypatch) -> list:
    """A list that grows by one each time the MD2 batch morphs a group."""
    from game.render.md2batch import Md2Batch

    calls = []
    real = Md2Batch.morphed
    monkeypatch.setattr(Md2Batch, "morphed", lambda self, *a: calls.append(1) or real(self, *a))
    return calls


def crowd(model):
    """Trolls in several poses, turned, tilted and scaled (one not uniformly)."""
    poses = [(0, 0, 0.0), (3, 4, 0.25), (10, 11, 0.5), (5, 5, 0.7), (7, 8, 1.0),
             (20, 2, 0.4)] * 2  # twelve: enough to be batched (md2batch.MIN_BATCH)

    def draw(rr):
        for k, (a, b, t) in enumerate(poses):
            rr.push()
            rr.translate((-5.0 + 2.0 * (k % 6), 4.0 + (k % 2) + 3.0 * (k // 6), -0.5))
            rr.rotate(math.radians(40 * k), (0, 0, 1))
            if k == 2:
                rr.rotate(math.radians(25), (1, 0, 0))
            rr.scale((1.0, 1.3, 0.8) if k == 3 else 0.9 + 0.05 * k)
            rr.md2(model, a, b, t)
            rr.pop()
    return draw


def test_batched_md2_models_look_as_drawn_one_by_one(r, troll, monkeypatch):
    morphs = count_morphs(monkeypatch)
    world = scene(crowd(troll), eye=(0, -6, 1), target=(0, 4, 0),
                  lights=[sun_from((0.4, -0.6, 0.7))], ambient=(0.2, 0.2, 0.2),
                  fog=Fog((0.5, 0.5, 0.6), 4.0, 20.0))
    pictures = queued_and_at_once(r, world)
    batched, single = pictures
    assert morphs == [1]  # the batched path drew them, once
    drawn = np.abs(single - single[0, 0]).max(axis=2) > 10  # pixels the trolls cover
    assert drawn.mean() > 0.05
    diff = np.abs(batched - single).max(axis=2)
    assert diff.max() <= 3  # rounding of the corners moved on the CPU, nothing more
    assert (diff > 1).mean() < 0.01


def test_md2_models_queued_outside_a_frame_are_drawn_by_read_pixels(r, troll):
    world = scene(eye=(0, -6, 1), target=(0, 4, 0), lights=[sun_from((0, -1, 1))])
    r.draw_frame(world, 0.5, hud=False)
    empty = r.read_pixels().astype(int)
    crowd(troll)(r)
    assert r.md2_batch.groups  # queued, not drawn yet
    img = r.read_pixels().astype(int)
    assert not r.md2_batch.groups
    assert (np.abs(img - empty).max(axis=2) > 10).mean() > 0.05


def fogged_sky(r, fog, texture="sky"):
    world = scene(eye=(0, 0, 1.7), target=(10, 0, 2.5), sky_sphere=SkySphere(texture, 90.0),
                  fog=fog, clear_color=(1.0, 0.0, 1.0))
    r.draw_frame(world, 0.5, hud=False)
    return r.read_pixels().astype(float) / 255.0


def test_the_all_fog_part_of_a_sky_is_left_to_the_clear_in_the_fog_colour(r):
    fog = Fog((0.55, 0.58, 0.62), 20.0, 110.0)
    verts, _, colors, _ = skymod.sky_arrays(fog)
    lowest = math.degrees(math.asin(verts[:, 2].min()))
    bottom = np.isclose(verts[:, 2], verts[:, 2].min())
    assert lowest > 0.0  # the rings under the haze's full band are gone: from the last
    assert (colors[bottom, 3] == 1.0).all() and (colors[~bottom, 3] < 1.0).all()  # all-fog one up
    assert skymod.sky_arrays(Fog((0.5, 0.5, 0.5), 0.0, 0.01)) is None  # all fog: no sky
    img = fogged_sky(r, fog)
    below = img[-20:].reshape(-1, 3)  # under the horizon: the clear, in the fog colour
    assert np.abs(below - np.array(fog.color)).max() < 2 / 255
    untextured = fogged_sky(r, fog, texture=None)
    assert np.abs(untextured[-20:].reshape(-1, 3) - np.array(fog.color)).max() < 2 / 255
    assert untextured[0].mean() > untextured[-1].mean()  # whiter overhead


def test_the_sky_sphere_maps_its_texture_as_a_glu_sphere_seen_from_inside():
    verts, tex, _, _ = skymod.sky_arrays(None)
    azimuth = np.arctan2(verts[:, 0], verts[:, 1]) % (2 * math.pi)
    elevation = np.arcsin(np.clip(verts[:, 2], -1, 1))
    inner = (tex[:, 0] > 1e-6) & (tex[:, 0] < 1 - 1e-6) & (np.abs(verts[:, 2]) < 0.999)
    assert np.allclose(tex[inner, 0], azimuth[inner] / (2 * math.pi), atol=1e-6)
    assert np.allclose(tex[:, 1], elevation / math.pi + 0.5, atol=1e-6)


def test_a_magnified_sky_is_sampled_without_mipmaps(r):
    r.set_view(scene().viewer)
    assert skymod.sky_filter(r, "sky") == "linear"  # 512 texels round, 150 px for 60 deg
    saved = r.size
    try:
        r.size = (8, 6)  # a postage stamp: the panorama is minified
        assert skymod.sky_filter(r, "sky") == "mipmap"
    finally:
        r.size = saved


class Field:
    """A height field as the troll game's terrain kind gives it to the renderer."""

    def __init__(self, heights, cell=2.0, texture=None):
        self.heights = np.asarray(heights, np.float32)
        self.cell, self.origin = cell, (0.0, 0.0)
        self.texture, self.texture_repeat = texture, 4.0

    def normals(self):
        gy, gx = np.gradient(self.heights.astype(np.float64), self.cell)
        n = np.stack([-gx, -gy, np.ones_like(gx)], -1)
        return (n / np.linalg.norm(n, axis=-1, keepdims=True)).astype(np.float32)


def hills(n=97, seed=3):
    rng = np.random.default_rng(seed)
    x, y = np.meshgrid(np.arange(n), np.arange(n))
    h = np.zeros((n, n))
    for _ in range(6):
        fx, fy, ph = rng.uniform(0.02, 0.15), rng.uniform(0.02, 0.15), rng.uniform(0, 6)
        h += rng.uniform(1, 4) * np.sin(fx * x + ph) * np.cos(fy * y - ph)
    return h


def test_a_coarse_level_knows_how_far_it_strays():
    x, y = np.meshgrid(np.arange(33.0), np.arange(33.0))
    assert terr.level_error(0.3 * x - 0.2 * y + 5.0, 8) < 1e-9  # a plane is exact
    bump = np.zeros((33, 33))
    bump[5, 5] = 1.0
    assert terr.level_error(bump, 1) == 0.0
    assert terr.level_error(bump, 2) == pytest.approx(1.0)  # an odd sample is skipped
    h = hills(33)
    errs = [terr.level_error(h, s) for s in terr.LOD_STEPS]
    assert errs[0] == 0.0 and errs[1] > 0.0 and errs[-1] >= errs[1]


def test_the_level_of_detail_coarsens_with_distance():
    errors = [0.0, 0.1, 0.3, 0.6]
    ppr = 400.0
    picks = [terr.lod_index(errors, d, ppr) for d in (0.0, 5, 30, 60, 120, 200, 1000)]
    assert picks[0] == 0 and picks[-1] == 3
    assert picks == sorted(picks)
    for d, k in zip((0.0, 5, 30, 60, 120, 200, 1000), picks, strict=True):
        assert errors[k] * ppr <= terr.LOD_ERROR_PX * max(d, 1e-6)  # within the bound


def test_skirts_hang_from_inner_edges_only():
    chunks = terr.terrain_chunks(Field(hills(65)), 32)
    assert len(chunks) == 4
    corner = chunks[0]  # the south-west one: inner edges east and north
    verts = corner.skirts[1][0]
    top = verts[: len(verts) // 2]
    assert top[:, 0].max() == pytest.approx(corner.hi[0])  # the east edge
    assert top[:, 1].max() == pytest.approx(corner.hi[1])  # the north edge
    assert top[:, 0].min() > corner.lo[0] or top[:, 1].min() > corner.lo[1]
    flat = terr.terrain_chunks(Field(np.zeros((65, 65))), 32)
    assert all(s is None for c in flat for s in c.skirts)  # nothing strays: no skirt


def terrain_frame(r, field, eye, target, lod_index=None):
    saved = terr.lod_index
    if lod_index is not None:
        terr.lod_index = lod_index
    try:
        world = scene(lambda rr: rr.terrain(field), eye=eye, target=target,
                      lights=[sun_from((0.3, 0.2, 0.9))], clear_color=(1.0, 0.0, 1.0))
        world.viewer.far = 1000.0
        r.draw_frame(world, 0.5, hud=False)
        return r.read_pixels().astype(int)
    finally:
        terr.lod_index = saved


MAGENTA = np.array([255, 0, 255])


@pytest.mark.parametrize("skirts", [True, False])
def test_coarse_chunks_beside_fine_ones_leave_no_cracks(r, skirts):
    field = Field(hills(129) * 3.0, cell=2.0)
    eye, target = (128.0, 100.0, 80.0), (128.0, 130.0, 0.0)  # all ground: no silhouette
    full = terrain_frame(r, field, eye, target, lambda e, d, p: 0)
    # every other chunk as coarse as it goes: the most edges between levels
    checker = [None]

    def alternate(errors, d, p):
        checker[0] = 0 if checker[0] else len(errors) - 1
        return checker[0]

    saved = terr._skirt
    if not skirts:
        terr._skirt = lambda *a: None  # no chunk hangs a skirt: the gaps show
    r.release_level()
    try:
        mixed = terrain_frame(r, field, eye, target, alternate)
    finally:
        terr._skirt = saved
        r.release_level()
    ground = np.abs(full - MAGENTA).max(axis=2) > 30
    holes = ground & (np.abs(mixed - MAGENTA).max(axis=2) <= 30)
    assert ground.all()
    if skirts:
        assert holes.sum() == 0
    else:  # the check sees cracks when there are some
        assert holes.sum() > 0


def test_a_distant_field_is_drawn_with_fewer_triangles_and_nearly_the_same_picture(r):
    field = Field(hills(129), cell=2.0)
    eye, target = (-60.0, 128.0, 25.0), (128.0, 128.0, 0.0)
    picks = []
    real = terr.lod_index

    def spy(errors, d, p):
        k = real(errors, d, p)
        picks.append(k)
        return k
    lod = terrain_frame(r, field, eye, target, spy)
    full = terrain_frame(r, field, eye, target, lambda e, d, p: 0)
    assert max(picks) > 0  # coarse levels were drawn
    diff = np.abs(lod - full).max(axis=2)
    assert (diff > 40).mean() < 0.01  # a few silhouette pixels at most


def test_mipmaps_halve_each_side_down_to_one_texel_by_a_rounded_box_filter():
    from game.render.textures import mipmaps

    img = np.arange(4 * 6 * 3, dtype=np.uint8).reshape(4, 6, 3) * 2
    levels = mipmaps(img)
    assert [lv.shape[:2] for lv in levels] == [(4, 6), (2, 3), (1, 1)]
    box = img.astype(int).reshape(2, 2, 3, 2, 3).sum(axis=(1, 3))
    assert (levels[1] == (box + 2) // 4).all()
    assert (levels[2] == (levels[1][:, :2].astype(int).sum(axis=(0, 1)) + 2) // 4).all()
    assert [lv.shape[:2] for lv in mipmaps(np.zeros((1, 8, 4), np.uint8))] == [
        (1, 8), (1, 4), (1, 2), (1, 1)]


def test_a_terrain_queued_under_a_transform_lands_where_it_is_drawn_at_once(r, troll):
    field = Field(hills(65), cell=1.0, texture="grass")

    def draw(rr):
        rr.push()
        rr.translate((-20.0, 10.0, -6.0))
        rr.rotate(math.radians(15), (0, 0, 1))
        rr.terrain(field)
        rr.pop()
        rr.push()
        rr.translate((0.0, 4.0, 0.0))
        rr.md2(troll, 3, 4, 0.5)
        rr.pop()

    world = scene(draw, eye=(0, -6, 3), target=(0, 10, 0), lights=[sun_from((0.3, -0.5, 0.8))],
                  ambient=(0.2, 0.2, 0.2))
    pictures = queued_and_at_once(r, world)
    ground = np.abs(pictures[1] - pictures[1][0, 0]).max(axis=2) > 10
    assert ground.mean() > 0.3
    diff = np.abs(pictures[0] - pictures[1]).max(axis=2)
    assert (diff > 3).mean() < 0.002  # a few pixels where feet meet the ground, at most


def test_normals_are_carried_by_the_inverse_transpose_up_to_a_positive_factor():
    from game.render.md2batch import normal_rows

    rng = np.random.default_rng(1)
    lin = rng.normal(size=(30, 3, 3))
    ratio = normal_rows(lin) / np.linalg.inv(lin).transpose(0, 2, 1)
    assert np.allclose(ratio, ratio[:, :1, :1], rtol=1e-6)  # one factor per matrix
    assert (ratio[:, 0, 0] > 0).all()  # and never turned round, mirrors included
    assert not normal_rows(np.zeros((1, 3, 3))).any()  # defined where no inverse is


def test_a_model_scaled_to_nothing_is_queued_and_drawn_without_error(r, troll):
    def draw(rr):
        rr.push()
        rr.scale(0.0)
        rr.md2(troll, 0, 1, 0.5)
        rr.pop()

    r.draw_frame(scene(draw, lights=[sun_from((0, -1, 1))]), 0.5, hud=False)
    img = r.read_pixels()
    assert (img == img[0, 0]).all()  # nothing to see, and no LinAlgError


def test_a_few_md2_models_are_drawn_one_by_one_at_the_end_of_the_pass(r, troll, monkeypatch):
    from game.render.md2batch import MIN_BATCH

    morphs = count_morphs(monkeypatch)

    def few(rr):
        for k in range(MIN_BATCH - 1):
            rr.push()
            rr.translate((-3.0 + k, 4.0, -0.5))
            rr.md2(troll, k, k + 1, 0.5)
            rr.pop()

    world = scene(few, eye=(0, -6, 1), target=(0, 4, 0), lights=[sun_from((0.4, -0.6, 0.7))])
    pictures = queued_and_at_once(r, world)
    assert morphs == []  # too few to be worth a batch
    assert (np.abs(pictures[0] - pictures[0][0, 0]).max(axis=2) > 10).mean() > 0.02
    assert np.abs(pictures[0] - pictures[1]).max() <= 1  # the same draws, only later


def test_a_small_sphere_is_coarser_within_its_pixel_error_and_a_near_one_is_not():
    from game.render.primitives import sphere_detail

    assert sphere_detail(32, 20, 200.0, 0.25) == (32, 20)  # near: as asked
    assert sphere_detail(32, 20, 0.5, 0.25) == (6, 4)  # a dot: the coarsest
    s, t = sphere_detail(32, 20, 6.0, 0.25)
    assert (6, 4) < (s, t) < (32, 20)
    assert 6.0 * (1 - math.cos(math.pi / min(s, 2 * t))) <= 0.25
    assert sphere_detail(14, 10, 0.5, 0.25) == (6, 4)
    assert sphere_detail(8, 6, 3.0, 0.25) == (8, 6)  # never finer than asked
    assert sphere_detail(32, 20, 6.0, None) == (32, 20)  # None: as asked


@pytest.mark.parametrize("distance", [0.0, 60.0])
def test_the_sphere_level_of_detail_is_off_by_default_and_nearly_invisible_when_on(r, distance):
    def ball(rr):
        rr.translate((0.0, distance, 0.0))
        rr.sphere(1.0, "terra", (1, 1, 1, 1))

    world = scene(ball, eye=(0, -6, 0), target=(0, distance, 0), lights=[sun_from((0.3, -1, 0.5))],
                  ambient=(0.3, 0.3, 0.3))
    r.release_level()  # no sphere lists from an earlier test
    r.draw_frame(world, 1.0, hud=False)
    full = r.read_pixels()
    assert ("sphere", 32, 20, False) in r.lists.names
    assert not any(k[0] == "sphere" and k[1] < 32 for k in r.lists.names)
    r.sphere_error_px = 0.1
    try:
        r.draw_frame(world, 1.0, hud=False)
        coarse = r.read_pixels()
    finally:
        r.sphere_error_px = None
    shown = (full.max(axis=-1) > 0).sum()
    assert shown > 0
    changed = (np.abs(full.astype(int) - coarse.astype(int)).max(axis=-1) > 24).sum()
    if distance == 0.0:  # near: drawn as asked, the same picture
        assert (full == coarse).all()
    else:  # far: a few pixels of its rim at most
        assert any(k[0] == "sphere" and k[1] < 32 for k in r.lists.names)
        assert changed <= max(3, shown // 4)


def test_the_skybox_is_one_display_list_per_texture_set(r):
    world = scene(lambda rr: None, skybox="starfield")
    r.draw_frame(world, 1.0, hud=False)
    first = r.read_pixels()
    boxes = [k for k in r.lists.names if k[0] == "skybox"]
    r.draw_frame(world, 1.0, hud=False)
    assert [k for k in r.lists.names if k[0] == "skybox"] == boxes and len(boxes) == 1
    assert (r.read_pixels() == first).all() and first.max() > 0


def test_a_figures_solids_batched_are_the_picture_of_drawing_them_one_by_one(r):
    from game.core.level import load_level
    from game.core.paths import level_path

    def solids(rr):  # the shape batch's kinds, under scales, turns and styles
        for k, x in enumerate((-2.0, 0.0, 2.0)):
            rr.push()
            rr.translate((x, 0.0, 0.0))
            rr.rotate(0.4 * k + 0.3, (0.2, 1.0, 0.5))
            rr.box((0.8, 0.5, 1.1), (0.9, 0.3, 0.2, 1.0))
            rr.translate((0.0, 0.0, 1.0))
            rr.scale((1.0, 0.6, 1.0))
            rr.cylinder(0.3, 0.9, (0.2, 0.8, 0.3, 1.0))
            rr.translate((0.0, 0.0, -2.0))
            rr.sphere(0.45, None, (0.3, 0.4, 0.9, 1.0), slices=14, stacks=10,
                      emission=(0.1 * k, 0.0, 0.0))
            rr.pop()

    world = scene(solids, eye=(0, -7, 1), lights=[sun_from((0.3, -1, 0.5))],
                  ambient=(0.2, 0.2, 0.2))
    queued, at_once = queued_and_at_once(r, world)
    assert (np.abs(queued - queued[0, 0]).max(axis=2) > 10).mean() > 0.05  # solids drawn
    assert np.abs(queued - at_once).max() <= 1
    assert (queued != at_once).any(axis=2).mean() < 0.001
    villager = load_level(level_path("troll/level1")).build(0)  # a figure of 17 parts
    villager.step()
    queued, at_once = queued_and_at_once(r, villager)
    assert np.abs(queued - at_once).max() <= 1


def test_cylinders_and_the_sky_are_coarser_only_within_their_pixel_error():
    from game.render.detail import facet_slide, outline_error, round_detail, sky_detail

    assert round_detail(16, 50.0, None) == 16 and sky_detail(32, 50.0, None) == 32  # as asked
    assert round_detail(16, 50.0, 0.25) == 16  # a near limb keeps its slices
    s = round_detail(16, 2.0, 0.25)
    assert s < 16 and outline_error(2.0, s) <= 0.25  # a far one: fewer, within the bound
    assert round_detail(6, 0.1, 1.0) == 6  # never finer than asked
    coarse = sky_detail(32, 80.0, 0.25)  # 80x60: few pixels per radian
    assert coarse < 32 and facet_slide(2 * math.pi / coarse) * 80.0 <= 0.25
    assert sky_detail(32, 1000.0, 0.25) == 32  # 800x600 and up: as authored


def test_a_frustum_test_in_model_space_follows_the_model_matrix():
    from pyglm import glm

    from game.render.cull import boxes_visible, frustum_planes

    proj = glm.perspective(math.radians(60.0), 1.0, 0.1, 100.0)
    view = glm.lookAt(glm.vec3(0, 0, 0), glm.vec3(0, 1, 0), glm.vec3(0, 0, 1))  # along +y
    planes = frustum_planes(proj, view)
    lo, hi = np.array([[-1.0, -1.0, -1.0]]), np.array([[1.0, 1.0, 1.0]])
    ahead = glm.translate(glm.mat4(1.0), glm.vec3(0.0, 20.0, 0.0))
    behind = glm.translate(glm.mat4(1.0), glm.vec3(0.0, -20.0, 0.0))
    turned = glm.rotate(behind, math.pi, glm.vec3(0.0, 0.0, 1.0)) * glm.translate(
        glm.mat4(1.0), glm.vec3(0.0, -40.0, 0.0))  # behind, turned round, then 40 on
    assert boxes_visible(planes, ahead, lo, hi).tolist() == [True]
    assert boxes_visible(planes, behind, lo, hi).tolist() == [False]
    assert boxes_visible(planes, turned, lo, hi).tolist() == [True]  # at y = +20 again


def test_tiles_off_screen_leave_the_picture_as_it_was_with_fewer_triangles(r):
    field = Field(hills(129) * 2.0, cell=2.0)
    eye, target = (40.0, 40.0, 12.0), (90.0, 60.0, 0.0)  # over a fine chunk, looking out
    counts = {}
    real = terr.TerrainMesh.frame

    def counting(self, *args):
        drawn = real(self, *args)
        counts[terr.TILE_LEVELS] = len(drawn[3]) + len(drawn[4])
        return drawn

    pictures = []
    saved = terr.TILE_LEVELS
    terr.TerrainMesh.frame = counting
    try:
        for levels in (saved, 0):  # tile culling as shipped, then none
            terr.TILE_LEVELS = levels
            r.release_level()
            pictures.append(terrain_frame(r, field, eye, target))
    finally:
        terr.TILE_LEVELS = saved
        terr.TerrainMesh.frame = real
        r.release_level()
    assert counts[saved] < 0.8 * counts[0]
    assert (pictures[0] == pictures[1]).all()
