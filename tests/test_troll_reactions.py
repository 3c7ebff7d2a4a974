"""Trolls react to a hit from any distance, and a blow from behind comes with a warning
and a wind-up that leave the player at least a second to react (issue 22)."""

from __future__ import annotations

import math

import pytest
from pyglm import glm

from game.api import ground_height
from game.api.tools import RecordingRenderer, load_level
from game.core.inputs import InputState
from game.core.paths import level_path
from game.troll.hud import hud

TROLL_LEVELS = ["troll/level1", "troll/level2", "troll/level3"]


def place(world, obj, x: float, y: float) -> None:
    obj.position = glm.vec3(x, y, ground_height(world, x, y) + obj.leg)
    obj.save_previous()


def setup(name: str, troll_name: str | None = None):
    world = load_level(level_path(name)).build(None)
    avatar = world.objects_of("avatar")[0]
    trolls = world.objects_of("troll")
    troll = next(t for t in trolls if t.name == troll_name) if troll_name else trolls[0]
    for other in trolls:  # the others out of the way, calm
        if other is not troll:
            other.kill()
    world.step(InputState())
    return world, avatar, troll


def flat(a, b) -> float:
    return math.hypot(a.position.x - b.position.x, a.position.y - b.position.y)


@pytest.mark.parametrize("name", TROLL_LEVELS)
def test_a_troll_hit_beyond_its_notice_distance_goes_for_the_thrower(name):
    world, avatar, troll = setup(name)
    far = troll.ai.notice_dist + 10.0
    place(world, troll, avatar.position.x + far, avatar.position.y)
    for _ in range(30):
        world.step(InputState())
    assert troll.state_name == "dont_care"  # too far to notice the avatar
    assert world.damage(troll, 1.0, avatar, cause="stone")
    start = flat(troll, avatar)
    for _ in range(120):
        world.step(InputState())
    assert troll.state_name == "chase", name
    assert flat(troll, avatar) < start - 3.0  # it runs at the thrower


def test_a_badly_hurt_troll_flees_and_calms_once_the_alert_is_over():
    world, avatar, troll = setup("troll/level1", "grumble")  # health 3
    place(world, troll, avatar.position.x + 25.0, avatar.position.y)
    world.damage(troll, 1.0, avatar, cause="stone")
    for _ in range(30):
        world.step(InputState())
    assert troll.state_name == "chase"
    world.damage(troll, 1.0, avatar, cause="stone")  # a third of its health left
    for _ in range(60):
        world.step(InputState())
    assert troll.state_name == "escape"
    before = flat(troll, avatar)
    for _ in range(int(troll.ai.alert_time * 60) + 60):
        world.step(InputState())
    assert flat(troll, avatar) > before + 10.0  # it ran off
    assert troll.state_name == "dont_care" and troll.alert == 0.0  # and forgot, far away


@pytest.mark.parametrize("name, troll_name", [("troll/level1", "grumble"),
                                              ("troll/level1", "boulder"),
                                              ("troll/level2", "old-one"),
                                              ("troll/level3", "cairn")])
def test_a_blow_from_behind_comes_over_a_second_after_its_warning(name, troll_name):
    world, avatar, troll = setup(name, troll_name)
    place(world, troll, avatar.position.x + 7.0, avatar.position.y)
    avatar.yaw = math.pi  # its back to the troll, standing still
    warned = windup = hurt = None
    for _ in range(60 * 15):
        world.step(InputState())
        rec = RecordingRenderer(eye=avatar.eye())
        hud(world, rec)
        if warned is None and any(c[0] == "hud_text" and c[1][2] == "BEHIND YOU!"
                                  for c in rec.calls):
            warned = world.tick
        if windup is None and any(e.kind == "windup" and e.data["behind"]
                                  for e in world.events_since(world.tick - 1)):
            windup = world.tick
        if avatar.health < avatar.p.health:
            hurt = world.tick
            break
    assert hurt is not None and warned is not None and windup is not None, name
    assert hurt - warned >= 60, (name, troll_name, hurt - warned)  # 1 s from the warning
    assert hurt - windup >= 60, (name, troll_name, hurt - windup)  # and from the growl
    assert world.spec.sounds["windup"] == "growl"
