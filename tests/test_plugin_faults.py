"""A plugin can't break anything else: a game's bug is one line naming the game, the kind,
the object and its level line, exit 2; in play, a message on screen and back to the title."""

from __future__ import annotations

import dataclasses
import os

import pygame
import pytest

from game.api.tools import HeadlessPlay
from game.cli import main
from game.core.errors import UserError
from game.core.level import parse_level
from game.core.registry import registered
from tests import plugin_games
from tests.hostile_util import LEVEL1, ROOT, game
from tests.render_util import FakeTime, frames

LEVEL = """[level]
game = "rocks"

[[objects]]
kind = "pebble"
position = [50.0, 0.0, 0.0]

[[objects]]
kind = "rock"
name = "big"
health = 2.0
"""
ROCK_LINE = 8  # the line of the rock's [[objects]] table above


def boom(*args, **kwargs):
    return {}["radius"]  # a KeyError, as a typo in a plugin gives


class BadRock(plugin_games.Rock):
    """A rock with a bug in each phase, switched on by ``broken``."""

    broken = ""

    @classmethod
    def from_params(cls, p, world):
        return {}["radius"] if cls.broken == "from_params" else cls(p)

    def control(self, dt):
        return {}["radius"] if self.broken == "control" else None

    def animate(self, dt):
        return {}["radius"] if self.broken == "animate" else None

    def draw(self, renderer):
        return {}["radius"] if self.broken == "draw" else None


def rocks_with(method: str, hook: str | None = None):
    """The rocks game with the rock's ``method`` (or the spec's ``hook``) raising."""
    if hook is not None:
        return dataclasses.replace(plugin_games.SPEC, **{hook: boom})
    rock = type("Rock", (BadRock,), {"broken": method})
    return dataclasses.replace(plugin_games.SPEC,
                               kinds={"rock": rock, "pebble": plugin_games.Pebble})


def one_line(capsys) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    assert "Traceback" not in err[0]
    return err[0]


@pytest.mark.parametrize("method, command", [
    ("from_params", ["validate"]),
    ("from_params", ["simulate", "--ticks", "3"]),
    ("control", ["simulate", "--ticks", "3"]),
    ("animate", ["simulate", "--ticks", "3"]),
    ("draw", ["render", "--size", "64x48"]),
])
def test_a_kind_that_raises_is_one_line_naming_game_kind_object_and_line(
        method, command, tmp_path, capsys):
    level = tmp_path / "rocks.toml"
    level.write_text(LEVEL)
    args = [command[0], str(level), *command[1:]]
    if command[0] == "render":
        args += ["--out", str(tmp_path / "r.png")]
    with registered(rocks_with(method)):
        code = main(args)
    line = one_line(capsys)
    assert code == 2
    assert line.startswith(f"error: {level}: objects[1]: game 'rocks', rock 'big': "
                           f"{method}() failed (KeyError: 'radius', at "
                           "tests/test_plugin_faults.py:")
    assert line.endswith(f"(line {ROCK_LINE})")


@pytest.mark.parametrize("hook, command", [
    ("setup", ["simulate", "--ticks", "1"]),
    ("hud", ["render", "--size", "64x48"]),
])
def test_a_spec_hook_that_raises_is_one_line_naming_the_game(hook, command, tmp_path, capsys):
    level = tmp_path / "rocks.toml"
    level.write_text(LEVEL)
    args = [command[0], str(level), *command[1:]]
    if command[0] == "render":
        args += ["--out", str(tmp_path / "r.png")]
    with registered(rocks_with("", hook=hook)):
        code = main(args)
    line = one_line(capsys)
    assert code == 2
    assert line.startswith(f"error: {level}: game 'rocks': {hook}() failed (KeyError: 'radius'")


def test_rules_that_raise_are_one_line(capsys):
    with registered(plugin_games.SPEC):
        world = parse_level(LEVEL, "rocks.toml").build()

        def rules(world):
            raise RuntimeError("no rules today")

        world.rules = rules
        with pytest.raises(UserError, match=r"game 'rocks': rules\(\) failed \(RuntimeError: "
                                            r"no rules today, at tests/test_plugin_faults.py"):
            world.step()


def test_an_object_made_during_play_is_named_by_kind_and_id():
    class Boom(plugin_games.Pebble):
        def animate(self, dt):
            raise ValueError("bad spin")

    with registered(plugin_games.SPEC):
        world = parse_level(LEVEL, "rocks.toml").build()
        world.join(Boom())
        with pytest.raises(UserError) as caught:
            world.step()
    assert "game 'rocks', pebble (#3, made during play): animate() failed (ValueError: " \
           "bad spin" in str(caught.value)
    assert "(line" not in str(caught.value)


def test_an_engine_bug_still_shows_its_traceback():
    """Only a game's own code becomes a one-line message: the engine's faults stay loud."""
    with registered(plugin_games.SPEC):
        world = parse_level(LEVEL, "rocks.toml").build()
        world._by_kind = None  # the engine's own state broken: not a plugin's fault
        with pytest.raises(AttributeError):
            world.step()


def test_in_play_a_failing_kind_shows_its_line_and_goes_back_to_the_title(tmp_path, capsys):
    from game.ui.player import Player
    from game.ui.progress import Progress
    from game.ui.settings import Store

    level = tmp_path / "rocks.toml"
    level.write_text(LEVEL)
    with registered(rocks_with("control")):
        clock = FakeTime()
        p = Player(level, size=(96, 64), time_source=clock, screenshots=tmp_path, max_fps=0,
                   ready_seconds=0.0, store=Store.load(tmp_path / "s.toml"),
                   progress=Progress.load(tmp_path / "p.json"))
        p.fake_time = clock
        try:
            frames(p, 3)
            assert p.running and p.level is None and p.menu.title == "RETRO3D"
            assert "rock 'big': control() failed (KeyError" in p.message
            assert p.message.endswith(f"(line {ROCK_LINE})")
            frames(p, 3)  # the title goes on
            assert p.running and p.menu.title == "RETRO3D"
        finally:
            p.close()
            pygame.display.quit()
    assert "control() failed" in capsys.readouterr().err


# -- asset names in code -------------------------------------------------------------------
class Marked(plugin_games.Rock):
    """A rock drawn as a textured sphere; its texture name is written in the code."""

    texture = "granit"  # a typo of the game's "granite"

    def draw(self, renderer):
        renderer.sphere(self.radius, self.texture)


def test_a_misspelt_texture_in_draw_fails_validate_with_the_object_line_and_a_hint(
        tmp_path, capsys):
    from tests.test_assets import solid

    assets = tmp_path / "rocks-assets"
    solid(assets / "textures" / "granite.png", (120, 120, 120))
    level = tmp_path / "rocks.toml"
    level.write_text(LEVEL)
    spec = dataclasses.replace(plugin_games.SPEC, assets=assets,
                               kinds={"rock": Marked, "pebble": plugin_games.Pebble})
    with registered(spec):
        assert main(["validate", str(level)]) == 2
        line = one_line(capsys)
        assert line.startswith(f"error: {level}: objects[1]: rock 'big': draw() asks for "
                               "the texture 'granit': no texture is named 'granit'")
        assert line.endswith("(did you mean 'granite'?) (line 8)")
        Marked.texture = "granite"
        try:
            assert main(["validate", str(level)]) == 0
        finally:
            Marked.texture = "granit"


def test_a_level_whose_game_cannot_build_it_is_a_message_and_the_title_stays(tmp_path):
    levels = tmp_path / "levels"
    levels.mkdir()
    (levels / "a_calm.toml").write_text('[level]\ngame = "rocks"\nname = "Calm"\n\n'
                                        '[[objects]]\nkind = "pebble"\n')
    (levels / "b_rocky.toml").write_text(LEVEL.replace('game = "rocks"',
                                                       'game = "rocks"\nname = "Rocky"'))
    spec = dataclasses.replace(rocks_with("from_params"), levels=levels)
    with registered(spec), HeadlessPlay(user_dir=tmp_path) as play:
        p = play.player
        p.title_game = "rocks"
        p.open_title()
        backdrop = play.world
        assert [i.text().split("   ")[0] for i in play.menu.items[1:3]] == ["Calm", "Rocky"]
        play.menu.selected = 2
        play.tap("return")
        assert play.menu.title == "RETRO3D" and p.level is None and play.world is backdrop
        assert "rock 'big': from_params() failed (KeyError: 'radius'" in play.message
        play.menu.selected = 1
        play.tap("return")  # the other level still starts
        assert p.level.header.name == "Calm" and play.menu is None


# -- a plugin that stops the interpreter on import (issue 23, failure 4) ----------------
@pytest.mark.parametrize("raised", ["SystemExit(3)", "KeyboardInterrupt()"])
def test_a_plugin_that_exits_on_import_breaks_only_itself(tmp_path, raised):
    from tests.test_plugins import fake_site

    site = fake_site(tmp_path, {"quitter-1.0": "quitter = quitter_plugin:SPEC"})
    (site / "quitter_plugin.py").write_text(f"raise {raised}\n")
    env = {"PYTHONPATH": f"{site}{os.pathsep}{ROOT}"}
    proc, _ = game("games", env=env)
    kind = raised.split("(")[0]
    assert proc.returncode == 0 and "quitter  (quitter 1.0, quitter_plugin:SPEC)" in proc.stdout
    assert f"  broken: cannot import it ({kind}" in proc.stdout
    assert "space  (retro3d-engine " in proc.stdout
    proc, _ = game("simulate", LEVEL1, "--ticks", 3, env=env)
    assert proc.returncode == 0
    level = tmp_path / "q.toml"
    level.write_text('[level]\ngame = "quitter"\n')
    proc, _ = game("validate", level, env=env)
    assert proc.returncode == 2 and "game plugin 'quitter'" in proc.line
