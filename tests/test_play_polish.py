"""The smaller things of issue 22: the replay's lines clear of the FPS line, the title
that shows FPS with F3 and does not redraw a still picture, messages over the replay."""

from __future__ import annotations

import pygame

from game.api.tools import HeadlessPlay, RecordingRenderer


def text_rows(p, draw_fps: bool) -> list[tuple[float, float, str]]:
    """(top, bottom, text) of every overlay line, and the renderer's FPS line."""
    rec = RecordingRenderer()
    rec.size = tuple(p.renderer.size)
    p.overlay(rec)
    rows = [(y, y + size, text) for (_, y, text, _, size) in
            (c[1] for c in rec.calls if c[0] == "hud_text")]
    if draw_fps:
        h = p.renderer.size[1]
        rows.append((h - 24, h - 24 + 16, "FPS"))  # where GLRenderer.frame_of puts it
    return sorted(rows)


def test_the_replay_lines_clear_the_fps_line_and_messages(tmp_path):
    run = tmp_path / "run.jsonl"
    with HeadlessPlay("space/level1", record=run, user_dir=tmp_path) as play:
        play.press("up").frames(30)
    with HeadlessPlay(replay=run, user_dir=tmp_path, size=(480, 270)) as play:
        play.frames(2)
        for fps in (False, True):
            play.player.renderer.show_fps = fps
            play.player.say("a message line")
            rows = text_rows(play.player, fps)
            assert len(rows) == 3 + fps  # replay state, keys, message (and FPS)
            for (_, bottom_a, a), (top_b, _, b) in zip(rows, rows[1:], strict=False):
                assert bottom_a <= top_b, (fps, a, b)


def test_f3_shows_fps_on_the_title_too(tmp_path, monkeypatch):
    with HeadlessPlay(None, user_dir=tmp_path, size=(320, 200)) as title:
        title.frames(2)
        drawn = []
        real = title.player.renderer.hud_text
        monkeypatch.setattr(title.player.renderer, "hud_text",
                            lambda x, y, text, *a, **k: (drawn.append(text),
                                                         real(x, y, text, *a, **k)))
        title.tap("f3").frames(1)
        assert title.player.store.settings.show_fps
        assert any(t.startswith("FPS") for t in drawn)


def test_a_still_title_is_not_drawn_again_until_something_changes(tmp_path, monkeypatch):
    with HeadlessPlay(None, user_dir=tmp_path, size=(320, 200)) as title:
        title.frames(3)
        swaps = []
        monkeypatch.setattr(title.player.ctx, "swap", lambda: swaps.append(1))
        title.frames(20)  # a third of a second, nothing pressed
        assert len(swaps) == 0
        title.tap("down")
        assert len(swaps) == 1  # the selection moved: drawn at once
        title.frames(40)  # more than STILL_REDRAW: drawn once again, no more
        assert len(swaps) == 2
        assert title.player.pace is not None and title.player.still()


def test_a_level_with_no_menu_is_never_still(tmp_path):
    with HeadlessPlay("space/level1", user_dir=tmp_path) as play:
        play.frames(2)
        assert not play.player.still()
        play.tap("escape")
        assert play.player.still() and play.menu.title == "Paused"
        pygame.event.clear()
