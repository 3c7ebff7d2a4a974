"""Terrain sampling and PNG height maps, ballistic stones, walking over a hill."""

import math
import struct
import zlib

import numpy as np
import pytest
from pyglm import glm

from game.core.errors import UserError
from game.core.heightmap import read_gray_png
from game.core.inputs import InputState
from game.core.level import parse_level
from game.core.world import World
from game.troll.bullet import Bullet
from game.troll.terrain import Terrain

FLAT = Terrain(np.zeros((11, 11), np.float32), cell=10.0)


def test_bilinear_height_is_exact_on_samples_and_linear_between():
    h = np.arange(12, dtype=np.float32).reshape(3, 4) ** 2  # not a plane
    t = Terrain(h, cell=2.0, origin=(10.0, 20.0))
    assert t.height(10.0, 20.0) == h[0, 0]
    assert t.height(16.0, 24.0) == h[2, 3]
    assert t.height(13.0, 21.0) == pytest.approx(h[0:2, 1:3].mean())
    assert t.height(11.0, 20.0) == pytest.approx((h[0, 0] + h[0, 1]) / 2)
    assert t.height(-100.0, 21.0) == pytest.approx((h[0, 0] + h[1, 0]) / 2)  # clamped
    assert t.bounds == (10.0, 20.0, 16.0, 24.0)


def test_normals_of_a_tilted_plane():
    ys, xs = np.mgrid[0:9, 0:9] * 1.0
    t = Terrain((0.5 * xs).astype(np.float32), cell=1.0)
    expected = np.array([-0.5, 0.0, 1.0]) / math.sqrt(1.25)
    np.testing.assert_allclose(t.normals()[4, 4], expected, rtol=1e-6)
    np.testing.assert_allclose(list(t.normal(0.3, 0.2)), expected, rtol=1e-6)
    assert t.slope_deg(0.0, 0.0) == pytest.approx(math.degrees(math.atan(0.5)))


def png(rows: np.ndarray, filters) -> bytes:
    """An 8-bit grey PNG whose rows use the given filter types (1 byte per pixel)."""
    out, prev = b"", np.zeros(rows.shape[1], np.int32)
    for row, f in zip(rows.astype(np.int32), filters, strict=True):
        left = np.r_[0, row[:-1]]
        up_left = np.r_[0, prev[:-1]]
        if f == 0:
            pred = np.zeros_like(row)
        elif f == 1:
            pred = left
        elif f == 2:
            pred = prev
        elif f == 3:
            pred = (left + prev) // 2
        else:
            p = left + prev - up_left
            pa, pb, pc = abs(p - left), abs(p - prev), abs(p - up_left)
            pred = np.where((pa <= pb) & (pa <= pc), left, np.where(pb <= pc, prev, up_left))
        out += bytes([f]) + ((row - pred) & 255).astype(np.uint8).tobytes()
        prev = row

    def chunk(tag, body):
        return struct.pack(">I", len(body)) + tag + body + struct.pack(">I", zlib.crc32(tag + body))

    h, w = rows.shape
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(out)) + chunk(b"IEND", b""))


def test_png_height_map_decodes_every_filter(tmp_path):
    rng = np.random.default_rng(0)
    rows = rng.integers(0, 256, (5, 7))
    path = tmp_path / "h.png"
    path.write_bytes(png(rows, [0, 1, 2, 3, 4]))
    np.testing.assert_allclose(read_gray_png(path), rows / 255.0)


def test_png_height_map_in_a_level_puts_the_image_top_north(tmp_path):
    rows = np.array([[255, 255], [0, 0]])  # white top row
    (tmp_path / "h.png").write_bytes(png(rows, [0, 0]))
    level = tmp_path / "l.toml"
    text = ('[level]\ngame = "troll"\n[[objects]]\nkind = "terrain"\nsize = 10.0\n'
            'heightmap = "h.png"\npng_height = 4.0\n[[objects]]\nkind = "avatar"\n'
            '[[objects]]\nkind = "troll"\n')
    level.write_text(text)
    world = parse_level(text, level).build()
    t = world.objects_of("terrain")[0]
    assert t.height(0.0, 5.0) == pytest.approx(4.0) and t.height(0.0, -5.0) == 0.0


@pytest.mark.parametrize("data, fragment", [
    (b"GIF89a", "not a PNG file"),
    (b"\x89PNG\r\n\x1a\n", "without an IHDR"),
    # an IHDR chunk shorter than its 13 bytes (struct.error escaped before)
    (b"\x89PNG\r\n\x1a\n" + struct.pack(">I", 9) + b"IHDR" + struct.pack(">IIB", 4, 4, 8)
     + b"\0" * 4, "IHDR"),
])
def test_bad_height_maps_are_user_errors(tmp_path, data, fragment):
    path = tmp_path / "bad.png"
    path.write_bytes(data)
    with pytest.raises(UserError, match=fragment):
        read_gray_png(path)
    with pytest.raises(UserError, match="height map not found"):
        read_gray_png(tmp_path / "none.png")


def test_a_thrown_stone_lands_where_the_parabola_says():
    world = World()
    world.join(Terrain(np.zeros((11, 11), np.float32), cell=20.0))
    p0, v0, g = glm.vec3(-80.0, 3.0, 2.0), glm.vec3(17.0, -2.0, 6.0), 9.81
    stone = world.join(Bullet(p0, v0, gravity=g))
    while stone.alive:
        world.step(InputState())
    dt = world.dt
    t_land = (v0.z + math.sqrt(v0.z**2 + 2 * g * p0.z)) / g  # z(t) = 0, closed form
    exact = p0 + v0 * t_land
    # Semi-implicit Euler falls g*dt*t/2 below the parabola by time t, so it may cross the
    # ground early by that drop over the landing speed; the stone is caught in the step after
    # crossing, which adds up to one step of travel the other way.
    drop = g * dt * t_land / 2
    vz_land = math.sqrt(v0.z**2 + 2 * g * p0.z)
    vh = math.hypot(v0.x, v0.y)
    along = (stone.landed - exact).x * v0.x / vh + (stone.landed - exact).y * v0.y / vh
    across = (stone.landed - exact).x * -v0.y / vh + (stone.landed - exact).y * v0.x / vh
    assert -vh * drop / vz_land - 1e-4 <= along <= vh * dt + 1e-4
    assert abs(across) < 1e-4
    assert vh * (drop / vz_land + dt) < 0.03 * vh * t_land  # the bound is tight: < 3 %
    assert world.event_counts["hit"] == 1
    assert world.tick == pytest.approx(t_land / dt, abs=2)


def test_a_fast_stone_cannot_pass_through_a_troll():
    level = ('[level]\ngame = "troll"\n[[objects]]\nkind = "avatar"\nposition = [-50.0, 0.0]\n'
             '[[objects]]\nkind = "troll"\nposition = [0.0, 0.0]\nai = { notice_dist = 1.0 }\n')
    world = parse_level(level, "x.toml").build()
    troll = world.objects_of("troll")[0]
    # 300 m/s moves 5 m per step: far more than the troll's 1.5 m diameter
    world.join(Bullet(glm.vec3(-10.0, 0.0, troll.hit_center().z), glm.vec3(300.0, 0, 0),
                      gravity=0.0))
    for _ in range(5):
        world.step(InputState())
    assert troll.health == troll.p.health - 1.0


def test_a_stone_that_reaches_two_trolls_in_one_step_hits_the_nearer():
    # the far troll comes first in the file (and in the world's order)
    level = ('[level]\ngame = "troll"\n[[objects]]\nkind = "avatar"\nposition = [-50.0, 0.0]\n'
             '[[objects]]\nkind = "troll"\nname = "far"\nposition = [1.6, 0.0]\n'
             'ai = { notice_dist = 1.0 }\n'
             '[[objects]]\nkind = "troll"\nname = "near"\nposition = [0.9, 0.0]\n'
             'ai = { notice_dist = 1.0 }\n')
    world = parse_level(level, "x.toml").build()
    far, near = world.find("far"), world.find("near")
    # 200 m/s: 3.3 m per step, into both bounding spheres within the first step
    world.join(Bullet(glm.vec3(-1.0, 0.0, near.hit_center().z), glm.vec3(200.0, 0, 0),
                      gravity=0.0))
    for _ in range(3):
        world.step(InputState())
    assert (near.health, far.health) == (near.p.health - 1.0, far.p.health)
    assert world.event_counts["hit"] == 1


def test_a_troll_walking_over_a_hill_stays_on_the_surface():
    text = """
[level]
game = "troll"
[[objects]]
kind = "terrain"
size = 80.0
cells = 40
amplitude = 0.0
hills = [{ x = 0.0, y = 0.0, height = 6.0, radius = 5.0 }]
[[objects]]
kind = "avatar"
position = [15.0, 0.5]
yaw_deg = 0.0
[[objects]]
kind = "troll"
position = [-15.0, 0.0]
yaw_deg = 0.0
ai = { notice_dist = 40.0, forget_dist = 60.0 }
"""
    world = parse_level(text, "hill.toml").build()
    troll, terrain = world.objects_of("troll")[0], world.objects_of("terrain")[0]
    heights, xs = [], []
    for _ in range(60 * 12):
        world.step(InputState())
        gap = troll.position.z - (terrain.height(troll.position.x, troll.position.y) + 0.9)
        assert abs(gap) < 1e-4
        heights.append(troll.position.z)
        xs.append(troll.position.x)
        if troll.position.x > 10.0:
            break
    assert troll.state_name in ("chase", "attack")
    assert min(xs) < -10.0 and max(xs) > 5.0  # it crossed the top at x = 0
    assert max(heights) > 0.9 + 5.5  # and went up near the 6 m peak on the way


@pytest.mark.parametrize("wavelength, octaves", [(5e-324, 8), (4.0, 1), (50.0, 5)])
def test_a_noise_lattice_too_fine_for_memory_is_a_user_error(wavelength, octaves):
    # the value-noise lattice has (size / finest wavelength)^2 points: 0.5 m over a
    # 10 km terrain asked for 48 GB; these cases are small enough to run unfixed
    text = ('[level]\ngame = "troll"\n[[objects]]\nkind = "avatar"\n[[objects]]\nkind = "troll"\n'
            f'[[objects]]\nkind = "terrain"\nsize = 10000.0\ncells = 512\n'
            f'wavelength = {wavelength!r}\noctaves = {octaves}\n')
    with pytest.raises(UserError, match=r"objects\[2\].*wavelength"):
        parse_level(text, "fine.toml").build()
    coarse = text.replace(f"wavelength = {wavelength!r}", "wavelength = 5000.0")
    assert parse_level(coarse, "coarse.toml").build().objects_of("terrain")  # the same, coarser


def test_a_height_map_whose_data_inflates_far_past_its_image_is_read_in_bounded_memory(tmp_path):
    import tracemalloc

    # a 2x2 image whose IDAT inflates to 64 MB of trailing zeros: a small file, a big inflate
    z = zlib.compressobj(9)
    body = z.compress(bytes([0, 10, 20, 0, 30, 40]))
    body += b"".join(z.compress(bytes(1 << 20)) for _ in range(64)) + z.flush()

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data))

    path = tmp_path / "bomb.png"
    ihdr = chunk(b"IHDR", struct.pack(">IIBBBBB", 2, 2, 8, 0, 0, 0, 0))
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + ihdr + chunk(b"IDAT", body) + chunk(b"IEND", b""))
    tracemalloc.start()
    try:
        img = read_gray_png(path)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    np.testing.assert_allclose(img * 255.0, [[10, 20], [30, 40]])
    assert peak < 8 * 1024 * 1024  # bytes; the image needs 6
