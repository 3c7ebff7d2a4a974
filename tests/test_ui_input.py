"""What reaches the game from the play window: held keys, mouse look and mouse steering
(recorded, replayed alike), and game time that waits through READY, in menus and while
the window is unfocused; driven by posted events and a fake clock (offscreen)."""

from __future__ import annotations

import pygame
import pytest

from tests.render_util import close_player, frames, key, open_player
from tests.ui_util import SPACE, TROLL1, ev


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
