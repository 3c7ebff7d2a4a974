"""The ``camera`` kind: its eye is on the spline, it looks at its target, it takes and hands
back the view; the fly-by demo level is deterministic."""

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import pytest
from pyglm import glm

from game.common.camera import LevelCamera
from game.core.errors import UserError
from game.core.level import load_level, parse_level
from game.core.spline import Spline
from game.space.planet import Planet

ROOT = Path(__file__).resolve().parents[1]
FLYBY = ROOT / "levels" / "space" / "flyby.toml"

SPACE = """
[level]
game = "space"
[[objects]]
kind = "planet"
name = "sun"
radius = 5.0
[[objects]]
kind = "planet"
name = "terra"
parent = "sun"
radius = 2.0
distance = 30.0
orbit_period = 20.0
{avatar}
[[objects]]
kind = "camera"
name = "cam"
{extra}
[objects.path]
loop = {loop}
{up}
keys = [
  {{ position = [60.0, 0.0, 10.0], time = 0.0, tension = 0.3 }},
  {{ position = [0.0, 50.0, 25.0], time = 3.0 }},
  {{ position = [-60.0, 0.0, 10.0], time = 6.0, bias = 0.4 }},
  {{ position = [0.0, -50.0, 0.0], time = 9.0 }},
]
"""
AVATAR = '[[objects]]\nkind = "avatar"\nname = "me"\nposition = [0.0, -100.0, 0.0]'


def space(extra='target = "terra"', loop="true", avatar="", up=""):
    text = SPACE.format(extra=extra, loop=loop, avatar=avatar, up=up)
    world = parse_level(text, "cam.toml").build()
    cam = world.objects_of("camera")[0]
    return world, cam, Spline.from_params(cam.p.path)


def close(a, b, tol=1e-4):
    return glm.distance(glm.vec3(a), glm.vec3(b)) < tol


def test_the_eye_is_on_the_spline_between_steps_and_looks_at_the_target():
    world, cam, spline = space()
    terra = world.find("terra")
    assert world.viewer is cam
    assert close(cam.view(1.0).eye, spline.position(0.0))
    for _ in range(200):
        world.step()
        for alpha in (0.0, 0.25, 0.5, 1.0):
            t = world.time - (1.0 - alpha) * world.dt
            view = cam.view(alpha)
            assert close(view.eye, spline.position(t))
            assert close(view.target, terra.lerp_position(alpha))
    assert close(cam.position, spline.position(world.time))  # the state follows it too
    assert glm.distance(cam.position, spline.position(0.0)) > 10.0  # and it really flew


def test_without_a_target_it_looks_along_the_path_with_its_frenet_frame():
    world, cam, spline = space(extra="")
    for _ in range(100):
        world.step()
    view = cam.view(1.0)
    t = world.time
    forward = glm.normalize(view.target - view.eye)
    assert close(forward, glm.normalize(spline.velocity(t)))
    binormal = glm.normalize(glm.cross(spline.velocity(t), spline.acceleration(t)))
    assert close(view.up, binormal, 1e-3)


def test_an_explicit_up_keeps_the_view_upright():
    world, cam, spline = space(extra="", up="up = [0.0, 0.0, 1.0]")
    for _ in range(100):
        world.step()
        view = cam.view(0.5)
        forward = glm.normalize(view.target - view.eye)
        assert abs(glm.dot(view.up, forward)) < 1e-4
        assert view.up.z > 0.9  # the path climbs gently: up stays near +Z


def test_a_fixed_point_and_a_fixed_camera():
    world, cam, spline = space(extra="look_at = [1.0, 2.0, 3.0]")
    world.step()
    assert close(cam.view(1.0).target, (1, 2, 3))
    text = '[level]\ngame = "space"\n[[objects]]\nkind = "camera"\nposition = [0.0, 0.0, 40.0]\n'
    world = parse_level(text, "fixed.toml").build()
    view = world.viewer.view(0.5)
    assert close(view.eye, (0, 0, 40)) and close(view.target, (0, 0, 0))
    assert glm.length(glm.cross(view.up, view.target - view.eye)) > 1.0  # straight down: ok


def test_an_intro_camera_hands_the_view_to_the_avatar_when_its_open_path_ends():
    world, cam, spline = space(loop="false", avatar=AVATAR)
    avatar = world.find("me")
    assert world.viewer is cam and cam.fallback is avatar
    ticks = 0
    while world.viewer is cam:
        world.step()
        ticks += 1
        assert ticks < 1000
    assert world.viewer is avatar
    assert ticks == pytest.approx(spline.end / world.dt, abs=1.5)
    assert world.event_counts["view"] == 1


@pytest.mark.parametrize("extra, loop", [("hand_over = false", "false"), ("", "true")])
def test_a_loop_or_hand_over_false_keeps_the_view(extra, loop):
    world, cam, _ = space(extra=extra, loop=loop, avatar=AVATAR)
    for _ in range(int(12.0 / world.dt)):
        world.step()
    assert world.viewer is cam


def test_an_inactive_camera_leaves_the_view_to_the_avatar():
    world, cam, _ = space(extra="active = false", avatar=AVATAR)
    assert world.viewer is world.find("me")


@pytest.mark.parametrize("extra, message", [
    ('target = "trerra"', "objects[2].target: no object is named 'trerra' (did you mean"),
    ('target = "cam"', "objects[2].target: a camera cannot look at itself"),
    ('target = "sun"\nlook_at = [0.0, 0.0, 0.0]', "give target or look_at, not both"),
    ("near = 10.0\nfar = 5.0", "far (5) must exceed near (10)"),
])
def test_bad_cameras_get_one_line_messages(extra, message):
    with pytest.raises(UserError) as err:
        space(extra=extra)
    assert message in str(err.value) and "cam.toml" in str(err.value)
    assert "\n" not in str(err.value)


def test_two_active_cameras_are_an_error():
    text = SPACE.format(extra="", loop="true", avatar="", up="")
    text += '[[objects]]\nkind = "camera"\nlook_at = [0.0, 0.0, 0.0]\n'
    with pytest.raises(UserError, match=r"objects\[3\]\.active: only one camera may be active"):
        parse_level(text, "two.toml").build()


def test_the_troll_game_has_the_kind_too():
    text = """
[level]
game = "troll"
[[objects]]
kind = "avatar"
name = "me"
[[objects]]
kind = "troll"
name = "grim"
[[objects]]
kind = "camera"
target = "grim"
position = [0.0, -10.0, 5.0]
"""
    world = parse_level(text, "t.toml").build()
    cam = world.objects_of("camera")[0]
    assert isinstance(cam, LevelCamera) and world.viewer is cam
    assert close(cam.view(1.0).target, world.find("grim").position)
    assert world.intersect((0.0, -20.0, 5.0), (0.0, 1.0, 0.0))[0] is not cam  # no body


def simulate(ticks, hash_seed):
    env = {**os.environ, "PYTHONHASHSEED": hash_seed}
    proc = subprocess.run([sys.executable, "-m", "game", "simulate", str(FLYBY), "--ticks",
                           str(ticks)], capture_output=True, text=True, cwd=ROOT, timeout=120,
                          env=env)
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


def test_the_flyby_demo_is_deterministic_and_its_ships_stay_on_their_paths():
    a, b = simulate(900, "0"), simulate(900, "5")
    assert a["state_hash"] == b["state_hash"]
    assert a["objects"] == {"camera": 1, "emitter": 3, "planet": 3, "ship": 3}
    assert a["outcome"] == "running"
    world = load_level(FLYBY).build()
    cam = world.viewer
    assert isinstance(cam, LevelCamera) and cam.target is world.find("sun")
    ships = world.objects_of("ship")
    for _ in range(900):
        world.step()
        for ship in ships:
            assert glm.distance(ship.position, ship.patrol.point(world.time)[0]) < 0.1
        for planet in world.objects_of("planet"):  # the camera never flies into a planet
            assert glm.distance(cam.position, planet.position) > planet.radius * 3
    assert all(ship.alive and ship.mode == "patrol" for ship in ships)
    assert all(isinstance(p, Planet) for p in world.objects_of("planet"))
    view = cam.view(1.0)
    assert math.isfinite(view.eye.x) and close(view.target, world.find("sun").position)
