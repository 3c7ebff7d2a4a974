"""The kept addresses of the frame's raw pointer and draw calls: the terrain's, the MD2
models' drawn one by one and the shape batch's arrays go to GL by addresses taken
when the arrays were made. An address that no longer names its array's data would
draw garbage (or read freed memory), so these check the addresses against the
arrays and the pictures against the ones PyOpenGL's checked calls draw."""

from __future__ import annotations

import ctypes

import numpy as np
import pytest
from OpenGL import GL

from game.core.draw import Fog
from game.core.paths import ASSETS_DIR
from game.md2.model import Md2Model
from game.render import terrain as terr
from game.render.geometry import KeyframeMesh
from game.render.shapebatch import Layout
from tests.render_util import offscreen_renderer, scene, sun_from
from tests.test_render_batches import Field, hills

WRAPPED = ("glVertexPointer", "glNormalPointer", "glTexCoordPointer", "glColorPointer",
           "glDrawElements", "glFogfv")


@pytest.fixture(scope="module")
def r():
    yield from offscreen_renderer((160, 120))


@pytest.fixture(scope="module")
def troll():
    return Md2Model.load(ASSETS_DIR / "models" / "troll.md2", skin="troll_skin")


def at(address, like: np.ndarray) -> bytes:
    """The bytes GL would read at ``address`` for an array shaped like ``like``."""
    value = address.value if isinstance(address, ctypes.c_void_p) else address
    return ctypes.string_at(value, like.nbytes)


def test_the_morph_pointers_name_the_morphed_corners(troll):
    mesh = KeyframeMesh(troll)
    last = len(mesh.vertices) - 1
    for a, b, t in ((0, 5, 0.0), (3, 3, 0.5), (2, 7, 1.0), (4, 9, 0.3), (-1, 0, 0.0),
                    (last, -2, 0.6)):
        verts, normals = mesh.morph(a, b, t)
        pv, pn = mesh.morph_pointers(a, b, t)
        assert at(pv, verts) == verts.tobytes() and at(pn, normals) == normals.tobytes()
    assert at(mesh.texcoords_p, mesh.texcoords) == mesh.texcoords.tobytes()
    assert at(mesh.indices_p, mesh.indices) == mesh.indices.tobytes()
    with pytest.raises(IndexError):
        mesh.morph_pointers(last + 1, 0, 0.0)  # as morph's indexing


def test_the_terrain_frame_gives_its_arrays_addresses_also_when_kept():
    mesh = terr.TerrainMesh(Field(hills(97) * 2.0, cell=2.0))
    from pyglm import glm

    from game.render.cull import frustum_planes

    proj = glm.perspective(1.0, 4 / 3, 0.1, 1000.0)
    for target in ((90.0, 60.0, 0.0), (90.0, 60.0, 0.0), (10.0, 90.0, 0.0)):
        view = glm.lookAt(glm.vec3(40.0, 40.0, 12.0), glm.vec3(target), glm.vec3(0, 0, 1))
        drawn = mesh.frame(frustum_planes(proj, view), (40.0, 40.0, 12.0), 100.0)
        *arrays, pointers = drawn
        assert len(pointers) == len(arrays) == 5
        for a, p in zip(arrays, pointers, strict=True):
            assert a.flags.c_contiguous and p.value == a.ctypes.data
        assert arrays[3].dtype == arrays[4].dtype == np.uint32


def test_a_layout_colours_each_vertex_by_its_part_and_keeps_its_addresses():
    lay = Layout((("box", (), 2), ("cylinder", (8,), 1)))
    arrays = (lay.vertices, lay.normals, lay.colors, lay.triangles)
    assert [p.value for p in lay.pointers] == [a.ctypes.data for a in arrays]
    colors = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 0.5]], np.float32)
    np.take(colors, lay.part_of, axis=0, out=lay.colors)
    assert np.array_equal(lay.colors, np.repeat(colors, lay.sizes, axis=0))


def test_terrain_trolls_and_shapes_draw_through_raw_calls_as_pyopengl_drew_them(
        r, troll, monkeypatch):
    """The reference picture has the trolls drawn at their calls (KeyframeMesh.draw,
    PyOpenGL's calls); the batch's few-instances path must draw the same pixels."""
    field = Field(hills(97) * 0.5, cell=1.0)

    def draw(g):
        g.terrain(field)
        for k, (a, b, t) in enumerate(((0, 1, 0.0), (3, 4, 0.4), (6, 7, 1.0))):
            g.push()
            g.translate((44.0 + 3.0 * k, 52.0, 2.0))
            g.md2(troll, a, b, t)
            g.pop()
        g.push()
        g.translate((48.0, 50.0, 3.0))
        g.box((1.0, 1.0, 1.0), color=(0.9, 0.2, 0.1, 1.0))
        g.cylinder(0.5, 2.0, color=(0.1, 0.2, 0.9, 1.0))
        g.pop()

    world = scene(draw, eye=(47.0, 40.0, 6.0), target=(47.0, 52.0, 2.0),
                  lights=[sun_from((0.3, -0.4, 0.8))], ambient=(0.2, 0.2, 0.2),
                  fog=Fog((0.5, 0.5, 0.6), 5.0, 40.0))
    world.viewer.far = 500.0
    r.batch_md2 = False
    r.draw_frame(world, 0.5, hud=False)
    reference = r.read_pixels()
    r.batch_md2 = True
    used = []
    for name in WRAPPED:
        monkeypatch.setattr(GL, name, lambda *a, name=name: used.append(name))
    r.draw_frame(world, 0.5, hud=False)
    again = r.read_pixels()
    monkeypatch.undo()
    assert used == []
    assert np.array_equal(again, reference)
    assert len(np.unique(reference.reshape(-1, 3), axis=0)) > 50  # a picture, not a blank
