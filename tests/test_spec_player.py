"""What a GameSpec tells the player side: title, levels, score, controls, music, palette.

Registration refuses a spec whose player-side fields are wrong, naming the field;
the built-in games declare every one, and their controls match what their kinds read.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest
from pyglm import glm

from game.api import Action, Controls
from game.core.level import load_level
from game.core.registry import games
from game.core.spec import spec_problems
from game.sim import run
from tests import plugin_games

ROOT = Path(__file__).resolve().parents[1]


def problems_with(**changes) -> list[str]:
    return spec_problems(dataclasses.replace(plugin_games.SPEC, **changes))


def test_a_spec_without_player_fields_gets_working_defaults():
    spec = plugin_games.SPEC
    assert spec_problems(spec) == []
    assert spec.display_title() == "Rocks"
    assert spec.level_score(object()) == 0
    assert spec.controls.actions == () and spec.controls.mouse == "none"
    assert spec.levels is None and spec.palette is None and spec.music is None


@pytest.mark.parametrize("changes, expected", [
    ({"title": "x" * 41}, "title: expected printable text"),
    ({"title": "a\x00b"}, "title: expected printable text"),
    ({"levels": Path("/nonexistent/levels")}, "levels: /nonexistent/levels is not a folder"),
    ({"score": 3}, "score: expected a function, got int"),
    ({"music": "Music Space"}, "music: expected a sound name"),
    ({"palette": ("rock", "rok")}, "palette names 'rok', not a kind of this game"),
    ({"palette": "rock"}, "palette: expected a tuple of kind names"),
    ({"controls": {"fire": ["space"]}}, "controls: expected a game.api.Controls, got dict"),
    ({"controls": Controls(mouse="wiggle")}, "controls.mouse: expected one of none, look, steer"),
    ({"controls": Controls(mouse_turn=0)}, "controls.mouse_turn: expected radians in (0, 10]"),
    ({"controls": Controls(axes="move_x")}, "controls.axes: expected a tuple of axis names"),
    ({"controls": Controls(actions=(Action("fire", "Fire", ("space",)),) * 2)},
     "controls action 'fire': named twice"),
    ({"controls": Controls(actions=(Action("Fire", "Fire", ("space",)),))},
     "controls action 'Fire': expected a lower-case name"),
    ({"controls": Controls(actions=(Action("fire", "", ("space",)),))},
     "controls action 'fire': label: expected 1 to 32 characters"),
    ({"controls": Controls(actions=(Action("fire", "Fire", ()),))},
     "controls action 'fire': keys: expected 1 to 8 key names"),
    ({"controls": Controls(actions=(Action("fire", "Fire", "space"),))},
     "controls action 'fire': keys: expected 1 to 8 key names"),
])
def test_registration_refuses_a_wrong_player_field_naming_it(changes, expected):
    found = problems_with(**changes)
    assert any(p.startswith(expected) for p in found), found


@pytest.mark.parametrize("name", ["space", "troll"])
def test_the_built_in_games_declare_every_player_field(name):
    spec = games()[name]
    assert spec.title and spec.display_title() == spec.title
    assert spec.levels is not None and sorted(spec.levels.glob("*.toml"))
    assert spec.score is not None and spec.music == f"music_{name}"
    assert spec.palette and set(spec.palette) <= set(spec.kinds)
    assert not {"bullet", "explosion"} & set(spec.palette)  # spawned in play, never placed
    assert spec.controls.mouse in ("look", "steer") and spec.controls.actions
    labels = [a.label for a in spec.controls.actions]
    assert len(set(a.name for a in spec.controls.actions)) == len(labels)


@pytest.mark.parametrize("name, action", [("space", "thrust"), ("troll", "forward")])
def test_holding_an_actions_first_key_is_what_the_kind_obeys(name, action):
    """keys[0] is the name the simulation reads: holding it moves the avatar."""
    from game.core.inputs import InputState

    spec = games()[name]
    key = spec.controls.action(action).keys[0]
    level = load_level(spec.levels / "level1.toml")

    def distance(held):
        world = level.build(seed=3)
        start = glm.vec3(world.objects_of("avatar")[0].position)
        for tick in range(90):
            world.step(InputState(held=frozenset(held), pressed=frozenset(held if tick == 0
                                                                          else ())))
        return glm.distance(world.objects_of("avatar")[0].position, start)

    assert distance({key}) > distance(set()) + 1.0


def test_the_space_score_outlives_the_avatar():
    """The score is read from the rules' avatar, which stays there after it died."""
    spec = games()["space"]
    world = load_level(spec.levels / "level1.toml").build(seed=1)
    run(world, 2)
    avatar = world.rules.avatar
    avatar.score = 250
    avatar.kill()
    run(world, 2)
    assert not world.objects_of("avatar")
    assert spec.level_score(world) == 250


def test_a_plugin_with_a_levels_folder_is_served_like_the_built_in_games(tmp_path):
    """Its levels are listed and named GAME/NAME, it is on the title screen, its score and
    its controls are the spec's, and its progress key does not depend on where it lives."""
    from game.core.paths import level_path, packaged_levels
    from game.core.registry import registered
    from game.ui import screens
    from game.ui.progress import level_key, level_score
    from game.ui.settings import Settings, default_keys

    levels = tmp_path / "site" / "rocks_pkg" / "levels"
    levels.mkdir(parents=True)
    (levels / "quarry.toml").write_text('[level]\ngame = "rocks"\nname = "Quarry"\n\n'
                                        '[[objects]]\nkind = "rock"\nname = "big"\n')
    controls = Controls(actions=(Action("smash", "Smash a rock", ("x", "pad 0")),))
    spec = dataclasses.replace(plugin_games.SPEC, title="Rock quarry", levels=levels,
                               score=lambda world: 7 * len(world.objects_of("rock")),
                               controls=controls)
    with registered(spec):
        assert ("rocks/quarry", levels / "quarry.toml") in packaged_levels()
        assert level_path("rocks/quarry") == levels / "quarry.toml"
        assert "rocks" in screens.title_games()
        assert screens.game_title("rocks") == "Rock quarry"
        assert [lv.header.name for lv in screens.game_levels("rocks")] == ["Quarry"]
        assert screens.action_label("rocks", "smash") == "Smash a rock"
        assert ("rocks", "Rock quarry") in screens.rebindable_games()
        assert default_keys()["rocks"] == {"smash": ["x", "pad 0"]}
        assert Settings().keys["rocks"] == {"smash": ["x", "pad 0"]}
        world = load_level("rocks/quarry").build()
        assert level_score(world) == 7
        assert level_key(levels / "quarry.toml") == "rocks/quarry.toml"
    assert "rocks" not in screens.title_games()


def test_old_settings_files_keep_the_mouse_option_and_other_games_keys():
    import warnings

    from game.ui.settings import Settings, parse

    s = parse('space_mouse = false\n[keys.gone]\nfly = ["g"]\n[keys.space]\nfire = ["k"]\n')
    assert s.mouse_steers is False  # the old name of the option
    assert s.keys["gone"] == {"fly": ["g"]}  # a game not installed now: kept as written
    assert s.keys["space"]["fire"] == ["k"]
    assert "[keys.gone]" in s.to_toml() and "mouse_steers = false" in s.to_toml()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        assert Settings().space_mouse is True
    assert caught and issubclass(caught[0].category, DeprecationWarning)
