"""Options and best scores on disk: defaults, corrupt files, atomic saves, the folders."""

from __future__ import annotations

import json
from pathlib import Path

from game.ui.bindings import Binder, rebind
from game.ui.paths import config_dir, data_dir
from game.ui.progress import Progress, level_key
from game.ui.settings import Settings, Store, parse

ROOT = Path(__file__).resolve().parents[1]


def test_the_user_folders_follow_the_environment(monkeypatch, tmp_path):
    monkeypatch.setenv("RETRO3D_CONFIG_DIR", str(tmp_path / "c"))
    monkeypatch.setenv("RETRO3D_DATA_DIR", str(tmp_path / "d"))
    assert config_dir() == tmp_path / "c" and data_dir() == tmp_path / "d"
    store = Store.load()
    store.settings.mute = True
    assert store.save() is None
    assert (tmp_path / "c" / "settings.toml").is_file()
    monkeypatch.delenv("RETRO3D_CONFIG_DIR")
    assert config_dir().name == "retro3d"  # platformdirs' folder, not the test's


def test_options_round_trip_through_the_file(tmp_path):
    store = Store.load(tmp_path / "settings.toml")
    assert store.settings == Settings()  # no file: the defaults, no warning needed
    s = store.settings
    s.master_volume, s.invert_y, s.mouse_sensitivity = 0.3, True, 2.5
    s.keys["troll"]["throw"] = ["x", "pad 2"]
    assert store.save() is None
    again = Store.load(tmp_path / "settings.toml").settings
    assert again == s
    assert again.volume("music") == 0.3 * s.music_volume
    again.mute = True
    assert again.volume("effects") == 0.0


def test_a_corrupt_file_warns_once_uses_defaults_for_what_is_bad_and_is_kept_until_saved(tmp_path):
    path = tmp_path / "settings.toml"
    path.write_text('master_volume = "loud"\nshow_fps = true\n')
    warnings = []
    store = Store.load(path, warn=warnings.append)
    # the default for the bad option, the rest as written (issue 23)
    assert store.settings == Settings(show_fps=True)
    assert len(warnings) == 1 and "master_volume" in warnings[0] and str(path) in warnings[0]
    assert path.read_text().startswith('master_volume = "loud"')  # untouched by loading
    path.write_text("this is [not toml")
    warnings.clear()
    store = Store.load(path, warn=warnings.append)
    assert len(warnings) == 1 and "not TOML" in warnings[0]
    assert path.read_text() == "this is [not toml"
    store.settings.mute = True
    assert store.save() is None  # the player saved: now it is replaced, whole
    assert Store.load(path, warn=warnings.append).settings.mute is True
    assert len(warnings) == 1


def test_numbers_out_of_range_are_clamped_and_unknown_keys_ignored():
    s = parse("master_volume = 3\nmouse_sensitivity = 0\nfuture_thing = 1\n"
              "[keys.space]\nfire = ['f']\nwarp = ['w']\n[keys.pinball]\nflip = ['x']\n")
    assert s.master_volume == 1.0 and s.mouse_sensitivity == 0.1
    assert s.keys["space"]["fire"] == ["f"] and "warp" not in s.keys["space"]


def test_rebinding_a_key_keeps_the_pad_button_and_vice_versa():
    assert rebind(["space", "pad 0", "mouse 1"], "f") == ["f", "pad 0"]
    assert rebind(["space", "pad 0"], "pad 3") == ["pad 3", "space"]


def test_the_binder_sends_the_avatars_own_key_names_whatever_was_pressed():
    avatar = {"thrust": ["up", "w"], "fire": ["space", "pad 0"]}
    b = Binder(avatar, {"thrust": ["i"], "fire": ["space", "pad 0"]})
    assert b.keys_for("i") == ["up"]
    assert b.keys_for("up") == [] and b.keys_for("w") == []  # unbound from thrust: swallowed
    assert b.keys_for("pad 0") == ["space"]
    assert b.keys_for("x") == ["x"]  # no action's key: passes through


def test_best_scores_and_times_are_kept_per_level(tmp_path):
    path = tmp_path / "data" / "progress.json"
    level = ROOT / "levels" / "space" / "level1.toml"
    prog = Progress.load(path)
    assert prog.record(level, 500, None) == []  # a loss beats nothing
    assert prog.best(level) == {"played": 1}
    assert prog.record(level, 300, 42.5) == ["score", "time"]
    assert prog.record(level, 200, 50.0) == []  # neither better
    assert prog.record(level, 900, None) == []  # a loss has no time and sets no best
    assert prog.record(level, 0, 30.0) == ["time"]  # 0 points is no best score
    assert prog.save() is None
    again = Progress.load(path)
    assert again.best(level) == {"best_score": 300, "best_time": 30.0, "played": 5}
    assert level_key(level) == "space/level1.toml"
    assert json.loads(path.read_text())["levels"]["space/level1.toml"]["best_score"] == 300
    path.write_text("{broken")
    warnings = []
    assert Progress.load(path, warn=warnings.append).levels == {}
    assert len(warnings) == 1 and str(path) in warnings[0]
