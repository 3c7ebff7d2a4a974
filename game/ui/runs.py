"""A level's run in the play window: start, restart, reload, the next level, recording.

:class:`PlayerRuns` is the half of :class:`game.ui.player.Player` that runs levels:
building a level's world, a fresh run of it (its recording, live input and game
clock, the "ready" moment), the chain of levels a win leads through, F5's reload when
the level file or an asset changed on disk (always with ``--dev``), and whether game
time runs. A restart or reload starts a new recording: ``--record`` saves the last
run's inputs, replayable from tick 0, in a file per level (the next levels of a chain
beside it, as ``NAME-STEM.jsonl``), whose header names the level and its content hash.
It is apart from the loop (:mod:`game.ui.player`) because it is what happens to the
level, not to the window.
"""

from __future__ import annotations

from pathlib import Path

from game.ui.clocks import GameTime, MouseInput


class PlayerRuns:
    """Run methods of the Player (``self.world``, ``self.level``, ``self.renderer``,
    ``self.audio``, ``self.time_source``, ``self.say``, ``self.set_caption``)."""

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
