"""Headless level runs and golden state hashes, for your own tests of your own levels.

The public name is ``game.api.tools.LevelRun`` (this module is its implementation, and
``from game.testing import LevelRun`` keeps working). The pytest plugin
(``game.pytest_plugin``, loaded automatically once retro3d is installed) wraps it in
fixtures; you can also use it without pytest::

    from game.api.tools import LevelRun

    run = LevelRun.load("levels/field.toml", seed=3)
    run.press("up")
    run.step(60)            # one second of game time
    run.release("up")
    run.step(30)
    print(run.world.tick, run.hash, run.events("hit"))

A run steps exactly as ``python -m game simulate`` does: the same level, seed and
inputs give the same state hash, so a hash your test checks is the one
``simulate`` prints. Inputs come from an input file (the JSON-lines format of
``game.core.inputs``), from a list of its lines given in Python, or from
``press``/``release`` calls between steps; :meth:`LevelRun.save_inputs` writes
them all as one input file that ``simulate --inputs`` and ``render --inputs`` replay.

Nothing here imports OpenGL or opens a window.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable, Iterable
from pathlib import Path

from game.core.errors import UserError

GOLDEN_FILE = "golden_hashes.json"  # the default file name, beside the test module
UPDATE_FLAG = "--update-golden"  # the pytest option that (re)writes golden hashes


def resolve_level(ref: str | os.PathLike, base: str | os.PathLike | None = None) -> Path:
    """The level file ``ref`` means.

    * a path (it ends in ``.toml``, or is a ``Path``): absolute, or relative to
      ``base`` (the test file's folder; the current directory without one);
    * a packaged name such as ``space/level1``: a level shipped with retro3d, as
      ``python -m game levels`` lists them.

    Raises UserError naming what was looked for.
    """
    text = os.fspath(ref)
    if isinstance(ref, os.PathLike) or text.endswith(".toml"):
        path = Path(text)
        if not path.is_absolute() and base is not None:
            path = Path(os.path.normpath(Path(base) / path))  # tests/../levels -> levels
        if not path.is_file():
            raise UserError(f"{path}: level file not found")
        return path
    from game.core.paths import packaged_level, unknown_level

    path = packaged_level(text)  # the names `python -m game levels` lists
    if path is None:
        raise UserError(f"{text}: {unknown_level(text)}")
    return path


def parse_inputs(inputs, base: str | os.PathLike | None = None):
    """An ``InputScript`` from a file path, a list of change lines, or None (no input).

    A list holds the lines of an input file after its header, as dicts:
    ``[{"tick": 0, "down": ["up"]}, {"tick": 45, "up": ["up"]}]``; it is checked
    exactly as a file is.
    """
    from game.core.inputs import FORMAT, VERSION, InputScript

    if inputs is None:
        return InputScript()
    if isinstance(inputs, InputScript):
        return inputs
    if isinstance(inputs, str | os.PathLike):
        path = Path(inputs)
        if not path.is_absolute() and base is not None:
            path = Path(os.path.normpath(Path(base) / path))
        return InputScript.load(path)
    if isinstance(inputs, Iterable) and not isinstance(inputs, dict | bytes):
        lines = [json.dumps({"format": FORMAT, "version": VERSION})]
        lines += [json.dumps(change) for change in inputs]
        return InputScript.parse("\n".join(lines), "<inputs given in Python>")
    raise TypeError("inputs: expected an input file path, a list of change dicts, or None")


class LevelRun:
    """A level built into a world, stepped tick by tick with scripted and Python input."""

    def __init__(self, level, seed: int | None = None, inputs=None, base=None):
        from game.core.clock import TICK_RATE
        from game.core.inputs import InputRecorder, InputTracker

        self.level = level  # the validated level (game.core.level.Level)
        script = parse_inputs(inputs, base)
        self.seed = level.header.seed if seed is None and script.seed is None else (
            script.seed if seed is None else int(seed))
        self.world = level.build(self.seed)
        self._script = script.changes  # tick -> (down, up, axes), from the file or list
        self._tracker = InputTracker()
        self._recorder = InputRecorder(TICK_RATE, self.seed)
        self._now: tuple[list, list, dict] = ([], [], {})  # Python changes for the next step

    @classmethod
    def load(cls, level: str | os.PathLike, seed: int | None = None, inputs=None,
             base: str | os.PathLike | None = None) -> LevelRun:
        """Validate and build a level (see :func:`resolve_level` for what ``level`` may be).

        ``seed`` defaults to the input file's seed, then the level's. A bad level or
        input file raises UserError with the one-line message ``validate`` prints.
        """
        from game.core.level import load_level

        return cls(load_level(resolve_level(level, base)), seed, inputs, base)

    # -- input -------------------------------------------------------------------------
    def press(self, *keys: str) -> LevelRun:
        """Hold ``keys`` from the next step on (pygame key names: "up", "space", "w")."""
        self._now[0].extend(keys)
        return self

    def release(self, *keys: str) -> LevelRun:
        """Let go of ``keys`` from the next step on."""
        self._now[1].extend(keys)
        return self

    def set_axes(self, **axes: float) -> LevelRun:
        """Set gamepad axes (``move_x=0.5``), each in [-1, 1], from the next step on."""
        from game.core.inputs import AXIS_DECIMALS

        for name, value in axes.items():
            if not -1.0 <= float(value) <= 1.0:
                raise ValueError(f"axis {name}: expected a value in [-1, 1], got {value}")
        # rounded as play and its recordings round them, so save_inputs replays exactly
        self._now[2].update({k: round(float(v), AXIS_DECIMALS) for k, v in axes.items()})
        return self

    def hold(self, *keys: str, ticks: int) -> LevelRun:
        """Press ``keys``, step ``ticks`` times, release them."""
        return self.press(*keys).step(ticks).release(*keys)

    def tap(self, *keys: str) -> LevelRun:
        """Press ``keys`` for exactly one step."""
        return self.hold(*keys, ticks=1)

    # -- stepping ----------------------------------------------------------------------
    def step(self, ticks: int = 1, until: Callable | None = None) -> LevelRun:
        """Run ``ticks`` simulation steps; stop early once ``until(world)`` is true."""
        if ticks < 0:
            raise ValueError(f"ticks: expected 0 or more, got {ticks}")
        for _ in range(ticks):
            if until is not None and until(self.world):
                break
            tick = self.world.tick
            down, up, axes = self._script.get(tick, ([], [], {}))
            down, up = list(down) + self._now[0], list(up) + self._now[1]
            axes = {**axes, **self._now[2]}
            self._now = ([], [], {})
            self._tracker.apply(down, up, axes)
            self._recorder.record(tick, down, up, axes)
            self.world.step(self._tracker.snapshot())
        return self

    def play(self, bot: str, max_ticks: int, stop_at_end: bool = True) -> LevelRun:
        """Let the game's bot ``bot`` (``pilot``, ``idle``, ``random``...) play, seeded
        with this run's seed, for at most ``max_ticks`` steps or until the level ends.

        Its inputs are recorded with the others, so :meth:`save_inputs` writes them.
        """
        from game.core.bots import BotDriver, make_bot

        policy = make_bot(self.level.spec, bot, self.seed)
        BotDriver(self.world, policy, self._recorder, bot, self._tracker).run(
            max_ticks, stop_at_end)
        return self

    def run_until_end(self, max_ticks: int) -> LevelRun:
        """Step until the game is won or lost, at most ``max_ticks`` steps."""
        return self.step(max_ticks, until=lambda w: w.outcome != "running")

    def save_inputs(self, path: str | os.PathLike) -> Path:
        """Write every input applied so far as an input file (``simulate --inputs``)."""
        self._recorder.save(path)
        return Path(path)

    # -- what a test reads -------------------------------------------------------------
    @property
    def tick(self) -> int:
        return self.world.tick

    @property
    def outcome(self) -> str:
        """"running", "won" or "lost"."""
        return self.world.outcome

    @property
    def hash(self) -> str:
        """The state hash ``simulate`` would print now (SHA-256 hex)."""
        from game.core.statehash import state_hash

        return state_hash(self.world)

    def events(self, kind: str | None = None, since: int = 0) -> list:
        """Events (``.tick``, ``.kind``, ``.data``) logged at or after tick ``since``.

        The world keeps the newest 10000; ``event_counts`` counts all of them.
        """
        return [e for e in self.world.events_since(since) if kind is None or e.kind == kind]

    @property
    def event_counts(self) -> dict[str, int]:
        """How many events of each kind were ever logged, by kind."""
        return dict(sorted(self.world.event_counts.items()))

    def objects(self, kind: str) -> list:
        """The live objects of one kind, in world order."""
        return list(self.world.objects_of(kind))

    def find(self, name: str):
        """The object with this name in the level file, or None (it may have died)."""
        return self.world.find(name)

    def summary(self) -> dict:
        """The JSON object ``simulate`` prints for this run."""
        from game.sim import summary

        return summary(self.world, str(self.level.path), self.world.tick)


# -- golden hashes ---------------------------------------------------------------------
def golden_record(run: LevelRun) -> dict:
    """What a golden entry keeps: the hash, and what explains a change when it breaks."""
    s = run.summary()
    return {"state_hash": s["state_hash"], "ticks": run.tick, "seed": run.seed,
            "outcome": s["outcome"], "objects": s["objects"], "events": s["events"]}


def explain_change(old: dict, new: dict) -> str:
    """The fields that differ between two golden records, one phrase each."""
    parts = []
    for key in ("ticks", "seed", "outcome"):
        if old.get(key) != new.get(key):
            parts.append(f"{key} {old.get(key)!r} -> {new.get(key)!r}")
    for key in ("objects", "events"):
        a, b = old.get(key) or {}, new.get(key) or {}
        for name in sorted(set(a) | set(b)):
            if a.get(name, 0) != b.get(name, 0):
                parts.append(f"{key}[{name}] {a.get(name, 0)} -> {b.get(name, 0)}")
    return "; ".join(parts) or "same counts and outcome; positions or other state differ"


class GoldenFile:
    """A JSON file of named golden records; changes are written by :meth:`save`."""

    def __init__(self, path: str | os.PathLike):
        self.path = Path(path)
        self.entries: dict[str, dict] = {}
        self.changed: set[str] = set()
        if self.path.exists():
            try:
                data = json.loads(self.path.read_text(encoding="utf-8"))
            except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
                raise UserError(f"{self.path}: not a golden hash file ({exc})") from None
            if not isinstance(data, dict) or not all(
                isinstance(v, dict) and isinstance(v.get("state_hash"), str)
                for v in data.values()
            ):
                raise UserError(f"{self.path}: expected an object of names -> "
                                "{\"state_hash\": ...}")
            self.entries = data

    def check(self, name: str, run: LevelRun, update: bool = False) -> str | None:
        """None when ``run`` matches the golden ``name`` (or was recorded), else why not."""
        new = golden_record(run)
        old = self.entries.get(name)
        if update:
            if old != new:
                self.entries[name] = new
                self.changed.add(name)
            return None
        if old is None:
            return (f"no golden hash {name!r} in {self.path}; run pytest with {UPDATE_FLAG} "
                    "to record it (then commit the file)")
        if old["state_hash"] != new["state_hash"]:
            return (f"state hash of {name!r} changed: {old['state_hash'][:12]} -> "
                    f"{new['state_hash'][:12]} ({explain_change(old, new)}); if the change "
                    f"is intended, run pytest with {UPDATE_FLAG} and commit {self.path.name}")
        return None

    def save(self) -> None:
        """Write the file atomically, names sorted, if anything changed."""
        from game.core.files import atomic_write_text

        if self.changed:
            text = json.dumps(dict(sorted(self.entries.items())), indent=2, sort_keys=True)
            atomic_write_text(self.path, text + "\n")
