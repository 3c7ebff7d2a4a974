"""MD2 reader and writer: round trip, glcmds, conventions, and every corrupt-file case."""

import struct

import numpy as np
import pytest

from game.core.errors import UserError
from game.md2 import (
    Frame,
    GlCmd,
    Md2,
    Md2Model,
    build_md2,
    md2_bytes,
    parse_md2,
    read_md2,
    write_md2,
)
from game.md2.build import glcmd_triangles
from game.md2.format import HEADER_FIELDS, MAX_FRAMES, MAX_TRIANGLES, MAX_VERTS

# A unit tetrahedron; triangles wound clockwise seen from outside, as Quake files are.
TETRA = np.array([[0, 0, 0], [2, 0, 0], [0, 2, 0], [0, 0, 2]], np.float64)
TETRA_CW = np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]])


def two_frame_md2(skins=("models/test/skin.pcx",)):
    """A hand-built two-frame file whose vertices are exact integers."""
    st = np.array([[0, 0], [32, 0], [0, 32], [32, 32]], np.int16)
    f0 = Frame("Stand 1", np.ones(3, np.float32), np.zeros(3, np.float32),
               np.array([[0, 0, 0], [2, 0, 0], [0, 2, 0], [0, 0, 2]], np.uint8),
               np.zeros(4, np.uint8))
    f1 = Frame("stand_2", np.ones(3, np.float32), np.array([1, 0, 0], np.float32),
               np.array([[4, 0, 0], [8, 2, 0], [4, 6, 0], [4, 0, 9]], np.uint8),
               np.zeros(4, np.uint8))
    md2 = Md2(64, 32, list(skins), st, TETRA_CW.astype(np.int16),
              np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]], np.int16), [f0, f1])
    md2.glcmds = [
        GlCmd(True, np.array([0, .5, 0], np.float32), np.array([0, 0, 1], np.float32),
              np.array([0, 1, 2], np.int32)),
        GlCmd(False, np.array([0, .5, 0, .5], np.float32), np.array([0, 0, 1, 1], np.float32),
              np.array([0, 3, 1, 2], np.int32)),
    ]
    return md2


def assert_md2_equal(a: Md2, b: Md2):
    assert (a.skin_width, a.skin_height, a.skins) == (b.skin_width, b.skin_height, b.skins)
    np.testing.assert_array_equal(a.st, b.st)
    np.testing.assert_array_equal(a.tri_xyz, b.tri_xyz)
    np.testing.assert_array_equal(a.tri_st, b.tri_st)
    assert len(a.frames) == len(b.frames)
    for fa, fb in zip(a.frames, b.frames, strict=True):
        assert fa.name == fb.name
        for key in ("scale", "translate", "verts", "normal_index"):
            np.testing.assert_array_equal(getattr(fa, key), getattr(fb, key))
    assert len(a.glcmds) == len(b.glcmds)
    for ca, cb in zip(a.glcmds, b.glcmds, strict=True):
        assert ca.fan == cb.fan
        for key in ("s", "t", "index"):
            np.testing.assert_array_equal(getattr(ca, key), getattr(cb, key))


def test_write_then_read_gives_everything_back(tmp_path):
    md2 = two_frame_md2()
    path = tmp_path / "t.md2"
    write_md2(md2, path)
    back = read_md2(path)
    assert_md2_equal(md2, back)
    assert md2_bytes(back) == path.read_bytes()  # and writing it again is byte-identical


def test_header_offsets_and_framesize_are_consistent():
    data = md2_bytes(two_frame_md2())
    h = dict(zip(HEADER_FIELDS, struct.unpack_from("<4s16i", data), strict=True))
    assert h["framesize"] == 40 + 4 * 4
    assert h["ofs_skins"] == 68 and h["ofs_st"] == 68 + 64
    assert h["ofs_tris"] == h["ofs_st"] + 4 * 4
    assert h["ofs_frames"] == h["ofs_tris"] + 12 * 4
    assert h["ofs_glcmds"] == h["ofs_frames"] + 2 * h["framesize"]
    assert h["num_glcmds"] == (1 + 9) + (1 + 12) + 1
    assert h["ofs_end"] == len(data) == h["ofs_glcmds"] + 4 * h["num_glcmds"]


def test_interpolation_at_half_is_exactly_the_midpoint():
    model = Md2Model(two_frame_md2())
    v0, _ = model.morph(0, 1, 0.0)
    v1, _ = model.morph(0, 1, 1.0)
    mid, normals = model.morph(0, 1, 0.5)
    assert mid.dtype == np.float32 and mid.shape == (12, 3)
    np.testing.assert_array_equal(mid, (v0.astype(np.float64) + v1) / 2)
    assert not np.array_equal(v0, v1)
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, rtol=1e-6)


def test_model_winds_counter_clockwise_and_maps_the_skin():
    model = Md2Model(two_frame_md2())
    v = model.vertices[0].reshape(-1, 3, 3)
    n = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
    outward = v.mean(axis=1) - TETRA.mean(axis=0)
    assert (np.einsum("ij,ij->i", n, outward) > 0).all()  # normals point out of the solid
    vn = model.normals[0].reshape(-1, 3, 3)
    assert (np.einsum("ikj,ij->ik", vn, outward) > 0).all()  # as do the vertex normals
    # first triangle, corners (0, 2, 1) of st indices (0, 1, 2): st (0,0), (0,32), (32,0)
    np.testing.assert_array_equal(model.texcoords[:3], [[0, 1], [0, 0], [0.5, 1]])
    assert model.skin == "skin"
    assert model.clips == {"stand": (0, 1)}


def test_builder_glcmds_draw_exactly_the_triangles_with_their_winding():
    rng = np.random.default_rng(3)
    # a 4x4 grid of quads, shared corners, clockwise triangles
    idx = np.arange(25).reshape(5, 5)
    tris = []
    for j in range(4):
        for i in range(4):
            a, b, c, d = idx[j, i], idx[j, i + 1], idx[j + 1, i + 1], idx[j + 1, i]
            tris += [(a, c, b), (a, d, c)]
    tris = np.array(tris)
    pos = np.c_[np.stack(np.meshgrid(np.arange(5), np.arange(5)), -1).reshape(-1, 2),
                rng.random(25)]
    md2 = build_md2([("a1", pos), ("a2", pos * 2)], tris, np.zeros((25, 2)) + 3, tris, (8, 8))
    drawn = []
    for cmd in md2.glcmds:
        drawn += [tuple(int(cmd.index[k]) for k in t) for t in glcmd_triangles(cmd)]
    def canon(t):  # rotation keeps winding
        k = t.index(min(t))
        return t[k:] + t[:k]
    assert sorted(map(canon, drawn)) == sorted(canon(tuple(map(int, t))) for t in tris)
    assert any(len(c.index) > 3 for c in md2.glcmds)  # real strips, not one per triangle
    back = parse_md2(md2_bytes(md2))
    np.testing.assert_allclose(back.frames[1].positions(), pos * 2, atol=8 / 255)


def test_quirks_of_real_files_are_accepted():
    md2 = two_frame_md2(skins=())  # no skins at all
    md2.frames[0].name, md2.frames[1].name = "Run 1", "RUN02"
    md2.glcmds = []
    back = parse_md2(md2_bytes(md2))
    model = Md2Model(back)
    assert back.skins == [] and model.skin is None
    assert model.clips == {"run": (0, 1)}


# -- corrupt files ----------------------------------------------------------------------
def patched(field: str, value: int) -> bytes:
    data = bytearray(md2_bytes(two_frame_md2()))
    struct.pack_into("<i", data, 4 * HEADER_FIELDS.index(field), value)
    return bytes(data)


GOOD = md2_bytes(two_frame_md2())
H = dict(zip(HEADER_FIELDS, struct.unpack_from("<4s16i", GOOD), strict=True))


def with_tri(value):
    data = bytearray(GOOD)
    struct.pack_into("<h", data, H["ofs_tris"] + 12 * 2 + 8, value)
    return bytes(data)


def with_float(offset, value):
    data = bytearray(GOOD)
    struct.pack_into("<f", data, offset, value)
    return bytes(data)


def with_glcmd(offset_words, value):
    data = bytearray(GOOD)
    struct.pack_into("<i", data, H["ofs_glcmds"] + 4 * offset_words, value)
    return bytes(data)


CORRUPT = [
    ("empty", b"", "header: truncated"),
    ("short header", GOOD[:40], "header: truncated"),
    ("bad ident", b"IDP3" + GOOD[4:], "ident: expected 'IDP2'"),
    ("bad version", patched("version", 7), "version: expected 8, got 7"),
    ("truncated in skins", GOOD[: H["ofs_skins"] + 10], "skins: truncated"),
    ("truncated in st", GOOD[: H["ofs_st"] + 6], "st: truncated"),
    ("truncated in tris", GOOD[: H["ofs_tris"] + 20], "tris: truncated"),
    ("truncated in frames", GOOD[: H["ofs_frames"] + 70], "frames: truncated"),
    ("truncated in glcmds", GOOD[: H["ofs_glcmds"] + 8], "glcmds: truncated"),
    ("truncated at ofs_end", GOOD[:-1], "glcmds: truncated"),
    ("st offset past the end", patched("ofs_st", 10**6), "ofs_st: offset 1000000 lies outside"),
    ("frames offset negative", patched("ofs_frames", -8), "ofs_frames: offset -8"),
    ("frames offset past the end", patched("ofs_frames", len(GOOD) - 10), "frames: truncated"),
    ("ofs_end past the end", patched("ofs_end", len(GOOD) + 4), "ofs_end: expected 68"),
    ("too many vertices", patched("num_xyz", MAX_VERTS + 1), "num_xyz: expected 1 to 2048"),
    ("too many triangles", patched("num_tris", MAX_TRIANGLES + 1), "num_tris: expected 1 to"),
    ("too many frames", patched("num_frames", MAX_FRAMES + 1), "num_frames: expected 1 to 512"),
    ("too many skins", patched("num_skins", 33), "num_skins: expected 0 to 32"),
    ("negative st count", patched("num_st", -1), "num_st: expected 1 to"),
    ("zero skin width", patched("skinwidth", 0), "skinwidth: expected 1 to"),
    ("wrong framesize", patched("framesize", 57), "framesize: expected 56"),
    ("NaN frame scale", with_float(H["ofs_frames"], float("nan")), "frames[0]: scale"),
    ("huge translate", with_float(H["ofs_frames"] + 56 + 12, 1e30), "frames[1]: scale"),
    ("st index out of range", with_tri(99), "tris[2]: st index 99 out of range 0 to 3"),
    ("glcmd count too long", with_glcmd(0, 50), "glcmds[0]: a command of 50 vertices"),
    ("glcmd index out of range", with_glcmd(3, 9), "glcmds[0]: vertex index 9 out of range"),
    ("glcmd stream without end", with_glcmd(H["num_glcmds"] - 1, 3), "glcmds"),
]


@pytest.mark.parametrize("label, data, fragment", CORRUPT, ids=[c[0] for c in CORRUPT])
def test_each_corrupt_file_gives_one_clear_line(tmp_path, label, data, fragment):
    path = tmp_path / "bad.md2"
    path.write_bytes(data)
    with pytest.raises(UserError) as info:
        read_md2(path)
    msg = str(info.value)
    assert msg.startswith(f"{path}: ")
    assert fragment in msg
    assert "\n" not in msg


def test_vertex_index_out_of_range_names_the_triangle():
    data = bytearray(GOOD)
    struct.pack_into("<h", data, H["ofs_tris"] + 12 * 3 + 4, 4)
    with pytest.raises(UserError, match=r"tris\[3\]: vertex index 4 out of range 0 to 3"):
        parse_md2(bytes(data), "x.md2")


def test_missing_file_and_folder(tmp_path):
    with pytest.raises(UserError, match="MD2 file not found"):
        read_md2(tmp_path / "nope.md2")
    with pytest.raises(UserError, match="is a folder"):
        read_md2(tmp_path)


def test_a_device_is_refused_without_reading_it():
    with pytest.raises(UserError, match="not a regular file"):
        read_md2("/dev/zero")  # reading it would never end (python -m game inspect hung)


def test_every_truncation_point_raises_user_error_only():
    for cut in range(0, len(GOOD), 7):
        with pytest.raises(UserError):
            parse_md2(GOOD[:cut], "cut.md2")


def test_random_corruption_gives_user_errors_or_valid_models():
    rng = np.random.default_rng(12)
    good = md2_bytes(build_md2(
        [("a1", TETRA), ("a2", TETRA * 2)], TETRA_CW, np.zeros((4, 2)), TETRA_CW, (8, 8)))
    outcomes = {"ok": 0, "error": 0}
    for _ in range(400):
        data = bytearray(good)
        for i in rng.integers(0, len(data), rng.integers(1, 4)):
            data[i] = rng.integers(0, 256)
        try:
            Md2Model(parse_md2(bytes(data), "fuzz.md2"))
            outcomes["ok"] += 1
        except UserError as exc:
            assert str(exc).startswith("fuzz.md2: ")
            outcomes["error"] += 1
    assert outcomes["ok"] > 0 and outcomes["error"] > 0
