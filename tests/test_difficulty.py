"""Difficulty by measurement: the stored pilot and idle runs of every shipped level are
the runs the code makes, they keep the promises of the level order, and docs --check
says when a level changed since it was measured."""

from __future__ import annotations

import json

import pytest

from game.core.errors import UserError
from game.core.inputs import level_hash
from game.difficulty import (
    BOT,
    MEASURE_FILE,
    SEEDS,
    measured_levels,
    read_measurements,
    stale_levels,
    stored_row,
    summarize,
)
from game.sweep import Task, run_task

READY_GRACE = 600  # ticks (10 s): no level kills the pilot sooner after READY
FLOORS = (90.0, 70.0, 50.0)  # % the pilot wins at least, level by level within a game


@pytest.fixture(scope="module")
def stored():
    return read_measurements()


def test_every_measured_level_is_measured_as_its_file_is_now(stored):
    assert stale_levels() == []
    levels = [name for name, _ in measured_levels()]
    assert sorted({r["level"] for r in stored}) == sorted(levels)
    for name in levels:
        pilot = [r["seed"] for r in stored if r["level"] == name and r["bot"] == BOT]
        assert pilot == list(range(SEEDS)), name


@pytest.mark.parametrize("name", [name for name, _ in measured_levels()])
def test_a_few_seeds_run_again_give_exactly_the_stored_rows(stored, name):
    path = dict(measured_levels())[name]
    rows = {(r["bot"], r["seed"]): r for r in stored if r["level"] == name}
    for bot, seed in ((BOT, 0), (BOT, 5), ("idle", 1)):
        want = rows[(bot, seed)]
        got = run_task(Task(name, str(path), seed, bot, want["tick_limit"]))
        assert stored_row(got, level_hash(path)) == want


def test_the_levels_of_a_game_get_harder_in_their_order(stored):
    by_game: dict[str, list[dict]] = {}
    for entry in summarize(stored):
        by_game.setdefault(entry["level"].split("/")[0], []).append(entry)
    assert set(by_game) == {"space", "troll"}
    for game, entries in by_game.items():
        entries.sort(key=lambda e: e["level"])
        rates = [e["won_pct"] for e in entries]
        times = [e["median_s"] for e in entries]
        assert rates == sorted(rates, reverse=True) and len(set(rates)) == len(rates), game
        assert all(r >= floor for r, floor in zip(rates, FLOORS, strict=False)), (game, rates)
        assert times == sorted(times) and len(set(times)) == len(times), (game, times)
    for row in stored:
        if row["bot"] == "idle":  # doing nothing never wins
            assert row["outcome"] in ("lost", "running"), row
        elif row["outcome"] == "lost":  # nobody is killed before they could find their feet
            assert row["ticks"] > READY_GRACE, row
        assert row["outcome"] != "error", row


def test_a_level_changed_since_it_was_measured_is_named(tmp_path, stored):
    name, path = measured_levels()[0]
    other = tmp_path / "difficulty.jsonl"
    rows = [dict(r, level_hash="0" * 16) if r["level"] == name else r for r in stored]
    rows = [r for r in rows if r["level"] != measured_levels()[1][0]]
    other.write_text("".join(json.dumps(r) + "\n" for r in rows), encoding="utf-8")
    lines = stale_levels(other)
    assert len(lines) == 2
    assert lines[0].startswith(f"{path}: changed since") and f"--measure {name}" in lines[0]
    assert lines[1].startswith(f"{measured_levels()[1][0]}: not measured")
    other.write_text("{\"level\": 3}\n", encoding="utf-8")
    with pytest.raises(UserError, match="difficulty.jsonl:1: not a difficulty row"):
        read_measurements(other)


def test_levels_md_shows_each_measured_level(stored):
    text = (MEASURE_FILE.parents[1] / "docs" / "levels.md").read_text(encoding="utf-8")
    for entry in summarize(stored):
        row = next(line for line in text.splitlines() if line.startswith(f"| `{entry['level']}`"))
        assert f"| {entry['won_pct']:g}% | {entry['median_s']:g} s |" in row
