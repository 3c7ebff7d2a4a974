"""Seed sweeps: the same lines on 1 worker, 2 workers and Dask; resuming; failing runs;
the table as data; the command line; a plugin game's levels."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest

from game.cli import main
from game.core.errors import UserError
from game.core.inputs import InputState
from game.core.registry import registered
from game.sweep import level_table, make_tasks, read_results, resume, run_local
from tests.fakegame import SPEC as FAKE

LEVELS = ["space/level1", "space/level2", "troll/level1"]
SEEDS = range(8)
TICKS = 600  # short enough that space/level1's pilot wins some runs and not others


def without_wall(rows):
    return [{k: v for k, v in r.items() if k != "wall_s"} for r in rows]


@pytest.fixture(scope="module")
def one_worker():
    return list(run_local(make_tasks(LEVELS, SEEDS, "pilot", TICKS), workers=1))


def test_one_worker_two_workers_and_dask_give_the_same_lines(one_worker, tmp_path):
    from distributed import LocalCluster

    two = tmp_path / "two.jsonl"
    assert main(["sweep", *LEVELS, "--seeds", "0:8", "--bot", "pilot", "--ticks", str(TICKS),
                 "--workers", "2", "--out", str(two)]) == 0
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster:
        dask = tmp_path / "dask.jsonl"
        assert main(["sweep", *LEVELS, "--seeds", "0:8", "--bot", "pilot", "--ticks",
                     str(TICKS), "--dask", cluster.scheduler_address, "--out", str(dask)]) == 0
    expected = without_wall(one_worker)
    assert without_wall(read_results(two)) == expected
    assert without_wall(read_results(dask)) == expected
    # line for line in the file too: the keys in one order, the runs in task order
    first = [json.loads(line) for line in two.read_text().splitlines()]
    assert [list(r) for r in first] == [list(r) for r in one_worker]
    assert [(r["level"], r["seed"]) for r in first] == [(lv, s) for lv in LEVELS for s in SEEDS]
    outcomes = {r["outcome"] for r in one_worker}
    assert outcomes == {"won", "running"}  # the limit cut some runs short
    assert len({r["state_hash"] for r in one_worker}) == len(one_worker)


def test_the_table_as_data(one_worker):
    table = {e["level"]: e for e in level_table(one_worker)}
    assert list(table) == LEVELS
    for level, e in table.items():
        runs = [r for r in one_worker if r["level"] == level]
        won = [r["ticks"] for r in runs if r["outcome"] == "won"]
        assert e["runs"] == 8 and e["won"] == len(won)
        assert e["won_pct"] == pytest.approx(100 * len(won) / 8, abs=0.05)
        assert e["won"] + e["lost"] + e["running"] + e["error"] == 8
        if won:
            assert min(won) <= e["median_ticks"] <= e["p90_ticks"] <= max(won)
        else:
            assert e["median_ticks"] is None
        scores = [r["score"] for r in runs]
        assert (e["score_min"], e["score_max"]) == (min(scores), max(scores))


def test_an_interrupted_sweep_resumes_from_its_file(one_worker, tmp_path):
    out = tmp_path / "part.jsonl"
    lines = [json.dumps(r) for r in one_worker[:10]]
    out.write_text("\n".join(lines) + "\n" + json.dumps(one_worker[10])[:40])  # cut in run 11
    tasks = make_tasks(LEVELS, SEEDS, "pilot", TICKS)
    have, todo = resume(out, tasks)
    assert have == one_worker[:10] and todo == tasks[10:]
    assert out.read_text().endswith("\n")  # the broken line is gone
    assert main(["sweep", *LEVELS[:2], "--seeds", "0:8", "--bot", "pilot", "--ticks",
                 str(TICKS), "--workers", "1", "--out", str(out)]) == 0
    assert without_wall(read_results(out)) == without_wall(one_worker[:16])
    assert main(["sweep", *LEVELS[:2], "--seeds", "0:8", "--bot", "pilot", "--ticks",
                 str(TICKS), "--out", str(out)]) == 0  # nothing left to run
    assert len(read_results(out)) == 16


def test_a_failing_run_is_a_line_with_its_error(tmp_path, capsys):
    def flaky(seed):
        def policy(world):
            if seed == 1 and world.tick == 3:
                raise RuntimeError("the bot broke")
            return InputState()
        return policy

    level = tmp_path / "fake.toml"
    level.write_text('[level]\ngame = "fake"\n\n[[objects]]\nkind = "marker"\n')
    with registered(replace(FAKE, bots={"flaky": flaky})):
        out = tmp_path / "r.jsonl"
        code = main(["sweep", str(level), "--seeds", "0:3", "--bot", "flaky", "--ticks", "10",
                     "--workers", "1", "--out", str(out)])
    rows = read_results(out)
    assert code == 1 and [r["outcome"] for r in rows] == ["running", "error", "running"]
    assert rows[1]["error"] == "RuntimeError: the bot broke" and rows[1]["ticks"] == 3
    assert rows[0]["ticks"] == 10 and rows[1]["state_hash"] is None
    assert "1 run(s) failed" in capsys.readouterr().out


def test_without_out_the_lines_go_to_stdout_and_the_table_to_stderr(capsys):
    assert main(["sweep", "space/level1", "--seeds", "0:2", "--bot", "idle", "--ticks", "30",
                 "--workers", "1"]) == 0
    out, err = capsys.readouterr()
    rows = [json.loads(line) for line in out.splitlines()]
    assert [r["seed"] for r in rows] == [0, 1] and rows[0]["outcome"] == "running"
    assert err.splitlines()[0].split()[:3] == ["level", "runs", "won"]


@pytest.mark.parametrize("args, message", [
    (["--seeds", "8:2"], "--seeds: expected 0 <= A < B"),
    (["--seeds", "x"], "--seeds: expected A:B"),
    (["--seeds", "0:2", "--ticks", "0"], "--ticks: expected 1"),
    (["--seeds", "0:2", "--workers", "0"], "--workers: expected 1"),
    (["--seeds", "0:2", "--bot", "pilott"], "did you mean 'pilot'"),
])
def test_bad_arguments_are_one_line_and_exit_2(args, message, capsys):
    assert main(["sweep", "space/level1", "--bot", "pilot", *args]) == 2  # the last --bot counts
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1


def test_a_bad_level_stops_the_sweep_before_it_starts(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text('[level]\ngame = "space"\n\n[[objects]]\nkind = "shipp"\n')
    assert main(["sweep", "space/level1", str(bad), "--seeds", "0:2", "--bot", "idle"]) == 2
    assert "shipp" in capsys.readouterr().err
    with pytest.raises(UserError, match="no such level"):
        make_tasks(["space/nothing"], [0], "idle")


def marble_level(spec, name: str) -> str:
    """A level file of the marble example, from its spec's levels folder."""
    from pathlib import Path

    return str(Path(spec.levels) / f"{name}.toml")


def test_a_plugin_games_levels_sweep_through_its_spec_alone(marble_game, tmp_path):
    level = marble_level(marble_game, "level1")
    out = tmp_path / "m.jsonl"
    assert main(["sweep", level, "--seeds", "0:2", "--bot", "pilot", "--ticks", "3000",
                 "--workers", "2", "--out", str(out), "--plot", str(tmp_path / "m.png")]) == 0
    rows = read_results(out)
    assert [r["outcome"] for r in rows] == ["won", "won"]
    assert rows[0]["state_hash"] != rows[1]["state_hash"]
    assert (tmp_path / "m.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_plot_draws_each_level(one_worker, tmp_path):
    from PIL import Image

    from game.sweep.plot import plot

    path = plot(one_worker, tmp_path / "s.png")
    img = Image.open(path).convert("RGB")
    colours = img.getcolors(1 << 20)
    green = sum(n for n, (r, g, b) in colours if g > 120 and r < 100 and b < 100)
    assert img.size[1] > 150 and green > 1000  # the won bars are drawn
