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
Optional ``level`` and ``level_hash`` (``play --record`` writes both) name the level
it was played on (a shipped name such as ``space/level2``, or the file's path) and
the SHA-256 of that file's bytes (:func:`level_hash`, 16 hex digits): a replay on
another level, or on the file changed since, warns (:func:`level_mismatch`), and
``play --replay FILE`` without a LEVEL replays the level it names.
Each further line changes the key state at the start of simulation step ``tick`` (0
is the first step): keys in ``down`` become held and count as pressed in that step,
keys in ``up`` are released, ``axes`` set axis values that hold until changed. Ticks
must not decrease, nor pass ``MAX_TICKS`` (``simulate --ticks``' own limit). Blank
lines and lines starting with ``#`` are ignored.

Only ``\\n`` ends a line (a form feed or U+2028 is a character of the line); a UTF-8
BOM at the start is skipped; numbers that are integers in the format (``version``,
``tick_rate``, ``tick``, ``seed``) must be JSON integers, not ``1.0`` or ``true``. A
file is read a line at a time and bounded: ``MAX_FILE_BYTES``, ``MAX_LINE_BYTES`` per
line, ``MAX_LINES`` lines, ``MAX_NAMES`` different key and axis names of at most
``MAX_NAME_CHARS`` printable characters (the Limits table of docs/levels.md).
"""

from __future__ import annotations

import codecs
import itertools
import json
import os
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

from game.core.clock import MAX_TICKS, TICK_RATE
from game.core.errors import UserError

FORMAT = "retro3d-inputs"
VERSION = 1
MAX_FILE_BYTES = 16 * 1024 * 1024  # bytes; 250,000 changes of 60 bytes and more
MAX_LINE_BYTES = 4096  # bytes in one line (UTF-8); a change is a line
MAX_LINES = 250_000  # lines; a change every tick for 69 minutes, every 2 s for 5 days
MAX_NAMES = 256  # different key and axis names in one file (pygame has about 230 keys)
MAX_NAME_CHARS = 32  # characters in one key or axis name ("left shift", "move_x")
_LINE_KEYS = frozenset(("tick", "down", "up", "axes"))
JSON_SPACE = " \t\r\n"  # what JSON calls whitespace: form feed and U+2028 are not
AXIS_DECIMALS = 4  # decimal places an axis keeps, live and in the file alike
MAX_LEVEL_CHARS = 4096  # characters of the header's level name (a path)
HASH_DIGITS = 16  # hex digits of a level's content hash (64 bits of its SHA-256)
_FRESH = object()  # InputState's axes given none: a new empty dict


@dataclass(frozen=True, init=False)
class InputState:
    """The keys and axes of one tick."""

    held: frozenset[str] = frozenset()
    pressed: frozenset[str] = frozenset()  # went down at the start of this tick
    released: frozenset[str] = frozenset()  # went up at the start of this tick
    axes: Mapping[str, float] = field(default_factory=dict)

    def __init__(self, held: frozenset[str] = frozenset(), pressed: frozenset[str] = frozenset(),
                 released: frozenset[str] = frozenset(), axes: Mapping[str, float] = _FRESH):
        # the frozen dataclass's __init__ in one update, not a setattr a field (2 a step)
        self.__dict__.update(held=held, pressed=pressed, released=released,
                             axes={} if axes is _FRESH else axes)

    def down(self, *keys: str) -> bool:
        """True when any of ``keys`` is held."""
        return any(k in self.held for k in keys)

    def hit(self, *keys: str) -> bool:
        """True when any of ``keys`` went down this tick."""
        return any(k in self.pressed for k in keys)

    def axis(self, name: str) -> float:
        """An axis value in [-1, 1], 0 when absent."""
        return float(self.axes.get(name, 0.0))


def _file_lines(f, name: str):
    """(number, text) of each line of a binary file, split at \\n only, bounded."""
    total = 0
    for n in itertools.count(1):
        raw = f.readline(MAX_LINE_BYTES + 2)  # + "\r\n"
        if not raw:
            return
        total += len(raw)
        if total > MAX_FILE_BYTES:  # the file grew while it was read
            raise UserError(f"{name}: over {MAX_FILE_BYTES} bytes, too large for an input file")
        if n == 1 and raw.startswith(codecs.BOM_UTF8):  # Notepad's BOM is not text
            raw = raw[len(codecs.BOM_UTF8):]
        body = raw.rstrip(b"\n").rstrip(b"\r")
        if len(body) > MAX_LINE_BYTES:
            raise UserError(f"{name}:{n}: line longer than {MAX_LINE_BYTES} bytes")
        try:
            yield n, body.decode("utf-8")
        except UnicodeDecodeError:
            raise UserError(f"{name}:{n}: not UTF-8 text") from None


def _text_lines(text: str, name: str):
    """(number, line) of text already read, with the limits of :func:`_file_lines`."""
    text = text.removeprefix("\ufeff")
    if len(text) > MAX_FILE_BYTES:
        raise UserError(f"{name}: over {MAX_FILE_BYTES} bytes, too large for an input file")
    for n, line in enumerate(text.split("\n"), 1):  # JSON lines end at \n, nothing else
        if len(line.encode("utf-8", "surrogatepass")) > MAX_LINE_BYTES + 1:
            raise UserError(f"{name}:{n}: line longer than {MAX_LINE_BYTES} bytes")
        yield n, line


def _json_object(name: str, n: int, line: str) -> dict:
    try:
        obj = json.loads(line)
    except json.JSONDecodeError as exc:
        raise UserError(f"{name}:{n}: not JSON ({exc.msg})") from None
    except RecursionError:
        raise UserError(f"{name}:{n}: JSON nested too deeply") from None
    except ValueError:  # an integer of more than 4300 digits
        raise UserError(f"{name}:{n}: a number too long to read") from None
    if not isinstance(obj, dict):
        raise UserError(f"{name}:{n}: expected a JSON object")
    return obj


def _whole(value) -> bool:
    """True for a JSON integer: not true/false (a bool is an int) and not 1.0."""
    return isinstance(value, int) and not isinstance(value, bool)


def _good_name(key) -> bool:
    return isinstance(key, str) and 0 < len(key) <= MAX_NAME_CHARS and key.isprintable()


def _shown(value) -> str:
    """A value from the file, short, quoted unless plain, control characters escaped."""
    if isinstance(value, str) and re.fullmatch(r"[A-Za-z0-9_]{1,40}", value):
        return value
    if isinstance(value, str | int | float | bool) or value is None:
        text = json.dumps(value)
    else:
        text = f"a JSON {type(value).__name__}"
    return text if len(text) <= 40 else text[:37] + "..."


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

    def __init__(self, changes: dict[int, tuple] | None = None):
        """``changes``: tick -> (keys down, keys up, {axis: value})."""
        self.changes = changes or {}
        self.tracker = InputTracker()
        self.seed: int | None = None  # the seed the recording was played with, if known
        self.level: str | None = None  # the level it was played on, if the header says
        self.level_hash: str | None = None  # that level file's content hash, if known

    @classmethod
    def load(cls, path: str | os.PathLike) -> InputScript:
        """Read an input file; a bad one raises UserError naming the file and line.

        The file is read a line at a time, each line at most ``MAX_LINE_BYTES``, so no
        file (a 100 MB line, /dev/zero) is ever held whole in memory.
        """
        path = Path(path)
        try:
            if path.exists() and not path.is_dir() and not path.is_file():
                # a device or a pipe: /dev/zero would be read until memory runs out
                raise UserError(f"{path}: not a regular file (a device or a pipe?)")
            size = path.stat().st_size
            if size > MAX_FILE_BYTES:
                raise UserError(f"{path}: {size} bytes, an input file may have {MAX_FILE_BYTES}")
            with open(path, "rb") as f:
                return cls._parse_lines(_file_lines(f, str(path)), str(path))
        except FileNotFoundError:
            raise UserError(f"{path}: input file not found") from None
        except IsADirectoryError:
            raise UserError(f"{path}: is a folder, not an input file") from None
        except OSError as exc:
            raise UserError(f"{path}: cannot read input file ({exc.strerror or exc})") from None

    @classmethod
    def parse(cls, text: str, name: str = "<inputs>") -> InputScript:
        """Parse the JSON-lines format described in this module's docstring."""
        return cls._parse_lines(_text_lines(text, name), name)

    @classmethod
    def _parse_lines(cls, lines: Iterable[tuple[int, str]], name: str) -> InputScript:
        """Parse numbered lines; every limit of the format is enforced here."""
        lines = ((n, ln.strip(JSON_SPACE)) for n, ln in lines)
        lines = ((n, ln) for n, ln in lines if ln and not ln.startswith("#"))
        first = next(lines, None)
        if first is None:
            raise UserError(f"{name}: empty input file (expected a header line)")
        at = f"{name}:{first[0]}"
        header = _json_object(name, *first)
        if header.get("format") != FORMAT:
            raise UserError(f"{at}: format: expected {FORMAT!r}")
        if not _whole(header.get("version")) or header["version"] != VERSION:
            raise UserError(f"{at}: version: expected the integer {VERSION}")
        rate = header.get("tick_rate", TICK_RATE)  # optional; ticks only mean this rate
        if not _whole(rate) or rate != TICK_RATE:
            raise UserError(f"{at}: tick_rate: expected {TICK_RATE}, got {_shown(rate)}")
        seed = header.get("seed")
        if seed is not None and not (_whole(seed) and 0 <= seed < 2**63):
            raise UserError(f"{at}: seed: expected a whole number >= 0")
        level = header.get("level")
        if level is not None and not (isinstance(level, str) and 0 < len(level) <= MAX_LEVEL_CHARS
                                      and level.isprintable()):
            raise UserError(f"{at}: level: expected a level name or path (printable text of "
                            f"1 to {MAX_LEVEL_CHARS} characters)")
        digest = header.get("level_hash")
        if digest is not None and not (isinstance(digest, str)
                                       and re.fullmatch(r"[0-9a-f]{16,64}", digest)):
            raise UserError(f"{at}: level_hash: expected 16 to 64 lowercase hex digits")
        # tick -> (keys down, keys up, axes); names interned, so MAX_LINES changes stay
        # within some 150 MB
        changes: dict[int, tuple[dict, dict, dict]] = {}
        names: dict[str, str] = {}  # every key and axis name, interned: a file has few

        def name_of(key, n: int, what: str) -> str:
            if type(key) is str and key in names:
                return names[key]
            if not _good_name(key):
                raise UserError(f"{name}:{n}: {what}: expected key names (text of 1 to "
                                f"{MAX_NAME_CHARS} printable characters)")
            if len(names) >= MAX_NAMES:
                raise UserError(f"{name}:{n}: over {MAX_NAMES} different key and axis "
                                "names, too many for an input file")
            names[key] = key
            return key

        last, count = -1, 1
        for n, ln in lines:
            count += 1
            if count > MAX_LINES:
                raise UserError(f"{name}:{n}: over {MAX_LINES} lines, too many for an input file")
            obj = _json_object(name, n, ln)
            if not obj.keys() <= _LINE_KEYS:
                unknown = sorted(set(obj) - _LINE_KEYS)[0]
                raise UserError(f"{name}:{n}: {_shown(unknown)}: unknown key")
            tick = obj.get("tick")
            if not _whole(tick) or not 0 <= tick <= MAX_TICKS:  # simulate's own cap
                raise UserError(f"{name}:{n}: tick: expected a whole number from 0 to "
                                f"{MAX_TICKS}")
            if tick < last:
                raise UserError(f"{name}:{n}: tick: {tick} comes after tick {last}")
            last = tick
            # lines of one tick are consecutive: merged into one change, in place (each
            # name once: a key pressed twice in a tick is pressed once), so any number of
            # lines on one tick costs linear time
            d, u, a = changes.get(tick) or changes.setdefault(tick, ({}, {}, {}))
            for key, into in (("down", d), ("up", u)):
                val = obj.get(key, ())
                if not isinstance(val, list | tuple):
                    raise UserError(f"{name}:{n}: {key}: expected a list of key names")
                into.update(dict.fromkeys(name_of(k, n, key) for k in val))
            axes = obj.get("axes", {})
            if not isinstance(axes, dict) or not all(
                type(v) in (int, float) and -1 <= v <= 1 for v in axes.values()
            ):
                raise UserError(f"{name}:{n}: axes: expected names mapped to numbers in [-1, 1]")
            a.update({name_of(k, n, "axes"): v for k, v in axes.items()})
        script = cls({t: (list(d), list(u), a) for t, (d, u, a) in changes.items()})
        script.seed = seed
        script.level, script.level_hash = level, digest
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

    def __init__(self, tick_rate: int, seed: int | None = None, level: str | None = None,
                 level_hash: str | None = None):
        """``level`` and ``level_hash`` (see :func:`level_hash`) name the level played."""
        header = {"format": FORMAT, "version": VERSION, "tick_rate": tick_rate}
        if seed is not None:
            header["seed"] = int(seed)
        if level is not None:
            header["level"] = str(level)
        if level_hash is not None:
            header["level_hash"] = str(level_hash)
        self.lines = [json.dumps(header)]
        self.full = False  # True once MAX_LINES are recorded: later changes are dropped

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
            if len(self.lines) >= MAX_LINES:  # a longer file could not be read back
                if not self.full:
                    from game.core.errors import warn

                    warn(f"input recording stopped at tick {tick}: an input file holds at "
                         f"most {MAX_LINES} lines")
                self.full = True
                return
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


def level_hash(path: str | os.PathLike) -> str | None:
    """The content hash a recording keeps of its level: the first ``HASH_DIGITS`` hex
    digits of the SHA-256 of the file's bytes (None when it cannot be read)."""
    import hashlib

    try:
        data = Path(path).read_bytes()
    except OSError:
        return None
    return hashlib.sha256(data).hexdigest()[:HASH_DIGITS]


def recorded_name(path) -> str:
    """How a recording names its level: the shipped name (``space/level2``), else the
    file's absolute path."""
    from game.core.paths import shipped_level_name

    return shipped_level_name(path) or str(Path(path).resolve())


def level_mismatch(script: InputScript, name: str, path, where: str) -> str | None:
    """The one warning line when ``script`` was recorded on another level than the file
    ``path`` (named ``name`` by the user), or on that file as it was before; None when
    it matches or the recording does not say (an old file without the header's level).

    The content hash decides when the recording has one: the same bytes under another
    name or path are the same level.
    """
    same = script.level is not None and _same_level(script.level, name, path)
    if script.level_hash is not None:
        digest = level_hash(path)
        if digest is None or digest[:HASH_DIGITS] == script.level_hash[:HASH_DIGITS]:
            return None
        if same:
            return (f"{where}: recorded on {script.level} as its file was then; the file "
                    "has changed since, so the replay may not be the run recorded")
    elif script.level is None or same:
        return None
    return (f"{where}: recorded on {script.level or 'another level'}, replayed on {name}: "
            "the replay is not the run recorded")


def _same_level(recorded: str, name: str, path) -> bool:
    from game.core.paths import level_path

    if recorded == name:
        return True
    try:
        return level_path(recorded).resolve() == Path(path).resolve()
    except OSError:
        return False
