"""Input as data: one key-state snapshot per tick, and the input file format.

Objects read ``world.input`` (an :class:`InputState`), never pygame. In play the
snapshots are built from pygame events; in tests and ``simulate`` they come from an
input file. Key names are pygame's ``pygame.key.name()`` names: ``"up"``, ``"left"``,
``"space"``, ``"w"``, ``"left shift"``, ``"f5"``. Axes are named floats in [-1, 1]
(``"move_x"``, ``"move_y"``, ``"look_x"`` ...) from a gamepad.

Input file format, version 1 (JSON lines, UTF-8)::

    {"format": "retro3d-inputs", "version": 1, "tick_rate": 60}
    {"tick": 0, "down": ["up"]}
    {"tick": 45, "down": ["space"], "up": ["up"]}
    {"tick": 46, "up": ["space"], "axes": {"move_x": 0.5}}

The first line is the header; its ``tick_rate``, when given, must be the simulation's
(``game.core.clock.TICK_RATE``), since tick numbers mean times only at that rate. An
optional ``seed`` (``play --record`` writes the one it played with) is the seed a
replay uses unless ``--seed`` says otherwise, so a recording replays as it was played.
Each further line changes the key state at the start of simulation step ``tick`` (0
is the first step): keys in ``down`` become held and count as pressed in that step,
keys in ``up`` are released, ``axes`` set axis values that hold until changed. Ticks
must not decrease. Blank lines and lines starting with ``#`` are ignored.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

from game.core.clock import TICK_RATE
from game.core.errors import UserError

FORMAT = "retro3d-inputs"
VERSION = 1
MAX_FILE_BYTES = 256 * 1024 * 1024  # bytes; a change every tick of a 10^6-tick run fits
AXIS_DECIMALS = 4  # decimal places an axis keeps, live and in the file alike


@dataclass(frozen=True)
class InputState:
    """The keys and axes of one tick."""

    held: frozenset[str] = frozenset()
    pressed: frozenset[str] = frozenset()  # went down at the start of this tick
    released: frozenset[str] = frozenset()  # went up at the start of this tick
    axes: Mapping[str, float] = field(default_factory=dict)

    def down(self, *keys: str) -> bool:
        """True when any of ``keys`` is held."""
        return any(k in self.held for k in keys)

    def hit(self, *keys: str) -> bool:
        """True when any of ``keys`` went down this tick."""
        return any(k in self.pressed for k in keys)

    def axis(self, name: str) -> float:
        """An axis value in [-1, 1], 0 when absent."""
        return float(self.axes.get(name, 0.0))


class InputTracker:
    """Turns key changes into per-tick snapshots; the shared core of play and replay."""

    def __init__(self):
        self.held: set[str] = set()
        self.axes: dict[str, float] = {}
        self._pressed: set[str] = set()
        self._released: set[str] = set()

    def apply(self, down: Iterable[str] = (), up: Iterable[str] = (), axes=None) -> None:
        """Record key changes; they show in the next snapshot."""
        for key in down:
            if key not in self.held:
                self.held.add(key)
                self._pressed.add(key)
        for key in up:
            if key in self.held:
                self.held.discard(key)
                self._released.add(key)
        if axes:
            self.axes.update({k: float(v) for k, v in axes.items()})

    def snapshot(self) -> InputState:
        """The state for one tick; pressed/released are cleared after it."""
        state = InputState(
            frozenset(self.held),
            frozenset(self._pressed),
            frozenset(self._released),
            dict(self.axes),
        )
        self._pressed.clear()
        self._released.clear()
        return state


class InputScript:
    """Snapshots for successive ticks, read from an input file (or built in tests)."""

    def __init__(self, changes: dict[int, tuple[list[str], list[str], dict]] | None = None):
        self.changes = changes or {}
        self.tracker = InputTracker()
        self.seed: int | None = None  # the seed the recording was played with, if known

    @classmethod
    def load(cls, path: str | os.PathLike) -> InputScript:
        """Read an input file; a bad one raises UserError naming the file and line."""
        path = Path(path)
        try:
            if path.exists() and not path.is_dir() and not path.is_file():
                # a device or a pipe: /dev/zero would be read until memory runs out
                raise UserError(f"{path}: not a regular file (a device or a pipe?)")
            with open(path, "rb") as f:
                raw = f.read(MAX_FILE_BYTES + 1)
            if len(raw) > MAX_FILE_BYTES:
                raise UserError(f"{path}: over {MAX_FILE_BYTES} bytes, too large for an input file")
            text = raw.decode("utf-8")
        except FileNotFoundError:
            raise UserError(f"{path}: input file not found") from None
        except (OSError, UnicodeDecodeError) as exc:
            raise UserError(f"{path}: cannot read input file ({exc})") from None
        return cls.parse(text, str(path))

    @classmethod
    def parse(cls, text: str, name: str = "<inputs>") -> InputScript:
        """Parse the JSON-lines format described in this module's docstring."""
        lines = [(n, ln.strip()) for n, ln in enumerate(text.splitlines(), 1)]
        lines = [(n, ln) for n, ln in lines if ln and not ln.startswith("#")]
        if not lines:
            raise UserError(f"{name}: empty input file (expected a header line)")

        def load_line(n, ln):
            try:
                obj = json.loads(ln)
            except json.JSONDecodeError as exc:
                raise UserError(f"{name}:{n}: not JSON ({exc.msg})") from None
            except RecursionError:
                raise UserError(f"{name}:{n}: JSON nested too deeply") from None
            if not isinstance(obj, dict):
                raise UserError(f"{name}:{n}: expected a JSON object")
            return obj

        header = load_line(*lines[0])
        if header.get("format") != FORMAT:
            raise UserError(f"{name}:{lines[0][0]}: format: expected {FORMAT!r}")
        if header.get("version") != VERSION:
            raise UserError(f"{name}:{lines[0][0]}: version: expected {VERSION}")
        rate = header.get("tick_rate", TICK_RATE)  # optional; ticks only mean this rate
        if rate != TICK_RATE or isinstance(rate, bool):
            raise UserError(f"{name}:{lines[0][0]}: tick_rate: expected {TICK_RATE}, got {rate!r}")
        seed = header.get("seed")
        if seed is not None and (
            not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed < 2**63
        ):
            raise UserError(f"{name}:{lines[0][0]}: seed: expected a whole number >= 0")
        changes: dict[int, tuple[list[str], list[str], dict]] = {}
        last = -1
        for n, ln in lines[1:]:
            obj = load_line(n, ln)
            unknown = set(obj) - {"tick", "down", "up", "axes"}
            if unknown:
                raise UserError(f"{name}:{n}: {sorted(unknown)[0]}: unknown key")
            tick = obj.get("tick")
            if not isinstance(tick, int) or isinstance(tick, bool) or tick < 0:
                raise UserError(f"{name}:{n}: tick: expected a whole number >= 0")
            if tick < last:
                raise UserError(f"{name}:{n}: tick: {tick} comes after tick {last}")
            last = tick
            down, up, axes = obj.get("down", []), obj.get("up", []), obj.get("axes", {})
            for key, val in (("down", down), ("up", up)):
                if not isinstance(val, list) or not all(isinstance(k, str) for k in val):
                    raise UserError(f"{name}:{n}: {key}: expected a list of key names")
            if not isinstance(axes, dict) or not all(
                isinstance(v, int | float) and not isinstance(v, bool) and -1 <= v <= 1
                for v in axes.values()
            ):
                raise UserError(f"{name}:{n}: axes: expected names mapped to numbers in [-1, 1]")
            d, u, a = changes.setdefault(tick, ([], [], {}))
            d.extend(down)
            u.extend(up)
            a.update(axes)
        script = cls(changes)
        script.seed = seed
        return script

    def snapshot(self, tick: int) -> InputState:
        """The state for step ``tick``; call once per tick, in increasing order."""
        change = self.changes.get(tick)
        if change is not None:
            self.tracker.apply(*change)
        return self.tracker.snapshot()

    @property
    def last_tick(self) -> int:
        """The last tick with a change (-1 for none)."""
        return max(self.changes, default=-1)


def recording_ticks(script: InputScript) -> int:
    """How many steps a recording covers.

    A file from ``play --record`` ends with an empty change at the tick the session
    stopped (that many steps ran); any other file covers its last change's step too.
    """
    last = script.last_tick
    if last < 0:
        return 0
    down, up, axes = script.changes[last]
    return last if not (down or up or axes) else last + 1


class InputRecorder:
    """Writes the changes of a live session as an input file (``play --record``)."""

    def __init__(self, tick_rate: int, seed: int | None = None):
        header = {"format": FORMAT, "version": VERSION, "tick_rate": tick_rate}
        if seed is not None:
            header["seed"] = int(seed)
        self.lines = [json.dumps(header)]

    def record(self, tick: int, down=(), up=(), axes=None) -> None:
        """Note the changes that apply from step ``tick`` on."""
        entry: dict = {"tick": tick}
        if down:
            entry["down"] = sorted(down)
        if up:
            entry["up"] = sorted(up)
        if axes:
            entry["axes"] = {k: round(float(v), AXIS_DECIMALS) for k, v in sorted(axes.items())}
        if len(entry) > 1:
            self.lines.append(json.dumps(entry))

    def save(self, path: str | os.PathLike, end_tick: int | None = None) -> None:
        """Write the file atomically (temporary file, fsync, rename).

        ``end_tick`` (the steps the session ran) ends the file with an empty change
        at that tick, so a replay knows how long the recording is (see
        :func:`recording_ticks`).
        """
        from game.core.files import atomic_write_text

        lines = list(self.lines)
        if end_tick is not None:
            lines.append(json.dumps({"tick": int(end_tick)}))
        atomic_write_text(path, "\n".join(lines) + "\n")


class LiveInput:
    """Key changes from a live session, turned into per-tick snapshots.

    The play loop calls ``key_down``/``key_up``/``set_axes`` from pygame events; the
    changes apply from the next tick on. A tap shorter than a tick is held for one
    tick and released on the next, so it is never lost. With a recorder every
    change is written with the tick it applied at, and replaying that file through
    :class:`InputScript` gives identical snapshots.
    """

    def __init__(self, recorder: InputRecorder | None = None):
        self.tracker = InputTracker()
        self.recorder = recorder
        self._events: list[tuple[bool, str]] = []  # (is_down, key), in arrival order
        self._axes: dict[str, float] = {}
        self._deferred: list[str] = []  # taps to release at the next tick

    def key_down(self, key: str) -> None:
        self._events.append((True, key))

    def key_up(self, key: str) -> None:
        self._events.append((False, key))

    def set_axes(self, axes: dict[str, float]) -> None:
        self._axes.update(axes)

    def snapshot(self, tick: int) -> InputState:
        """The state for step ``tick``: the changes since the last call apply now."""
        before = set(self.tracker.held)
        held = before - set(self._deferred)
        went_down: list[str] = []
        deferred: list[str] = []
        for is_down, key in self._events:
            if is_down and key not in held:
                held.add(key)
                went_down.append(key)
            elif not is_down and key in held:
                if key in went_down:
                    deferred.append(key)
                else:
                    held.discard(key)
        down = [k for k in went_down if k not in before]
        up = sorted(before - held)
        # rounded as the recorder writes them, so the live run and its replay see one value
        axes = {k: round(float(v), AXIS_DECIMALS) for k, v in self._axes.items()}
        axes = {k: v for k, v in axes.items() if self.tracker.axes.get(k) != v}
        self._events, self._axes, self._deferred = [], {}, deferred
        if self.recorder is not None:
            self.recorder.record(tick, down, up, axes)
        self.tracker.apply(down, up, axes)
        return self.tracker.snapshot()
