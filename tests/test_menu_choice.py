"""Menus act only on what the player chose (issue 22): the real play loop offscreen, its
pygame event queue driven through Esc, Enter with the cursor parked on every item."""

from __future__ import annotations

import pytest

from game.api.tools import HeadlessPlay

SIZE = (480, 320)  # pixels: every menu line at its full size


def park(play: HeadlessPlay, pos) -> None:
    """A motion event that leaves the cursor at ``pos`` (as a hidden, grabbed cursor
    lies wherever play left it)."""
    pg = play.player.pygame
    pg.event.post(pg.event.Event(pg.MOUSEMOTION, pos=pos, rel=(0, 0), buttons=(0, 0, 0)))


def centre(rect) -> tuple[float, float]:
    x, y, w, h = rect
    return (x + w / 2, y + h / 2)


@pytest.fixture
def play(tmp_path):
    with HeadlessPlay("space/level1", size=SIZE, user_dir=tmp_path) as session:
        session.frames(5)
        yield session


def pause_rects(play: HeadlessPlay) -> list:
    play.tap("escape").frames(2)  # drawn once: the items have their rectangles
    menu = play.menu
    assert menu.title == "Paused" and menu.items[0].text() == "Resume"
    rects = list(menu.rects)
    play.tap("escape")
    assert play.menu is None
    return rects


def test_esc_then_enter_resumes_wherever_the_cursor_is_parked(play):
    rects = pause_rects(play)
    assert len(rects) == 5
    for i, rect in enumerate(rects):
        spot = centre(rect)
        park(play, spot)
        play.frames(1)
        tick = play.world.tick
        play.tap("escape")
        assert play.menu.title == "Paused" and play.menu.selected == 0, i
        park(play, spot)  # what a window sends as it lets the mouse go, where it lay
        play.frames(4)
        park(play, spot)  # later motion events to the same spot are no movement
        play.frames(1)
        assert play.menu.selected == 0, i
        play.tap("return")
        assert play.menu is None, (i, play.menu and play.menu.title)
        play.frames(3)
        assert play.world.tick == tick + 3 and play.world.outcome == "running", i


def test_the_mouse_selects_once_it_moves_in_the_open_menu(play):
    rects = pause_rects(play)
    park(play, centre(rects[1]))
    play.frames(1)
    play.tap("escape").frames(4)
    park(play, centre(rects[3]))  # moved from Restart to Quit to title
    play.frames(1)
    assert play.menu.selected == 3
    play.tap("return")
    assert play.menu.title == "Leave this level?" and play.menu.items[0].text() == "No"


def test_restart_and_quit_ask_first_and_the_question_opens_on_no(play):
    tick = play.world.tick
    for down, question in ((1, "Restart this level?"), (3, "Leave this level?"),
                           (4, "Quit retro3d?")):
        play.tap("escape")
        for _ in range(down):
            play.tap("down")
        play.tap("return")
        assert play.menu.title == question and play.menu.selected == 0
        play.tap("return")  # No
        assert play.menu.title == "Paused"
        play.tap("escape")
        assert play.menu is None
    assert play.world.tick == tick and play.running  # nothing restarted, nothing quit
    play.tap("escape").tap("down").tap("return").tap("down").tap("return")  # Yes
    assert play.menu is None and play.world.tick == 0  # restarted


def test_game_over_opens_on_retry_with_the_cursor_parked_on_quit(play):
    play.world.rules = lambda world: "lost"
    play.frames(100)  # the end plays on, then the result menu
    menu = play.menu
    assert menu.title == "Game over"
    assert [i.text() for i in menu.items] == ["Retry", "Quit to title"]
    play.frames(1)
    spot = centre(menu.rects[1])  # the cursor lies on Quit to title
    play.tap("return")
    assert play.menu is None  # retried
    park(play, spot)
    play.world.rules = lambda world: "lost"
    play.frames(100)
    menu = play.menu
    assert menu.title == "Game over" and menu.selected == 0
    park(play, spot)
    play.frames(5)
    assert menu.selected == 0
    play.tap("return")
    assert play.menu is None and play.world.tick == 0 and play.player.level is not None


def test_a_level_paused_by_losing_the_focus_runs_after_its_menu_with_no_focus_event(play):
    pg = play.player.pygame
    pg.event.post(pg.event.Event(pg.WINDOWFOCUSLOST, window=None))
    play.frames(3)
    tick = play.world.tick
    assert play.menu.title == "Paused"
    play.tap("return")  # Resume: the key came to the window, so it has the focus
    play.frames(3)  # and no WINDOWFOCUSGAINED ever came (no window manager)
    assert play.menu is None and play.world.tick == tick + 3
