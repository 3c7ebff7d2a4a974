"""Installing and starting on a fresh machine: shipped level names, one-line errors."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tomllib
from pathlib import Path

from game.cli import main
from game.core.paths import LEVELS_DIR, level_path, packaged_levels

ROOT = Path(__file__).resolve().parents[1]


def stripped_env(**extra) -> dict:
    """A new user's shell: no display, no runtime dir, no audio driver chosen."""
    env = {"PATH": os.environ["PATH"], "HOME": os.environ.get("HOME", "/tmp")}
    env.update(extra)
    return env


def run_game(*args, env=None, timeout=120):
    return subprocess.run([sys.executable, "-m", "game", *args], capture_output=True, text=True,
                          env=env or stripped_env(), cwd=ROOT, timeout=timeout)


def test_a_shipped_level_by_name_simulates_exactly_as_its_file(capsys):
    assert main(["simulate", "space/level2", "--ticks", "90"]) == 0
    by_name = json.loads(capsys.readouterr().out)
    assert main(["simulate", str(LEVELS_DIR / "space" / "level2.toml"), "--ticks", "90"]) == 0
    by_path = json.loads(capsys.readouterr().out)
    assert by_name["state_hash"] == by_path["state_hash"]
    assert by_name["level"] == "space/level2"


def test_levels_lists_every_shipped_level_with_its_game_and_title(capsys):
    from game.core.registry import games

    assert main(["levels", "--json"]) == 0
    rows = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    named = sorted((f"{name}/{p.stem}", p) for name, spec in games().items() if spec.levels
                   for p in Path(spec.levels).glob("*.toml"))  # installed plugins' too
    files = [p for _, p in named]
    assert [r["name"] for r in rows] == [n for n, _ in named]
    assert {f"space/{p.stem}" for p in LEVELS_DIR.glob("space/*.toml")} <= set(
        r["name"] for r in rows)
    for row, path in zip(rows, files, strict=True):
        header = tomllib.loads(path.read_text())["level"]
        assert (row["game"], row["title"]) == (header["game"], header.get("name", ""))
    assert main(["levels"]) == 0
    table = capsys.readouterr().out.splitlines()
    assert table[0].split() == ["NAME", "GAME", "TITLE"] and len(table) == len(files) + 1
    assert any(line.split()[:2] == ["troll/level1", "troll"] for line in table)


def test_an_existing_file_is_never_shadowed_by_a_shipped_name(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "space").mkdir()
    (tmp_path / "space" / "level1").write_text("not a level")
    assert level_path("space/level1") == Path("space/level1")
    assert level_path("space/level3") == LEVELS_DIR / "space" / "level3.toml"
    assert level_path("../space/level3") == Path("../space/level3")  # never a name
    names = [name for name, _ in packaged_levels()]
    assert names == sorted(names) and [n for n in names if n.startswith("space/")][:1] == [
        "space/flyby"]


def test_an_unknown_level_name_is_one_line_pointing_at_levels(capsys):
    assert main(["simulate", "space/nope", "--ticks", "1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "space/nope" in err[0] and "python -m game levels" in err[0]


def test_a_shipped_name_first_means_play(tmp_path, capsys):
    # play refuses the unwritable --record before it opens a window: proof it was play.
    code = main(["troll/level1", "--record", str(tmp_path / "no" / "such" / "r.jsonl")])
    err = capsys.readouterr().err
    assert code == 2 and "--record" in err


def test_no_display_at_all_is_one_line_saying_so():
    proc = run_game("play", "space/level1")
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == 2 and len(lines) == 1, proc.stderr
    assert "neither DISPLAY nor WAYLAND_DISPLAY is set" in lines[0]
    assert "XDG_RUNTIME_DIR" not in proc.stderr


def test_a_display_nobody_answers_on_is_one_line_naming_it():
    display = next(f":{n}" for n in range(87, 200) if not Path(f"/tmp/.X11-unix/X{n}").exists())
    proc = run_game("play", "space/level1", env=stripped_env(DISPLAY=display))
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == 2 and len(lines) == 1, proc.stderr
    assert repr(display) in lines[0] and "no X server answers" in lines[0]
    assert "not set" not in lines[0]


def test_sound_without_a_card_is_one_line_of_ours_or_nothing():
    code = ("from game.ui.audio import Audio\n"
            "s = Audio()\nprint('ok' if s.ok else 'silent')\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env=stripped_env(SDL_AUDIODRIVER="alsa"), cwd=ROOT, timeout=60)
    lines = proc.stderr.strip().splitlines()
    if proc.stdout.strip() == "ok":  # this machine has a sound card
        assert lines == []
    else:
        assert proc.stdout.strip() == "silent"
        assert len(lines) == 1 and lines[0].startswith("note: no sound"), proc.stderr
        assert "ALSA lib" not in proc.stderr


def test_c_level_stderr_is_captured_and_kept_off_the_terminal():
    code = ("import os\nfrom game.quiet import c_stderr_captured\n"
            "with c_stderr_captured() as box:\n    os.write(2, b'ALSA lib noise\\n')\n"
            "print(repr(box[0]))\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env=stripped_env(), cwd=ROOT, timeout=60)
    assert proc.stderr == "" and proc.stdout.strip() == repr("ALSA lib noise\n")


def test_a_mismatched_accelerate_warning_never_reaches_stderr():
    # The logger PyOpenGL 4.0 warns on when accelerate is 3.1 (see GL-NOTES.md).
    code = ("import logging, game.render\n"
            "logging.getLogger('OpenGL.acceleratesupport').warning('Incompatible version')\n"
            "logging.getLogger('OpenGL.other').warning('still shown')\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env=stripped_env(), cwd=ROOT, timeout=60)
    assert "Incompatible" not in proc.stderr and "still shown" in proc.stderr
