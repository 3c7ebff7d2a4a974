"""The bench command: every case runs once at tiny sizes and reports figures of the right shape.

No timing is asserted (the machine is shared); the tests check what is printed.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
LEVEL = ROOT / "levels" / "space" / "level1.toml"
TINY = ["--spheres", "2", "--billboards", "3", "--ships", "4", "--count", "3", "--steps", "2",
        "--frames", "2", "--runs", "1", "--size", "64x48"]


def bench(*args, timeout=240):
    return subprocess.run([sys.executable, "-m", "game", "bench", *args], cwd=ROOT,
                          capture_output=True, text=True, timeout=timeout)


def figures(d: dict, unit: str = "ms") -> None:
    """A summary: a positive median inside its p10..p90 spread, and a sample count."""
    med, lo, hi = d[f"median_{unit}"], d[f"p10_{unit}"], d[f"p90_{unit}"]
    assert 0 < lo <= med <= hi
    assert d["samples"] >= 1


@pytest.fixture(scope="module")
def every_case(tmp_path_factory):
    """One run of every case and a level, as JSON lines, with a profile of the timed parts."""
    prof = tmp_path_factory.mktemp("bench") / "bench.prof"
    proc = bench("scene", "sim", "trolls", "particles", "startup", str(LEVEL), "--floor",
                 "--json", "--profile", str(prof), *TINY)
    assert proc.returncode == 0, proc.stderr
    results = [json.loads(line) for line in proc.stdout.splitlines() if line.strip()]
    return {r["case"]: r for r in results}, prof


def test_every_case_prints_one_json_object_with_its_headline_figure(every_case):
    results, _ = every_case
    assert sorted(results) == ["level", "particles", "scene", "sim", "startup", "trolls"]
    for case, r in results.items():
        figures(r, "s" if case == "startup" else "ms")
        if case != "startup":  # CPU time over all threads beside the wall time
            assert r["cpu_ms"] > 0


def test_the_scene_is_compared_with_its_raw_gl_floor(every_case):
    r = every_case[0]["scene"]
    assert (r["spheres"], r["billboards"], r["size"]) == (2, 3, "64x48")
    figures(r["floor"])
    assert r["ratio"] == pytest.approx(r["median_ms"] / r["floor"]["median_ms"], rel=1e-2)


def test_particles_are_compared_with_a_bare_numpy_kernel(every_case):
    r = every_case[0]["particles"]
    figures(r["kernel"])
    assert r["count"] == 3 and r["alive_at_end"] == 3  # nobody dies in the first steps
    assert r["ratio"] == pytest.approx(r["median_ms"] / r["kernel"]["median_ms"], rel=1e-2)


def test_sim_trolls_and_levels_say_what_they_timed(every_case):
    results = every_case[0]
    assert results["sim"]["ships"] == 4
    assert results["sim"]["objects_at_end"]["avatar"] == 1  # bench mode: it takes no damage
    trolls = results["trolls"]
    assert trolls["objects"]["troll"] == 3 and trolls["objects"]["terrain"] == 1
    for part in ("step", "draw"):
        figures(trolls[part])
        figures(results["level"][part])
    figures(results["level"]["sim"])
    assert results["level"]["level"] == str(LEVEL)


def test_several_ship_counts_alternate_in_one_run_and_give_their_ratio():
    proc = bench("sim", "--ships", "3,6", "--steps", "2", "--json")
    assert proc.returncode == 0, proc.stderr
    small, big = (json.loads(line) for line in proc.stdout.splitlines())
    assert (small["ships"], big["ships"]) == (3, 6) and "ratio" not in small
    # the ratio is rounded to 3 places: a tiny one (noisy 2-step runs) is only that exact
    expected = big["median_ms"] / small["median_ms"]
    assert big["ratio"] == pytest.approx(expected, rel=1e-2, abs=1e-3)


def test_the_profile_holds_the_timed_drawing(every_case):
    import pstats

    stats = pstats.Stats(str(every_case[1]))
    names = {func for (_, _, func) in stats.stats}
    assert "draw_frame" in names and "step" in names


def test_without_json_each_case_prints_lines_with_units():
    proc = bench("scene", "particles", "--floor", *TINY)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert lines[0].startswith("scene ") and "ms per frame" in lines[0]
    assert "raw-GL floor" in lines[1] and "ratio" in lines[1]
    assert lines[2].startswith("particles ") and "bare numpy kernel" in lines[3]


@pytest.mark.parametrize("args, fragment", [
    (["warp"], "unknown case 'warp'"),
    (["sim", "--ships", "-1"], "--ships: expected 0 to"),
    (["sim", "--ships", "10,x"], "--ships"),
    (["scene", "--frames", "0"], "--frames: expected 1 to"),
    (["scene", "--size", "big"], "--size"),
    ([str(ROOT / "no-such.toml")], "no-such.toml"),
])
def test_bad_bench_arguments_exit_2_with_one_line(args, fragment):
    proc = bench(*args)
    assert proc.returncode == 2, proc.stderr
    assert fragment in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1


def test_small_frames_of_every_shipped_level_and_steps_per_second_are_reported():
    from game.core.paths import packaged_levels

    proc = bench("small", "step", "--frames", "3", "--steps", "5", "--json")
    assert proc.returncode == 0, proc.stderr
    small, step = (json.loads(line) for line in proc.stdout.splitlines() if line.strip())
    names = [name for name, _ in packaged_levels()]
    assert small["case"] == "small" and small["size"] == "80x60"
    assert sorted(small["levels"]) == sorted(step["levels"]) == sorted(names)
    for s in small["levels"].values():
        figures(s)
        figures(s["step"])
        figures(s["draw"])
        assert s["per_s"] == pytest.approx(1000.0 / s["median_ms"], rel=1e-2)
        assert s["samples"] == 3
    assert small["miniworld"] is None or len(small["miniworld"]) == 2  # installed or not
    for s in step["levels"].values():
        figures(s)
        assert s["samples"] == 5
    ref = step["levels"]["space/level1"]
    assert step["sweep_minutes"] == pytest.approx(
        1000 * 3600 * ref["median_ms"] / 1000 / 2 / 60, rel=1e-2)


def test_the_small_and_step_lines_name_their_targets():
    from game.commands.bench.report import describe

    frame = {"median_ms": 2.0, "p10_ms": 1.5, "p90_ms": 3.0, "samples": 3, "per_s": 500.0,
             "step": {"median_ms": 0.3}, "draw": {"median_ms": 1.7}}
    mw = {"median_ms": 1.0, "p10_ms": 0.9, "p90_ms": 1.2, "samples": 9, "per_s": 1000.0}
    small = {"case": "small", "size": "80x60", "levels": {"space/level1": frame},
             "miniworld": [mw, mw]}
    lines = "\n".join(describe(small))
    assert "MiniWorld-Hallway-v0 before: 1000 steps/s" in lines
    assert "space/level1      500 frames/s" in lines and "0.50x MiniWorld (MISSED)" in lines
    assert "not installed" in "\n".join(describe({**small, "miniworld": None}))
    step = {"case": "step", "levels": {"space/level1": {**frame, "per_s": 5000.0,
                                                        "median_ms": 0.2}},
            "sweep_minutes": 6.0}
    lines = "\n".join(describe(step))
    assert "target >= 4000/s ok" in lines and "6.0 min (target < 10 min ok" in lines
