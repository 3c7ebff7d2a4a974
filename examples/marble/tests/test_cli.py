"""The installed game through retro3d's command line: games, validate, simulate, render."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

LEVELS = Path(__file__).resolve().parents[1] / "marble_maze" / "levels"
ENV = {**os.environ, "SDL_VIDEODRIVER": "offscreen", "PYOPENGL_PLATFORM": "egl",
       "SDL_AUDIODRIVER": "dummy", "PYGAME_HIDE_SUPPORT_PROMPT": "1"}


def game(*args, cwd=None) -> subprocess.CompletedProcess:
    """``python -m game ARGS`` in a fresh interpreter, as a user types it."""
    return subprocess.run([sys.executable, "-m", "game", *map(str, args)], capture_output=True,
                          text=True, env=ENV, cwd=cwd, timeout=300)


def test_games_lists_the_marble_game_its_package_and_its_kinds():
    proc = game("games")
    assert proc.returncode == 0, proc.stderr
    out = proc.stdout
    assert "marble" in out and "retro3d-marble" in out
    for kind in ("marble", "floor", "wall", "hole", "gem", "goal", "bumper"):
        assert kind in out
    assert "Tilt the board to roll a marble" in out


def test_validate_passes_both_levels_and_names_a_broken_one(tmp_path):
    proc = game("validate", LEVELS / "level1.toml", LEVELS / "level2.toml")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    bad = tmp_path / "bad.toml"
    bad.write_text((LEVELS / "level1.toml").read_text().replace(
        'kind = "gem"\nname = "gem1"', 'kind = "gem"\nname = "gem1"\nvalue = -5', 1))
    proc = game("validate", bad)
    assert proc.returncode == 2
    assert "bad.toml: objects[8].value: expected" in proc.stdout + proc.stderr
    assert "Traceback" not in proc.stdout + proc.stderr


def test_simulate_replays_a_winning_run_to_the_hash_the_plugin_saw(retro3d, tmp_path):
    run = retro3d.load("../marble_maze/levels/level1.toml")
    run.play("pilot", 60 * 90)
    assert run.outcome == "won"
    inputs = run.save_inputs(tmp_path / "win.jsonl")
    proc = game("simulate", LEVELS / "level1.toml", "--ticks", run.tick, "--inputs", inputs)
    assert proc.returncode == 0, proc.stderr
    summary = json.loads(proc.stdout)
    assert summary["outcome"] == "won" and summary["state_hash"] == run.hash
    assert summary["events"]["collected"] == 3


@pytest.mark.parametrize("name", ["level1", "level2"])
def test_render_draws_the_board_lit_and_textured(name, tmp_path):
    import pygame

    out = tmp_path / f"{name}.png"
    proc = game("render", LEVELS / f"{name}.toml", "--out", out, "--ticks", 30,
                "--size", "320x180")
    assert proc.returncode == 0, proc.stderr
    img = pygame.surfarray.array3d(pygame.image.load(str(out))).astype(float)
    assert img.shape == (320, 180, 3)
    assert img.std() > 25  # not flat: board, walls, marble and background differ
    colours = {tuple(c) for c in (img[::8, ::8].reshape(-1, 3) // 32).astype(int)}
    assert len(colours) > 12
    middle = img[120:200, 60:120]  # the marble sits mid-screen: the view follows it
    assert middle.std() > 15
