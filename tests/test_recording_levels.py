"""Recordings name their level (issue 22): the header's level and content hash, a file per
level of a chain, a warning when a recording is replayed on another level, and old
recordings without the header still playing."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from game.api.tools import HeadlessPlay, state_hash
from game.core.inputs import InputScript, level_hash, recording_ticks
from game.sim import simulate

ROOT = Path(__file__).resolve().parents[1]
SPACE = ROOT / "levels" / "space"


def header(path: Path) -> dict:
    return json.loads(path.read_text().splitlines()[0])


@pytest.fixture
def chain(tmp_path):
    for name in ("level1.toml", "level2.toml", "level3.toml"):
        shutil.copy(SPACE / name, tmp_path / name)
    return tmp_path


def test_record_across_next_level_keeps_a_file_per_level_each_replaying(chain):
    run = chain / "run.jsonl"
    with HeadlessPlay(chain / "level1.toml", record=run, user_dir=chain) as play:
        play.press("up").frames(30).release("up").frames(5)
        for ship in play.world.objects_of("ship"):
            ship.kill()  # won: the result menu opens on Next level
        play.frames(100)
        assert play.menu.title == "You won"
        play.tap("return")
        assert play.player.level.path.name == "level2.toml"
        play.press("left", "space").frames(40).release("left").frames(20)
        live = state_hash(play.world)
    first, second = header(run), header(chain / "run-level2.jsonl")
    assert first["level"] == str((chain / "level1.toml").resolve())
    assert second["level"] == str((chain / "level2.toml").resolve())
    assert first["level_hash"] == level_hash(chain / "level1.toml") != second["level_hash"]
    assert recording_ticks(InputScript.load(run)) > 30  # level 1's run, not level 2's
    script = InputScript.load(chain / "run-level2.jsonl")
    replayed = simulate(str(chain / "level2.toml"), recording_ticks(script), None,
                        str(chain / "run-level2.jsonl"))
    assert replayed["state_hash"] == live  # the second level's run, bit for bit


def test_a_recording_replayed_on_another_level_warns_in_one_line(chain, capsys):
    run = chain / "run.jsonl"
    with HeadlessPlay(chain / "level2.toml", record=run, user_dir=chain) as play:
        play.press("up").frames(20)
    capsys.readouterr()
    simulate(str(chain / "level2.toml"), 20, None, str(run))
    assert capsys.readouterr().err == ""  # its own level: nothing to say
    simulate(str(chain / "level1.toml"), 20, None, str(run))
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("warning: ") and "level2.toml" in err[0]
    assert "replayed on" in err[0]
    (chain / "level2.toml").write_text((chain / "level2.toml").read_text() + "\n# edited\n")
    simulate(str(chain / "level2.toml"), 20, None, str(run))
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "has changed since" in err[0]


def test_play_replay_takes_the_recorded_level_and_warns_about_another(chain, capsys,
                                                                      monkeypatch):
    from game.cli import main

    run = chain / "run.jsonl"
    with HeadlessPlay(chain / "level2.toml", record=run, user_dir=chain) as play:
        play.press("up", "space").frames(25)
        live = state_hash(play.world)
    monkeypatch.setenv("RETRO3D_DATA_DIR", str(chain))
    monkeypatch.setenv("RETRO3D_CONFIG_DIR", str(chain))
    for env, value in (("SDL_VIDEODRIVER", "offscreen"), ("PYOPENGL_PLATFORM", "egl"),
                       ("SDL_AUDIODRIVER", "dummy")):
        monkeypatch.setenv(env, value)
    capsys.readouterr()
    assert main(["play", "--replay", str(run), "--exit-at-end", "--size", "64x48"]) == 0
    out = capsys.readouterr()
    assert json.loads(out.out)["state_hash"] == live and out.err == ""
    assert main(["play", str(chain / "level1.toml"), "--replay", str(run), "--exit-at-end",
                 "--size", "64x48"]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("warning: ") and "replayed on" in err[0]


def test_an_old_recording_without_the_level_still_plays(chain, capsys):
    old = chain / "old.jsonl"
    old.write_text('{"format": "retro3d-inputs", "version": 1, "tick_rate": 60}\n'
                   '{"tick": 0, "down": ["up"]}\n{"tick": 30, "up": ["up"]}\n')
    script = InputScript.load(old)
    assert script.level is None and script.level_hash is None
    out = simulate(str(chain / "level1.toml"), 40, None, str(old))
    assert out["ticks"] == 40 and capsys.readouterr().err == ""


@pytest.mark.parametrize("line, field", [
    ('{"format": "retro3d-inputs", "version": 1, "level": 3}', "level"),
    ('{"format": "retro3d-inputs", "version": 1, "level": ""}', "level"),
    ('{"format": "retro3d-inputs", "version": 1, "level_hash": "XYZ"}', "level_hash"),
])
def test_a_bad_level_in_the_header_is_one_line_naming_it(tmp_path, line, field):
    from game.core.errors import UserError

    bad = tmp_path / "bad.jsonl"
    bad.write_text(line + "\n")
    with pytest.raises(UserError, match=rf"bad.jsonl:1: {field}: "):
        InputScript.load(bad)
