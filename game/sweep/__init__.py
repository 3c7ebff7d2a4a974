"""Seed sweeps: every (level, seed) pair played by a bot, one result line per run.

``python -m game sweep`` is the command; this package is its engine, usable from
Python too (tuning a level's difficulty, a test suite's own sweep)::

    from game.sweep import make_tasks, run_local, level_table

    rows = list(run_local(make_tasks(["space/level1"], range(32), "pilot", 3600), workers=2))
    for entry in level_table(rows):
        print(entry["level"], entry["won_pct"], entry["median_ticks"])

A run (:func:`run_task`) builds the level with the seed, lets the bot (made with the
same seed) play until the level is won or lost or ``tick_limit`` steps have run, and
returns a row: ``level``, ``seed``, ``bot``, ``tick_limit``, ``outcome`` (``won``,
``lost``, ``running`` when the limit came first, or ``error``), ``ticks`` (to the
outcome, or to the limit), ``score``, ``state_hash`` and ``wall_s`` (seconds the run
took). An exception in a game's code or a bot is caught: the row's outcome is
``error`` and its ``error`` says what was raised; the sweep goes on.

Runs are independent and deterministic, so the rows are the same, line for line
apart from ``wall_s``, whether one process runs them, a pool of K
(:func:`run_local`), or a Dask cluster (:func:`game.sweep.dask.run_dask`); every
runner yields them in task order. A results file is appended to a line at a time,
and :func:`resume` tells which tasks a file already holds, so an interrupted sweep
picks up where it stopped.
"""

from __future__ import annotations

import json
import math
import os
import statistics
import time
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path

from game.core.errors import UserError

FIELDS = ("level", "seed", "bot", "tick_limit", "outcome", "ticks", "score", "state_hash",
          "wall_s")  # a row's keys, in order (an error row adds "error")
OUTCOMES = ("won", "lost", "running", "error")
DEFAULT_TICKS = 3600  # ticks (one minute of game time) a run may take at most
ERROR_CHARS = 300  # characters of an exception's message kept in its row


@dataclass(frozen=True)
class Task:
    """One run: the level as the user named it, the file it is, the seed, bot and limit."""

    level: str  # as given (a shipped name such as space/level1, or a path)
    path: str  # the level file, absolute (a worker elsewhere opens the same file)
    seed: int
    bot: str
    tick_limit: int

    @property
    def key(self) -> tuple:
        """What identifies the run in a results file."""
        return (self.level, self.seed, self.bot, self.tick_limit)


def check_levels(levels: Iterable[str], bot: str) -> list[tuple[str, Path]]:
    """(name, path) of each LEVEL argument; UserError for a bad level or an unknown bot."""
    from game.core.bots import bot_factory
    from game.core.level import load_level
    from game.core.paths import level_path

    out = []
    for ref in levels:
        path = level_path(ref)
        if not path.is_file():
            raise UserError(f"{ref}: no such level file or shipped level name "
                            "(python -m game levels lists them)")
        level = load_level(path)  # a bad level stops the sweep before it starts
        bot_factory(level.spec, bot)
        out.append((str(ref), path.resolve()))
    return out


def make_tasks(levels: Iterable[str], seeds: Iterable[int], bot: str,
               tick_limit: int = DEFAULT_TICKS) -> list[Task]:
    """Every (level, seed) pair, level by level, seeds in order; the levels are checked."""
    seeds = list(seeds)
    return [Task(name, str(path), int(seed), bot, int(tick_limit))
            for name, path in check_levels(levels, bot) for seed in seeds]


_LEVELS: dict[tuple, object] = {}  # (path, mtime, size) -> Level, per process


def _level(path: str):
    from game.core.level import load_level

    stat = os.stat(path)
    key = (path, stat.st_mtime_ns, stat.st_size)
    if key not in _LEVELS:
        if len(_LEVELS) > 64:
            _LEVELS.clear()
        _LEVELS[key] = load_level(path)
    return _LEVELS[key]


def run_task(task: Task) -> dict:
    """Play one run and return its row (an ``error`` row if the game or bot raised)."""
    from game.core.bots import BotDriver, make_bot
    from game.core.statehash import state_hash

    start = time.perf_counter()
    row = {"level": task.level, "seed": task.seed, "bot": task.bot,
           "tick_limit": task.tick_limit}
    world = None
    try:
        level = _level(task.path)
        world = level.build(task.seed)
        policy = make_bot(level.spec, task.bot, task.seed)
        BotDriver(world, policy, name=task.bot).run(task.tick_limit)
        row.update(outcome=world.outcome, ticks=world.tick, score=level.spec.level_score(world),
                   state_hash=state_hash(world))
    except Exception as exc:  # a plugin's bug is this run's result, not the sweep's end
        text = f"{type(exc).__name__}: {exc}"
        row.update(outcome="error", ticks=world.tick if world is not None else 0, score=None,
                   state_hash=None, error=text[:ERROR_CHARS])
    row["wall_s"] = round(time.perf_counter() - start, 3)
    return {k: row[k] for k in (*FIELDS, "error") if k in row}


def run_local(tasks: list[Task], workers: int = 1) -> Iterator[dict]:
    """The rows of ``tasks`` in order: in this process (1 worker) or a pool of ``workers``."""
    if workers <= 1 or len(tasks) <= 1:
        for task in tasks:
            yield run_task(task)
        return
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    # forkserver: the workers start from a clean interpreter, whatever this one holds
    # (a GL context, threads); each imports the engine once and keeps its levels loaded
    ctx = multiprocessing.get_context("forkserver")
    with ProcessPoolExecutor(max_workers=min(workers, len(tasks)), mp_context=ctx) as pool:
        yield from pool.map(run_task, tasks)


def default_workers() -> int:
    """Every core this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


# -- results files ---------------------------------------------------------------------
def row_line(row: dict) -> str:
    return json.dumps(row, separators=(", ", ": "))


def read_results(path: str | os.PathLike) -> list[dict]:
    """The rows of a results file; a line cut short at the end (an interrupted write) is
    left out; any other line that is not a row is a UserError naming the line."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        return []
    except (OSError, UnicodeDecodeError) as exc:
        raise UserError(f"{path}: cannot read the results file ({exc})") from None
    lines = text.split("\n")
    rows = []
    for n, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            row = json.loads(line)
        except json.JSONDecodeError:
            if n == len(lines):  # the last line, without its newline: cut short
                break
            raise UserError(f"{path}:{n}: not a sweep result line (JSON)") from None
        if not isinstance(row, dict) or not all(k in row for k in FIELDS):
            raise UserError(f"{path}:{n}: not a sweep result line (expected the keys "
                            f"{', '.join(FIELDS)})")
        rows.append(row)
    return rows


def resume(path: str | os.PathLike, tasks: list[Task]) -> tuple[list[dict], list[Task]]:
    """(rows the file holds for ``tasks``, in task order; the tasks still to run).

    A line cut short at the end of the file is removed from it, so that appending
    goes on from a whole line.
    """
    path = Path(path)
    if path.is_file():
        data = path.read_bytes()
        if data and not data.endswith(b"\n"):
            with open(path, "r+b") as f:
                f.truncate(data.rfind(b"\n") + 1)
    done = {(r["level"], r["seed"], r["bot"], r["tick_limit"]): r for r in read_results(path)}
    have = [done[t.key] for t in tasks if t.key in done]
    return have, [t for t in tasks if t.key not in done]


# -- the table -------------------------------------------------------------------------
def _p90(values: list[int]) -> int:
    """The 90th percentile by nearest rank: 9 in 10 runs took at most this long."""
    ordered = sorted(values)
    return ordered[max(0, math.ceil(0.9 * len(ordered)) - 1)]


def level_table(rows: Iterable[dict]) -> list[dict]:
    """One entry per level (in the order the rows first name them), as data.

    Each entry: ``level``, ``runs``, the counts ``won``, ``lost``, ``running``
    (unfinished at the limit) and ``error``, ``won_pct`` and ``lost_pct`` (of the
    runs), ``median_ticks`` and ``p90_ticks`` to the outcome over the won and lost
    runs (None without any), and the score's ``score_min``, ``score_median`` and
    ``score_max`` over the runs that did not fail (None without any).
    """
    by_level: dict[str, list[dict]] = {}
    for row in rows:
        by_level.setdefault(row["level"], []).append(row)
    out = []
    for level, runs in by_level.items():
        counts = {o: sum(r["outcome"] == o for r in runs) for o in OUTCOMES}
        ended = [r["ticks"] for r in runs if r["outcome"] in ("won", "lost")]
        scores = [r["score"] for r in runs if r["outcome"] != "error" and r["score"] is not None]
        n = len(runs)
        out.append({
            "level": level, "runs": n, **counts,
            "won_pct": round(100.0 * counts["won"] / n, 1),
            "lost_pct": round(100.0 * counts["lost"] / n, 1),
            "median_ticks": statistics.median(ended) if ended else None,
            "p90_ticks": _p90(ended) if ended else None,
            "score_min": min(scores) if scores else None,
            "score_median": statistics.median(scores) if scores else None,
            "score_max": max(scores) if scores else None,
        })
    return out


def format_table(entries: list[dict]) -> list[str]:
    """The table as text lines, one per level."""
    head = ("level", "runs", "won %", "lost %", "unfin.", "errors", "median ticks",
            "p90 ticks", "score min/median/max")

    def shown(v):
        return "-" if v is None else (f"{v:g}" if isinstance(v, float) else str(v))

    body = [(e["level"], str(e["runs"]), f"{e['won_pct']:.1f}", f"{e['lost_pct']:.1f}",
             str(e["running"]), str(e["error"]), shown(e["median_ticks"]),
             shown(e["p90_ticks"]),
             "/".join(shown(e[k]) for k in ("score_min", "score_median", "score_max")))
            for e in entries]
    widths = [max(len(r[i]) for r in [head, *body]) for i in range(len(head))]
    return ["  ".join(c.ljust(w) if i == 0 else c.rjust(w)
                      for i, (c, w) in enumerate(zip(r, widths, strict=True)))
            for r in [head, *body]]
