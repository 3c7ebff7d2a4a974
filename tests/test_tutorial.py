"""docs/tutorial.md runs as written: its files make a game that installs, lists, validates,
simulates, renders, plays and passes its own golden-hash test."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pygame
import pytest

ROOT = Path(__file__).resolve().parents[1]
TUTORIAL = ROOT / "docs" / "tutorial.md"
BLOCK = re.compile(r"^```(\w+)\n(.*?)^```", re.S | re.M)


def tutorial_files() -> dict[str, str]:
    """Every code block whose first line is ``# file: PATH``, by PATH."""
    files = {}
    for _lang, body in BLOCK.findall(TUTORIAL.read_text(encoding="utf-8")):
        first = body.splitlines()[0]
        if first.startswith("# file: "):
            files[first[len("# file: "):].strip()] = body
    return files


@pytest.fixture(scope="module")
def project(tmp_path_factory):
    """The tutorial's folder, "installed" by a dist-info beside it on PYTHONPATH.

    pip-installing into the test's interpreter would change it for every later test;
    a dist-info folder with the entry points from the tutorial's own pyproject.toml
    registers the game the same way (importlib.metadata reads it) for subprocesses
    that get the folder on their path.
    """
    root = tmp_path_factory.mktemp("tutorial") / "balloon"
    for rel, text in tutorial_files().items():
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
    meta = tomllib.loads((root / "pyproject.toml").read_text())["project"]
    info = root / f"{meta['name'].replace('-', '_')}-{meta['version']}.dist-info"
    info.mkdir()
    (info / "METADATA").write_text(
        f"Metadata-Version: 2.1\nName: {meta['name']}\nVersion: {meta['version']}\n")
    lines = []
    for group, entries in meta["entry-points"].items():
        lines.append(f"[{group}]")
        lines += [f"{name} = {value}" for name, value in entries.items()]
    (info / "entry_points.txt").write_text("\n".join(lines) + "\n")
    return root


def run(project, *args, module="game"):
    env = {**os.environ, "PYTHONPATH": str(project)}
    return subprocess.run([sys.executable, "-m", module, *map(str, args)], cwd=project,
                          env=env, capture_output=True, text=True, timeout=300)


def test_the_tutorial_names_every_file_of_its_folder():
    assert sorted(tutorial_files()) == ["balloon_game/__init__.py", "balloon_game/balloon.py",
                                        "levels/first.toml", "pyproject.toml",
                                        "tests/test_balloon.py"]


def test_the_game_imports_only_the_public_api():
    for rel, text in tutorial_files().items():
        if rel.endswith(".py"):
            mods = set(re.findall(r"^(?:from|import) (game[\w.]*)", text, re.M))
            assert mods <= {"game.api"}, rel


def test_games_validate_simulate_and_render_take_the_new_game(project):
    games = run(project, "games")
    assert games.returncode == 0, games.stderr
    assert "balloon  (balloon-game 0.1.0, balloon_game:SPEC)" in games.stdout
    assert "A hot-air balloon the player flies." in games.stdout

    check = run(project, "validate", "levels/first.toml")
    assert check.returncode == 0 and "levels/first.toml: ok" in check.stdout

    bad = project / "levels" / "bad.toml"
    bad.write_text((project / "levels" / "first.toml").read_text().replace(
        "fuel = 10.0", "fuel = -1"))
    broken = run(project, "validate", "levels/bad.toml")
    assert broken.returncode == 2
    said = broken.stdout + broken.stderr
    assert "levels/bad.toml: objects[0].fuel: expected a number >= 0.001" in said
    assert "(line 13)" in said and "Traceback" not in said

    sim = run(project, "simulate", "levels/first.toml", "--ticks", 120)
    assert sim.returncode == 0, sim.stderr
    summary = json.loads(sim.stdout)
    assert summary["objects"] == {"balloon": 1} and summary["outcome"] == "running"
    again = json.loads(run(project, "simulate", "levels/first.toml", "--ticks", 120).stdout)
    assert again["state_hash"] == summary["state_hash"]

    render = run(project, "render", "levels/first.toml", "--out", "first.png",
                 "--size", "160x120")
    assert render.returncode == 0, render.stderr
    img = pygame.surfarray.array3d(pygame.image.load(str(project / "first.png")))
    sky = img[5, 60]
    balloon = img[80, 60]  # the view is centred on the balloon
    assert abs(int(balloon[0]) - int(balloon[2])) > 60 and tuple(sky) != tuple(balloon)


def test_its_own_test_needs_a_golden_then_passes(project):
    first = run(project, "-p", "no:cacheprovider", "tests", module="pytest")
    assert first.returncode == 1
    assert "run pytest with --update-golden to record it" in first.stdout
    assert "1 failed, 1 passed" in first.stdout
    update = run(project, "-p", "no:cacheprovider", "tests", "--update-golden",
                 module="pytest")
    assert update.returncode == 0, update.stdout
    golden = json.loads((project / "tests" / "golden_hashes.json").read_text())
    assert list(golden) == ["test_the_burner_lifts_the_balloon"]
    again = run(project, "-p", "no:cacheprovider", "tests", module="pytest")
    assert again.returncode == 0 and "2 passed" in again.stdout


def test_it_plays_space_lifts_the_balloon(project, tmp_path, monkeypatch):
    from game.api.tools import register_games
    from game.ui.player import Player
    from tests.render_util import FakeTime, frames, key

    monkeypatch.syspath_prepend(str(project))
    import balloon_game

    with register_games(balloon_game.SPEC):
        clock = FakeTime()
        p = Player(project / "levels" / "first.toml", size=(96, 64), time_source=clock,
                   screenshots=tmp_path, max_fps=0, ready_seconds=0.0)
        p.fake_time = clock
        try:
            balloon = p.world.find("player")
            frames(p, 60, [key(pygame.KEYDOWN, "space")])
            assert balloon.position.z > 3.0 and balloon.burning  # from 2 m, one second up
            frames(p, 1, [key(pygame.KEYUP, "space")])
            assert not balloon.burning
            frames(p, 1, [key(pygame.KEYDOWN, "escape")])
            assert p.menu.title == "Paused"  # a plugin game gets the menus too
            p.quit()
            assert not p.running
        finally:
            p.close()
