"""The play window's screens, driven by posted events and a fake clock (offscreen)."""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import pygame
import pytest

from tests.render_util import FakeTime, close_player, frames, key, open_player

ROOT = Path(__file__).resolve().parents[1]
SPACE = ROOT / "levels" / "space"
TROLL1 = ROOT / "levels" / "troll" / "level1.toml"


def open_title(tmp_path, **kw):
    from game.ui.player import Player
    from game.ui.progress import Progress
    from game.ui.settings import Store

    clock = FakeTime()
    p = Player(None, size=(320, 240), time_source=clock, max_fps=0,
               store=Store.load(tmp_path / "settings.toml"),
               progress=Progress.load(tmp_path / "progress.json"), **kw)
    p.fake_time = clock
    return p


def ev(kind, **data):
    return pygame.event.Event(kind, **data)


@pytest.fixture
def title(tmp_path):
    p = open_title(tmp_path)
    yield p
    close_player(p)


def texts(menu):
    return [i.text() for i in menu.items]


def show_game(p, name: str) -> None:
    """Cycle the title's game line to ``name`` (installed plugins may come first)."""
    from game.core.registry import games

    for _ in range(len(games())):
        if p.title_game == name:
            break
        p.cycle_game(1)
    assert p.title_game == name
    p.menu.selected = 1


def test_the_title_lists_each_games_levels_with_their_best_and_starts_one(title, tmp_path):
    assert title.menu.title == "RETRO3D" and title.level is None
    show_game(title, "space")
    labels = texts(title.menu)
    assert labels[0].startswith("Game:") and "Space shooter" in labels[0]
    assert labels[1] == "First light   not played"  # the campaign's first level first
    frames(title, 1, [key(pygame.KEYDOWN, "up"), key(pygame.KEYDOWN, "right")])
    assert "Troll hunt" in texts(title.menu)[0]
    assert any(t.startswith("The clearing") or "not played" in t for t in texts(title.menu)[1:])
    frames(title, 1, [key(pygame.KEYDOWN, "left")])  # back to space
    title.progress.record(SPACE / "level1.toml", 700, 65.0)
    title.cycle_game(0)  # the title rebuilt: the best shows
    assert texts(title.menu)[1] == "First light   best 700  1:05.0"
    frames(title, 1, [key(pygame.KEYDOWN, "down"), key(pygame.KEYDOWN, "return")])
    assert title.level.path == SPACE / "level1.toml" and title.menu is None


def test_the_ready_moment_holds_the_first_step_then_the_level_runs(tmp_path):
    p = open_player(SPACE / "level1.toml", tmp_path, ready=1.0)
    try:
        frames(p, 50, [key(pygame.KEYDOWN, "up")])
        # the simulation waits while READY shows, on its first step (what READY shows),
        # taken with no key down
        assert p.world.tick == 1 and not p.world.input.down("up")
        frames(p, 20)
        assert 6 <= p.world.tick <= 12 and p.world.input.down("up")
    finally:
        close_player(p)


def test_mouse_hovers_and_clicks_menu_items(title):
    frames(title, 3)  # drawn: the items have rectangles; the menu settled
    menu = title.menu
    x, y, w, h = menu.rects[-2]  # Options
    frames(title, 1, [ev(pygame.MOUSEMOTION, pos=(x + w / 2, y + h / 2), rel=(0, 0),
                         buttons=(0, 0, 0))])
    assert menu.selected == len(menu.items) - 2
    frames(title, 1, [ev(pygame.MOUSEBUTTONDOWN, pos=(x + w / 2, y + h / 2), button=1)])
    assert title.menu.title == "Options"


def test_a_gamepad_drives_the_menus_and_start_pauses(title):
    frames(title, 1, [ev(pygame.JOYHATMOTION, instance_id=0, hat=0, value=(0, -1))])
    assert title.menu.selected == 2  # down from the first level
    frames(title, 1, [ev(pygame.JOYAXISMOTION, instance_id=0, axis=1, value=-0.9),
                      ev(pygame.JOYAXISMOTION, instance_id=0, axis=1, value=-0.95)])
    assert title.menu.selected == 1  # a held stick is one step, not one per event
    title.ready_seconds = 0.0
    frames(title, 1, [ev(pygame.JOYBUTTONDOWN, instance_id=0, button=0)])
    assert title.level is not None and title.menu is None
    frames(title, 3)
    tick = title.world.tick
    frames(title, 1, [ev(pygame.JOYBUTTONDOWN, instance_id=0, button=7)])  # Start
    assert title.menu.title == "Paused"
    frames(title, 10)
    assert title.world.tick == tick
    frames(title, 1, [ev(pygame.JOYBUTTONDOWN, instance_id=0, button=0)])  # Resume
    frames(title, 3)
    assert title.menu is None and title.world.tick == tick + 3  # from the frame after


def test_losing_the_window_focus_pauses_the_level(tmp_path):
    p = open_player(SPACE / "level1.toml", tmp_path)
    try:
        frames(p, 3)
        frames(p, 5, [ev(pygame.WINDOWFOCUSLOST, window=None)])
        assert p.world.tick == 3 and p.menu.title == "Paused"
        frames(p, 1, [ev(pygame.WINDOWFOCUSGAINED, window=None), key(pygame.KEYDOWN, "p")])
        frames(p, 2)
        assert p.menu is None and p.world.tick == 5  # P pauses and P resumes
    finally:
        close_player(p)


def test_keys_held_when_a_menu_opens_are_let_go(tmp_path):
    p = open_player(SPACE / "level1.toml", tmp_path)
    try:
        frames(p, 2, [key(pygame.KEYDOWN, "up")])
        assert p.world.input.down("up")
        frames(p, 1, [key(pygame.KEYDOWN, "escape")])
        frames(p, 1, [key(pygame.KEYUP, "up"), key(pygame.KEYDOWN, "escape")])  # resume
        frames(p, 1)
        assert not p.world.input.down("up")  # released in the menu, not stuck on
    finally:
        close_player(p)


def test_options_change_live_and_are_saved_on_leaving(title, tmp_path):
    frames(title, 1)
    title.menu.selected = len(title.menu.items) - 2
    frames(title, 1, [key(pygame.KEYDOWN, "return")])  # Options
    assert title.menu.title == "Options"
    frames(title, 1, [key(pygame.KEYDOWN, "left")])  # master volume 80% -> 70%
    assert title.store.settings.master_volume == pytest.approx(0.7)
    assert title.audio.effects_volume == pytest.approx(0.7 * 0.8)
    assert not (tmp_path / "settings.toml").exists()  # nothing written before leaving
    frames(title, 1, [key(pygame.KEYDOWN, "f3")])
    assert title.renderer.show_fps and title.store.settings.show_fps
    frames(title, 1, [key(pygame.KEYDOWN, "escape")])  # back: saves
    assert title.menu.title == "RETRO3D"
    text = (tmp_path / "settings.toml").read_text()
    assert "master_volume = 0.7" in text and "show_fps = true" in text


def test_a_key_is_rebound_by_pressing_it_and_the_game_follows(title, tmp_path):
    from game.ui import screens

    title.push(screens.options(title))
    title.push(screens.controls(title, "troll"))
    menu = title.menu
    menu.selected = [i.text().startswith("Throw") for i in menu.items].index(True)
    frames(title, 1, [key(pygame.KEYDOWN, "return")])
    assert title.capturing == ("troll", "throw")
    assert "Press a key" in menu.text_lines()[0]
    frames(title, 1, [key(pygame.KEYDOWN, "t")])
    assert title.capturing is None
    assert title.store.settings.keys["troll"]["throw"] == ["t", "pad 0"]
    frames(title, 1, [key(pygame.KEYDOWN, "escape"), key(pygame.KEYDOWN, "escape")])
    assert "throw = [\"t\", \"pad 0\"]" in (tmp_path / "settings.toml").read_text()
    from game.core.level import load_level

    title.ready_seconds = 0.0
    title.begin(load_level(TROLL1))
    frames(title, 2, [key(pygame.KEYDOWN, "t")])
    assert title.world.input.down("space")  # the avatar sees its own throw key
    assert title.world.event_counts["fired"] == 1
    frames(title, 2, [key(pygame.KEYUP, "t"), key(pygame.KEYDOWN, "space")])
    assert title.world.event_counts["fired"] == 1  # space is no longer bound


def test_mouse_look_turns_the_troll_hunter_and_replays_identically(tmp_path, monkeypatch):
    from game.core.inputs import InputScript, recording_ticks
    from game.core.statehash import state_hash
    from game.sim import run

    grabs = []  # the offscreen driver has no pointer to grab: watch what play asks for
    monkeypatch.setattr(pygame.event, "set_grab", grabs.append)
    monkeypatch.setattr(pygame.mouse, "set_visible", lambda visible: grabs.append(
        ("visible", visible)))
    p = open_player(TROLL1, tmp_path, "level1.toml")
    try:
        avatar = p.world.objects_of("avatar")[0]
        yaw0 = avatar.yaw
        assert grabs[-2:] == [("visible", False), True]  # playing: hidden and grabbed
        frames(p, 1, [ev(pygame.MOUSEMOTION, pos=(0, 0), rel=(40, -20), buttons=(0, 0, 0))])
        frames(p, 3)
        turned = avatar.yaw - yaw0
        rad = 40 * p.store.settings.mouse_rad_per_pixel()
        assert turned == pytest.approx(-rad, abs=1e-3)  # right is clockwise, once
        assert avatar.pitch == pytest.approx(20 * p.store.settings.mouse_rad_per_pixel(),
                                             abs=1e-3)
        p.store.settings.invert_y = True
        frames(p, 1, [ev(pygame.MOUSEMOTION, pos=(0, 0), rel=(0, -20), buttons=(0, 0, 0))])
        frames(p, 2)
        assert avatar.pitch == pytest.approx(0.0, abs=1e-3)  # inverted: up looks down
        frames(p, 1, [key(pygame.KEYDOWN, "escape")])
        assert grabs[-2:] == [("visible", True), False]  # released in the menu
        live = state_hash(p.world)
        ticks = p.world.tick
        p.running = False
        p.close()
        script = InputScript.load(tmp_path / "rec.jsonl")
        assert recording_ticks(script) == ticks
        replay = run(p.level.build(script.seed), ticks, script)
        assert state_hash(replay) == live
    finally:
        close_player(p)


def test_a_replay_with_exit_at_end_prints_what_simulate_prints(tmp_path, monkeypatch):
    """`play --replay FILE --exit-at-end` under the offscreen driver == `simulate --inputs`."""
    from tests.render_util import command_output

    p = open_player(SPACE / "level1.toml", tmp_path, "level1.toml")
    frames(p, 20, [key(pygame.KEYDOWN, "up"), key(pygame.KEYDOWN, "space")])
    frames(p, 25, [key(pygame.KEYUP, "space"), key(pygame.KEYDOWN, "left")])
    ticks = p.world.tick
    p.close()
    rec = tmp_path / "rec.jsonl"
    level = str(tmp_path / "level1.toml")

    printed = command_output(monkeypatch)
    watched = printed("play", level, "--replay", str(rec), "--exit-at-end", "--size", "64x48")
    assert watched == printed("simulate", level, "--inputs", str(rec))  # byte for byte
    assert watched == printed("simulate", level, "--ticks", str(ticks), "--inputs", str(rec))
    summary = json.loads(watched)
    assert summary["ticks"] == ticks and summary["level"] == level
    assert summary["events"].get("fired", 0) >= 2


def test_replay_keys_pause_and_change_speed(tmp_path):
    from game.ui.player import Player
    from game.ui.progress import Progress
    from game.ui.settings import Store

    rec = tmp_path / "r.jsonl"
    rec.write_text('{"format": "retro3d-inputs", "version": 1}\n{"tick": 0, "down": ["up"]}\n'
                   '{"tick": 600}\n')
    clock = FakeTime()
    p = Player(SPACE / "level1.toml", size=(64, 48), time_source=clock, max_fps=0,
               replay=rec, store=Store.load(tmp_path / "s.toml"),
               progress=Progress.load(tmp_path / "p.json"))
    p.fake_time = clock
    try:
        frames(p, 10)
        assert p.world.tick == 10
        frames(p, 10, [key(pygame.KEYDOWN, "space")])
        assert p.world.tick == 10  # paused
        frames(p, 10, [key(pygame.KEYDOWN, "space"), key(pygame.KEYDOWN, "]")])
        assert p.world.tick == 28  # x2, from the frame after the resume
        frames(p, 10, [key(pygame.KEYDOWN, "["), key(pygame.KEYDOWN, "[")])
        assert p.world.tick == 33  # x0.5
        frames(p, 1, [key(pygame.KEYDOWN, "]")] * 4)  # up to x4, the fastest
        frames(p, 200)
        assert p.world.tick == 600 and p.replay.finished  # never past the end
        frames(p, 1, [key(pygame.KEYDOWN, "escape")])
        assert not p.running
    finally:
        close_player(p)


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


def test_quitting_from_the_title_and_closing_the_window_ask_first(title):
    frames(title, 1, [ev(pygame.QUIT)])
    assert title.running and title.menu.title == "Quit retro3d?"
    assert texts(title.menu) == ["No", "Yes"]
    frames(title, 1, [key(pygame.KEYDOWN, "return")])  # No is the default
    assert title.running and title.menu.title == "RETRO3D"
    frames(title, 1, [key(pygame.KEYDOWN, "escape")])
    frames(title, 1, [key(pygame.KEYDOWN, "down"), key(pygame.KEYDOWN, "return")])
    assert not title.running


def test_music_follows_the_game_and_shots_sound_by_who_fired(tmp_path):
    from game.core.world import Event
    from game.space import SOUNDS
    from game.ui.events import sound_for

    assert sound_for(Event(0, "fired", {"by": "ship"}), SOUNDS) == "enemy_shot"
    assert sound_for(Event(0, "fired", {"by": "avatar"}), SOUNDS) == "shot"
    p = open_player(TROLL1, tmp_path, "level1.toml")
    try:
        if p.audio.ok:  # the dummy audio driver still runs the mixer
            assert p.audio.track == "music_troll" and pygame.mixer.music.get_busy()
            assert pygame.mixer.music.get_volume() == pytest.approx(
                p.store.settings.volume("music"), abs=0.01)
            p.set_option("mute", True)
            assert pygame.mixer.music.get_volume() == 0.0
        else:
            assert p.audio.music("music_troll") is False
    finally:
        close_player(p)


def test_f11_and_alt_enter_toggle_fullscreen_and_the_option_follows(tmp_path, monkeypatch):
    p = open_player(SPACE / "level1.toml", tmp_path)
    try:
        toggles = []
        monkeypatch.setattr(pygame.display, "toggle_fullscreen", lambda: toggles.append(1))
        frames(p, 1, [key(pygame.KEYDOWN, "f11")])
        assert p.is_fullscreen() and p.store.settings.fullscreen and len(toggles) == 1
        frames(p, 1, [pygame.event.Event(pygame.KEYDOWN, key=pygame.K_RETURN,
                                         mod=pygame.KMOD_LALT)])
        assert not p.is_fullscreen() and not p.store.settings.fullscreen and len(toggles) == 2
        frames(p, 1, [key(pygame.KEYDOWN, "return")])  # Enter alone is the game's
        assert len(toggles) == 2
        monkeypatch.setattr(pygame.display, "toggle_fullscreen",
                            lambda: (_ for _ in ()).throw(pygame.error("no")))
        frames(p, 1, [key(pygame.KEYDOWN, "f11")])
        assert not p.is_fullscreen() and "fullscreen" in p.message  # one line, no crash
    finally:
        close_player(p)


def test_a_pad_button_is_rebound_by_pressing_it(title):
    from game.ui import screens

    title.push(screens.controls(title, "space"))
    title.menu.selected = [i.text().startswith("Fire") for i in title.menu.items].index(True)
    frames(title, 1, [key(pygame.KEYDOWN, "return")])
    frames(title, 1, [ev(pygame.JOYBUTTONDOWN, instance_id=0, button=3)])
    assert title.store.settings.keys["space"]["fire"] == ["pad 3", "space", "mouse 1"]


def test_the_mouse_steers_the_ship_only_when_the_option_says_so(tmp_path):
    p = open_player(SPACE / "level1.toml", tmp_path)
    try:
        avatar = p.world.objects_of("avatar")[0]
        nose0 = avatar.nose()
        frames(p, 1, [ev(pygame.MOUSEMOTION, pos=(0, 0), rel=(-15, 0), buttons=(0, 0, 0))])
        assert p.world.input.axis("mouse_x") == -1.0  # a full step of turn; the rest waits
        frames(p, 1)
        assert -1.0 < p.world.input.axis("mouse_x") < 0.0  # the remainder, the next step
        frames(p, 1)
        assert p.world.input.axis("mouse_x") == 0.0  # then nothing more
        turned = nose0.x * avatar.nose().y - nose0.y * avatar.nose().x
        assert turned > 0.01  # yawed left (counter-clockwise seen from above)
        p.set_option("mouse_steers", False)
        n = len(p.recorder.lines)
        frames(p, 3, [ev(pygame.MOUSEMOTION, pos=(0, 0), rel=(-60, 0), buttons=(0, 0, 0))])
        assert p.world.input.axis("mouse_x") == 0.0
        assert not any("mouse_x" in line for line in p.recorder.lines[n:])  # nothing recorded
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


def test_closing_the_window_of_a_replay_just_closes_it(tmp_path):
    from game.ui.player import Player
    from game.ui.progress import Progress
    from game.ui.settings import Store

    rec = tmp_path / "r.jsonl"
    rec.write_text('{"format": "retro3d-inputs", "version": 1}\n{"tick": 60}\n')
    clock = FakeTime()
    p = Player(SPACE / "level1.toml", size=(64, 48), time_source=clock, max_fps=0,
               replay=rec, store=Store.load(tmp_path / "s.toml"),
               progress=Progress.load(tmp_path / "p.json"))
    p.fake_time = clock
    try:
        frames(p, 1, [ev(pygame.QUIT)])
        assert not p.running and p.menu is None
    finally:
        close_player(p)


def test_replay_options_refuse_bad_use_in_one_line(tmp_path, capsys):
    from game.cli import main

    assert main(["play", "--exit-at-end"]) == 2
    assert main(["play", "--replay", str(tmp_path / "none.jsonl")]) == 2
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"format": "something else"}\n')
    assert main(["play", "space/level1", "--replay", str(bad)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 3 and all(line.startswith("error: ") for line in err)
    assert "--exit-at-end" in err[0] and "none.jsonl" in err[1] and "format" in err[2]


def test_rebinding_a_key_another_action_has_asks_to_swap_and_refuses_reserved_keys(title):
    from game.ui import screens

    keys = title.store.settings.keys["troll"]
    title.push(screens.options(title))
    title.push(screens.controls(title, "troll"))
    controls = title.menu
    row = [i.text().startswith("Throw") for i in controls.items].index(True)

    def press_for_throw(name):
        controls.selected = row
        frames(title, 1, [key(pygame.KEYDOWN, "return")])
        frames(title, 1, [key(pygame.KEYDOWN, name)])

    press_for_throw("f5")  # the reload key (F3, F11 and F12 act before any capture)
    assert title.menu is controls and "F5" in controls.text_lines()[0]
    assert keys["throw"][0] == "space"  # refused: unchanged
    press_for_throw("w")  # Walk forward's key
    assert title.menu.title == "w is Walk forward's key: swap?" and title.menu.selected == 0
    frames(title, 1, [key(pygame.KEYDOWN, "return")])  # No
    assert title.menu is controls and keys["throw"][0] == "space" and "w" in keys["forward"]
    press_for_throw("w")
    frames(title, 1, [key(pygame.KEYDOWN, "down"), key(pygame.KEYDOWN, "return")])  # Yes
    assert title.menu is controls
    assert keys["throw"] == ["w", "pad 0"] and keys["forward"] == ["space", "up"]
    press_for_throw("p")  # the menu's pause key is asked about too
    assert title.menu.title == "p is Pause's key: swap?"
