"""Best scores and times per level, kept in the user data folder as JSON.

``progress.json`` in :func:`game.ui.paths.data_dir`: ``{"levels": {KEY: {"best_score":
N, "best_time": S, "played": R}}}`` where KEY is a shipped level's ``GAME/FILE``
(``space/level1.toml``, ``marble/level2.toml``: the same wherever the game is
installed, a checkout or site-packages) or, for a level elsewhere, its absolute path.
``best_time`` is the shortest won run in game seconds, ``best_score`` the highest score of a won run
(a score of 0 is no best), ``played`` how many runs of the level ended, won or lost.
Only a win sets a best: a loss counts as played and beats nothing. Play-tests (the
editor's F5, ``play --playtest``) and its temporary files (``.playtest-*.toml``)
are never recorded (:func:`kept`). Written atomically after every finished level; an
unreadable file is one warning line and a fresh start (the old file is replaced only
when a new best is saved).

The score of a level is what its game's spec says (``GameSpec.score``, through
``spec.level_score(world)``); a game without a score hook scores 0. A chain of levels
(``next``) adds its levels' scores up.
"""

from __future__ import annotations

import json
import sys
from dataclasses import dataclass, field
from pathlib import Path

from game.core.clock import DT, MAX_TICKS
from game.core.paths import LEVELS_DIR, shipped_level_name
from game.ui.paths import data_dir

FILE_NAME = "progress.json"
MAX_BYTES = 4 * 1024 * 1024  # bytes; a best score per level is some 80
MAX_SCORE = 10**12  # points; more is no score a level gives, and would not fit the HUD
MAX_SECONDS = MAX_TICKS * DT  # s; the longest run, about 46 hours of game time
MAX_KEY_CHARS = 4096  # characters of a level's key (a path)
RECORD_FIELDS = ("best_score", "best_time", "played")
PLAYTEST_PREFIX = ".playtest-"  # the editor's temporary copies of the level it tests
LEVELS = LEVELS_DIR  # deprecated: the title screen asks the games' specs for their levels


def level_key(path) -> str:
    """The key of a level in progress.json: ``GAME/FILE`` for a shipped level, else its
    absolute path."""
    name = shipped_level_name(path)
    if name is not None:
        return f"{name}.toml"
    return str(Path(path).resolve())


def level_score(world) -> int:
    """The score of this level so far, by its game's ``score`` hook (read-only)."""
    spec = getattr(world, "spec", None)
    return spec.level_score(world) if spec is not None else 0


@dataclass
class Progress:
    """The best results per level and the file they live in."""

    path: Path
    levels: dict = field(default_factory=dict)

    @classmethod
    def load(cls, path: Path | None = None, warn=None) -> Progress:
        """The best results in the file; an unreadable file is a fresh start, a bad
        record (a score that is no whole number in range, a time that is not finite)
        is left out; either way one warning line, and the file stays until a save."""
        path = Path(path) if path is not None else data_dir() / FILE_NAME
        warn = warn or (lambda line: print(line, file=sys.stderr))
        from game.core.errors import escape_controls
        from game.core.files import read_bounded

        try:
            data = json.loads(read_bounded(path, MAX_BYTES).decode("utf-8"))
            levels = data["levels"]
            if not isinstance(levels, dict):
                raise ValueError("levels: expected an object")
        except FileNotFoundError:
            return cls(path)
        except (OSError, ValueError, KeyError, TypeError, RecursionError) as exc:
            text = str(exc)
            text = text if len(text) <= 200 else text[:197] + "..."
            warn(escape_controls(f"warning: {path}: cannot read the best scores ({text}); "
                                 "starting afresh"))
            return cls(path)
        clean, bad = {}, []
        for key, rec in levels.items():
            if not isinstance(rec, dict) or len(key) > MAX_KEY_CHARS:
                bad.append(f"levels: {_short(key)}: expected an object of best results")
                continue
            good = {}
            for field_name, value in rec.items():
                problem = _record_problem(field_name, value)
                if problem:
                    bad.append(f"levels: {_short(key)}: {field_name}: {problem}")
                elif field_name in RECORD_FIELDS:
                    good[field_name] = value
            clean[key] = good
        if bad:
            more = f" (and {len(bad) - 1} more)" if len(bad) > 1 else ""
            warn(escape_controls(f"warning: {path}: {bad[0]}{more}; left out (the file is "
                                 "kept until a new best is saved)"))
        return cls(path, clean)

    def best(self, level_path) -> dict:
        return dict(self.levels.get(level_key(level_path), {}))

    def record(self, level_path, score: int, seconds: float | None) -> list[str]:
        """Note a finished level (``seconds`` only for a win, None for a loss); returns
        what was beaten: ``"score"`` (a win's score above 0 and above the best) and
        ``"time"``. A loss counts as played and beats nothing."""
        rec = self.levels.setdefault(level_key(level_path), {})
        rec["played"] = min(MAX_SCORE, int(rec.get("played", 0)) + 1)
        if seconds is None:
            return []
        beaten = []
        if score > 0 and score > rec.get("best_score", 0):
            rec["best_score"] = int(score)
            beaten.append("score")
        if seconds < rec.get("best_time", float("inf")):
            rec["best_time"] = round(float(seconds), 3)
            beaten.append("time")
        return beaten

    def save(self) -> str | None:
        """Write atomically; an error line instead of an exception."""
        from game.core.files import atomic_write_text

        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            text = json.dumps({"levels": self.levels}, indent=1, sort_keys=True)
            atomic_write_text(self.path, text + "\n")
        except OSError as exc:
            return f"{self.path}: cannot save the best scores ({exc.strerror or exc})"
        return None


def _short(key: str) -> str:
    return repr(key) if len(key) <= 40 else repr(key[:37]) + "..."


def _record_problem(name: str, value) -> str | None:
    """Why a best result cannot be shown, or None (unknown fields are passed over)."""
    if name not in RECORD_FIELDS:
        return None
    if isinstance(value, bool) or not isinstance(value, int | float):
        return "expected a number"
    if name in ("best_score", "played"):
        if not isinstance(value, int) or not 0 <= value <= MAX_SCORE:
            return f"expected a whole number from 0 to {MAX_SCORE}"
    elif not 0 <= value <= MAX_SECONDS:  # false for nan too
        return f"expected seconds from 0 to {MAX_SECONDS:g}"
    return None


def kept(level_path) -> bool:
    """Whether a level's runs go into the best scores: not the editor's temporary
    play-test copies."""
    return not Path(level_path).name.startswith(PLAYTEST_PREFIX)


def format_time(seconds: float) -> str:
    """``1:05.3`` for 65.3 s; ``-:--.-`` for a time that is no finite number of seconds."""
    seconds = float(seconds)
    if not 0 <= seconds <= MAX_SECONDS:
        return "-:--.-"
    m, s = divmod(seconds, 60.0)
    return f"{int(m)}:{s:04.1f}"
