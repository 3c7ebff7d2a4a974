"""Games are plugins: found through the entry-point group retro3d.games, broken ones isolated."""

from __future__ import annotations

import subprocess
import sys
from importlib.metadata import EntryPoint
from pathlib import Path

import pytest

from game.core import registry
from game.core.errors import UserError
from game.core.level import check_text, parse_level
from tests import plugin_games

ROOT = Path(__file__).resolve().parents[1]
GROUP = registry.GROUP


def ep(name: str, value: str) -> EntryPoint:
    return EntryPoint(name=name, value=value, group=GROUP)


def fake_site(tmp_path: Path, dists: dict[str, str]) -> Path:
    """A folder of installed-looking distributions: name-version -> entry_points.txt body."""
    site = tmp_path / "site"
    for dist, entry_points in dists.items():
        name, version = dist.rsplit("-", 1)
        info = site / f"{name}-{version}.dist-info"
        info.mkdir(parents=True)
        (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {name}\nVersion: {version}\n")
        (info / "entry_points.txt").write_text(f"[{GROUP}]\n{entry_points}\n")
    return site


def cli(site: Path, *args: str) -> subprocess.CompletedProcess:
    import os

    env = {**os.environ, "PYTHONPATH": f"{site}{os.pathsep}{ROOT}"}
    return subprocess.run([sys.executable, "-m", "game", *args], capture_output=True, text=True,
                          cwd=ROOT, env=env, timeout=120)


ROCKS_LEVEL = """
[level]
game = "rocks"
[[objects]]
kind = "rock"
name = "big"
health = 2.0
[[objects]]
kind = "pebble"
"""


def test_the_built_in_games_register_through_entry_points_like_any_plugin():
    found = registry.entries()
    assert {"space", "troll"} <= set(found)
    for name in ("space", "troll"):
        assert found[name].dist.startswith("retro3d-engine ") and found[name].problem is None
        assert found[name].value == f"game.{name}:SPEC"


def test_games_lists_an_installed_plugin_with_its_package_and_kinds(tmp_path):
    site = fake_site(tmp_path, {"rocksgame-1.0": "rocks = tests.plugin_games:SPEC"})
    proc = cli(site, "games")
    assert proc.returncode == 0, proc.stderr
    out = proc.stdout.splitlines()
    assert "rocks  (rocksgame 1.0, tests.plugin_games:SPEC)" in out
    assert "  Rocks to break." in out
    assert "  rock    A rock that breaks after a few hits." in out
    assert any(line.startswith("space  (retro3d-engine ") for line in out)
    assert any(line.startswith("troll  (retro3d-engine ") for line in out)
    level = tmp_path / "rocks.toml"
    level.write_text(ROCKS_LEVEL)
    proc = cli(site, "validate", str(level))
    assert proc.returncode == 0 and "ok" in proc.stdout, proc.stderr
    proc = cli(site, "simulate", str(level), "--ticks", "3")
    assert proc.returncode == 0 and '"outcome": "won"' in proc.stdout, proc.stderr


def test_a_broken_plugin_stops_only_the_levels_that_need_it(tmp_path):
    site = fake_site(tmp_path, {"brokengame-0.1": "broken = no_such_module_xyz:SPEC"})
    proc = cli(site, "games")
    assert proc.returncode == 0
    assert "broken  (brokengame 0.1, no_such_module_xyz:SPEC)" in proc.stdout
    assert "  broken: cannot import it (ModuleNotFoundError: No module named" in proc.stdout
    assert "space  (retro3d-engine " in proc.stdout
    level = tmp_path / "b.toml"
    level.write_text('[level]\ngame = "broken"\n')
    proc = cli(site, "validate", str(level))
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in proc.stderr
    assert "level.game: game plugin 'broken' (brokengame 0.1, no_such_module_xyz:SPEC) is " \
           "broken: cannot import it" in lines[0]
    assert "(line 2)" in lines[0]
    proc = cli(site, "validate", str(ROOT / "levels/space/level1.toml"))
    assert proc.returncode == 0, proc.stderr


def test_a_second_package_with_a_taken_name_is_refused_and_the_first_keeps_working(tmp_path):
    site = fake_site(tmp_path, {"dupe-0.2": "troll = tests.plugin_games:SPEC"})
    proc = cli(site, "validate", str(ROOT / "levels/troll/level1.toml"))
    assert proc.returncode == 0, proc.stderr  # the built-in troll game still plays
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("warning: game plugin 'troll' (dupe 0.2, "
                                                   "tests.plugin_games:SPEC) refused: ")
    assert "the name 'troll' is registered by retro3d" in lines[0]
    assert "(game.troll:SPEC) already" in lines[0] and "Traceback" not in proc.stderr
    games = cli(site, "games")
    assert games.returncode == 0
    out = games.stdout.splitlines()
    assert "troll  (dupe 0.2, tests.plugin_games:SPEC)" in out
    assert any(line.startswith("  refused: the name 'troll'") for line in out)
    assert any(line.startswith("  troll ") for line in out)  # the built-in game's kinds


def test_of_two_plugins_with_one_name_the_first_by_package_keeps_it():
    a, b = ep("rocks", "tests.plugin_games:SPEC"), ep("rocks", "tests.plugin_games:ROCKS_TOO")
    for order in ([a, b], [b, a]):  # the same winner whatever order they are found in
        refused: list = []
        found = registry.load_entries(order, refused)
        assert found["rocks"].spec is plugin_games.ROCKS_TOO and found["rocks"].problem is None
        assert [e.value for e in refused] == ["tests.plugin_games:SPEC"]
        assert refused[0].problem.startswith("refused: the name 'rocks' is registered by ")


def test_registered_refuses_a_name_that_is_taken():
    import dataclasses

    with pytest.raises(ValueError, match="game 'space': the name is registered by retro3d"):
        with registry.registered(dataclasses.replace(plugin_games.SPEC, name="space")):
            pass
    assert registry.games()["space"].title == "Space shooter"


def test_every_registration_problem_is_listed():
    found = registry.load_entries([ep("bad", "tests.plugin_games:MANY_PROBLEMS")])
    problem = found["bad"].problem
    assert "(and" not in problem and problem.count("; ") >= 2, problem
    for part in ("title: expected printable text", "music: expected a sound name",
                 "palette names 'rok'"):
        assert part in problem


@pytest.mark.parametrize("value, problem", [
    ("tests.plugin_games:NOT_A_SPEC", "expected a game.api.GameSpec, got dict"),
    ("tests.plugin_games:TYPO", "kind 'typo': interacts_with names 'rok', not a kind of this "
                                "game (did you mean 'rock'?)"),
    ("tests.plugin_games:MISNAMED", "its spec is named 'other'; the entry point must use"),
    ("tests.plugin_games:NO_SUCH_NAME", "cannot import it (AttributeError"),
    ("tests.plugin_games", "expected a game.api.GameSpec, got module"),
])
def test_a_broken_entry_point_is_one_problem_naming_it_and_the_rest_load(value, problem):
    found = registry.load_entries([ep("bad", value), ep("rocks", "tests.plugin_games:SPEC")])
    assert found["rocks"].spec is plugin_games.SPEC and found["rocks"].problem is None
    assert found["bad"].spec is None and problem in found["bad"].problem
    assert found["bad"].describe() == f"game plugin 'bad' (no package, {value})"


def test_one_package_seen_twice_on_the_path_is_one_registration():
    found = registry.load_entries([ep("rocks", "tests.plugin_games:SPEC")] * 2)
    assert found["rocks"].problem is None


def test_metadata_left_under_the_old_distribution_name_breaks_nothing(tmp_path):
    # a checkout installed as "retro3d" before keeps a retro3d.egg-info at its top
    site = fake_site(tmp_path, {"retro3d-0.1.0": "space = game.space:SPEC\n"
                                                 "troll = game.troll:SPEC"})
    proc = cli(site, "validate", str(ROOT / "levels/troll/level1.toml"))
    assert proc.returncode == 0 and "registered twice" not in proc.stderr, proc.stderr
    proc = cli(site, "docs", "--check")
    assert proc.returncode == 0, proc.stderr


def test_an_unknown_game_names_the_choices_and_a_level_never_imports_a_module(tmp_path):
    with pytest.raises(UserError, match=r"unknown game 'spaec' \(did you mean 'space'\?\)"):
        registry.get("spaec")
    level = tmp_path / "x.toml"
    level.write_text('[level]\ngame = "tests.plugin_games:SPEC"\n')
    code = ("import sys; from game.core.level import check_file\n"
            f"_, issues = check_file({str(level)!r})\n"
            "print(issues[0]); print('tests.plugin_games' in sys.modules)\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    message, imported = proc.stdout.splitlines()
    assert "level.game: " in message and "unknown game" in message
    assert imported == "False"


def test_a_registered_game_plays_by_its_own_kinds_and_leaves_afterwards():
    with registry.registered(plugin_games.SPEC):
        world = parse_level(ROCKS_LEVEL, "rocks.toml").build()
        rock = world.find("big")
        assert world.settings.clear_color == (0.0, 0.0, 0.1)
        world.step()  # the pebble sits inside the rock: one hit per step
        assert [amount for amount, _ in rock.hits] == [1.0]
        assert rock.hits[0][1].kind == "pebble"
        world.step()
        assert not rock.alive and world.outcome == "won"
    level, issues = check_text(ROCKS_LEVEL, "rocks.toml")
    assert level is None and "unknown game 'rocks'" in str(issues[0])


def test_registered_refuses_a_spec_that_would_not_register():
    with pytest.raises(ValueError, match="interacts_with names 'rok'"), \
            registry.registered(plugin_games.TYPO):
        pass
    assert "typo" not in registry.games()


def test_a_plugin_check_that_raises_is_one_line_naming_the_game(tmp_path, capsys):
    import dataclasses

    from game.cli import main
    from game.core.registry import registered
    from tests import plugin_games

    def broken_check(objects, report):
        raise KeyError("radius")

    spec = dataclasses.replace(plugin_games.SPEC, check=broken_check)
    level = tmp_path / "rocks.toml"
    level.write_text('[level]\ngame = "rocks"\n\n[[objects]]\nkind = "rock"\n')
    with registered(spec):
        code = main(["validate", str(level)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1, err
    assert "game 'rocks'" in err[0] and "check() failed" in err[0] and "KeyError" in err[0]
    assert "level.game" in err[0]


def test_games_lists_every_problem_of_a_broken_spec_on_its_own_line(tmp_path):
    site = fake_site(tmp_path, {"badgame-0.3": "bad = tests.plugin_games:MANY_PROBLEMS"})
    proc = cli(site, "games")
    assert proc.returncode == 0, proc.stderr
    out = proc.stdout.splitlines()
    at = out.index("bad  (badgame 0.3, tests.plugin_games:MANY_PROBLEMS)")
    assert out[at + 1] == "  broken: 3 problems"
    assert [line.split(":")[0].strip() for line in out[at + 2:at + 5]] == [
        "title", "music", "palette names 'rok', not a kind of this game (did you mean 'rock'?)"]
