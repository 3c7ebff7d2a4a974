"""Watching a recording in the window: ``play [LEVEL] --replay FILE``.

The recording's inputs drive the level from tick 0, with the seed it was played
with, as ``simulate --inputs FILE`` does, step for step. Keys: Space or P pauses,
``[``/``-`` halves the speed and ``]``/``=`` doubles it (x0.25 to x4), R starts it
over, Esc or Q quits. The replay stops at the recording's end
(:func:`game.core.inputs.recording_ticks`); with ``--exit-at-end`` the window closes
there and the same JSON summary as ``simulate LEVEL --ticks N --inputs FILE``
is printed (the same state hash: the replay never steps past the end, and speed
and pause only change how fast the steps come). A replayed run that ends the level
counts as a run: its score (and, for a win, its time) goes into the best scores,
as when it was played.
"""

from __future__ import annotations

SPEEDS = (0.25, 0.5, 1.0, 2.0, 4.0)
BAR_COLOR = (0.7, 0.9, 1.0, 1.0)
OVERLAY_BAND = 60  # pixels at the bottom of the window the replay's lines and bar take
FPS_LINE = 28  # pixels the renderer's FPS line takes at the bottom-left


class Replay:
    """The replay state of a Player: the script, the clock, speed and pause."""

    def __init__(self, p, recording, level_path, exit_at_end=False):
        """``recording``: an input file's path, or the InputScript already read from it
        (``play --replay`` reads the file once, before the window opens)."""
        from game.core.errors import UserError
        from game.core.inputs import InputScript, level_mismatch, recording_ticks
        from game.core.level import load_level

        self.p = p
        self.exit_at_end = exit_at_end
        if not isinstance(recording, InputScript):
            recording = InputScript.load(recording)  # a bad file: one line, no window
        if level_path is None:  # the level the recording names
            if recording.level is None:
                raise UserError("replay: the recording does not name its level; name it")
            level_path = recording.level
        self.level_arg = str(level_path)
        self.recording = recording  # read once; each start replays its changes afresh
        self.level = load_level(level_path)
        mismatch = level_mismatch(recording, self.level_arg, self.level.path, "replay")
        if mismatch:  # play --replay warned on stderr already; the window says it too
            p.say(mismatch)
        self.end = recording_ticks(recording)
        self.speed_index = SPEEDS.index(1.0)
        self.paused = False
        self.finished = False
        self.start()

    def start(self) -> None:
        """From tick 0 again."""
        from game.core.clock import FixedClock
        from game.core.inputs import InputScript
        from game.ui.clocks import GameTime

        self.script = InputScript(self.recording.changes)  # a fresh key state
        seed = self.p.seed if self.p.seed is not None else self.recording.seed
        self.p.seed_used = seed
        world = self.level.build(seed)
        p = self.p
        p.renderer.release_level()
        p.renderer.use_assets(world.assets)
        p.audio.use(world.assets)
        p.level, p.world = None, world  # no level run: the player's own keys stay off
        self.game_time = GameTime(p.time_source)
        self.clock = FixedClock(self.game_time)
        self.finished = False
        self.recorded = False  # the outcome's score noted in the best scores
        self.game_time.running = self.running()
        p.set_caption(f"retro3d - replay of {self.level.header.name or self.level.path.stem}")
        p.audio.music(world.spec.music_track() if world.spec is not None else None)

    @property
    def speed(self) -> float:
        return SPEEDS[self.speed_index]

    def running(self) -> bool:
        return not self.paused and not self.finished

    def key(self, name: str) -> None:
        if name in ("space", "p"):
            self.paused = not self.paused
        elif name in ("[", "-", "kp -"):
            self.speed_index = max(0, self.speed_index - 1)
        elif name in ("]", "=", "+", "kp +"):
            self.speed_index = min(len(SPEEDS) - 1, self.speed_index + 1)
        elif name == "r":
            self.start()
        elif name in ("escape", "q"):
            self.p.quit()

    def frame(self) -> None:
        """Run the due steps, never past the recording's end."""
        world = self.p.world
        self.game_time.speed = self.speed
        self.game_time.update(self.running())
        before = world.tick
        steps, self.p.alpha = self.clock.advance()
        for _ in range(steps):
            if world.tick >= self.end:
                break
            world.step(self.script.snapshot(world.tick))
        self.p.play_sounds(before)
        if world.outcome != "running" and not self.recorded:
            self.record(world)
        # a recording of 0 steps (a header alone) ends at the first frame, as any other
        # ends at its last step: the summary is printed and --exit-at-end quits
        if world.tick >= self.end and not self.finished:
            self.finished = True
            self.p.alpha = 1.0 - 1e-9
            if self.exit_at_end:
                self.print_summary()
                self.p.quit()

    def record(self, world) -> None:
        """The level ended in the replay: note its score and time as a played run's."""
        from game.ui.progress import kept, level_score

        self.recorded = True
        if self.p.playtest or not kept(self.level.path):
            return
        won = world.outcome == "won"
        self.p.progress.record(self.level.path, level_score(world), world.time if won else None)
        problem = self.p.progress.save()
        if problem:
            self.p.say(problem)

    def summary(self) -> dict:
        from game.sim import summary

        return summary(self.p.world, self.level_arg, self.end)

    def print_summary(self) -> None:
        from game.sim import summary_line

        print(summary_line(self.summary()), file=self.p.out, flush=True)

    def overlay(self, renderer) -> None:
        """The replay's state, its keys and a progress bar at the bottom, above the FPS
        line when it shows (the renderer draws it at the bottom-left corner)."""
        w, h = self.p.renderer.size
        bottom = h - self.band_height() + OVERLAY_BAND
        world = self.p.world
        state = "ended" if self.finished else "paused" if self.paused else f"x{self.speed:g}"
        text = (f"REPLAY  {state}   {world.tick * world.dt:.1f} s of "
                f"{self.end * world.dt:.1f} s")
        renderer.hud_text(16, bottom - 56, text, BAR_COLOR, 20)
        renderer.hud_text(16, bottom - 32, "Space pause   [ ] speed   R restart   Esc quit",
                          (0.8, 0.8, 0.8, 1.0), 16)
        frac = min(1.0, world.tick / self.end) if self.end else 1.0
        renderer.hud_rect(16, bottom - 10, (w - 32) * frac, 4, BAR_COLOR)

    def band_height(self) -> int:
        """Pixels the overlay takes at the bottom of the window (the FPS line's too)."""
        return OVERLAY_BAND + (FPS_LINE if self.p.renderer.show_fps else 0)
