"""The marble's physics and the other kinds, on small levels stepped with the retro3d plugin."""

from __future__ import annotations

import math

import pytest
from marble_maze.marble import FALL_TIME, ROLL

HEADER = '[level]\ngame = "marble"\nseed = 1\n\n'
BOARD = '[[objects]]\nkind = "floor"\nposition = [0.0, 0.0]\nsize = [40.0, 40.0]\n\n'
GOAL = '[[objects]]\nkind = "goal"\nposition = [18.0, 18.0]\n\n'


def obj(kind: str, **keys) -> str:
    """One [[objects]] table in TOML."""
    lines = ["[[objects]]", f'kind = "{kind}"']
    for key, value in keys.items():
        text = f'"{value}"' if isinstance(value, str) else str(list(value) if isinstance(
            value, tuple) else value).replace("True", "true").replace("False", "false")
        lines.append(f"{key} = {text}")
    return "\n".join(lines) + "\n\n"


@pytest.fixture
def level(tmp_path):
    """Write a level of the given object tables (a big floor and a far goal included)."""

    def make(*tables: str, settings: str = "", floor: bool = True) -> str:
        path = tmp_path / "test.toml"
        text = HEADER + (f"[settings]\n{settings}\n\n" if settings else "")
        path.write_text(text + (BOARD if floor else "") + GOAL + "".join(tables))
        return str(path)

    return make


def test_holding_right_rolls_the_marble_with_five_sevenths_of_the_slope(retro3d, level):
    run = retro3d.load(level(obj("marble", name="m", drag=0.0, tilt_rate_deg=1000.0)))
    run.hold("right", ticks=60)
    m = run.find("m")
    expected = ROLL * 9.81 * math.sin(math.radians(12.0))  # m/s^2 at full tilt
    # the tilt reaches 12 degrees in 1/60 s, so the speed is about expected * 1 s
    assert m.velocity.x == pytest.approx(expected, rel=0.03)
    assert abs(m.velocity.y) < 1e-9 and m.position.x > 0.5
    assert m.orientation.w < 0.999  # it turned as it rolled


def test_letting_go_levels_the_board_and_drag_slows_the_marble(retro3d, level):
    run = retro3d.load(level(obj("marble", name="m", drag=0.5)))
    run.hold("up", ticks=40)
    fast = run.find("m").velocity.y
    run.step(120)
    m = run.find("m")
    assert m.tilt.y == 0.0
    assert 0 < m.velocity.y < fast * 0.5


def test_a_wall_stops_the_marble_however_fast_it_comes(retro3d, level):
    wall = obj("wall", name="w", position=(3.0, 0.0), size=(0.1, 6.0))
    run = retro3d.load(level(obj("marble", name="m", position=(0.0, 0.0), drag=0.0,
                                 max_tilt_deg=45.0, tilt_rate_deg=1000.0), wall))
    for _ in range(240):
        run.press("right").step(1)
        m = run.find("m")
        assert m.position.x <= 3.0 - 0.05 - m.radius + 1e-6  # never into the wall
    assert run.events("bumped")  # it hit hard enough to knock


def test_the_marble_bounces_back_with_the_share_bounce_keeps(retro3d, level):
    marble = obj("marble", name="m", position=(0.0, 0.0), drag=0.0, bounce=0.5)
    run = retro3d.load(level(marble, obj("wall", position=(2.0, 0.0), size=(0.2, 4.0))))
    m = run.find("m")
    m.velocity.x = 4.0  # rolling east at 4 m/s on a level board
    run.step(40)
    assert m.velocity.x == pytest.approx(-2.0, abs=1e-6)


def test_a_bumper_kicks_the_marble_away_and_lights_up(retro3d, level):
    marble = obj("marble", name="m", position=(0.0, 0.0), drag=0.0, bounce=0.5)
    run = retro3d.load(level(marble, obj("bumper", name="b", position=(2.0, 0.0), kick=5.0)))
    run.find("m").velocity.x = 2.0
    run.step(50, until=lambda w: w.event_counts["bumped"])
    assert run.find("b").glow > 0
    run.step(1)
    assert run.find("m").velocity.x == pytest.approx(-(1.0 + 5.0), abs=1e-6)


def test_a_hole_swallows_the_marble_which_starts_again_with_a_life_less(retro3d, level):
    run = retro3d.load(level(obj("marble", name="m", position=(0.0, 0.0), lives=2),
                             obj("hole", name="pit", position=(1.0, 0.0), radius=0.5)))
    run.find("m").velocity.x = 2.0
    run.step(60, until=lambda w: w.event_counts["fell"])
    m = run.find("m")
    assert m.falling and run.events("fell")[0].data == {"into": "pit", "lives": 1}
    run.step(round(FALL_TIME * 60) + 1)
    assert not m.falling and m.lives == 1 and m.position == m.start
    assert run.event_counts["respawned"] == 1 and run.outcome == "running"
    m.velocity.x = 2.0
    run.step(200)
    assert m.lives == 0 and run.outcome == "lost"


def test_rolling_off_the_edge_is_a_fall_too(retro3d, level):
    small = obj("floor", position=(0.0, 0.0), size=(4.0, 4.0))
    island = obj("floor", position=(18.0, 18.0), size=(2.0, 2.0))  # the goal's
    run = retro3d.load(level(small, island, obj("marble", name="m"), floor=False))
    run.hold("left", ticks=150)
    assert run.events("fell")[0].data["into"] == "edge"


def test_gems_score_and_open_the_goal_which_wins(retro3d, level):
    run = retro3d.load(level(obj("marble", name="m", position=(0.0, 0.0), drag=0.0),
                             obj("gem", position=(1.0, 0.0), value=7),
                             obj("goal", name="g2", position=(2.5, 0.0), radius=0.5),
                             obj("gem", position=(-15.0, -15.0), value=3)))
    goal = run.find("g2")
    run.find("m").velocity.x = 1.5
    run.step(120)
    assert run.find("m").score == 7 and run.event_counts["collected"] == 1
    assert not goal.open and not goal.reached and run.outcome == "running"  # rolled through
    run.world.objects_of("gem")[0].kill()
    run.step(1)
    assert goal.open
    m = run.find("m")
    m.position.x, m.velocity.x = 2.5, 0.0
    run.step(1)
    assert goal.reached and run.outcome == "won" and run.events("reached")


def test_the_time_limit_loses_the_level(retro3d, level):
    run = retro3d.load(level(obj("marble"), settings="time_limit = 2.0"))
    run.step(119)
    assert run.outcome == "running"
    run.step(1)
    assert run.outcome == "lost"


def test_a_level_breaking_the_games_rules_fails_validation_with_the_lines(level):
    from game.api.tools import check_file

    path = level(obj("marble", position=(30.0, 0.0)), obj("marble"))
    built, issues = check_file(path)
    assert built is None
    text = [str(i) for i in issues]
    assert any("objects: expected exactly one marble, found 2" in t for t in text), text
    assert any("objects[2].position: the marble is not over any floor (line 16)" in t
               for t in text), text
