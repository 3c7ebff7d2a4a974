"""Best scores and times per level, kept in the user data folder as JSON.

``progress.json`` in :func:`game.ui.paths.data_dir`: ``{"levels": {KEY: {"best_score":
N, "best_time": S}}}`` where KEY is the level's path relative to the repository's
``levels/`` folder (``space/level1.toml``) or, for a level elsewhere, its absolute
path. ``best_time`` is the shortest won run in game seconds. Written atomically after
every finished level; an unreadable file is one warning line and a fresh start (the
old file is replaced only when a new best is saved).

The score of a level: the space avatar's score; in the troll game 100 points per
troll killed. A chain of levels (``next``) adds its levels' scores up.
"""

from __future__ import annotations

import json
import sys
from dataclasses import dataclass, field
from pathlib import Path

from game.core.paths import LEVELS_DIR
from game.ui.paths import data_dir

FILE_NAME = "progress.json"
MAX_BYTES = 4 * 1024 * 1024  # bytes; a best score per level is some 80
LEVELS = LEVELS_DIR


def level_key(path) -> str:
    path = Path(path).resolve()
    try:
        return path.relative_to(LEVELS).as_posix()
    except ValueError:
        return str(path)


def level_score(world) -> int:
    """The score of this level so far (read-only: the world is not touched)."""
    if world.game == "troll":
        from game.troll.hud import score

        return score(world)
    avatars = world.objects_of("avatar")
    if avatars:
        return int(avatars[0].score)
    rules = getattr(world, "rules", None)  # a dead avatar has left the world
    avatar = getattr(rules, "avatar", None)
    return int(getattr(avatar, "score", 0))


@dataclass
class Progress:
    """The best results per level and the file they live in."""

    path: Path
    levels: dict = field(default_factory=dict)

    @classmethod
    def load(cls, path: Path | None = None, warn=None) -> Progress:
        path = Path(path) if path is not None else data_dir() / FILE_NAME
        warn = warn or (lambda line: print(line, file=sys.stderr))
        from game.core.files import read_bounded

        try:
            data = json.loads(read_bounded(path, MAX_BYTES).decode("utf-8"))
            levels = data["levels"]
            if not isinstance(levels, dict):
                raise ValueError("levels: expected an object")
            clean = {}
            for key, rec in levels.items():
                if isinstance(rec, dict):
                    clean[str(key)] = {k: v for k, v in rec.items()
                                       if k in ("best_score", "best_time")
                                       and isinstance(v, int | float) and not isinstance(v, bool)}
            return cls(path, clean)
        except FileNotFoundError:
            return cls(path)
        except (OSError, ValueError, KeyError, TypeError, RecursionError) as exc:
            warn(f"warning: {path}: cannot read the best scores ({exc}); starting afresh")
            return cls(path)

    def best(self, level_path) -> dict:
        return dict(self.levels.get(level_key(level_path), {}))

    def record(self, level_path, score: int, seconds: float | None) -> list[str]:
        """Note a finished level (``seconds`` only for a win); returns what was beaten."""
        rec = self.levels.setdefault(level_key(level_path), {})
        beaten = []
        if score > rec.get("best_score", -1):
            rec["best_score"] = int(score)
            beaten.append("score")
        if seconds is not None and seconds < rec.get("best_time", float("inf")):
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


def format_time(seconds: float) -> str:
    m, s = divmod(float(seconds), 60.0)
    return f"{int(m)}:{s:04.1f}"
