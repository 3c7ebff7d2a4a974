"""The play window's options, applied live and saved on leaving: volumes and music,
FPS, fullscreen (F11, Alt+Enter), and keys and pad buttons rebound by pressing them;
driven by posted events and a fake clock (offscreen)."""

from __future__ import annotations

import pygame
import pytest

from tests.render_util import close_player, frames, key, open_player
from tests.ui_util import SPACE, TROLL1, ev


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


def test_a_pad_button_is_rebound_by_pressing_it(title):
    from game.ui import screens

    title.push(screens.controls(title, "space"))
    title.menu.selected = [i.text().startswith("Fire") for i in title.menu.items].index(True)
    frames(title, 1, [key(pygame.KEYDOWN, "return")])
    frames(title, 1, [ev(pygame.JOYBUTTONDOWN, instance_id=0, button=3)])
    assert title.store.settings.keys["space"]["fire"] == ["pad 3", "space", "mouse 1"]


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
