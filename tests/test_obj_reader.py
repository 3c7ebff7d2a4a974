"""The simple OBJ reader gives what trimesh gives for the project's meshes, and hands
every other OBJ to trimesh."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from game.render.meshes import load_obj, read_simple_obj

MESHES = Path(__file__).resolve().parents[1] / "assets" / "meshes"


def trimesh_arrays(path: Path):
    import trimesh

    mesh = trimesh.load(str(path), file_type="obj", process=False, maintain_order=True,
                        skip_materials=True)
    return (np.asarray(mesh.vertices, np.float32), np.asarray(mesh.vertex_normals, np.float32),
            np.asarray(mesh.visual.uv, np.float32), np.asarray(mesh.faces, np.uint32))


@pytest.mark.parametrize("name", sorted(p.name for p in MESHES.glob("*.obj")))
def test_the_shipped_meshes_read_as_trimesh_reads_them(name):
    ours = read_simple_obj((MESHES / name).read_text())
    assert ours is not None  # the assets are in the simple form
    for a, b in zip(ours, trimesh_arrays(MESHES / name), strict=True):
        assert a.dtype == b.dtype and np.array_equal(a, b)


QUAD_OBJ = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1 4//1\n"


@pytest.mark.parametrize("text", [
    QUAD_OBJ,  # a quad, and v//vn corners
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\n"
    "f 1/1/1 2/2/2 3/3/3\nusemtl red\n",  # a statement it does not know
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\n"
    "f 1/1/1 2/3/2 3/2/3\n",  # corners whose indices differ
    "v 0 0 x\n",  # not a number
])
@pytest.mark.filterwarnings("ignore::RuntimeWarning")  # trimesh, on a mesh without uvs
def test_other_objs_are_left_to_trimesh(text, tmp_path):
    assert read_simple_obj(text) is None
    path = tmp_path / "m.obj"
    path.write_text(QUAD_OBJ)
    verts, _, _, faces = load_obj(path)  # trimesh triangulates the quad
    assert len(verts) == 4 and faces.shape == (2, 3)
