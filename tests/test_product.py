"""The command line as a product: it names itself as it was run, errs in one style, writes
only where it should, and the README tells the truth about its name and its levels."""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from game import __version__
from game.cli import build_parser, main
from game.core.paths import DISTRIBUTION, LEVELS_DIR

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = Path(sys.executable).with_name("retro3d")  # the console script beside this Python
WIN = ROOT / "levels" / "space" / "level1.win.jsonl"


def run_cli(capsys, *args) -> tuple[int, str, str]:
    code = main([str(a) for a in args])
    out, err = capsys.readouterr()
    return code, out, err


def one_error_line(err: str) -> str:
    """The single ``error: ...`` line of ``err`` (the assertion fails on any other shape)."""
    lines = err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    return lines[0]


# -- the name it goes by -----------------------------------------------------------------
def test_the_distribution_has_its_own_name_and_one_version():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert project["name"] == DISTRIBUTION == "retro3d-engine"
    assert "version" not in project and project["dynamic"] == ["version"]
    assert re.search(r'^version = \{attr = "game.__version__"\}$',
                     (ROOT / "pyproject.toml").read_text(), re.M)
    from importlib.metadata import version

    assert version(DISTRIBUTION) == __version__  # what pip installed is the one number
    marble = tomllib.loads((ROOT / "examples/marble/pyproject.toml").read_text())["project"]
    assert any(re.match(r"retro3d-engine\b", d) for d in marble["dependencies"])


def test_version_prints_the_distribution_and_its_version(capsys):
    assert run_cli(capsys, "--version") == (0, f"{DISTRIBUTION} {__version__}\n", "")


def test_usage_and_hints_name_the_command_as_it_was_run(tmp_path):
    assert SCRIPT.is_file(), "the retro3d console script is installed beside this Python"
    env = {**os.environ, "RETRO3D_CONFIG_DIR": str(tmp_path), "RETRO3D_DATA_DIR": str(tmp_path)}
    for cmd, name in (([str(SCRIPT)], "retro3d"), ([sys.executable, "-m", "game"],
                                                    "python -m game")):
        def run(*args, cmd=cmd):
            return subprocess.run([*cmd, *args], capture_output=True, text=True, env=env,
                                  cwd=tmp_path, timeout=120)

        assert run("--help").stdout.startswith(f"usage: {name} [-h] [--version] COMMAND")
        assert run("simulate", "--help").stdout.startswith(f"usage: {name} simulate ")
        proc = run("simulate", "space/nope", "--ticks", "1")
        assert proc.stderr == ("error: space/nope: no such level file or level name "
                               f"({name} levels lists the names)\n")
        proc = run("simulate", "space/level1", "--ticks", "abc")
        assert proc.stderr == ("error: --ticks: expected an integer, got 'abc'; try: "
                               f"{name} simulate --help\n")


# -- one error style ---------------------------------------------------------------------
@pytest.mark.parametrize("args, words", [
    (["space/levl1"], "space/levl1: no such level file or level name (did you mean "
                      "'space/level1'?)"),
    (["simulate", "space/levl1", "--ticks", "5"], "(did you mean 'space/level1'?)"),
    (["simulate", "space/level1", "--ticks", "abc"], "--ticks: expected an integer, got 'abc'"),
    (["simulat"], "unknown command 'simulat' (did you mean 'simulate'?)"),
    (["simulate", "space/level1"], "--ticks: required without --inputs"),
    (["render", "space/level1"], "the following arguments are required: --out"),
    (["render", "space/level1", "--out", "x.png", "--seed", "1.5"], "--seed: expected an integer"),
    (["assets", "--only", "textur"], "--only: unknown value 'textur' (did you mean 'textures'?)"),
    (["levels", "--bogus"], "unrecognized arguments: --bogus"),
    (["play", "--size"], "--size: expected one argument"),
    (["validate"], "the following arguments are required: LEVEL"),
    (["troll/levle2", "--seed", "3"], "(did you mean 'troll/level2'?)"),
    (["render", "troll/levl3", "--out", "x.png"], "(did you mean 'troll/level3'?)"),
    (["edit", "space/flyb"], "(did you mean 'space/flyby'?)"),
    (["validate", "space/lvel2"], "(did you mean 'space/level2'?)"),
    (["bench", "space/levl1"], "(did you mean 'space/level1'?)"),
    (["bench", "scen"], "unknown case 'scen' (did you mean 'scene'?)"),
    (["play", "--replay", str(WIN), "spce/level1"], "(did you mean 'space/level1'?)"),
])
def test_every_mistake_is_one_error_line_with_exit_2(capsys, tmp_path, monkeypatch, args, words):
    monkeypatch.chdir(tmp_path)
    code, out, err = run_cli(capsys, *args)
    assert code == 2 and out == ""
    assert words in one_error_line(err)


def test_argparse_errors_end_in_a_hint_to_the_commands_help(capsys):
    code, _, err = run_cli(capsys, "render", "space/level1")
    assert one_error_line(err).endswith("; try: python -m game render --help")


def test_a_level_argument_that_exists_as_a_file_is_played_even_without_toml(tmp_path, capsys):
    level = tmp_path / "mine.level"
    level.write_text((LEVELS_DIR / "space" / "level1.toml").read_text())
    code, _, err = run_cli(capsys, level, "--record", tmp_path / "no" / "r.jsonl")
    assert code == 2 and "--record" in one_error_line(err)  # play's own check: it was play


def test_bench_checks_every_argument_before_it_runs_anything(capsys, tmp_path, monkeypatch):
    import game.commands.bench as bench

    def ran(*args, **kwargs):
        raise AssertionError("a case ran before the arguments were checked")

    monkeypatch.setattr(bench, "run_one", ran)
    monkeypatch.setattr("game.commands.bench.suite.run_suite", ran)
    for args, words in ((["--size", "0x0"], "--size"),
                        (["sim", "--profile", str(tmp_path)], "--profile"),
                        (["scene", "--shots", str(tmp_path / "no" / "shot")], "--shots"),
                        (["startup", "--level", "space/levl1"], "did you mean 'space/level1'"),
                        (["sim", "nope.toml"], "nope.toml: level file not found")):
        code, out, err = run_cli(capsys, "bench", *args)
        assert (code, out) == (2, "") and words in one_error_line(err), args


# -- help ----------------------------------------------------------------------------------
def test_every_value_has_a_metavar_of_one_style_and_every_default_shows(capsys):
    parser = build_parser()
    for name, sub in parser.commands.items():
        for action in sub._actions:
            if action.nargs == 0 or isinstance(action, argparse._HelpAction):
                continue
            where = f"{name} {'/'.join(action.option_strings) or action.dest}"
            # LEVEL, FILE, N, WxH, CASE|LEVEL: what the value is, never the option's name
            assert re.fullmatch(r"[A-Z][A-Z0-9|,.:\[\]]*|WxH", action.metavar or ""), where
            if action.default is not None and action.default is not False:
                shown = sub._get_formatter()._get_help_string(action)
                assert "default" in shown, where
    assert main(["render", "--help"]) == 0
    assert "--ticks N" in capsys.readouterr().out.replace("\n", " ")


def test_render_help_shows_that_ticks_defaults_to_0(capsys):
    assert main(["render", "--help"]) == 0
    help_text = " ".join(capsys.readouterr().out.split())
    assert "--ticks N simulation steps before the frame (default: 0)" in help_text


# -- writing only where it should --------------------------------------------------------
def test_without_a_checkout_docs_and_assets_default_to_the_current_folder(monkeypatch):
    import game.core.paths as paths

    monkeypatch.setattr(paths, "CHECKOUT", None)
    assert paths.output_dir("docs") == Path("docs")  # relative: under the current folder
    monkeypatch.setattr(paths, "CHECKOUT", ROOT)
    assert paths.output_dir("assets") == ROOT / "assets"


def test_a_shipped_level_inside_an_installed_package_is_not_edited_in_place(
        monkeypatch, capsys):
    import game.core.paths as paths

    monkeypatch.setattr(paths, "CHECKOUT", None)  # as if installed from a wheel
    monkeypatch.setattr("game.editor.app.main", lambda *a: pytest.fail("the editor opened"))
    code, _, err = run_cli(capsys, "edit", "space/level1")
    assert code == 2 and "space/level1: a level of the installed package" in one_error_line(err)
    assert "edit a copy instead: copy it to level1.toml here" in err


def test_docs_check_against_a_missing_file_says_what_it_compares_with(tmp_path, capsys):
    missing = tmp_path / "levels.md"
    code, _, err = run_cli(capsys, "docs", "--check", "--out", missing)
    line = one_error_line(err)
    assert code == 2 and f"{missing}: not found, so nothing to compare with (--check " in line
    assert "write them with: python -m game docs" in line and not missing.exists()


# -- replay == simulate ----------------------------------------------------------------------
def test_a_replay_without_level_asks_for_it_in_one_line():
    """No default level: the engine names no game, and a recording made on another
    level would replay as a different game."""
    proc = subprocess.run([sys.executable, "-m", "game", "play", "--replay", str(WIN)],
                          capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert proc.returncode == 2 and proc.stdout == ""
    assert proc.stderr.splitlines() == [
        f"error: --replay {WIN}: the recording does not name its level (it is older than "
        "recordings that do); name the LEVEL it was made on (python -m game play LEVEL "
        "--replay FILE)"]


# -- the window --------------------------------------------------------------------------
def test_the_window_class_is_retro3d_unless_the_player_chose_one():
    from game.render.context import name_the_window

    env = {"SDL_VIDEO_X11_WMCLASS": "__main__.py"}  # what importing pygame set
    name_the_window(env, "/x/game/__main__.py")
    assert env == {"SDL_VIDEO_X11_WMCLASS": "retro3d", "SDL_VIDEO_WAYLAND_WMCLASS": "retro3d"}
    env = {}
    name_the_window(env, "/venv/bin/retro3d")
    assert env["SDL_VIDEO_X11_WMCLASS"] == "retro3d"
    env = {"SDL_VIDEO_X11_WMCLASS": "mine", "SDL_VIDEO_WAYLAND_WMCLASS": "mine"}
    name_the_window(env, "/x/game/__main__.py")
    assert env == {"SDL_VIDEO_X11_WMCLASS": "mine", "SDL_VIDEO_WAYLAND_WMCLASS": "mine"}


@pytest.mark.parametrize("command", [["play", "space/level1"], ["edit", "space/level1"]])
def test_the_editor_fails_without_a_display_exactly_as_play_does(command):
    display = next(f":{n}" for n in range(87, 200) if not Path(f"/tmp/.X11-unix/X{n}").exists())
    hint = "`render` works headless" if command[0] == "play" else "--screenshot PNG works headless"
    base = {"PATH": os.environ["PATH"], "HOME": os.environ.get("HOME", "/tmp")}
    for env, words in ((base, "no display to open a window on (neither DISPLAY nor "
                              "WAYLAND_DISPLAY is set)"),
                       ({**base, "DISPLAY": display}, f"cannot reach the X display {display!r}")):
        proc = subprocess.run([sys.executable, "-m", "game", *command], capture_output=True,
                              text=True, env=env, cwd=ROOT, timeout=120)
        assert proc.returncode == 2 and proc.stdout == ""
        assert proc.stderr == f"error: {words}" + (
            f"; {hint}\n" if "neither" in words else
            f" (DISPLAY is set, but no X server answers there); {hint}\n")


# -- the README ------------------------------------------------------------------------------
def test_the_readme_names_the_distribution_and_says_how_the_name_was_checked():
    readme = (ROOT / "README.md").read_text()
    name = readme[readme.index("### The name: retro3d-engine"):]
    name = name[:name.index("\n## ")]
    assert "pip index versions retro3d-engine" in name and "unrelated" in name
    # PyPI's retro3d is another project: outside the warning, nothing says to install it
    assert not re.search(r"pip install retro3d(?![-\w])", readme.replace(name, ""))
    for doc in ("docs/testing.md", "docs/tutorial.md", "examples/marble/README.md"):
        assert not re.search(r"pip install retro3d(?![-\w])", (ROOT / doc).read_text()), doc


def test_the_readme_lists_exactly_the_shipped_levels():
    readme = (ROOT / "README.md").read_text()
    listed = re.search(r"^retro3d levels +# the shipped levels: (.+)$", readme, re.M)
    assert listed, "README.md: the line `retro3d levels  # the shipped levels: ...`"
    shipped = sorted(f"{p.parent.name}/{p.stem}" for p in LEVELS_DIR.glob("*/*.toml"))
    assert listed.group(1).split(", ") == shipped
