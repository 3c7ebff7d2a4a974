"""Helpers of the play-window tests: the real Player offscreen on the title screen or a
replay, with a fake clock, and the events the tests post to it.

``open_player`` (a level being played) and ``frames``, ``key`` and ``close_player`` are in
:mod:`tests.render_util`; the ``title`` fixture (tests/conftest.py) is ``open_title``.
"""

from __future__ import annotations

from pathlib import Path

import pygame

from tests.render_util import FakeTime

ROOT = Path(__file__).resolve().parents[1]
SPACE = ROOT / "levels" / "space"
TROLL1 = ROOT / "levels" / "troll" / "level1.toml"


def open_title(tmp_path, **kw):
    """The Player on its title screen, options and best scores in ``tmp_path``."""
    from game.ui.player import Player
    from game.ui.progress import Progress
    from game.ui.settings import Store

    clock = FakeTime()
    p = Player(None, size=(320, 240), time_source=clock, max_fps=0,
               store=Store.load(tmp_path / "settings.toml"),
               progress=Progress.load(tmp_path / "progress.json"), **kw)
    p.fake_time = clock
    return p


def open_replay(tmp_path, recording: Path):
    """The Player watching ``recording`` of space/level1, options and bests in ``tmp_path``."""
    from game.ui.player import Player
    from game.ui.progress import Progress
    from game.ui.settings import Store

    clock = FakeTime()
    p = Player(SPACE / "level1.toml", size=(64, 48), time_source=clock, max_fps=0,
               replay=recording, store=Store.load(tmp_path / "s.toml"),
               progress=Progress.load(tmp_path / "p.json"))
    p.fake_time = clock
    return p


def ev(kind, **data):
    """A pygame event of ``kind`` with ``data`` (mouse, pad, window events)."""
    return pygame.event.Event(kind, **data)


def texts(menu) -> list[str]:
    """The text of each item of ``menu``, in order."""
    return [i.text() for i in menu.items]
