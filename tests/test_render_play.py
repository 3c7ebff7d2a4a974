"""The play loop on the offscreen context, driven by posted events and a fake clock."""

from __future__ import annotations

import shutil
import wave
from pathlib import Path
from types import SimpleNamespace

import pygame
import pytest

from game.core.draw import RecordingRenderer
from game.core.gameobject import GameObject
from tests.render_util import TICK, close_player, frames, key, open_player

ROOT = Path(__file__).resolve().parents[1]
LEVEL = ROOT / "levels" / "space" / "level1.toml"


@pytest.fixture
def player(tmp_path):
    p = open_player(LEVEL, tmp_path, "level.toml")
    yield p
    close_player(p)


def test_play_steps_by_the_clock_records_inputs_that_replay_identically(player, tmp_path):
    from game.core.inputs import InputScript
    from game.core.statehash import state_hash
    from game.sim import run

    frames(player, 3)
    assert player.world.tick == 3
    frames(player, 4, [key(pygame.KEYDOWN, "up")])
    assert player.world.input.down("up")
    frames(player, 2, [key(pygame.KEYUP, "up")])
    player.fake_time.now += 5 * TICK  # a slow frame runs five steps
    player.frame()
    assert player.world.tick == 14
    live_hash = state_hash(player.world)
    frames(player, 1, [key(pygame.KEYDOWN, "escape")])
    assert player.menu.title == "Paused" and player.running
    frames(player, 30)
    assert player.world.tick == 14  # menus never reach the step
    player.menu.command("up")  # wraps to the last item: Quit game, then Yes
    player.menu.command("enter")
    assert player.menu.title == "Quit retro3d?" and player.running  # quitting asks first
    player.menu.command("down")
    frames(player, 1, [key(pygame.KEYDOWN, "return")])
    assert not player.running
    player.close()
    script = InputScript.load(tmp_path / "rec.jsonl")
    assert script.changes[3][0] == ["up"] and script.changes[7][1] == ["up"]
    replay = run(player.level.build(), 14, script)
    assert state_hash(replay) == live_hash


def test_f3_toggles_fps_and_f12_saves_an_upright_screenshot(player, tmp_path, monkeypatch):
    texts = []
    draw_text = player.renderer.hud_text
    monkeypatch.setattr(player.renderer, "hud_text",
                        lambda x, y, text, *a: texts.append(text) or draw_text(x, y, text, *a))
    frames(player, 1, [key(pygame.KEYDOWN, "f3")])
    assert player.renderer.show_fps
    assert any(t.startswith("FPS") for t in texts)
    frames(player, 1, [key(pygame.KEYDOWN, "f3"), key(pygame.KEYDOWN, "f12")])
    assert not player.renderer.show_fps
    shots = list((tmp_path / "shots").glob("*.png"))
    assert len(shots) == 1 and shots[0].name.startswith("level-")
    assert pygame.image.load(str(shots[0])).get_size() == (96, 64)
    assert not player.world.input.down("f12")  # engine keys do not reach the game


def test_f5_reload_keeps_the_level_on_error_and_takes_the_fixed_file(player, tmp_path):
    frames(player, 2)
    old = player.world
    level = tmp_path / "level.toml"
    text = level.read_text()
    level.write_text(text.replace('kind = "planet"', 'kind = "plnet"', 1))
    frames(player, 1, [key(pygame.KEYDOWN, "f5")])
    assert player.world is old and player.world.tick == 3
    assert "level.toml: objects[0].kind" in player.message
    rec = RecordingRenderer()
    player.overlay(rec)
    assert any(c[0] == "hud_text" and "objects[0].kind" in c[1][2] for c in rec.calls)
    level.write_text(text.replace("radius = 12.0", "radius = 9.0"))
    frames(player, 1, [key(pygame.KEYDOWN, "f5")])
    assert player.world is not old and player.world.find("sun").radius == 9.0


def end_level(player, outcome):
    """Force ``outcome`` and let the end play on until the result menu opens."""
    from game.ui.player import END_SECONDS

    player.world.rules = lambda world: outcome
    frames(player, 1)
    assert player.ended_at is not None and player.menu is None  # the end plays on a moment
    frames(player, int(END_SECONDS * 60) + 2)
    return player.menu


def test_r_restarts_only_after_the_end_and_the_result_screen_says_so(player):
    frames(player, 2, [key(pygame.KEYDOWN, "r")])
    assert player.world.tick == 2  # running: R is just a key for the game
    menu = end_level(player, "lost")
    tick = player.world.tick
    frames(player, 5)
    assert player.world.tick == tick  # the result menu pauses the world
    assert menu.title == "Game over"
    assert [i.text() for i in menu.items] == ["Retry", "Quit to title"]
    assert any(line.startswith("Score 0") for line in menu.text_lines())
    rec = RecordingRenderer()
    rec.size = (96, 64)
    player.overlay(rec)
    assert "Game over" in [c[1][2] for c in rec.calls if c[0] == "hud_text"]
    frames(player, 1, [key(pygame.KEYDOWN, "r")])
    assert player.world.outcome == "running" and player.world.tick == 0  # a fresh world
    assert player.menu is None

def test_gamepad_axes_and_buttons_become_named_inputs(player):
    pg = pygame
    player.handle(SimpleNamespace(type=pg.JOYAXISMOTION, instance_id=99, axis=1, value=-0.8))
    player.handle(SimpleNamespace(type=pg.JOYAXISMOTION, instance_id=99, axis=0, value=0.05))
    player.handle(SimpleNamespace(type=pg.JOYBUTTONDOWN, instance_id=99, button=2))
    frames(player, 1)
    state = player.world.input
    assert state.axis("move_y") == pytest.approx(0.8)  # stick up is positive
    assert state.axis("move_x") == 0.0  # inside the dead zone
    assert state.down("pad 2")


class Boom(GameObject):
    kind = "boom"

    def control(self, dt):
        self.world.emit("boom")


def test_events_named_in_the_game_sounds_play_and_missing_files_are_silent(
    player, tmp_path, monkeypatch
):
    import game.ui.player as play
    from game.ui.audio import Audio
    from game.ui.settings import Settings

    monkeypatch.setattr(play, "world_sounds", lambda world: {"boom": "bang"})
    played = []
    monkeypatch.setattr(player.audio, "play", played.append)
    player.world.join(Boom())
    frames(player, 2)
    assert played == ["bang", "bang"]

    from game.core.assets import Assets

    with wave.open(str(tmp_path / "bang.wav"), "wb") as w:  # beside the level
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(22050)
        w.writeframes(b"\x00\x10" * 2205)
    sounds = Audio(Assets(tmp_path), Settings())
    assert sounds.assets.find("bang", "sounds") == tmp_path / "bang.wav"
    assert sounds.play("bang") is sounds.ok
    assert sounds.play("nothing") is False
    assert sounds.play("shot") is sounds.ok  # the shared assets/sounds/shot.wav
    sounds.set_volumes(Settings(mute=True))
    assert sounds.play("bang") is False  # muted: nothing plays


def test_no_arguments_runs_play_on_the_title_screen(monkeypatch):
    import game.commands.play as play
    from game.cli import main

    seen = []
    monkeypatch.setattr(play, "run", lambda args: seen.append(args) or 0)
    assert main([]) == 0
    assert seen[0].level is None and seen[0].record is None  # None: the title screen


def test_a_window_resize_resets_the_viewport_and_keeps_the_picture_aspect(player):
    player.handle(SimpleNamespace(type=pygame.VIDEORESIZE, size=(80, 40), w=80, h=40))
    frames(player, 1)
    proj = player.renderer.proj
    assert player.renderer.size == (80, 40)
    assert proj[1][1] / proj[0][0] == pytest.approx(80 / 40)


def test_n_after_a_win_opens_the_next_level_and_a_missing_one_is_only_a_message(player):
    frames(player, 1, [key(pygame.KEYDOWN, "n")])
    assert player.level.path.name == "level.toml"  # running: N is just a key
    menu = end_level(player, "won")
    assert menu.title == "You won" and menu.items[0].text() == "Next level"
    frames(player, 1, [key(pygame.KEYDOWN, "n")])
    assert player.level.path.name == "level.toml"  # level2.toml is not in tmp_path
    assert "level2.toml" in player.message
    shutil.copy(LEVEL.parent / "level2.toml", player.level.path.parent / "level2.toml")
    frames(player, 1, [key(pygame.KEYDOWN, "return")])  # Enter on "Next level"
    assert player.level.path.name == "level2.toml"
    assert player.world.outcome == "running" and player.world.tick == 0
    assert pygame.display.get_caption()[0] == "retro3d - Crossfire"  # the title follows


def test_play_is_the_default_for_options_and_level_files_but_not_for_typos(monkeypatch, capsys):
    import game.commands.play as play
    from game.cli import main

    seen = []
    monkeypatch.setattr(play, "run", lambda args: seen.append(args) or 0)
    troll = ROOT / "levels" / "troll" / "level1.toml"
    assert main(["--record", "r.jsonl"]) == 0
    assert seen[-1].level is None and seen[-1].record == "r.jsonl"
    assert main([str(troll), "--seed", "3"]) == 0
    assert Path(seen[-1].level) == troll and seen[-1].seed == 3
    assert main(["simulte", "x.toml"]) == 2
    assert capsys.readouterr().err == ("error: unknown command 'simulte' (did you mean "
                                       "'simulate'?); try: python -m game --help\n")
    assert len(seen) == 2

