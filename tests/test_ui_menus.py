"""The play window's title and menus: each game's levels with their best results, the
mouse, the gamepad and the quit dialog, driven by posted events and a fake clock
(offscreen)."""

from __future__ import annotations

import pygame

from tests.render_util import frames, key
from tests.ui_util import SPACE, ev, texts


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


def test_quitting_from_the_title_and_closing_the_window_ask_first(title):
    frames(title, 1, [ev(pygame.QUIT)])
    assert title.running and title.menu.title == "Quit retro3d?"
    assert texts(title.menu) == ["No", "Yes"]
    frames(title, 1, [key(pygame.KEYDOWN, "return")])  # No is the default
    assert title.running and title.menu.title == "RETRO3D"
    frames(title, 1, [key(pygame.KEYDOWN, "escape")])
    frames(title, 1, [key(pygame.KEYDOWN, "down"), key(pygame.KEYDOWN, "return")])
    assert not title.running
