"""A troll with a path walks it on the ground in Don't care and still reacts at the seed's
thresholds."""

import math

import pytest
from pyglm import glm

from game.core.level import parse_level
from game.core.spline import Spline
from game.troll.terrain import ground_height

# A hilly terrain; the path's z (50) is nonsense on purpose: the ground gives the height.
LEVEL = """
[level]
game = "troll"
[[objects]]
kind = "terrain"
size = 120.0
cells = 60
amplitude = 3.0
wavelength = 25.0
noise_seed = 4
[[objects]]
kind = "avatar"
position = [{ax}, {ay}]
yaw_deg = {ayaw}
[[objects]]
kind = "troll"
position = [90.0, 90.0]
[objects.path]
loop = {loop}
keys = [
  {{ position = [-20.0, -10.0, 50.0], time = 0.0 }},
  {{ position = [0.0, -14.0, 50.0], time = 8.0 }},
  {{ position = [20.0, -10.0, 50.0], time = 16.0 }},
  {{ position = [10.0, 10.0, 50.0], time = 24.0 }},
]
"""


def build(ax=0.0, ay=45.0, ayaw=90.0, loop="true"):
    world = parse_level(LEVEL.format(ax=ax, ay=ay, ayaw=ayaw, loop=loop), "patrol.toml").build()
    troll = world.objects_of("troll")[0]
    return world, troll, Spline.from_params(troll.p.path)


def on_ground(world, troll) -> float:
    """How far the hips are from where the legs put them, m."""
    return abs(troll.position.z - (ground_height(world, troll.position.x, troll.position.y)
                                   + troll.leg))


def flat_distance(a, b) -> float:
    return math.hypot(a.x - b.x, a.y - b.y)


def test_in_dont_care_the_troll_walks_its_path_on_the_ground_with_the_run_clip():
    world, troll, spline = build()  # the avatar is 45 m away: no reaction
    assert flat_distance(troll.position, spline.position(0.0)) < 1e-5  # starts on the path
    assert on_ground(world, troll) < 1e-4
    worst, heights = 0.0, set()
    for _ in range(int(40.0 / world.dt)):
        world.step()
        assert troll.state_name == "dont_care"
        worst = max(worst, flat_distance(troll.position, spline.position(world.time)))
        assert on_ground(world, troll) < 1e-4
        heights.add(round(troll.position.z, 2))
    assert worst < 0.05  # m
    assert len(heights) > 20  # the hills really moved it up and down
    assert troll.anim.move.name == "run"
    heading = glm.vec3(math.cos(troll.yaw), math.sin(troll.yaw), 0.0)
    assert glm.dot(heading, glm.normalize(troll.velocity)) > 0.95  # it faces where it walks


def test_an_open_path_ends_with_the_troll_standing_at_its_last_key():
    world, troll, spline = build(loop="false")
    for _ in range(int(30.0 / world.dt)):
        world.step()
    assert flat_distance(troll.position, glm.vec3(10.0, 10.0, 0.0)) < 0.05
    assert glm.length(troll.velocity) == 0.0 and troll.anim.move.name == "stand"
    assert on_ground(world, troll) < 1e-4


@pytest.mark.parametrize("ayaw, expected", [(0.0, "chase"), (150.0, "escape")])
def test_a_patrolling_troll_changes_state_exactly_at_the_seed_thresholds(ayaw, expected):
    # The avatar stands 3 m south of the path's lowest point; the troll comes from the
    # west-north-west. Looking east it has its back to the troll (chase); looking
    # west-north-west it watches the troll come (escape).
    world, troll, _ = build(ax=0.0, ay=-17.0, ayaw=ayaw)
    avatar = world.objects_of("avatar")[0]
    ai = troll.ai
    assert troll.measures()["dist"] > ai.notice_dist  # it starts out of range
    for _ in range(int(16.0 / world.dt)):
        m = troll.measures()  # what the troll decides on in this step
        near = m["dist"] < ai.notice_dist
        chase = near and m["avatar_angle"] > ai.chase_angle
        escape = near and m["avatar_angle"] < ai.escape_angle
        world.step()
        avatar.position.x, avatar.position.y = 0.0, -17.0  # hold it still
        if chase or escape:
            break
        assert troll.state_name == "dont_care"  # no threshold crossed: still patrolling
    assert (chase, escape) == (expected == "chase", expected == "escape")
    assert troll.state_name == expected


def test_after_a_chase_the_troll_walks_back_to_where_its_path_is_now():
    world, troll, spline = build(ax=0.0, ay=-17.0, ayaw=-90.0)
    avatar = world.objects_of("avatar")[0]
    for _ in range(int(12.0 / world.dt)):
        world.step()
        if troll.state_name == "chase":
            break
    assert troll.state_name == "chase"
    for _ in range(60):
        world.step()
    assert flat_distance(troll.position, spline.position(world.time)) > 1.0  # off the path
    avatar.position = glm.vec3(55.0, 55.0, avatar.position.z)  # gone: beyond forget_dist
    for _ in range(int(20.0 / world.dt)):
        world.step()
        avatar.position.x, avatar.position.y = 55.0, 55.0
    assert troll.state_name == "dont_care"
    assert flat_distance(troll.position, spline.position(world.time)) < 0.05
    assert on_ground(world, troll) < 1e-4
