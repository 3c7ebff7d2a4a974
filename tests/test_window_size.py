"""The window size is the drawing size (issue 22): after a fullscreen switch or a resize
the renderer follows the window as the display server has it, which SDL's idea of it
may not be (no window manager)."""

from __future__ import annotations

import pygame

from tests.render_util import close_player, frames, key, open_player
from tests.ui_util import SPACE


def test_the_drawing_follows_the_real_window_not_sdls_idea_of_it(tmp_path, monkeypatch):
    p = open_player(SPACE / "level1.toml", tmp_path, size=(320, 180))
    try:
        real = {"size": (320, 180)}
        monkeypatch.setattr(p.ctx, "drawable_size", lambda: real["size"])
        placed = []
        monkeypatch.setattr(p.ctx, "place_window", lambda: placed.append(real["size"]))
        monkeypatch.setattr(pygame.display, "toggle_fullscreen", lambda: None)
        # SDL says 640x400 (the fullscreen mode) while the window stays 320x180
        monkeypatch.setattr(pygame.display, "get_window_size", lambda: (640, 400))
        frames(p, 1, [key(pygame.KEYDOWN, "f11")])
        assert p.is_fullscreen() and placed  # the window is asked to follow SDL
        assert tuple(p.renderer.size) == (320, 180)  # and the drawing follows the window
        real["size"] = (640, 400)  # the window took the size it was given
        frames(p, 1, [pygame.event.Event(pygame.WINDOWSIZECHANGED, x=640, y=400)])
        assert tuple(p.renderer.size) == (640, 400)
        real["size"] = (500, 300)  # a resize the event gets wrong
        frames(p, 1, [pygame.event.Event(pygame.VIDEORESIZE, size=(510, 310), w=510, h=310)])
        assert tuple(p.renderer.size) == (500, 300)
        monkeypatch.setattr(p.ctx, "drawable_size", lambda: None)  # nothing to ask: SDL's
        frames(p, 1, [pygame.event.Event(pygame.VIDEORESIZE, size=(400, 240), w=400, h=240)])
        assert tuple(p.renderer.size) == (400, 240)
    finally:
        close_player(p)


def test_offscreen_has_no_window_to_ask(tmp_path):
    p = open_player(SPACE / "level1.toml", tmp_path)
    try:
        assert p.ctx.drawable_size() is None
        p.ctx.place_window()  # nothing to place, nothing raised
        assert tuple(p.renderer.size) == (96, 64)
    finally:
        close_player(p)
