"""The window's loop: screens, a level's run, the options applied live.

Per frame: the game clock follows the time source only while the level runs (not
in a menu, not in the "ready" moment, not while the window is unfocused); pygame
events go to the open menu, or become inputs through the player's bindings
(:mod:`game.ui.bindings`) and mouse motion; the due steps run; this frame's events
play their sounds; one draw with the HUD, the menus over it.

Keys besides the game's and the menus': F3 FPS, F11 or Alt+Enter fullscreen, F12
screenshot, F5 reloads the level when its file or an asset changed on disk (always
with ``--dev``), R restarts and N opens the next level once a level has ended. A
restart or reload starts a new recording: ``--record`` saves the last run's inputs,
replayable from tick 0, in a file per level (the next levels of a chain beside it, as
``NAME-STEM.jsonl``), whose header names the level and its content hash.
"""

from __future__ import annotations

import sys
from pathlib import Path

from game.ui import screens
from game.ui.clocks import GameTime, MouseInput
from game.ui.options import PlayerOptions
from game.ui.progress import Progress
from game.ui.results import PlayerResults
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


class Player(PlayerOptions, PlayerResults):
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

    # -- screens -------------------------------------------------------------------
    @property
    def menu(self):
        return self.menus[-1] if self.menus else None

    def push(self, menu) -> None:
        self.release_keys()
        self.menus.append(menu)
        self.grab_mouse()
        self.opened(menu)

    def opened(self, menu) -> None:
        """A menu shows from now: it acts only on what the player chooses from here."""
        pos = self.mouse_pos
        if pos is None:
            try:
                pos = self.pygame.mouse.get_pos()
            except self.pygame.error:
                pos = None
        menu.opened(pos, self.frames)

    def pop(self) -> None:
        if self.menus:
            self.menus.pop()
        self.grab_mouse()

    def open_title(self) -> None:
        """The title screen over the first level of the chosen game (not running)."""
        from game.core.errors import UserError

        self.title_levels = screens.game_levels(self.title_game)
        self.level = None
        if self.title_levels:
            try:
                self.show(self.title_levels[0])
            except UserError as exc:  # its game cannot build it: no backdrop
                self.world = None
                self.say(str(exc))
        self.level = None  # a backdrop only: no run, no game HUD
        self.menus = [screens.title(self)]
        self.opened(self.menu)
        spec = screens.game_spec(self.title_game)
        self.audio.music(spec.music_track() if spec is not None else None)
        self.grab_mouse()

    def cycle_game(self, step: int) -> None:
        names = screens.title_games()
        if self.title_game not in names:
            names.append(self.title_game)
        self.title_game = names[(names.index(self.title_game) + step) % len(names)]
        row = self.menu.selected if self.menu is not None else 1
        self.open_title()
        if row == 0:
            self.menu.selected = 0  # stay on the game line, to cycle on

    def to_title(self) -> None:
        self.save_recording(quiet=True)  # the run left: its recording is kept
        game = self.world.game if self.world is not None else None
        self.title_game = game if game in screens.title_games() else first_game()
        self.carried, self.chain_scores = 0, []
        self.open_title()
        self.set_caption("retro3d")

    def resume(self) -> None:
        self.menus = []
        try:  # the window has the keyboard (a focus-in event may never have come)
            if self.pygame.key.get_focused():
                self.focused = True
        except self.pygame.error:
            pass
        self.grab_mouse()

    def quit(self) -> None:
        self.running = False

    def level_title(self) -> str:
        return self.level.header.name or self.level.path.stem if self.level else ""

    # -- levels --------------------------------------------------------------------
    def show(self, level) -> None:
        """Build ``level``'s world for drawing; the previous world's GL names are freed."""
        world = level.build(self.seed)  # may raise UserError: the old level stays
        self.renderer.release_level()
        self.renderer.use_assets(world.assets)
        self.audio.use(world.assets)
        self.level, self.world = level, world

    def start(self, level) -> None:
        """A fresh run of ``level``: a new world, recording and input, the ready moment."""
        from game.core.clock import FixedClock
        from game.core.inputs import InputRecorder, LiveInput, level_hash, recorded_name

        ran = self.world.tick if self.world is not None else 0
        self.show(level)
        world = self.world
        self.save_recording(ran, quiet=True)  # the last run of the level before, kept
        target = self.record_file(level)
        self.recorder = (InputRecorder(round(1 / world.dt), world.seed, recorded_name(level.path),
                                       level_hash(level.path))
                         if target is not None else None)
        self.recording_to = target
        self.live = LiveInput(self.recorder)
        self.input = MouseInput(self.live)
        self.game_time = GameTime(self.time_source)
        self.clock = FixedClock(self.game_time)
        self.menus = []
        self.ended_at = None
        self.ready_until = self.time_source() + self.ready_seconds
        self.game_time.running = self.simulating()  # a run with no ready moment runs at once
        self.alpha = 1.0 - 1e-9  # the READY frame shows the latest state as it is
        self.first_tick = world.tick
        if self.ready_seconds > 0:
            # READY is the first frame: the first step runs now (no keys are down yet),
            # so what READY shows is what play starts from, every object and particle
            # and the camera alike; play goes on from it when READY ends
            world.step(self.input.snapshot(world.tick))
            self.first_tick = world.tick
        self.binder = self.make_binder()
        self.watched = watched_files(level, world.assets)
        self.set_caption(f"retro3d - {self.level_title() or 'play'}")
        self.audio.music(world.spec.music_track() if world.spec is not None else None)
        self.grab_mouse()

    def begin(self, level) -> None:
        """Start a level from the title: a new chain, score from 0."""
        self.carried, self.chain_scores = 0, []
        self.chain_start = level
        self.start(level)

    def choose(self, level) -> None:
        """A level chosen on the title: begin it; one its game cannot build is a message,
        and the title stays."""
        from game.core.errors import UserError

        try:
            self.begin(level)
        except UserError as exc:
            print(f"error: {exc}", file=self.err)
            self.say(str(exc))

    def play_again(self) -> None:
        """From the ending: the chain again from the level it was started at."""
        self.begin(self.chain_start)

    def restart(self) -> None:
        self.start(self.level)

    def reload(self) -> None:
        """F5: read the level (and changed assets) again; on an error keep playing."""
        from game.core.errors import UserError
        from game.core.level import load_level

        changed = [p for p, t in self.watched.items() if mtime(p) != t]
        if not changed and not self.dev:
            self.say("F5: nothing changed on disk (--dev reloads always)")
            return
        from game.md2 import forget_models

        forget_models([p for p in changed if p.suffix == ".md2"])  # free the stale ones
        try:
            self.start(load_level(self.level.path))
            self.say(f"reloaded {self.level.path.name}")
        except UserError as exc:
            self.say(str(exc))

    def next_level(self) -> None:
        """After a win: the level named by ``next`` in [level], from the same folder."""
        from game.core.errors import UserError
        from game.core.level import load_level

        try:
            level = load_level(self.level.path.parent / f"{self.level.header.next}.toml")
        except UserError as exc:
            self.say(str(exc))
            return
        self.carried = self.total_score()
        self.chain_scores.append((self.level_title(), self.score()))
        self.start(level)
        self.say(self.level_title())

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

    # -- the state of a run --------------------------------------------------------
    def playing(self) -> bool:
        """A level is on screen with no menu over it (it may be in its ready moment)."""
        return self.level is not None and not self.menus and self.replay is None

    def simulating(self) -> bool:
        """Whether game time runs now: playing, past the ready moment, focused."""
        if self.replay is not None:
            return self.replay.running()
        return (self.playing() and self.focused
                and self.time_source() >= self.ready_until)

    def release_keys(self) -> None:
        """Let go of every held key and stick (a menu opens): nothing stays pressed."""
        live = getattr(self, "live", None)
        if live is None:
            return
        for key in sorted(live.tracker.held):
            live.key_up(key)
        live.set_axes({k: 0.0 for k in live.tracker.axes if live.tracker.axes[k]})
        self.input.pending = [0.0, 0.0]

    def game_key(self, name: str, down: bool) -> None:
        for key in self.binder.keys_for(name):
            (self.live.key_down if down else self.live.key_up)(key)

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

    def record_file(self, level) -> Path | None:
        """Where ``--record`` keeps the last run of ``level``: the file named for the first
        level recorded in this session, ``NAME-STEM.jsonl`` beside it for each other
        (a chain through Next level: ``run.jsonl``, ``run-level2.jsonl``, ...)."""
        if not self.record_path:
            return None
        key = level.path.resolve()
        if key not in self.record_files:
            base = Path(self.record_path)
            self.record_files[key] = base if not self.record_files else base.with_name(
                f"{base.stem}-{level.path.stem}{base.suffix}")
        return self.record_files[key]

    def save_recording(self, end_tick: int | None = None, quiet: bool = False) -> None:
        """Write the run's recording (its level's file); a failure is one UserError line,
        or with ``quiet`` a message on screen (play goes on)."""
        from game.core.errors import UserError

        recorder, target = self.recorder, getattr(self, "recording_to", None)
        if recorder is None or target is None:
            return
        self.recorder = None
        try:
            recorder.save(target, end_tick=self.world.tick if end_tick is None else end_tick)
        except OSError as exc:
            message = f"--record: cannot write {target} ({exc.strerror})"
            if not quiet:
                raise UserError(message) from None
            print(f"error: {message}", file=self.err)
            self.say(message)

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


def mtime(path: Path) -> float | None:
    try:
        return path.stat().st_mtime_ns
    except OSError:
        return None


def watched_files(level, assets) -> dict[Path, float | None]:
    """The level file and the asset files a reload would read again, with their mtimes:
    the textures, meshes and models of every folder the level's assets resolve in."""
    paths = [level.path]
    for _, folder in assets.roots:
        for sub in ("", "textures", "meshes", "models"):
            d = folder / sub
            if d.is_dir():
                paths += [p for p in d.iterdir()
                          if p.is_file() and p.suffix in (".png", ".obj", ".md2")]
    return {p: mtime(p) for p in paths}


def first_game() -> str:
    """The game the title screen opens on: the first installed game that ships levels."""
    names = screens.title_games()
    return names[0] if names else ""
