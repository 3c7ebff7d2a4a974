"""The MD2 normal table and the writer's choice of the nearest entry."""

from pathlib import Path

import numpy as np
import pytest

from game.md2 import build_md2, md2_bytes, parse_md2, read_md2
from game.md2.model import CCW, vertex_normals
from game.md2.normals import NORMALS, geodesic, nearest_index

ROOT = Path(__file__).resolve().parents[1]


def angles_deg(a, b):
    a = a / np.linalg.norm(a, axis=-1, keepdims=True)
    b = b / np.linalg.norm(b, axis=-1, keepdims=True)
    return np.degrees(np.arccos(np.clip((a * b).sum(-1), -1, 1)))


def test_the_table_is_the_geodesic_sphere_of_162_unit_normals():
    assert NORMALS.shape == (162, 3)
    assert np.abs(np.linalg.norm(NORMALS, axis=1) - 1).max() < 1e-6
    g = geodesic(4)
    assert len(g) == 162  # 10 f^2 + 2
    # every entry is a point of the construction and every point an entry: as sets equal
    d = np.linalg.norm(NORMALS[:, None].astype(float) - g[None], axis=2)
    assert d.min(axis=1).max() < 2e-6 and d.min(axis=0).max() < 2e-6
    assert np.linalg.norm(NORMALS[:, None] + NORMALS[None], axis=2).min(axis=1).max() < 1e-6
    # the axes and first icosahedron vertex, where anorms.h puts them
    assert NORMALS[0] == pytest.approx((-0.525731, 0.0, 0.850651))
    for i, axis in ((5, (0, 0, 1)), (52, (1, 0, 0)), (32, (0, 1, 0)), (84, (0, 0, -1)),
                    (104, (0, -1, 0)), (143, (-1, 0, 0))):
        assert NORMALS[i] == pytest.approx(axis)


def test_the_nearest_index_is_the_entry_with_the_smallest_angle():
    assert (nearest_index(NORMALS) == np.arange(162)).all()
    rng = np.random.default_rng(4)
    dirs = rng.normal(size=(3000, 3))
    idx = nearest_index(dirs * rng.uniform(0.1, 10, (3000, 1)))  # length does not matter
    best = angles_deg(dirs[:, None], NORMALS[None].astype(float)).min(axis=1)
    assert angles_deg(dirs, NORMALS[idx].astype(float)) == pytest.approx(best, abs=1e-4)
    assert best.max() < 11.0  # no direction is farther than this from the table
    assert nearest_index([[0.0, 0.0, 0.0]])[0] == 5  # no direction: straight up


def octahedron_sphere():
    """A closed, convex test mesh: an octahedron split once, pushed onto a sphere."""
    import trimesh

    m = trimesh.creation.icosphere(subdivisions=2, radius=20.0)
    v = np.asarray(m.vertices) + 30.0
    ccw = np.asarray(m.faces)
    return v, ccw[:, [0, 2, 1]]  # the file's winding is clockwise from outside


def test_the_writer_stores_the_outward_normal_of_every_vertex_of_every_frame():
    v, cw = octahedron_sphere()
    frames = [("grow1", v), ("grow2", (v - 30.0) * 1.5 + 30.0)]
    md2 = parse_md2(md2_bytes(build_md2(frames, cw, np.zeros((1, 2)), np.zeros_like(cw),
                                        (8, 8))))
    for frame in md2.frames:
        stored = NORMALS[frame.normal_index].astype(float)
        out = frame.positions() - frame.positions().mean(axis=0)
        assert angles_deg(stored, out).max() < 11.0
    assert len(set(md2.frames[0].normal_index.tolist())) > 100  # not one index for all


def test_the_shipped_troll_stores_its_geometric_normals():
    md2 = read_md2(ROOT / "assets" / "models" / "troll.md2")
    pos = np.stack([f.positions() for f in md2.frames]).astype(float)
    geo = vertex_normals(pos, md2.tri_xyz[:, CCW].astype(np.intp))
    for frame, n in zip(md2.frames, geo, strict=True):
        # the writer saw the positions before quantising them to bytes: a little more
        # than the table's own spacing allows
        err = angles_deg(NORMALS[frame.normal_index].astype(float), n)
        assert err.max() < 12.5 and err.mean() < 7.0
