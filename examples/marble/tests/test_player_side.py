"""The player side serves the installed game as it serves the built-in ones: its levels
are listed and named, they start from the title screen, record their best scores, and
their controls are rebound in the options."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

from game.api.tools import HeadlessPlay, games

HERE = Path(__file__).resolve().parent
WIN = HERE / "inputs" / "level1_win.jsonl"


def game(*args, env=None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "game", *map(str, args)], capture_output=True,
                          text=True, env={**os.environ, **(env or {})}, timeout=300)


def test_levels_lists_and_names_the_games_shipped_levels():
    proc = game("levels", "--json")
    assert proc.returncode == 0, proc.stderr
    rows = {r["name"]: r for r in map(json.loads, proc.stdout.splitlines())}
    assert rows["marble/level1"]["game"] == "marble"
    assert rows["marble/level1"]["title"] == "First roll"
    assert rows["marble/level2"]["title"] == "Bumper island"
    shipped = Path(rows["marble/level1"]["path"])
    assert shipped.parent == games()["marble"].levels  # inside the installed package
    sim = game("simulate", "marble/level2", "--ticks", "30")
    assert sim.returncode == 0 and json.loads(sim.stdout)["level"] == "marble/level2"


def test_the_recording_wins_level1():
    proc = game("simulate", "marble/level1", "--ticks", "1439", "--inputs", WIN)
    assert proc.returncode == 0, proc.stderr
    summary = json.loads(proc.stdout)
    assert summary["outcome"] == "won" and summary["events"]["collected"] == 3


def test_replaying_the_win_records_a_best_score(tmp_path):
    """`play marble/level1 --replay level1_win.jsonl --exit-at-end`, as a user types it."""
    env = {"RETRO3D_DATA_DIR": str(tmp_path / "data"),
           "RETRO3D_CONFIG_DIR": str(tmp_path / "config")}
    proc = game("play", "marble/level1", "--replay", WIN, "--exit-at-end", "--size", "96x64",
                env=env)
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout.splitlines()[-1])["outcome"] == "won"
    best = json.loads((tmp_path / "data" / "progress.json").read_text())["levels"]
    assert best["marble/level1.toml"]["best_score"] > 0  # the same key wherever installed
    assert 0 < best["marble/level1.toml"]["best_time"] < 1439 / 60


def test_the_title_screen_offers_the_game_and_starts_its_level(tmp_path):
    with HeadlessPlay(user_dir=tmp_path) as play:
        p = play.player
        for _ in range(len(games())):  # cycle the title's game line to the marble maze
            if p.title_game == "marble":
                break
            play.tap("right")
        assert p.title_game == "marble"
        labels = [item.text() for item in play.menu.items]
        assert labels[0] == "Game:  < Marble maze >"
        assert labels[1].startswith("First roll") and labels[2].startswith("Bumper island")
        play.menu.selected = 1  # the first level (as a click on it would choose)
        play.tap("return")
        assert play.menu is None and p.level.header.name == "First roll"
        assert play.world.game == "marble"
        p.world.rules.marble.score = 20  # as if two gems were collected
        for goal in p.world.objects_of("goal"):
            goal.reached = True  # and the marble rolled into the goal: the rules say won
        play.frames(120)
        assert play.menu.title == "You won"
    best = json.loads((tmp_path / "progress.json").read_text())["levels"]
    assert best == {"marble/level1.toml": {"best_score": 20, "played": 1, "best_time": best[
        "marble/level1.toml"]["best_time"]}}  # a win: played once, and its best


def test_its_controls_are_rebound_in_the_options_and_the_marble_obeys(tmp_path):
    with HeadlessPlay(user_dir=tmp_path) as play:
        options = [i.text() for i in play.menu.items].index("Options")
        play.menu.selected = options
        play.tap("return")
        labels = [i.text() for i in play.menu.items]
        assert "Controls: Marble maze" in labels
        play.menu.selected = labels.index("Controls: Marble maze")
        play.tap("return")
        assert play.menu.title == "Controls: Marble maze"
        labels = [i.text() for i in play.menu.items]
        assert labels[0] == "Tilt forward:  up, w"
        play.tap("return")  # capture a key for Tilt forward
        play.tap("i")
        assert play.menu.items[0].text() == "Tilt forward:  i"
        play.tap("escape").tap("escape")  # back to the options, save and back to the title
    saved = (tmp_path / "settings.toml").read_text()
    assert "[keys.marble]" in saved and 'up = ["i"]' in saved
    with HeadlessPlay(Path(games()["marble"].levels) / "level1.toml", user_dir=tmp_path) as play:
        marble = play.world.find("player")
        play.press("i").frames(30)
        assert marble.tilt.y > 0.1  # "i" tilts the board forward now
        play.release("i").frames(30).press("up").frames(30)
        assert marble.tilt.y < 0.05  # and "up" no longer does
