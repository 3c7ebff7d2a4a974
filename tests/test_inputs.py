"""Input snapshots, the input file format, and record -> replay equality."""

import pytest

from game.core.errors import UserError
from game.core.inputs import InputRecorder, InputScript, LiveInput

HEADER = '{"format": "retro3d-inputs", "version": 1, "tick_rate": 60}\n'


def test_script_holds_presses_and_releases_at_their_ticks():
    s = InputScript.parse(HEADER + '{"tick": 1, "down": ["up"]}\n{"tick": 3, "up": ["up"]}\n')
    states = [s.snapshot(t) for t in range(5)]
    assert [st.down("up") for st in states] == [False, True, True, False, False]
    assert [st.hit("up") for st in states] == [False, True, False, False, False]
    assert "up" in states[3].released


@pytest.mark.parametrize(
    "text, fragment",
    [
        ("", "empty input file"),
        ('{"format": "x", "version": 1}\n', "format"),
        ('{"format": "retro3d-inputs", "version": 2}\n', "version"),
        # recorded at another rate, every tick number would mean another time
        ('{"format": "retro3d-inputs", "version": 1, "tick_rate": 30}\n', "tick_rate"),
        ('{"format": "retro3d-inputs", "version": 1, "tick_rate": "60"}\n', "tick_rate"),
        (HEADER + "not json\n", ":2: not JSON"),
        (HEADER + '{"tick": -1}\n', "tick"),
        (HEADER + '{"tick": 5}\n{"tick": 2}\n', ":3: tick"),
        (HEADER + '{"tick": 1, "down": "up"}\n', "down"),
        (HEADER + '{"tick": 1, "axes": {"x": 3}}\n', "axes"),
        (HEADER + '{"tick": 1, "keys": []}\n', "keys: unknown key"),
    ],
)
def test_bad_input_files_name_file_and_field(text, fragment):
    with pytest.raises(UserError) as err:
        InputScript.parse(text, "rec.jsonl")
    assert str(err.value).startswith("rec.jsonl")
    assert fragment in str(err.value)


def test_live_input_recorded_then_replayed_gives_identical_snapshots(tmp_path):
    rec = InputRecorder(60)
    live = LiveInput(rec)
    script_of_events = {
        0: [("down", "up")],
        4: [("down", "space"), ("up", "space")],  # a tap within one tick
        7: [("up", "up"), ("down", "left")],
        9: [("axes", {"move_x": 0.5})],
        12: [("up", "left")],
    }
    live_states = []
    for tick in range(15):
        for action, arg in script_of_events.get(tick, []):
            if action == "down":
                live.key_down(arg)
            elif action == "up":
                live.key_up(arg)
            else:
                live.set_axes(arg)
        live_states.append(live.snapshot(tick))
    assert live_states[4].hit("space") and live_states[4].down("space")
    assert not live_states[5].down("space")
    path = tmp_path / "rec.jsonl"
    rec.save(path)
    replay = InputScript.load(path)
    assert [replay.snapshot(t) for t in range(15)] == live_states


def test_missing_input_file_is_a_user_error(tmp_path):
    with pytest.raises(UserError, match="not found"):
        InputScript.load(tmp_path / "none.jsonl")


def test_deeply_nested_json_line_is_a_user_error():
    with pytest.raises(UserError, match=r"rec\.jsonl:2: "):
        InputScript.parse(HEADER + "[" * 100_000 + "\n", "rec.jsonl")


def test_an_input_path_that_is_a_device_is_refused_without_reading_it():
    with pytest.raises(UserError, match="not a regular file"):
        InputScript.load("/dev/zero")  # reading it would never end


def test_an_input_path_that_is_a_folder_is_a_user_error(tmp_path):
    with pytest.raises(UserError, match=str(tmp_path)):
        InputScript.load(tmp_path)


def test_live_axes_replay_exactly_as_they_were_played(tmp_path):
    rec = InputRecorder(60)
    live = LiveInput(rec)
    live.set_axes({"move_x": 0.123456789, "look_y": -0.987654321})
    played = [live.snapshot(0), live.snapshot(1)]
    rec.save(tmp_path / "rec.jsonl")
    replay = InputScript.load(tmp_path / "rec.jsonl")
    assert [replay.snapshot(t) for t in range(2)] == played
    assert played[0].axis("move_x") != 0.0


def test_a_recording_carries_its_seed_and_simulate_replays_with_it(tmp_path):
    from pathlib import Path

    from game.core.level import load_level
    from game.core.statehash import state_hash
    from game.sim import run, simulate

    level = Path(__file__).resolve().parents[1] / "levels" / "space" / "level2.toml"
    rec = InputRecorder(60, seed=42)
    live = LiveInput(rec)
    world = load_level(level).build(42)
    for tick in range(120):
        if tick == 10:
            live.key_down("space")
        world.step(live.snapshot(world.tick))
    path = tmp_path / "rec.jsonl"
    rec.save(path)
    assert InputScript.load(path).seed == 42
    assert simulate(str(level), 120, None, str(path))["state_hash"] == state_hash(world)
    assert simulate(str(level), 120, 7, str(path))["state_hash"] != state_hash(world)
    replay = run(load_level(level).build(), 120, InputScript.load(path))  # the level's seed
    assert state_hash(replay) != state_hash(world)


@pytest.mark.parametrize("seed", ['"7"', "-1", "true", "1.5"])
def test_a_bad_seed_in_the_header_is_a_user_error(seed):
    text = '{"format": "retro3d-inputs", "version": 1, "seed": ' + seed + "}\n"
    with pytest.raises(UserError, match="rec.jsonl:1: seed"):
        InputScript.parse(text, "rec.jsonl")
