"""Input snapshots, the input file format, and record -> replay equality."""

import pytest

from game.core.errors import UserError
from game.core.inputs import InputRecorder, InputScript, InputState, LiveInput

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


# -- limits and strictness (issue 12: each a shrunk reproducer) ---------------------------
@pytest.mark.parametrize("header, field", [
    ('{"format": "retro3d-inputs", "version": true}', "version"),  # True == 1 in Python
    ('{"format": "retro3d-inputs", "version": 1.0}', "version"),
    ('{"format": "retro3d-inputs", "version": 1, "tick_rate": 60.0}', "tick_rate"),
    ('{"format": "retro3d-inputs", "version": 1, "tick_rate": true}', "tick_rate"),
])
def test_header_numbers_must_be_json_integers(header, field):
    with pytest.raises(UserError, match=f"rec.jsonl:1: {field}: expected"):
        InputScript.parse(header + "\n", "rec.jsonl")


def test_a_tick_must_be_an_integer_not_a_float_or_a_flag():
    for tick in ("1.0", "true"):
        with pytest.raises(UserError, match="rec.jsonl:2: tick"):
            InputScript.parse(HEADER + '{"tick": ' + tick + "}\n", "rec.jsonl")


def test_a_utf8_bom_is_accepted_as_in_level_files(tmp_path):
    path = tmp_path / "rec.jsonl"
    path.write_bytes(b"\xef\xbb\xbf" + (HEADER + '{"tick": 1, "down": ["up"]}\n').encode())
    script = InputScript.load(path)
    assert [script.snapshot(t).down("up") for t in range(2)] == [False, True]
    assert InputScript.parse("\ufeff" + HEADER).last_tick == -1


@pytest.mark.parametrize("separator", ["\u2028", "\x85", "\x0c", "\x1e"])
def test_only_newline_ends_a_line(tmp_path, separator):
    # split at the separator these would be two good lines; as one line it is not JSON
    text = HEADER + '{"tick": 1, "down": ["up"]}' + separator + '{"tick": 2}\n'
    with pytest.raises(UserError, match=r"rec\.jsonl:2: not JSON"):
        InputScript.parse(text, "rec.jsonl")
    path = tmp_path / "rec.jsonl"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(UserError, match=r"rec\.jsonl:2: not JSON"):
        InputScript.load(path)


def test_a_huge_line_is_refused_after_reading_one_line_length(tmp_path):
    import tracemalloc

    from game.core.inputs import MAX_LINE_BYTES

    path = tmp_path / "rec.jsonl"
    path.write_text(HEADER + '{"tick": 1, "down": ["' + "a" * 8_000_000 + '"]}\n')
    tracemalloc.start()
    try:
        with pytest.raises(UserError, match=f"rec.jsonl:2: line longer than {MAX_LINE_BYTES}"):
            InputScript.load(path)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < 1024 * 1024  # bytes; the whole 8 MB line is never read (100 MB took 2 GB)


def test_a_file_over_the_size_limit_is_refused_before_reading(tmp_path):
    from game.core.inputs import MAX_FILE_BYTES

    path = tmp_path / "rec.jsonl"
    with open(path, "wb") as f:
        f.write(HEADER.encode())
        f.truncate(MAX_FILE_BYTES + 1)  # sparse: costs no disk
    with pytest.raises(UserError, match=f"{MAX_FILE_BYTES + 1} bytes, an input file may"):
        InputScript.load(path)


def test_distinct_key_names_and_lines_are_bounded(monkeypatch):
    from game.core import inputs

    many = HEADER + "".join(f'{{"tick": {i}, "down": ["k{i}"]}}\n' for i in range(300))
    with pytest.raises(UserError, match=r"rec.jsonl:258: over 256 different key and axis"):
        InputScript.parse(many, "rec.jsonl")
    monkeypatch.setattr(inputs, "MAX_LINES", 10)
    lines = HEADER + "".join(f'{{"tick": {i}}}\n' for i in range(20))
    with pytest.raises(UserError, match=r"rec.jsonl:11: over 10 lines"):
        InputScript.parse(lines, "rec.jsonl")


def test_key_names_with_control_characters_are_refused_and_never_echoed():
    for bad in ('"\\u001b[2J"', '""', '"' + "x" * 33 + '"', "3"):
        with pytest.raises(UserError, match="down: expected key names") as err:
            InputScript.parse(HEADER + '{"tick": 1, "down": [' + bad + "]}\n", "rec.jsonl")
        assert "\x1b" not in str(err.value)
    with pytest.raises(UserError, match=r'"\\u001b\[2J": unknown key') as err:
        InputScript.parse(HEADER + '{"tick": 1, "\\u001b[2J": 1}\n', "rec.jsonl")
    assert "\x1b" not in str(err.value)


def test_the_recorder_stops_at_the_line_limit_with_one_warning(tmp_path, monkeypatch, capsys):
    from game.core import errors, inputs

    monkeypatch.setattr(inputs, "MAX_LINES", 5)
    monkeypatch.setattr(errors, "_WARNED", set())
    rec = InputRecorder(60)
    for tick in range(10):
        rec.record(tick, down=["up"] if tick % 2 == 0 else (), up=["up"] if tick % 2 else ())
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "recording stopped at tick 4" in err
    rec.save(tmp_path / "rec.jsonl")
    assert InputScript.load(tmp_path / "rec.jsonl").last_tick == 3  # the file reads back


def test_lines_of_one_tick_merge_and_axes_hold():
    s = InputScript.parse(HEADER + '{"tick": 2, "down": ["a"]}\n{"tick": 2, "down": ["b"], '
                          '"axes": {"move_x": 0.5}}\n')
    state = [s.snapshot(t) for t in range(4)][2]
    assert state.held == {"a", "b"} and state.axis("move_x") == 0.5


def test_input_states_are_frozen_dataclasses_with_fresh_axes_each():
    """InputState's own __init__ keeps what the dataclass's gave: positional and keyword
    fields, a new axes dict each, equality, replace() and no assignment."""
    import dataclasses

    a, b = InputState(), InputState()
    assert a == b and a.axes == {} and a.axes is not b.axes
    c = InputState(frozenset({"x"}), frozenset({"x"}), axes={"move_x": 0.5})
    assert (c.held, c.pressed, c.released, c.axes) == ({"x"}, {"x"}, frozenset(),
                                                       {"move_x": 0.5})
    assert dataclasses.replace(c, held=frozenset()) == InputState(
        pressed=frozenset({"x"}), axes={"move_x": 0.5})
    with pytest.raises(dataclasses.FrozenInstanceError):
        a.held = frozenset({"y"})
