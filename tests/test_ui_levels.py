"""Levels in the play window: a chain of levels carrying its score to the ending, and
F5 reloading a changed level file or texture; offscreen, fake clock."""

from __future__ import annotations

import json
import os
import shutil

import pygame

from tests.render_util import close_player, frames, key, open_player
from tests.ui_util import SPACE


def win(world) -> None:
    """End a space level won, by its own rules: every enemy ship gone."""
    for ship in world.objects_of("ship"):
        ship.kill()


def test_the_score_carries_through_a_chain_and_the_last_level_ends_the_game(tmp_path):
    from game.core.draw import RecordingRenderer

    for name in ("level2.toml", "level3.toml"):
        shutil.copy(SPACE / name, tmp_path / name)
    p = open_player(SPACE / "level1.toml", tmp_path, "level1.toml")
    try:
        p.world.objects_of("avatar")[0].score = 300
        win(p.world)
        frames(p, 100)
        assert p.menu.title == "You won"
        assert p.progress.best(tmp_path / "level1.toml")["best_score"] == 300
        assert json.loads((tmp_path / "progress.json").read_text())  # saved at once
        p.menu.command("enter")  # Next level
        assert p.level.path.name == "level2.toml" and p.carried == 300
        rec = RecordingRenderer()
        frames(p, 1)
        rec.hud_info = dict(p.renderer.hud_info)  # what the play loop handed the HUD
        from game.core.registry import games

        games()["space"].hud(p.world, rec)
        assert any(c[1][2] == "SCORE 300" for c in rec.calls if c[0] == "hud_text")
        p.world.objects_of("avatar")[0].score = 50
        win(p.world)
        frames(p, 100)
        p.menu.command("enter")
        assert p.level.path.name == "level3.toml" and p.carried == 350
        win(p.world)
        frames(p, 100)
        assert p.menu.title == "The end"
        lines = p.menu.text_lines()
        assert "Total score 350" in lines and len([x for x in lines if ": " in x]) == 3
        p.menu.command("down")
        p.menu.command("enter")  # play again: the chain from its start, score from 0
        assert p.level.path.name == "level1.toml" and p.carried == 0 and p.menu is None
        win(p.world)
        frames(p, 100)
        p.menu.command("down")
        p.menu.command("down")
        p.menu.command("enter")  # quit to title
        assert p.menu.title == "RETRO3D" and p.carried == 0
    finally:
        close_player(p)


def test_f5_reloads_only_when_a_file_changed_unless_dev(tmp_path):
    p = open_player(SPACE / "level1.toml", tmp_path)
    try:
        frames(p, 3)
        world = p.world
        frames(p, 1, [key(pygame.KEYDOWN, "f5")])
        assert p.world is world and "nothing changed" in p.message  # no silent restart
        level = tmp_path / "level.toml"
        level.write_text(level.read_text().replace("radius = 12.0", "radius = 9.0"))
        os.utime(level, ns=(1, 1))  # a different mtime even on a coarse clock
        frames(p, 1, [key(pygame.KEYDOWN, "f5")])
        assert p.world is not world and p.world.find("sun").radius == 9.0
        p.dev = True
        world = p.world
        frames(p, 1, [key(pygame.KEYDOWN, "f5")])
        assert p.world is not world  # --dev: always
    finally:
        close_player(p)


def test_f5_reads_a_changed_texture_again(tmp_path):
    """Only a texture changed (not the level file): F5 reloads and the new image shows."""
    import numpy as np

    folder = tmp_path / "textures"
    folder.mkdir()

    def paint(rgb):
        surf = pygame.Surface((8, 8))
        surf.fill(rgb)
        pygame.image.save(surf, str(folder / "sun.png"))

    paint((255, 0, 0))
    src = tmp_path / "src.toml"
    text = (SPACE / "level1.toml").read_text()
    assert 'texture = "sun"' in text
    src.write_text(text.replace('texture = "sun"', 'texture = "textures/sun.png"'))
    p = open_player(src, tmp_path, size=(160, 90))
    try:
        p.ctx.swap = lambda: None  # read what was drawn
        frames(p, 1)

        def sun_colour():
            img = p.renderer.read_pixels().astype(float)
            x, y, on = p.renderer.project(p.world.find("sun").position)
            assert on
            return img[int(y) - 2:int(y) + 3, int(x) - 2:int(x) + 3].reshape(-1, 3).mean(axis=0)

        red = sun_colour()
        assert red[0] > 2 * red[2]
        paint((0, 0, 255))
        os.utime(folder / "sun.png", ns=(5, 5))
        frames(p, 1, [key(pygame.KEYDOWN, "f5")])
        assert "reloaded" in p.message
        frames(p, 1)
        blue = sun_colour()
        assert blue[2] > 2 * blue[0]
        assert np.abs(blue - red).max() > 50
    finally:
        close_player(p)
