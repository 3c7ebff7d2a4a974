"""The window's loop: screens, a level's run, the options applied live.

Per frame: the game clock follows the time source only while the level runs (not
in a menu, not in the "ready" moment, not while the window is unfocused); pygame
events go to the open menu, or become inputs through the player's bindings
(:mod:`game.ui.bindings`) and mouse motion; the due steps run; this frame's events
play their sounds; one draw with the HUD, the menus over it.

Keys besides the game's and the menus': F3 FPS, F11 or Alt+Enter fullscreen, F12
screenshot, F5 reloads the level when its file or an asset changed on disk (always
with ``--dev``), R restarts and N opens the next level once a level has ended.

:class:`Player` is the window and this loop; its halves live beside it:
:class:`~game.ui.menustack.PlayerMenus` (the menu stack and the title),
:class:`~game.ui.runs.PlayerRuns` (a level's run, its reload and its recording),
:class:`~game.ui.options.PlayerOptions` (the options applied live) and
:class:`~game.ui.results.PlayerResults` (scores and the result menus).
"""

from __future__ import annotations

import sys
from pathlib import Path

from game.ui.menustack import PlayerMenus, first_game
from game.ui.options import PlayerOptions
from game.ui.progress import Progress
from game.ui.results import PlayerResults
from game.ui.runs import PlayerRuns, mtime, watched_files
from game.ui.settings import Store

MESSAGE_SECONDS = 4.0  # s, how long a HUD message stays
READY_SECONDS = 1.5  # s, the "ready" moment before a level's first step
END_SECONDS = 1.5  # s the end of a level plays on before its result menu opens
DEAD_ZONE = 0.15  # gamepad stick values below this count as centred
MAX_FPS = 240  # frames per second cap, so a fast machine does not spin
IDLE_FPS = 30  # frames per second a still screen (a menu over a still world) polls at
STILL_REDRAW = 0.5  # s; a still screen is drawn again at least this often
MIN_TEXT = 12  # pixels, the smallest font a HUD line is shrunk to
MARGIN = 10  # pixels, kept free at the window's sides by the play loop's HUD lines
MESSAGE_COLOR = (1.0, 0.85, 0.4, 1.0)

__all__ = ["DEAD_ZONE", "END_SECONDS", "IDLE_FPS", "MARGIN", "MAX_FPS", "MESSAGE_COLOR",
           "MESSAGE_SECONDS", "MIN_TEXT", "READY_SECONDS", "STILL_REDRAW", "Player",
           "clock_source", "first_game", "fit_text", "mtime", "watched_files", "world_sounds"]


class Player(PlayerMenus, PlayerOptions, PlayerResults, PlayerRuns):
    """One play session: the window, the screens, the level; ``frame()`` is one frame.

    ``level_path`` None opens the title screen; ``replay`` is a recording to watch, a
    path or its InputScript (``game.ui.replay``); ``playtest`` keeps the runs out of
    the best scores. ``store`` and ``progress`` default to
    the user folders' files (``RETRO3D_CONFIG_DIR``/``RETRO3D_DATA_DIR`` override them).
    """

    def __init__(self, level_path=None, seed=None, record=None, size=(960, 540),
                 fullscreen=False, time_source=None, screenshots="screenshots",
                 max_fps=MAX_FPS, replay=None, exit_at_end=False, dev=False, store=None,
                 progress=None, ready_seconds=READY_SECONDS, out=None, playtest=False):
        import pygame

        from game.render.context import Context
        from game.render.renderer import GLRenderer
        from game.ui.audio import Audio

        self.pygame = pygame
        self.seed = seed
        self.record_path = record
        self.time_source = time_source or clock_source()
        self.screenshots = Path(screenshots)
        self.max_fps = max_fps
        self.dev = dev
        self.playtest = playtest  # a play-test (the editor's F5): no best scores kept
        self.ready_seconds = ready_seconds
        self.out = out or sys.stdout
        self.err = sys.stderr
        self.store = store or Store.load()
        self.progress = progress or Progress.load()
        settings = self.store.settings
        self.ctx = Context(size, title="retro3d", fullscreen=fullscreen or settings.fullscreen)
        self.renderer = GLRenderer(self.ctx.size)
        self.renderer.show_fps = settings.show_fps
        self.audio = Audio(None, settings)
        self.sounds = self.audio  # the name the effects went by
        self.pace = pygame.time.Clock()
        self.joysticks: dict = {}
        pygame.joystick.init()
        for i in range(pygame.joystick.get_count()):
            self._add_joystick(i)
        self.message, self.message_until = "", 0.0
        self.running = True
        self.frames = 0
        self.menus: list = []  # the open menus, the top one last
        self.drawn_key, self.drawn_at = None, 0.0  # what the last frame drawn showed, when
        self.stick: dict = {}  # menu stick state (see menu.command_of)
        self.capturing = None  # (group, action) waiting for a key in the controls menu
        self.options_note = ""
        self.options_dirty = False
        self.focused = True
        self.mouse_pos = None  # where the last mouse motion event left the cursor (pixels)
        self.ready_until = 0.0
        self.ended_at = None  # the time the level's outcome was decided
        self.carried = 0  # score of the earlier levels of this chain
        self.chain_scores: list[tuple[str, int]] = []
        self.world = None
        self.recorder = None
        self.record_files: dict = {}  # level file -> where --record keeps its last run
        self.replay = None
        if replay is not None:
            from game.ui.replay import Replay

            self.replay = Replay(self, replay, level_path, exit_at_end)
        elif level_path is not None:
            from game.core.level import load_level

            self.begin(load_level(level_path))
        else:
            self.title_game = first_game()
            self.open_title()

    def set_caption(self, text: str) -> None:
        """The window's title; control characters escaped (SDL refuses a NUL), cut short."""
        from game.core.errors import escape_controls

        text = escape_controls(text)
        self.pygame.display.set_caption(text if len(text) <= 200 else text[:197] + "...")

    def say(self, text: str) -> None:
        self.message, self.message_until = text, self.time_source() + MESSAGE_SECONDS

    def screenshot(self) -> Path | None:
        """F12: save the frame; a folder that cannot be written is a message, not a crash."""
        from game.core.errors import UserError

        level = self.level or (self.replay.level if self.replay else None)
        stem = level.path.stem if level is not None else "title"
        base = f"{stem}-{self.world.tick if self.world else 0:06d}"
        path, n = self.screenshots / f"{base}.png", 1
        try:
            self.screenshots.mkdir(parents=True, exist_ok=True)
            while path.exists():
                n += 1
                path = self.screenshots / f"{base}-{n}.png"
            self.renderer.screenshot(path)
        except OSError as exc:
            self.say(f"{self.screenshots}: cannot save a screenshot ({exc.strerror})")
            return None
        except UserError as exc:
            self.say(str(exc))
            return None
        self.say(f"saved {path}")
        return path

    def _add_joystick(self, index: int) -> None:
        try:
            js = self.pygame.joystick.Joystick(index)
            js.init()
            self.joysticks[js.get_instance_id()] = js
        except self.pygame.error:
            pass

    # -- events --------------------------------------------------------------------
    def handle(self, event) -> None:
        from game.ui import events

        events.handle(self, event)

    # -- the loop ------------------------------------------------------------------
    def frame(self) -> None:
        from game.core.errors import UserError

        try:
            self._frame()
        except UserError as exc:  # a game's bug (game.core.faults) or a level that broke
            self.fault(str(exc))
        self.frames += 1
        if self.max_fps:
            self.pace.tick(min(self.max_fps, IDLE_FPS) if self.still() else self.max_fps)

    def still(self) -> bool:
        """Whether nothing on screen moves by itself: a menu over a world that does not
        step (the title's backdrop, a pause), no READY, no message counting down."""
        if self.replay is not None or not self.menus:
            return False
        now = self.time_source()
        return now >= self.ready_until and not (self.message and now < self.message_until)

    def screen_key(self) -> tuple:
        """What a still screen's picture depends on besides events."""
        menu = self.menu
        return (id(menu), menu.selected if menu else None, len(self.menus), self.message,
                self.capturing, tuple(self.renderer.size), self.renderer.show_fps,
                id(self.world), self.world.tick if self.world is not None else None)

    def _frame(self) -> None:
        events = self.pygame.event.get()
        for event in events:
            self.handle(event)
            if not self.running:
                return
        if self.still() and not events:
            # a still picture is not drawn again until something changes (an event, the
            # menus) or STILL_REDRAW passed: the title used 60% of a core for nothing
            key, now = self.screen_key(), self.time_source()
            if key == self.drawn_key and now - self.drawn_at < STILL_REDRAW:
                return
        if self.replay is None and self.level is not None:
            # after the events: a menu opened by this frame's Esc already holds the clock
            self.game_time.update(self.simulating())
        if self.replay is not None:
            self.replay.frame()
            if not self.running:
                return
        elif self.level is not None:
            self.step_level()
        self.draw()

    def fault(self, message: str) -> None:
        """A game's code failed (one line): say so on screen and go back to the title.

        The line goes to stderr too. A replay that should exit at its end stops with
        the error instead (exit code 2), as ``simulate`` would; a failure of the
        title's backdrop level drops the backdrop and keeps the menus.
        """
        from game.core.errors import UserError

        print(f"error: {message}", file=self.err)
        if self.replay is not None and self.replay.exit_at_end:
            self.running = False
            raise UserError(message)
        on_title = self.level is None and self.replay is None
        self.replay = None
        if on_title:
            self.world = None
        else:
            self.to_title()
        self.say(message)

    def step_level(self) -> None:
        world = self.world
        before = world.tick
        steps, alpha = self.clock.advance()
        if steps or world.tick > self.first_tick:  # until play's first step: READY's frame
            self.alpha = alpha
        for _ in range(steps):
            world.step(self.input.snapshot(world.tick))
        self.play_sounds(before)
        if world.outcome != "running" and self.ended_at is None:
            self.end_of_level()
        if (self.ended_at is not None and not self.menus
                and self.time_source() >= self.ended_at + END_SECONDS):
            self.open_result()

    def play_sounds(self, since_tick: int) -> None:
        from game.ui.events import sound_for

        table = world_sounds(self.world)
        for event in self.world.events_since(since_tick):
            name = sound_for(event, table)
            if name:
                self.audio.play(name)

    def draw(self) -> None:
        alpha = getattr(self, "alpha", 1.0) if self.level is not None else 1.0
        if self.world is None:  # no backdrop: the menus over a plain background
            from game.core.world import World

            if not self.menus:
                self.renderer.hud_text(20, 20, "no levels found", (1, 1, 1, 1), 24)
            self.overlay(self.renderer)
            self.renderer.draw_frame(World(), 1.0, hud=False)
        elif self.level is None and self.replay is None:  # the title: no game HUD
            self.overlay(self.renderer)  # queued now, drawn at the end of the frame
            self.renderer.draw_frame(self.world, alpha, hud=False)
        else:
            self.renderer.hud_info = {"score_before": self.carried, "overlay": True}
            self.renderer.draw_frame(self.world, alpha, overlay=self.overlay)
        self.ctx.swap()
        self.drawn_key, self.drawn_at = self.screen_key(), self.time_source()

    def text_width(self, text: str, size: int) -> int:
        """Pixel width of a HUD line, as the HUD draws it."""
        return self.renderer.hud_text_size(text, size)[0]

    def overlay(self, renderer) -> None:
        """The play loop's own HUD: ready, messages, replay state, the open menu."""
        from game.ui.events import draw_overlay

        draw_overlay(self, renderer)

    def run(self, max_frames: int | None = None, stop=None) -> int:
        """The loop until quit (or ``max_frames``); the exit code (see game.ui.signals).

        SIGTERM and SIGINT end it as quitting does, without the dialog: changed
        settings are saved, the recording written and the window closed; ``stop`` is
        the :class:`~game.ui.signals.StopSignals` entered before the window opened.
        """
        from game.ui.signals import StopSignals

        stop = stop or StopSignals()
        with stop:
            try:
                while (self.running and stop.signum is None
                       and (max_frames is None or self.frames < max_frames)):
                    self.frame()
                if stop.signum is not None and self.options_dirty:
                    from game.core.errors import warn

                    problem = self.store.save()  # the options menu was open: keep its changes
                    if problem:
                        warn(problem)
            finally:
                self.close()
        return stop.exit_code()

    def close(self) -> None:
        """Save the recording (a failure is one UserError line) and close the window."""

        try:
            self.save_recording()
        finally:
            self.audio.music(None)
            self.renderer.close()
            self.ctx.close()


def clock_source():
    """The wall clock play runs by (tests replace it or pass ``time_source``)."""
    import time

    return time.perf_counter


def fit_text(text: str, size: int, width: int, measure) -> int:
    """The font size, at most ``size`` and at least ``MIN_TEXT``, at which ``text`` fits.

    ``measure(text, size)`` is the text's width in pixels in the HUD's font.
    """
    while size > MIN_TEXT and measure(text, size) > width:
        size -= 1
    return size


def world_sounds(world) -> dict[str, str]:
    spec = world.spec
    return dict(spec.sounds) if spec is not None else {}

