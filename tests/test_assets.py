"""One asset resolver: what validates is what loads, for every asset kind beside a level."""

from __future__ import annotations

import dataclasses
import os
import shutil
from pathlib import Path

import numpy as np
import pytest
from pyglm import glm

from game.assetgen.textures import write_png
from game.core.assets import Assets
from game.core.draw import RenderSettings, View
from game.core.errors import UserError
from game.core.level import check_file, load_level
from game.core.paths import ASSETS_DIR
from game.core.registry import registered
from tests import plugin_games
from tests.render_util import offscreen_renderer

SIZE = (96, 72)  # pixels


@pytest.fixture(scope="module")
def r():
    yield from offscreen_renderer(SIZE)


def solid(path: Path, rgb) -> Path:
    return write_png(path, np.tile(np.array([*rgb, 255], np.uint8), (8, 8, 1)))


def level(folder: Path, text: str, name="level.toml") -> Path:
    path = folder / name
    path.write_text(text)
    return path


def centre_colour(r, world, eye=(0, -12, 0), up=(0, 0, 1)) -> np.ndarray:
    world.viewer = View(glm.vec3(eye), glm.vec3(0.0), glm.vec3(up), fov_deg=40)
    world.settings = RenderSettings(ambient=(1.0, 1.0, 1.0))
    r.draw_frame(world, 1.0 - 1e-9, hud=False)
    px = r.read_pixels()
    h, w = px.shape[:2]
    return px[h // 2 - 2: h // 2 + 2, w // 2 - 2: w // 2 + 2].reshape(-1, 3).mean(axis=0)


# -- the rules -----------------------------------------------------------------------
def test_the_level_folder_comes_first_then_the_game_then_the_shared_assets(tmp_path):
    lvl, game = tmp_path / "lvl", tmp_path / "game"
    solid(game / "textures" / "rock.png", (0, 255, 0))
    solid(game / "textures" / "moss.png", (0, 255, 0))
    solid(lvl / "moss.png", (255, 0, 0))
    assets = Assets(lvl, game)
    assert assets.find("moss", "textures") == lvl / "moss.png"
    assert assets.find("rock", "textures") == game / "textures" / "rock.png"
    assert assets.find("sun", "textures") == ASSETS_DIR / "textures" / "sun.png"
    assert assets.find("moss.png", "textures") == lvl / "moss.png"
    assert assets.find("rock.png", "textures") == game / "textures" / "rock.png"
    assert assets.find("sun", "meshes") is None  # a category looks only for its own files
    assert assets.missing("nope", "textures") == (
        "no texture is named 'nope' (looked for nope.png in the level folder, the game's "
        "assets or assets/)")
    assert assets.missing("nope.md2", "models") == (
        "MD2 model 'nope.md2' not found in the level folder, the game's assets or assets/")
    with pytest.raises(UserError, match="no sound is named 'nope'"):
        assets.path("nope", "sounds")


def test_a_link_leading_outside_the_folders_resolves_to_nothing(tmp_path):
    lvl = tmp_path / "lvl"
    outside = solid(tmp_path / "secret.png", (9, 9, 9))
    lvl.mkdir()
    os.symlink(outside, lvl / "mine.png")
    assert Assets(lvl).find("mine", "textures") is None
    path = level(lvl, '[level]\ngame = "space"\n[[objects]]\nkind = "planet"\n'
                      'texture = "mine"\n')
    _, issues = check_file(path)
    assert "'mine' is a link that leads outside assets/ and the level folder" in str(issues[0])


# -- each asset kind beside a level: validates, and the same file loads ------------------
def test_a_texture_beside_a_level_validates_and_is_the_one_drawn(tmp_path, r):
    solid(tmp_path / "mine.png", (250, 30, 30))
    for ref in ("mine", "mine.png"):
        path = level(tmp_path, '[level]\ngame = "space"\n[[objects]]\nkind = "planet"\n'
                               f'radius = 3.0\nemissive = true\ntexture = "{ref}"\n')
        world = load_level(path).build()
        colour = centre_colour(r, world)
        assert colour[0] > 150 and colour[1] < 80 and colour[2] < 80, (ref, colour)


def test_a_mesh_beside_a_level_validates_and_is_the_one_drawn(tmp_path, r):
    shutil.copy(ASSETS_DIR / "meshes" / "enemy.obj", tmp_path / "mine.obj")
    solid(tmp_path / "mine.png", (30, 30, 250))  # a texture named like the mesh skins it
    for ref in ("mine", "mine.obj"):
        path = level(tmp_path, '[level]\ngame = "space"\n[[objects]]\nkind = "ship"\n'
                               f'radius = 4.0\nmesh = "{ref}"\n')
        world = load_level(path).build()
        colour = centre_colour(r, world, eye=(0, 0, 12), up=(0, 1, 0))  # from above
        assert colour[2] > 120 and colour[0] < 80, (ref, colour)
    (tmp_path / "mine.obj").unlink()
    _, issues = check_file(path)
    assert "objects[0].mesh: mesh 'mine.obj' not found in the level folder or assets/" \
        in str(issues[0])


def test_an_md2_model_beside_a_level_validates_and_loads(tmp_path):
    from game.md2.cache import _MODELS

    shutil.copy(ASSETS_DIR / "models" / "troll.md2", tmp_path / "mine.md2")
    for ref in ("mine.md2", "mine"):
        path = level(tmp_path, '[level]\ngame = "troll"\n[[objects]]\nkind = "avatar"\n'
                               f'[[objects]]\nkind = "troll"\nmodel = "{ref}"\n')
        assert check_file(path)[1] == []
        troll = load_level(path).build().objects_of("troll")[0]
        assert troll.model.name == str(tmp_path / "mine.md2")
    assert any(key[0] == (tmp_path / "mine.md2").resolve() for key in _MODELS)
    path = level(tmp_path, '[level]\ngame = "troll"\n[[objects]]\nkind = "avatar"\n'
                           '[[objects]]\nkind = "troll"\nmodel = "yours.md2"\n')
    _, issues = check_file(path)
    assert "objects[1].model: MD2 model 'yours.md2' not found in the level folder or " \
           "assets/ (line 7)" in str(issues[0])


def test_a_sound_beside_a_level_is_the_one_play_finds(tmp_path):
    shutil.copy(ASSETS_DIR / "sounds" / "hit.wav", tmp_path / "shot.wav")
    path = level(tmp_path, '[level]\ngame = "space"\n[[objects]]\nkind = "avatar"\n')
    world = load_level(path).build()
    assert world.assets.find("shot", "sounds") == tmp_path / "shot.wav"
    assert world.assets.find("explosion", "sounds") == ASSETS_DIR / "sounds" / "explosion.wav"


def test_a_height_map_beside_a_level_validates_and_shapes_the_terrain(tmp_path):
    img = np.zeros((5, 5, 4), np.uint8)
    img[..., 3] = 255
    img[2, 2, :3] = 255  # one bright sample in the middle: a peak
    write_png(tmp_path / "peak.png", img)
    path = level(tmp_path, '[level]\ngame = "troll"\n[[objects]]\nkind = "terrain"\n'
                           'heightmap = "peak"\npng_height = 10.0\n[[objects]]\nkind = "avatar"\n'
                           '[[objects]]\nkind = "troll"\n')
    terrain = load_level(path).build().objects_of("terrain")[0]
    assert terrain.heights.max() - terrain.heights.min() == pytest.approx(10.0, abs=0.1)


def test_a_game_ships_its_own_assets_and_the_level_folder_still_wins(tmp_path):
    game_assets = tmp_path / "rocks-assets"
    solid(game_assets / "textures" / "granite.png", (0, 200, 0))
    spec = dataclasses.replace(plugin_games.SPEC, assets=game_assets)
    lvl = tmp_path / "lvl"
    lvl.mkdir()
    path = level(lvl, '[level]\ngame = "rocks"\n[[objects]]\nkind = "rock"\nskin = "granite"\n')
    with registered(spec):
        world = load_level(path).build()
        assert world.assets.find("granite", "textures") == game_assets / "textures" / "granite.png"
        solid(lvl / "granite.png", (200, 0, 0))
        assert load_level(path).build().assets.find("granite", "textures") == lvl / "granite.png"
        path.write_text(path.read_text().replace("granite", "basalt"))
        _, issues = check_file(path)
        assert "no texture is named 'basalt' (looked for basalt.png in the level folder, " \
               "the game's assets or assets/)" in str(issues[0])
