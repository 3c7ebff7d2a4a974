"""``play``: the interactive game in a window (the default command).

The loop per frame: pygame events -> LiveInput (keys by ``pygame.key.name``, gamepad
axes and buttons); the GameLoop runs the steps the FixedClock says are due; sounds
for this frame's events; one draw at the interpolation alpha; swap.

Keys besides the game's: Esc quits, F3 toggles the FPS counter, F12 saves a
screenshot into ``screenshots/``, F5 reloads the level from disk (a bad file shows
its one-line error in the HUD and the running level stays), R restarts once the
level is won or lost, N after a win opens the level named by ``next``. A restart
or reload starts a new recording: the file that ``--record`` saves on exit holds the
inputs of the last run, replayable from tick 0.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from game.core.paths import LEVELS_DIR
from game.quiet import c_stderr_captured

DEFAULT_LEVEL = LEVELS_DIR / "space" / "level1.toml"
MESSAGE_SECONDS = 4.0  # s, how long a HUD message stays
DEAD_ZONE = 0.15  # gamepad stick values below this count as centred
MAX_FPS = 240  # frames per second cap, so a fast machine does not spin
MIN_TEXT = 12  # pixels, the smallest font a HUD line is shrunk to
MARGIN = 10  # pixels, kept free at the window's sides by the play loop's HUD lines


def add_parser(sub) -> None:
    p = sub.add_parser(
        "play",
        help="play a level in a window (the default command)",
        description="Open a window and play LEVEL (default: levels/space/level1.toml). "
        "Esc quits, F3 shows FPS, F5 reloads the level, F12 saves a screenshot, "
        "R restarts after the end, N after a win opens the next level.",
    )
    p.add_argument("level", nargs="?", default=str(DEFAULT_LEVEL),
                   help="level file (TOML) or shipped level name (space/level1)")
    p.add_argument("--seed", type=int, default=None, help="random seed (default: the level's)")
    p.add_argument("--record", default=None, help="save the inputs to this file on exit")
    p.add_argument("--size", default="960x540", help="window size WxH in pixels")
    p.add_argument("--fullscreen", action="store_true", help="use the whole screen")
    p.set_defaults(run=run)


class Sounds:
    """Plays sounds by name, found as every asset is (the level's folder, the game's,
    then ``assets/sounds/<name>.wav``); silent when there is no audio or no file."""

    def __init__(self, assets=None):
        import pygame

        self.assets = assets  # a game.core.assets.Assets; start() gives the world's
        self.cache: dict = {}
        try:
            with c_stderr_captured():  # ALSA prints a dozen lines on a machine with no card
                pygame.mixer.init()
            self.ok = True
        except pygame.error as exc:  # no audio device: the game runs silent
            print(f"note: no sound ({exc}); playing silent", file=sys.stderr)
            self.ok = False

    def use(self, assets) -> None:
        """Find sounds through ``assets`` from now on (a new level may bring its own)."""
        if assets != self.assets:
            self.assets, self.cache = assets, {}

    def play(self, name: str) -> bool:
        """Start a sound; False when it could not be played."""
        import pygame

        if not self.ok or self.assets is None:
            return False
        if name not in self.cache:
            path = self.assets.find(name, "sounds")
            try:
                self.cache[name] = pygame.mixer.Sound(str(path)) if path is not None else None
            except pygame.error:
                self.cache[name] = None
        sound = self.cache[name]
        if sound is None:
            return False
        sound.play()
        return True


class Player:
    """One play session: the window, the level, the loop; ``frame()`` is one frame."""

    def __init__(self, level_path, seed=None, record=None, size=(960, 540), fullscreen=False,
                 time_source=time.perf_counter, screenshots="screenshots", max_fps=MAX_FPS):
        import pygame

        from game.core.level import load_level
        from game.render.context import Context
        from game.render.renderer import GLRenderer

        self.pygame = pygame
        self.level = load_level(level_path)
        self.seed = seed
        self.record_path = record
        self.time_source = time_source
        self.screenshots = Path(screenshots)
        self.max_fps = max_fps
        self.ctx = Context(size, title=f"retro3d - {self.level.header.name or 'play'}",
                           fullscreen=fullscreen)
        self.renderer = GLRenderer(self.ctx.size)
        self.sounds = Sounds()
        self.pace = pygame.time.Clock()
        self.joysticks: dict = {}
        pygame.joystick.init()
        for i in range(pygame.joystick.get_count()):
            self._add_joystick(i)
        self.message, self.message_until = "", 0.0
        self.running = True
        self.frames = 0
        self.start(self.level)

    # -- the level -----------------------------------------------------------------
    def start(self, level) -> None:
        """Build a fresh world of ``level``; free the old one's GL names."""
        from game.core.clock import FixedClock
        from game.core.inputs import InputRecorder, LiveInput
        from game.core.loop import GameLoop

        world = level.build(self.seed)  # may raise UserError: the old level stays
        self.renderer.release_level()
        self.renderer.use_assets(world.assets)
        self.sounds.use(world.assets)
        self.level, self.world = level, world
        self.recorder = (InputRecorder(round(1 / world.dt), world.seed)
                         if self.record_path else None)
        self.live = LiveInput(self.recorder)
        self.loop = GameLoop(world, FixedClock(self.time_source), self.live)

    def reload(self) -> None:
        """F5: read the level file again; on an error keep playing and show it."""
        from game.core.errors import UserError
        from game.core.level import load_level

        try:
            self.start(load_level(self.level.path))
            self.say(f"reloaded {self.level.path.name}")
        except UserError as exc:
            self.say(str(exc))

    def next_level(self) -> None:
        """N after a win: the level named by ``next`` in [level], from the same folder."""
        from game.core.errors import UserError
        from game.core.level import load_level

        try:
            self.start(load_level(self.level.path.parent / f"{self.level.header.next}.toml"))
            self.say(self.level.header.name or self.level.path.stem)
        except UserError as exc:
            self.say(str(exc))

    def say(self, text: str) -> None:
        self.message, self.message_until = text, time.monotonic() + MESSAGE_SECONDS

    def screenshot(self) -> Path | None:
        """F12: save the frame; a folder that cannot be written is a message, not a crash."""
        from game.core.errors import UserError

        base = f"{self.level.path.stem}-{self.world.tick:06d}"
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

    # -- events --------------------------------------------------------------------
    def _add_joystick(self, index: int) -> None:
        try:
            js = self.pygame.joystick.Joystick(index)
            js.init()
            self.joysticks[js.get_instance_id()] = js
        except self.pygame.error:
            pass

    def handle(self, event) -> None:
        pg = self.pygame
        if event.type == pg.QUIT:
            self.running = False
        elif event.type == pg.VIDEORESIZE:
            self.renderer.resize(self.ctx.resize(event.size))
        elif event.type == pg.KEYDOWN:
            key = pg.key.name(event.key)
            if key == "escape":
                self.running = False
            elif key == "f3":
                self.renderer.show_fps = not self.renderer.show_fps
            elif key == "f12":
                self.screenshot()
            elif key == "f5":
                self.reload()
            elif key == "r" and self.world.outcome != "running":
                self.start(self.level)
            elif key == "n" and self.world.outcome == "won" and self.level.header.next:
                self.next_level()
            else:
                self.live.key_down(key)
        elif event.type == pg.KEYUP:
            self.live.key_up(pg.key.name(event.key))
        elif event.type == pg.JOYDEVICEADDED:
            self._add_joystick(event.device_index)
        elif event.type == pg.JOYDEVICEREMOVED:
            self.joysticks.pop(event.instance_id, None)
        elif event.type == pg.JOYAXISMOTION:
            js = self.joysticks.get(event.instance_id)
            names = axis_names(js.get_numaxes() if js else 4)
            if event.axis in names:
                name, sign = names[event.axis]
                value = event.value if abs(event.value) >= DEAD_ZONE else 0.0
                self.live.set_axes({name: max(-1.0, min(1.0, sign * value))})
        elif event.type == pg.JOYBUTTONDOWN:
            self.live.key_down(f"pad {event.button}")
        elif event.type == pg.JOYBUTTONUP:
            self.live.key_up(f"pad {event.button}")

    def text_width(self, text: str, size: int) -> int:
        """Pixel width of a HUD line, measured with the font the HUD draws it in."""
        return self.renderer.hud.font(size).size(text or " ")[0]

    def overlay(self, renderer) -> None:
        """The play loop's own HUD lines: messages and the result screen."""
        w, h = self.renderer.size
        if self.message and time.monotonic() < self.message_until:
            size = fit_text(self.message, 20, w - 2 * MARGIN, self.text_width)
            renderer.hud_text(MARGIN, h - 50, self.message, (1.0, 0.85, 0.4, 1.0), size)
        outcome = self.world.outcome
        if outcome in ("won", "lost"):
            title = "You won" if outcome == "won" else "Game over"
            hint = "R to restart, Esc to quit"
            if outcome == "won" and self.level.header.next:
                hint = "N for the next level, " + hint
            for text, y, color, size in ((title, h // 2 - 40, (1, 1, 1, 1), 56),
                                         (hint, h // 2 + 20, (0.9, 0.9, 0.9, 1), 24)):
                size = fit_text(text, size, w - 2 * MARGIN, self.text_width)
                x = max(MARGIN, (w - self.text_width(text, size)) // 2)
                renderer.hud_text(x, y, text, color, size)

    # -- the loop ------------------------------------------------------------------
    def frame(self) -> None:
        for event in self.pygame.event.get():
            self.handle(event)
            if not self.running:
                return
        world = self.world
        before = world.tick
        alpha = self.loop.frame()
        sounds = world_sounds(world)
        for event in world.events_since(before):
            if event.kind in sounds:
                self.sounds.play(sounds[event.kind])
        self.renderer.draw_frame(world, alpha, overlay=self.overlay)
        self.ctx.swap()
        self.frames += 1
        if self.max_fps:
            self.pace.tick(self.max_fps)

    def run(self, max_frames: int | None = None) -> int:
        try:
            while self.running and (max_frames is None or self.frames < max_frames):
                self.frame()
        finally:
            self.close()
        return 0

    def close(self) -> None:
        """Save the recording (a failure is one UserError line) and close the window."""
        from game.core.errors import UserError

        try:
            if self.recorder is not None and self.record_path:
                try:
                    self.recorder.save(self.record_path)
                except OSError as exc:
                    raise UserError(f"--record: cannot write {self.record_path} "
                                    f"({exc.strerror})") from None
        finally:
            self.renderer.close()
            self.ctx.close()


def fit_text(text: str, size: int, width: int, measure) -> int:
    """The font size, at most ``size`` and at least ``MIN_TEXT``, at which ``text`` fits.

    ``measure(text, size)`` is the text's width in pixels in the HUD's font.
    """
    while size > MIN_TEXT and measure(text, size) > width:
        size -= 1
    return size


def axis_names(count: int) -> dict[int, tuple[str, float]]:
    """Stick axes -> (axis name, sign); y is flipped so up is positive.

    Pads with 5+ axes put the triggers at 2 (and 5) and the right stick at 3, 4.
    """
    right = (3, 4) if count >= 5 else (2, 3)
    return {0: ("move_x", 1.0), 1: ("move_y", -1.0), right[0]: ("look_x", 1.0),
            right[1]: ("look_y", -1.0)}


def world_sounds(world) -> dict[str, str]:
    spec = world.spec
    return dict(spec.sounds) if spec is not None else {}


def check_writable(path: Path) -> None:
    """Refuse a --record path before playing, not after: the session would be lost."""
    import os
    import tempfile

    from game.core.errors import UserError

    if path.is_dir():
        raise UserError(f"--record: {str(path)!r} is a folder, not a file name")
    if not path.resolve().parent.is_dir():
        raise UserError(f"--record: folder of {str(path)!r} does not exist")
    try:  # the save makes a temporary file beside it; try that now
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
        os.close(fd)
        os.unlink(tmp)
    except OSError as exc:
        raise UserError(f"--record: cannot write into the folder of {str(path)!r} "
                        f"({exc.strerror})") from None


def run(args: argparse.Namespace) -> int:
    from game.core.errors import UserError
    from game.render.context import parse_size

    if args.seed is not None and not 0 <= args.seed < 2**63:
        raise UserError(f"--seed: expected 0 to 2^63-1, got {args.seed}")
    if args.record:
        check_writable(Path(args.record))
    size = parse_size(args.size)
    return Player(args.level, args.seed, args.record, size, args.fullscreen).run()
