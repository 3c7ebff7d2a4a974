"""Difficulty by measurement: each shipped level's win rate and time to win, by its pilot.

``python -m game docs --measure`` plays every shipped level of the built-in games that
has a player (not a ``demo``) with the game's ``pilot`` bot on seeds 0 to
``SEEDS - 1`` and with ``idle`` on the first ``IDLE_SEEDS`` (a sweep, on every core),
and writes the rows into ``levels/difficulty.jsonl``: one sweep row per run (without
``wall_s``) with the ``level_hash`` of the file measured. docs/levels.md renders that
file (``python -m game docs`` reads it and runs nothing), and ``docs --check`` fails
when a level file changed since it was measured. Runs are deterministic, so a test
re-runs a few seeds and must find exactly the stored rows.
"""

from __future__ import annotations

import json
import statistics
from pathlib import Path

from game.core.clock import TICK_RATE
from game.core.errors import UserError, program
from game.core.paths import data_dir

MEASURE_FILE = data_dir("levels") / "difficulty.jsonl"
BOT = "pilot"
SEEDS = 64  # pilot runs per level
IDLE_SEEDS = 8  # idle runs per level (idle's play hardly depends on the seed)
TICK_LIMIT = 7200  # ticks (two minutes of game time) a measured run may take
KEYS = ("level", "level_hash", "seed", "bot", "tick_limit", "outcome", "ticks", "score",
        "state_hash")  # a stored row's keys, in order


def measured_levels() -> list[tuple[str, Path]]:
    """(name, path) of the shipped levels measured: the built-in games' levels with a
    player (no ``demo``) whose game has a ``pilot`` bot, in name order."""
    from game.core.bots import bot_names
    from game.core.level import load_level
    from game.core.paths import packaged_levels
    from game.core.registry import entries

    builtin = {name for name, e in entries().items() if e.builtin}
    out = []
    for name, path in packaged_levels():
        if name.split("/")[0] not in builtin:
            continue
        level = load_level(path)
        if not level.header.demo and BOT in bot_names(level.spec):
            out.append((name, path))
    return out


def read_measurements(path: Path = MEASURE_FILE) -> list[dict]:
    """The stored rows ([] with no file); a line that is not a row is a UserError."""
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except FileNotFoundError:
        return []
    rows = []
    for n, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            row = json.loads(line)
        except json.JSONDecodeError:
            row = None
        if not isinstance(row, dict) or any(k not in row for k in KEYS):
            raise UserError(f"{path}:{n}: not a difficulty row (expected the keys "
                            f"{', '.join(KEYS)}); measure again with: {program()} docs --measure")
        rows.append(row)
    return rows


def stored_row(row: dict, level_hash: str) -> dict:
    """A sweep row as the file keeps it: the level's hash in, the wall time out."""
    return {k: (level_hash if k == "level_hash" else row[k]) for k in KEYS}


def measure(names: list[str] | None = None, workers: int = 1, out: Path = MEASURE_FILE,
            progress=print) -> list[dict]:
    """Measure ``names`` (every measured level when None) and write the file: the other
    levels' rows are kept, in level order. Returns all rows."""
    from game.core.files import atomic_write_text
    from game.core.inputs import level_hash
    from game.sweep import make_tasks, run_local

    levels = dict(measured_levels())
    for name in names or ():
        if name not in levels:
            raise UserError(f"{name}: not a measured level (one of: {', '.join(levels)})")
    todo = list(names) if names else list(levels)
    keep = [r for r in read_measurements(out) if r["level"] in levels and r["level"] not in todo]
    fresh = []
    for name in todo:
        digest = level_hash(levels[name])
        tasks = (make_tasks([name], range(SEEDS), BOT, TICK_LIMIT)
                 + make_tasks([name], range(IDLE_SEEDS), "idle", TICK_LIMIT))
        rows = [stored_row(r, digest) for r in run_local(tasks, workers)]
        errors = [r for r in rows if r["outcome"] == "error"]
        if errors:
            raise UserError(f"{name}: seed {errors[0]['seed']} ({errors[0]['bot']}) raised; "
                            f"see: {program()} simulate {name} --bot {errors[0]['bot']} "
                            f"--seed {errors[0]['seed']}")
        fresh += rows
        progress(summary_line(summarize(rows)[0]))
    order = list(levels)
    rows = sorted(keep + fresh, key=lambda r: (order.index(r["level"]), r["bot"] != BOT,
                                              r["seed"]))
    atomic_write_text(out, "".join(json.dumps(r, separators=(", ", ": ")) + "\n" for r in rows))
    return rows


def summarize(rows: list[dict], dt: float = 1.0 / TICK_RATE) -> list[dict]:
    """Per level (in row order): ``level``, ``level_hash``, ``runs``, ``won_pct``,
    ``median_s`` (the median time to win, s; None without a win), ``first_loss_s``
    (the earliest loss, s; None without one), ``idle`` (idle's outcomes, counted)."""
    by: dict[str, list[dict]] = {}
    for row in rows:
        by.setdefault(row["level"], []).append(row)
    out = []
    for level, runs in by.items():
        pilot = [r for r in runs if r["bot"] == BOT]
        won = [r["ticks"] for r in pilot if r["outcome"] == "won"]
        lost = [r["ticks"] for r in pilot if r["outcome"] == "lost"]
        idle: dict[str, int] = {}
        for r in runs:
            if r["bot"] == "idle":
                idle[r["outcome"]] = idle.get(r["outcome"], 0) + 1
        out.append({
            "level": level, "level_hash": runs[0]["level_hash"], "runs": len(pilot),
            "won_pct": round(100.0 * len(won) / len(pilot), 1) if pilot else 0.0,
            "median_s": round(statistics.median(won) * dt, 1) if won else None,
            "first_loss_s": round(min(lost) * dt, 1) if lost else None,
            "idle": idle, "tick_limit": runs[0]["tick_limit"],
        })
    return out


def summary_line(entry: dict) -> str:
    median = "-" if entry["median_s"] is None else f"{entry['median_s']:g} s"
    first = "none" if entry["first_loss_s"] is None else f"{entry['first_loss_s']:g} s"
    idle = ", ".join(f"{n} {o}" for o, n in sorted(entry["idle"].items()))
    return (f"{entry['level']}: pilot won {entry['won_pct']:g}% of {entry['runs']}, median "
            f"{median}, first loss {first}; idle {idle}")


def stale_levels(path: Path = MEASURE_FILE) -> list[str]:
    """One line per measured level whose file changed since it was measured (or that
    was never measured)."""
    from game.core.inputs import level_hash

    stored = {e["level"]: e["level_hash"] for e in summarize(read_measurements(path))}
    out = []
    for name, level_path in measured_levels():
        if name not in stored:
            out.append(f"{name}: not measured; run: {program()} docs --measure {name}")
        elif stored[name] != level_hash(level_path):
            out.append(f"{level_path}: changed since its difficulty was measured "
                       f"({path.name}); run: {program()} docs --measure {name}")
    return out


def difficulty_markdown(game: str, titles: dict[str, str], path: Path = MEASURE_FILE
                        ) -> list[str]:
    """The Markdown table of ``game``'s measured levels ([] when none is measured)."""
    entries = [e for e in summarize(read_measurements(path))
               if e["level"].split("/")[0] == game]
    if not entries:
        return []
    limit_s = entries[0]["tick_limit"] / TICK_RATE
    out = ["Difficulty, measured (`python -m game docs --measure`): the game's `pilot` bot "
           f"plays each level on seeds 0 to {SEEDS - 1}, at most {limit_s:g} s a run, and "
           f"`idle` (pressing nothing) on seeds 0 to {IDLE_SEEDS - 1}. Within a game the "
           "win rates fall and the times to win rise from level to level.", "",
           "| level | pilot wins | median time to win | earliest loss | idle |",
           "| --- | --- | --- | --- | --- |"]
    for e in entries:
        name = f"`{e['level']}`" + (f" ({titles[e['level']]})" if titles.get(e["level"]) else "")
        median = "-" if e["median_s"] is None else f"{e['median_s']:g} s"
        first = "none" if e["first_loss_s"] is None else f"{e['first_loss_s']:g} s"
        idle = ", ".join(f"{n} {'unfinished' if o == 'running' else o}"
                         for o, n in sorted(e["idle"].items()))
        out.append(f"| {name} | {e['won_pct']:g}% | {median} | {first} | {idle} |")
    return [*out, ""]
