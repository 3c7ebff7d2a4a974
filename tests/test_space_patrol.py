"""Ships on a path: they fly it under their own physics, break off for the avatar, rejoin."""

import math

import pytest
from pyglm import glm

from game.core.errors import UserError
from game.core.level import parse_level
from game.core.spline import PathParams, Spline
from game.core.world import World
from game.space.avatar import Avatar
from game.space.ship import Ship

R = 40.0  # units, radius of the test loop
LAP = 24.0  # s


def circle_path(r=R, lap=LAP, n=8, z=0.0, loop=True) -> PathParams:
    keys = [{"position": (r * math.cos(2 * math.pi * i / n), r * math.sin(2 * math.pi * i / n),
                          z + 3.0 * math.sin(4 * math.pi * i / n)), "time": lap * i / n}
            for i in range(n)]
    return PathParams(keys=keys, loop=loop)


def patrol_ship(world, path, **kw) -> Ship:
    ship = Ship(path=path, **kw)  # the keys a level would give; follow() starts it
    ship.follow(path, world.time)
    return world.join(ship)


def angle_deg(a, b):
    c = glm.dot(glm.normalize(a), glm.normalize(b))
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))


def test_a_patrolling_ship_with_no_avatar_stays_on_its_path_nose_along_the_velocity():
    world = World()
    path = circle_path()
    spline = Spline.from_params(path)
    ship = patrol_ship(world, path)
    assert glm.distance(ship.position, spline.position(0.0)) < 1e-5
    worst, worst_nose = 0.0, 0.0
    for _ in range(int(2 * LAP / world.dt)):  # two laps
        world.step()
        worst = max(worst, glm.distance(ship.position, spline.position(world.time)))
        worst_nose = max(worst_nose, angle_deg(ship.nose(), ship.velocity))
    assert worst < 0.1  # units, on a loop of radius 40
    assert worst_nose < 3.0  # degrees: the nose follows the velocity
    assert ship.mode == "patrol" and ship.alive
    assert glm.length(ship.velocity) == pytest.approx(2 * math.pi * R / LAP, rel=0.15)


def test_an_avatar_beyond_engage_range_leaves_the_patrol_alone():
    world = World()
    world.join(Avatar(position=(0.0, 0.0, 300.0)))
    ship = patrol_ship(world, circle_path(), engage_range=60.0)
    spline = Spline.from_params(ship.patrol.path)
    for _ in range(600):
        world.step()
        assert glm.distance(ship.position, spline.position(world.time)) < 0.1
    assert ship.mode == "patrol" and world.event_counts["engaged"] == 0


def test_the_ship_breaks_off_for_a_near_avatar_and_rejoins_the_path_when_it_leaves():
    world = World()
    avatar = world.join(Avatar(position=(0.0, 0.0, 200.0)))
    avatar.health = avatar.max_health = 1e6  # the test is about the ship, not a duel
    ship = patrol_ship(world, circle_path(), engage_range=50.0)
    spline = Spline.from_params(ship.patrol.path)

    def hold(at):
        avatar.position = glm.vec3(at)
        avatar.velocity = glm.vec3(0.0)

    for _ in range(120):
        hold((0.0, 0.0, 200.0))
        world.step()
    assert ship.mode == "patrol"
    # the avatar appears 45 units above the ship's path point: inside the range
    near = ship.position + glm.vec3(0.0, 0.0, 45.0)
    hold(near)
    world.step()
    assert ship.mode == "attack" and world.event_counts["engaged"] == 1
    before = glm.distance(ship.position, near)
    off_path = 0.0
    for _ in range(90):
        hold(near)
        world.step()
        off_path = max(off_path, glm.distance(ship.position, spline.position(world.time)))
    assert off_path > 5.0  # it left the path ...
    assert glm.distance(ship.position, near) < before - 5.0  # ... toward the avatar
    # the avatar goes far away: beyond 1.5 engage ranges the ship flies back
    for _ in range(int(12.0 / world.dt)):
        hold((0.0, 0.0, 400.0))
        world.step()
    assert ship.mode == "patrol" and world.event_counts["patrolling"] == 1
    assert glm.distance(ship.position, spline.position(world.time)) < 0.5


def test_path_only_never_leaves_the_path_even_with_the_avatar_alongside():
    world = World()
    avatar = world.join(Avatar(position=(0.0, 0.0, 0.0)))
    avatar.health = 1e6
    ship = patrol_ship(world, circle_path(), engage_range=500.0, path_only=True)
    spline = Spline.from_params(ship.patrol.path)
    for _ in range(600):
        avatar.position, avatar.velocity = glm.vec3(0.0, 0.0, 20.0), glm.vec3(0.0)
        world.step()
        assert ship.mode == "patrol"
    assert glm.distance(ship.position, spline.position(world.time)) < 0.1


def test_an_open_path_ends_with_the_ship_parked_at_its_last_key():
    world = World()
    path = PathParams(keys=[{"position": (0, 0, 0), "time": 0},
                            {"position": (30, 10, 0), "time": 4},
                            {"position": (40, 40, 5), "time": 8}])
    ship = patrol_ship(world, path)
    for _ in range(int(14.0 / world.dt)):
        world.step()
    assert glm.distance(ship.position, glm.vec3(40, 40, 5)) < 0.2
    assert glm.length(ship.velocity) < 0.2


LEVEL = """
[level]
game = "space"
[[objects]]
kind = "ship"
name = "patrol"
{extra}
[objects.path]
loop = true
keys = [
  {{ position = [40.0, 0.0, 0.0], time = 0.0 }}, {{ position = [0.0, 40.0, 0.0], time = 6.0 }},
  {{ position = [-40.0, 0.0, 0.0], time = 12.0 }}, {{ position = [0.0, -40.0, 0.0], time = 18.0 }},
]
"""


def test_a_level_ship_with_a_path_starts_on_it_and_position_is_unused():
    world = parse_level(LEVEL.format(extra="position = [500.0, 0.0, 0.0]"), "p.toml").build()
    ship = world.objects_of("ship")[0]
    assert glm.distance(ship.position, glm.vec3(40, 0, 0)) < 1e-5
    assert angle_deg(ship.nose(), glm.vec3(0, 1, 0)) < 1.0  # the nose along the path
    assert ship.mode == "patrol"


def test_path_only_without_a_path_is_a_one_line_error():
    text = '[level]\ngame = "space"\n[[objects]]\nkind = "ship"\npath_only = true\n'
    with pytest.raises(UserError) as err:
        parse_level(text, "bad.toml")
    message = str(err.value)
    assert "bad.toml" in message and "objects[0]" in message and "path_only" in message
    assert "\n" not in message
