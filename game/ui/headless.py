"""The play loop in a test: the real window loop, offscreen, one frame one step.

:class:`HeadlessPlay` (public as ``game.api.tools.HeadlessPlay``) opens what ``python -m
game play`` opens, menus, options, bindings, HUD, sounds, recording and all, in an
offscreen window (SDL's offscreen driver, an EGL context: no display needed), with a
clock that the test moves: every :meth:`HeadlessPlay.frames` frame runs exactly one
simulation step. Keys are pygame key events posted to the window, so they go through
the player's bindings as a player's presses do::

    from game.api.tools import HeadlessPlay

    with HeadlessPlay("marble/level1") as play:
        play.press("up").frames(40).release("up").frames(20)
        assert play.world.find("player").position.y > -3.0
        play.press("escape").frames(1)
        assert play.menu.title == "Paused"

Options and best scores go to ``user_dir`` when given (``settings.toml``,
``progress.json``), else to the user folders (``RETRO3D_CONFIG_DIR`` and
``RETRO3D_DATA_DIR`` choose them). Nothing here is imported before the first
session: importing ``game.api`` opens no window and loads no pygame.
"""

from __future__ import annotations

import os
from pathlib import Path

OFFSCREEN = {"SDL_VIDEODRIVER": "offscreen", "PYOPENGL_PLATFORM": "egl",
             "SDL_AUDIODRIVER": "dummy", "PYGAME_HIDE_SUPPORT_PROMPT": "1"}
STEP = 1 / 60  # s of the test's clock per frame: one simulation step


class SteppedClock:
    """The time source of a session: it moves only when the session runs a frame."""

    def __init__(self, now: float = 100.0):
        self.now = now  # s

    def __call__(self) -> float:
        return self.now


class HeadlessPlay:
    """One play session in an offscreen window, driven frame by frame.

    ``level``: a level file or shipped name (``"marble/level1"``); None opens the title
    screen. ``record``: save the inputs there when the session closes (a file that
    ``simulate --inputs`` replays). ``replay``: watch that recording instead of
    playing. ``ready``: seconds of the "ready" moment before the first step (none by
    default, so frames count steps from the first). ``size`` is the window in pixels.
    """

    def __init__(self, level=None, *, seed: int | None = None, record=None, replay=None,
                 size: tuple[int, int] = (160, 96), ready: float = 0.0, user_dir=None,
                 exit_at_end: bool = False):
        for name, value in OFFSCREEN.items():
            os.environ.setdefault(name, value)
        from game.ui.player import Player
        from game.ui.progress import Progress
        from game.ui.settings import Store

        self.clock = SteppedClock()
        store = progress = None
        if user_dir is not None:
            user_dir = Path(user_dir)
            store = Store.load(user_dir / "settings.toml")
            progress = Progress.load(user_dir / "progress.json")
        shots = Path(user_dir) / "screenshots" if user_dir is not None else Path("screenshots")
        self.player = Player(level, seed=seed, record=record, size=size,
                             time_source=self.clock, screenshots=shots, max_fps=0,
                             replay=replay, exit_at_end=exit_at_end, store=store,
                             progress=progress, ready_seconds=ready)

    # -- driving it ----------------------------------------------------------------
    def frames(self, count: int = 1) -> HeadlessPlay:
        """Run ``count`` frames, each one step of the test's clock (1/60 s)."""
        for _ in range(count):
            if not self.player.running:
                break
            self.clock.now += STEP
            self.player.frame()
        return self

    def press(self, *keys: str) -> HeadlessPlay:
        """Post key presses (pygame key names: "up", "escape", "return"); the next
        frame handles them, through the player's bindings."""
        return self._post("KEYDOWN", keys)

    def release(self, *keys: str) -> HeadlessPlay:
        """Post key releases."""
        return self._post("KEYUP", keys)

    def tap(self, *keys: str) -> HeadlessPlay:
        """Press and release ``keys`` within one frame (a menu's Enter, Esc)."""
        return self.press(*keys).release(*keys).frames(1)

    def move_mouse(self, dx: int, dy: int) -> HeadlessPlay:
        """Post a mouse motion of (dx, dy) pixels (mouse look, when the game has it)."""
        pg = self.player.pygame
        pg.event.post(pg.event.Event(pg.MOUSEMOTION, rel=(dx, dy), pos=(0, 0), buttons=(0,) * 3))
        return self

    def _post(self, kind: str, keys) -> HeadlessPlay:
        pg = self.player.pygame
        for name in keys:
            pg.event.post(pg.event.Event(getattr(pg, kind), key=pg.key.key_code(name), mod=0))
        return self

    # -- what a test reads -----------------------------------------------------------
    @property
    def world(self):
        """The World on screen (a level's, a replay's or the title's backdrop), or None."""
        return self.player.world

    @property
    def menu(self):
        """The open menu (``.title``, ``.items``, ``.text_lines()``), or None."""
        return self.player.menu

    @property
    def message(self) -> str:
        """The play loop's last message line (an error, "saved ...")."""
        return self.player.message

    @property
    def running(self) -> bool:
        """False once the session quit (Quit, the window closed, a replay's end)."""
        return self.player.running

    def screenshot(self):
        """Save the window's picture as F12 does; its path (None if it could not)."""
        return self.player.screenshot()

    def close(self) -> None:
        """Close the window (and save the recording, if one was asked for)."""
        pg = self.player.pygame
        if self.player.ctx.surface is not None and pg.display.get_init():
            self.player.close()

    def __enter__(self) -> HeadlessPlay:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
