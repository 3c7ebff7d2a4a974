"""The retro3d pytest plugin, run on users' test folders through pytester."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from game.core.errors import UserError
from game.sim import simulate
from game.testing import LevelRun, resolve_level

pytest_plugins = ["pytester"]

ROOT = Path(__file__).resolve().parents[1]
LEVEL = ROOT / "levels" / "space" / "level1.toml"
INPUTS = (
    '{"format": "retro3d-inputs", "version": 1}\n'
    '{"tick": 0, "down": ["up"]}\n'
    '{"tick": 30, "down": ["space"], "up": ["up"]}\n'
    '{"tick": 31, "up": ["space"]}\n'
)


@pytest.fixture
def project(pytester):
    """A user's project: a level folder and a tests folder beside it."""
    (pytester.path / "levels").mkdir()
    shutil.copy(LEVEL, pytester.path / "levels" / "field.toml")
    (pytester.path / "tests").mkdir()
    (pytester.path / "tests" / "thrust.jsonl").write_text(INPUTS)
    return pytester


# -- LevelRun: the same steps as simulate -------------------------------------------------
def test_a_run_with_an_input_file_has_the_hash_simulate_prints(tmp_path):
    inputs = tmp_path / "in.jsonl"
    inputs.write_text(INPUTS)
    expected = simulate(str(LEVEL), 90, None, str(inputs))
    run = LevelRun.load(LEVEL, inputs=inputs).step(90)
    assert run.hash == expected["state_hash"]
    assert run.event_counts == expected["events"] == {"fired": 1, "hit": 1}
    assert [e.kind for e in run.events()] == ["fired", "hit"]
    assert run.summary() == expected


def test_keys_pressed_in_python_save_as_an_input_file_that_simulate_replays(tmp_path):
    run = LevelRun.load("space/level1")
    run.hold("up", ticks=30).tap("space").step(59)
    assert run.tick == 90 and len(run.events("fired")) == 1
    saved = run.save_inputs(tmp_path / "saved.jsonl")
    assert simulate(str(LEVEL), 90, None, str(saved))["state_hash"] == run.hash
    moved = LevelRun.load(LEVEL).step(90)
    assert moved.hash != run.hash  # the keys did something


def test_inputs_given_as_a_list_are_checked_like_a_file():
    run = LevelRun.load(LEVEL, inputs=[{"tick": 0, "down": ["up"]}, {"tick": 30, "up": ["up"]}])
    run.step(40)
    assert run.find("player").velocity != LevelRun.load(LEVEL).step(40).find("player").velocity
    with pytest.raises(UserError, match=r"<inputs given in Python>:3: tick: 2 comes after"):
        LevelRun.load(LEVEL, inputs=[{"tick": 5}, {"tick": 2}])


def test_until_stops_early_and_level_names_resolve():
    run = LevelRun.load(LEVEL).step(500, until=lambda w: w.tick >= 7)
    assert run.tick == 7
    assert resolve_level("troll/level1") == ROOT / "levels" / "troll" / "level1.toml"
    with pytest.raises(UserError, match="space/levl1: no such level file or level name "
                       r"\(did you mean 'space/level1'\?\)"):
        resolve_level("space/levl1")
    with pytest.raises(UserError, match="nope.toml: level file not found"):
        resolve_level("nope.toml", ROOT)


# -- the fixtures, in a user's project --------------------------------------------------
GOLDEN_TEST = """
def test_field(retro3d):
    run = retro3d.run("../levels/field.toml", 90, inputs="thrust.jsonl")
    assert run.event_counts["fired"] == 1
    retro3d.check_golden(run)
"""


def test_a_missing_golden_fails_naming_the_flag_which_then_records_it(project):
    project.makefile(".py", **{"tests/test_field": GOLDEN_TEST})
    result = project.runpytest("tests")
    result.assert_outcomes(failed=1)
    result.stdout.fnmatch_lines(["*no golden hash 'test_field' in *golden_hashes.json; run "
                                 "pytest with --update-golden to record it*"])
    golden = project.path / "tests" / "golden_hashes.json"
    assert not golden.exists()

    result = project.runpytest("tests", "--update-golden")
    result.assert_outcomes(passed=1)
    result.stdout.fnmatch_lines(["retro3d: recorded 1 golden hash(es) in *golden_hashes.json"])
    entry = json.loads(golden.read_text())["test_field"]
    inputs = project.path / "tests" / "thrust.jsonl"
    expected = simulate(str(project.path / "levels" / "field.toml"), 90, None, str(inputs))
    assert entry["state_hash"] == expected["state_hash"]
    assert entry["ticks"] == 90 and entry["events"] == {"fired": 1, "hit": 1}

    project.runpytest("tests").assert_outcomes(passed=1)


def test_a_changed_hash_fails_and_says_what_changed(project):
    project.makefile(".py", **{"tests/test_field": GOLDEN_TEST})
    project.runpytest("tests", "--update-golden").assert_outcomes(passed=1)
    level = project.path / "levels" / "field.toml"
    level.write_text(level.read_text().replace("[10.0, 90.0, 0.0]", "[12.0, 90.0, 0.0]"))
    result = project.runpytest("tests")
    result.assert_outcomes(failed=1)
    result.stdout.fnmatch_lines(["*state hash of 'test_field' changed: * -> * (same counts "
                                 "and outcome; *); if the change is intended, run pytest "
                                 "with --update-golden*"])
    project.runpytest("tests", "--update-golden").assert_outcomes(passed=1)
    project.runpytest("tests").assert_outcomes(passed=1)


def test_the_level_mark_gives_a_stepped_run_and_parametrized_cases_have_own_goldens(project):
    project.makefile(".py", **{"tests/test_marked": """
import pytest

@pytest.mark.level("../levels/field.toml", ticks=90, inputs="thrust.jsonl")
def test_marked(level_run, retro3d):
    assert level_run.tick == 90 and level_run.events("fired")
    retro3d.check_golden(level_run, "thrust")

@pytest.mark.parametrize("seed", [1, 2])
def test_seeds(retro3d, seed):
    retro3d.check_golden(retro3d.run("space/level1", 30, seed=seed))

@pytest.mark.level("../levels/field.toml", tick=3)
def test_typo(level_run):
    pass
"""})
    result = project.runpytest("tests", "--update-golden")
    result.assert_outcomes(passed=3, errors=1)
    result.stdout.fnmatch_lines(["*pytest.mark.level: unknown argument 'tick'*"])
    entries = json.loads((project.path / "tests" / "golden_hashes.json").read_text())
    assert sorted(entries) == ["test_seeds[1]", "test_seeds[2]", "thrust"]
    assert entries["test_seeds[1]"]["state_hash"] != entries["test_seeds[2]"]["state_hash"]
    assert entries["thrust"]["seed"] == 1


def test_a_bad_level_fails_the_test_with_its_one_line_message(project):
    level = project.path / "levels" / "field.toml"
    level.write_text(level.read_text().replace("radius = 12.0", "radius = -3.0", 1))
    project.makefile(".py", **{"tests/test_bad": """
def test_bad(retro3d):
    retro3d.load("../levels/field.toml")
"""})
    result = project.runpytest("tests")
    result.assert_outcomes(failed=1)
    result.stdout.fnmatch_lines(["*/levels/field.toml: objects[[]0].radius: expected a "
                                 "number >= 0.001*"])
    result.stdout.no_fnmatch_line("*During handling*")
    result.stdout.no_fnmatch_line("*Traceback*")


def test_the_ini_option_keeps_one_golden_file_for_the_project(project):
    project.makeini("[pytest]\nretro3d_golden = goldens/all.json\n")
    (project.path / "goldens").mkdir()
    project.makefile(".py", **{"tests/test_field": GOLDEN_TEST})
    project.runpytest("tests", "--update-golden").assert_outcomes(passed=1)
    assert "test_field" in json.loads((project.path / "goldens" / "all.json").read_text())
    assert not (project.path / "tests" / "golden_hashes.json").exists()
