"""``python -m game simulate``: output, determinism across processes, no GL loaded."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
LEVEL = ROOT / "levels" / "space" / "level1.toml"
KEYS = ["level", "seed", "ticks", "sim_time", "objects", "events", "outcome", "state_hash"]


def simulate_cli(*args, hash_seed="0"):
    env = dict(os.environ, PYTHONHASHSEED=hash_seed)
    proc = subprocess.run(
        [sys.executable, "-m", "game", "simulate", *map(str, args)],
        capture_output=True, text=True, cwd=ROOT, timeout=120, env=env,
    )
    return proc


def test_simulate_prints_the_summary_and_is_deterministic_across_processes():
    # Different string-hash seeds: set and dict orders of str keys must not leak in.
    a = simulate_cli(LEVEL, "--ticks", 300, "--seed", 7, hash_seed="1")
    b = simulate_cli(LEVEL, "--ticks", 300, "--seed", 7, hash_seed="2")
    assert a.returncode == 0, a.stderr
    out_a, out_b = json.loads(a.stdout), json.loads(b.stdout)
    assert list(out_a) == KEYS
    assert out_a["ticks"] == 300 and out_a["seed"] == 7
    assert out_a["sim_time"] == pytest.approx(5.0)
    assert out_a["outcome"] in ("running", "won", "lost")
    assert out_a["state_hash"] == out_b["state_hash"]
    other = json.loads(simulate_cli(LEVEL, "--ticks", 300, "--seed", 8).stdout)
    assert other["state_hash"] != out_a["state_hash"]
    longer = json.loads(simulate_cli(LEVEL, "--ticks", 301, "--seed", 7).stdout)
    assert longer["state_hash"] != out_a["state_hash"]


def test_simulate_in_process_matches_the_cli():
    from game.sim import simulate

    cli = json.loads(simulate_cli(LEVEL, "--ticks", 50, "--seed", 2).stdout)
    mine = simulate(str(LEVEL), 50, 2)
    assert mine["state_hash"] == cli["state_hash"]
    assert mine["objects"] == cli["objects"]


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["missing.toml", "--ticks", 5], "missing.toml: level file not found"),
        ([LEVEL, "--ticks", -1], "--ticks"),
        ([LEVEL, "--ticks", 5, "--inputs", "nope.jsonl"], "nope.jsonl: input file not found"),
    ],
)
def test_simulate_bad_arguments_exit_2_with_one_line(args, fragment):
    proc = simulate_cli(*args)
    assert proc.returncode == 2
    assert fragment in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1
    assert "Traceback" not in proc.stderr


def test_simulation_never_imports_gl_nor_opens_a_display():
    """The level check decodes images as the renderer will, with pygame's image module
    (libpng; no display): that is all of pygame a simulation touches."""
    code = (
        "import sys, json, os\n"
        "os.environ.pop('SDL_VIDEODRIVER', None)\n"
        "import game.core.world, game.core.level, game.sim, game.core.registry\n"
        "from game.core.registry import games\n"
        "for spec in games().values(): list(spec.kinds.values())\n"
        f"for level in {[str(p) for p in sorted((ROOT / 'levels').rglob('*.toml'))]!r}:\n"
        "    game.sim.simulate(level, 30)\n"
        "bad = sorted(m for m in sys.modules if m.split('.')[0] == 'OpenGL')\n"
        "pg = sys.modules.get('pygame')\n"
        "print(json.dumps([bad, bool(pg and (pg.display.get_init() or pg.get_init()))]))\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout) == [[], False]
