"""The avatar: keys and gamepad steer it along its own axes; camera; health; keys config."""

import math

import pytest
from pyglm import glm

from game.core.errors import UserError
from game.core.inputs import InputState
from game.core.level import parse_level
from game.core.world import World
from game.space.avatar import CAM_BACK, Avatar

X, Z = glm.vec3(1, 0, 0), glm.vec3(0, 0, 1)


def hold(*keys, axes=None):
    return InputState(frozenset(keys), frozenset(keys), frozenset(), axes or {})


def fly(avatar_kw, keys=(), axes=None, steps=60):
    world = World()
    avatar = world.join(Avatar(**avatar_kw))
    for _ in range(steps):
        world.step(hold(*keys, axes=axes))
    return world, avatar


def test_thrust_accelerates_along_the_nose_up_to_the_terminal_speed():
    _, avatar = fly({"heading_deg": 90.0}, ["up"], steps=600)
    assert avatar.velocity.y == pytest.approx(avatar.max_speed, rel=0.02)
    assert abs(avatar.velocity.x) < 1e-3


@pytest.mark.parametrize("keys, axes", [(["left"], None), (["a"], None), ([], {"move_x": -1.0})])
def test_left_yaws_counter_clockwise_from_keys_or_the_gamepad(keys, axes):
    _, avatar = fly({}, keys, axes, steps=30)  # 0.5 s at 90 degrees/s
    assert math.degrees(math.atan2(avatar.nose().y, avatar.nose().x)) == pytest.approx(45, abs=1)


def test_climb_pitches_the_nose_up_about_the_ships_own_right_axis():
    _, avatar = fly({"heading_deg": 90.0}, ["e"], steps=30)
    assert avatar.nose().z > 0.4 and abs(avatar.nose().x) < 1e-4


def test_fire_repeats_at_the_cooldown_and_bullets_fly_along_the_nose():
    world, avatar = fly({}, ["space"], steps=60)
    bullets = world.objects_of("bullet")
    assert world.event_counts["fired"] == math.ceil(1.0 / avatar.fire_cooldown)
    assert bullets and all(b.owner is avatar and b.velocity.x > 100 for b in bullets)


def test_configured_keys_replace_the_defaults_for_their_action():
    _, avatar = fly({"keys": {"thrust": ["i"]}}, ["up"], steps=30)
    assert glm.length(avatar.velocity) == 0.0
    _, avatar = fly({"keys": {"thrust": ["i"]}}, ["i"], steps=30)
    assert avatar.velocity.x > 5.0


def test_an_unknown_action_in_the_level_is_a_one_line_error():
    text = '[level]\ngame = "space"\n[[objects]]\nkind = "avatar"\nkeys = { jump = ["j"] }\n'
    with pytest.raises(UserError, match=r"lvl.toml: objects\[0\]\.keys.*jump"):
        parse_level(text, "lvl.toml")


def test_chase_camera_sits_behind_and_above_looking_along_the_heading():
    _, avatar = fly({"heading_deg": 90.0, "position": (5, 5, 0)}, steps=1)
    cam = avatar.view(1.0)
    assert cam.eye.y == pytest.approx(5 - CAM_BACK) and cam.eye.z > 0
    assert cam.target.y > avatar.position.y
    assert glm.dot(cam.up, Z) == pytest.approx(1.0)


def test_health_reaching_zero_kills_the_avatar_and_loses_the_level():
    from game.core.level import load_level

    world = load_level("levels/space/level1.toml").build()
    avatar = world.viewer
    assert isinstance(avatar, Avatar)
    world.damage(avatar, avatar.health)
    world.step()
    assert world.outcome == "lost"
    assert avatar not in world.objects and world.objects_of("explosion")


def test_the_camera_holds_still_once_the_avatar_is_dead():
    from game.space.bullet import Bullet

    world = World()
    avatar = world.join(Avatar(speed=20.0, health=1.0))
    world.join(Bullet(position=(10, 0, 0), velocity=(-100, 0, 0)))
    for _ in range(10):
        world.step()
    assert not avatar.alive and avatar.prev_position != avatar.position  # died mid-flight
    assert avatar.view(0.0).eye == avatar.view(0.9).eye


def test_the_gamepad_thrusts_and_fires():
    world, avatar = fly({}, ["pad 0"], axes={"move_y": 1.0}, steps=30)
    assert avatar.velocity.x > 5.0 and world.event_counts["fired"] >= 2


@pytest.mark.parametrize("entry, where", [
    ('kind = "ship"\nhull = -1', r"objects\[0\]\.hull"),
    ('kind = "ship"\nfire_angle_deg = 270', r"objects\[0\]\.fire_angle_deg"),
    ('kind = "avatar"\nshield = 5', r"objects\[0\]\.shield: unknown key"),
])
def test_bad_space_object_keys_name_the_field(entry, where):
    with pytest.raises(UserError, match=where):
        parse_level(f'[level]\ngame = "space"\n[[objects]]\n{entry}\n', "bad.toml")


def test_the_state_observation_reads_the_nearest_raider_the_first_joined_of_a_tie():
    """space's observe(): the avatar's pose and health, the nearest ship relative to it
    (of two as near, the one joined first), how many are left; zeros with no avatar."""
    from game.space.pilot import observe
    from game.space.ship import Ship

    world = World()
    assert observe(world)["position"] == (0.0, 0.0, 0.0) and observe(world)["enemies"] == 0.0
    me = world.join(Avatar(position=(1.0, 2.0, 3.0)))
    far = world.join(Ship(position=(50.0, 2.0, 3.0)))
    first = world.join(Ship(position=(1.0, 12.0, 3.0)))
    world.join(Ship(position=(1.0, -8.0, 3.0)))  # as near as the one before it
    first.velocity = glm.vec3(0.0, 4.0, 0.0)
    obs = observe(world)
    assert obs["enemy"] == (0.0, 10.0, 0.0) and obs["enemy_velocity"] == (0.0, 4.0, 0.0)
    assert obs["position"] == (1.0, 2.0, 3.0) and obs["enemies"] == 3.0
    assert obs["nose"] == tuple(me.orientation * glm.vec3(1, 0, 0))
    far.position = glm.vec3(1.0, 2.0, 4.0)
    assert observe(world)["enemy"] == (0.0, 0.0, 1.0)
