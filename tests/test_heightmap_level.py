"""A shipped troll level stands on a height map that the project's asset code makes."""

from pathlib import Path

import numpy as np
import pytest

from game.assetgen import heightmaps
from game.assetgen.textures import png_bytes
from game.core.assets import Assets
from game.core.errors import UserError
from game.core.heightmap import read_gray_png
from game.core.level import load_level, parse_level

ROOT = Path(__file__).resolve().parents[1]
LEVEL3 = ROOT / "levels" / "troll" / "level3.toml"
PNG = ROOT / "assets" / "heightmaps" / "highlands.png"


def test_the_generator_writes_the_committed_grey_png_and_the_reader_reads_it_back(tmp_path):
    made = heightmaps.generate(tmp_path)
    assert [p.name for p in made] == ["highlands.png"]
    assert made[0].read_bytes() == PNG.read_bytes()  # deterministic, and committed as made
    img = heightmaps.highlands()
    assert img.shape == (heightmaps.SIZE, heightmaps.SIZE) and img.dtype == np.uint8
    assert read_gray_png(PNG) == pytest.approx(img / 255.0)
    assert png_bytes(img)[25] == 0  # colour type 0: grey
    # the basin is low, the ridge round it high, the pass to the north-east lower
    c = heightmaps.SIZE // 2
    ridge_w = img[c, int(c * (1 - 0.72))]
    ne = int(c * 0.72 / 2**0.5)
    assert img[c, c] < 90 < ridge_w and img[c - ne, c + ne] < ridge_w - 40


def test_level3_is_the_height_map_scaled_to_its_size_and_height():
    world = load_level(LEVEL3).build()
    terrain = world.objects_of("terrain")[0]
    img = read_gray_png(PNG)
    assert terrain.heights.shape == img.shape
    x0, y0, x1, y1 = terrain.bounds
    assert (x1 - x0, y1 - y0) == pytest.approx((300.0, 300.0))
    # image row 0 is the north edge: the last row of the height field
    want = -6.0 + 40.0 * img[::-1]
    assert terrain.heights == pytest.approx(want.astype(np.float32), abs=1e-4)
    assert terrain.height(x0, y1) == pytest.approx(-6.0 + 40.0 * img[0, 0], abs=1e-4)
    avatar = world.objects_of("avatar")[0]
    assert avatar.position.z == pytest.approx(
        terrain.height(avatar.position.x, avatar.position.y) + avatar.p.leg_length)


def test_heightmaps_are_found_in_the_level_folder_then_in_assets(tmp_path):
    def heightmap_file(ref, level_dir):
        return Assets(level_dir).path(ref, "heightmaps")

    assert heightmap_file("heightmaps/highlands.png", tmp_path) == PNG
    assert heightmap_file("highlands", tmp_path) == PNG  # a bare name: assets/heightmaps/
    own = tmp_path / "heightmaps" / "highlands.png"
    own.parent.mkdir()
    own.write_bytes(png_bytes(np.zeros((4, 4), np.uint8)))
    assert heightmap_file("heightmaps/highlands.png", tmp_path) == own  # the level's first
    text = LEVEL3.read_text().replace('heightmap = "heightmaps/highlands.png"',
                                      'heightmap = "highlands"')
    level = parse_level(text, tmp_path / "l.toml")
    flat = level.build().objects_of("terrain")[0]
    assert flat.heights.shape == (4, 4)  # the level folder's own map won
    with pytest.raises(UserError, match="nowhere.png"):
        heightmap_file("nowhere.png", tmp_path)
