"""The figure kind: clips on the joints, feet planted on the terrain, an arm that reaches."""

import math

import pytest
from pyglm import glm

from game.common import villager
from game.common.figure import Figure
from game.core.draw import RecordingRenderer
from game.core.keyframes import angle_of, euler_deg
from game.core.level import check_text, parse_level
from game.core.statehash import state_hash
from game.sim import run

X, Y, Z = glm.vec3(1, 0, 0), glm.vec3(0, 1, 0), glm.vec3(0, 0, 1)

LEVEL = """
[level]
game = "troll"

[[objects]]
kind = "terrain"
size = 80.0
cells = 80
amplitude = 0.0
hills = [{{ x = 6.0, y = 0.0, height = {hill}, radius = {radius} }}]

[[objects]]
kind = "avatar"
position = [{ax}, {ay}]

[[objects]]
kind = "troll"
position = [30.0, 30.0]

[[objects]]
kind = "figure"
name = "villager"
position = [0.0, 0.0, 0.0]
wave_dist = {wave}
reach_dist = {reach}
{extra}
"""
PATH = """
[objects.path]
keys = [{ position = [0.0, 0.0, 0.0], time = 0.0 }, { position = [13.0, 0.0, 0.0], time = 10.0 }]
"""


def world(hill=0.0, ax=-30.0, ay=0.0, wave=10.0, reach=2.5, extra=PATH, radius=3.0):
    text = LEVEL.format(hill=hill, ax=ax, ay=ay, wave=wave, reach=reach, extra=extra,
                        radius=radius)
    w = parse_level(text, "figure.toml").build()
    return w, w.find("villager")


def angle_about(q: glm.quat, axis: glm.vec3) -> float:
    """Signed angle (degrees) of a rotation about a given axis."""
    a = math.degrees(angle_of(q))
    v = glm.vec3(q.x, q.y, q.z)
    return a if glm.dot(v, axis) * (1 if q.w >= 0 else -1) >= 0 else -a


def test_the_walk_clip_turns_the_joints_by_its_keys_and_in_between():
    w, f = world()
    walk = f.clips["walk"]
    pose = walk.sample(0.0)
    assert angle_about(pose["r_thigh"], Y) == pytest.approx(-villager.THIGH_SWING, abs=1e-3)
    assert angle_about(pose["l_thigh"], Y) == pytest.approx(villager.THIGH_SWING, abs=1e-3)
    half = walk.sample(villager.WALK_SECONDS / 2)  # the legs have swapped
    assert angle_about(half["r_thigh"], Y) == pytest.approx(villager.THIGH_SWING, abs=1e-3)
    k1, k2 = villager.WALK_SECONDS / 8, villager.WALK_SECONDS / 4
    between = walk.sample((k1 + k2) / 2)  # halfway between two keys: the mean angle
    a1 = angle_about(walk.sample(k1)["r_thigh"], Y)
    a2 = angle_about(walk.sample(k2)["r_thigh"], Y)
    assert angle_about(between["r_thigh"], Y) == pytest.approx((a1 + a2) / 2, abs=1e-3)
    assert walk.speed == villager.WALK_SPEED


def test_a_figure_walks_its_path_with_the_walk_clip_timed_to_its_speed():
    w, f = world()
    run(w, 120)
    assert f.mode == "walk" and f.clip == "walk"
    assert f.speed == pytest.approx(1.3, abs=0.05)  # 13 m in 10 s
    assert f.clip_time == pytest.approx((120 - 1) / 60 * f.speed / villager.WALK_SPEED, rel=0.05)
    assert f.position.x == pytest.approx(1.3 * 2.0, abs=0.15)
    assert (f.orientation * X).x > 0.99  # facing along the path


def test_on_flat_ground_the_feet_are_where_the_clip_puts_them_and_the_lower_one_stands():
    w, f = world(hill=0.0)
    for _ in range(40):
        w.step()
        ankles = [f.tip_of("l_shin"), f.tip_of("r_shin")]
        assert min(a.z for a in ankles) == pytest.approx(villager.ANKLE, abs=1e-4)
        clip = f.clip_pose()
        i = f.skeleton.index["r_shin"]
        # planting on flat ground changes no joint: it only lowers the hips
        assert glm.dot(f.pose[i], clip[i]) ** 2 == pytest.approx(1.0, abs=1e-6)
    assert f.root_z < 0.0


def test_on_a_hill_each_foot_is_planted_on_the_terrain_under_it():
    w, f = world(hill=1.2)
    terrain = w.objects_of("terrain")[0]
    lifts = []
    for tick in range(420):  # across the hill's flank and over its top
        w.step()
        if tick % 7:
            continue
        ankles = [f.tip_of("l_shin"), f.tip_of("r_shin")]
        over = [a.z - terrain.height(a.x, a.y) - villager.ANKLE for a in ankles]
        assert min(over) == pytest.approx(0.0, abs=2e-3)  # one foot stands on the ground
        assert max(over) < 0.3  # the other is lifted by the walk, not floating
        lifts.append(max(over))
        for name, leg in (("l_thigh", "l_shin"), ("r_thigh", "r_shin")):
            # bone lengths survive the IK
            hip, knee = f.world_pose()[0][f.skeleton.index[name]], f.tip_of(name)
            assert glm.distance(hip, knee) == pytest.approx(villager.LEG, abs=1e-4)
            assert glm.distance(knee, f.tip_of(leg)) == pytest.approx(villager.LEG, abs=1e-4)
    assert max(lifts) > 0.05  # the swinging foot leaves the ground


def test_standing_across_a_slope_the_uphill_knee_bends_more_than_the_clip_says():
    w, f = world(hill=2.0, radius=1.5, wave=0.0, reach=0.0, extra="yaw_deg = -90.0")
    f.position = glm.vec3(4.5, 0.0, 0.0)  # on the hill's flank, facing -y: the left leg is up
    f.settle()
    w.step()
    clip = f.clip_pose()
    idx = f.skeleton.index
    knee = {leg: angle_about(f.pose[idx[leg]], Y) for leg in ("l_shin", "r_shin")}
    terrain = w.objects_of("terrain")[0]
    left, right = f.tip_of("l_shin"), f.tip_of("r_shin")
    assert terrain.height(left.x, left.y) > terrain.height(right.x, right.y) + 0.1
    assert knee["r_shin"] == pytest.approx(angle_about(clip[idx["r_shin"]], Y), abs=0.5)
    assert knee["l_shin"] > knee["r_shin"] + 5.0
    for a in (left, right):
        assert a.z == pytest.approx(terrain.height(a.x, a.y) + villager.ANKLE, abs=2e-3)


def test_the_figure_stops_and_waves_at_the_avatar_then_walks_on_when_it_leaves():
    w, f = world(ax=4.0, ay=4.0)
    run(w, 60)
    assert f.mode == "wave" and f.clip == "wave" and glm.length(f.velocity) == 0.0
    to = glm.normalize(glm.vec3(4.0, 4.0, 0.0) - glm.vec3(f.position.x, f.position.y, 0))
    assert glm.dot(f.orientation * X, to) > 0.99  # facing the avatar
    arm = f.pose[f.skeleton.index["r_upper_arm"]]
    assert abs(angle_about(arm, X)) > 90  # the right arm is up
    wrist = f.tip_of("r_forearm")
    assert wrist.z > f.world_pose()[0][f.skeleton.index["head"]].z  # the hand above the head
    avatar = w.objects_of("avatar")[0]
    avatar.position = glm.vec3(-40.0, 0.0, avatar.position.z)
    run(w, 60)
    assert f.mode == "walk" and glm.length(f.velocity) > 0.5


def test_the_hand_reaches_a_target_within_reach_and_points_at_one_beyond():
    w, f = world(ax=0.55, ay=0.0, extra="")
    run(w, 60)  # turn, raise the arm (REACH_FADE), hold
    assert f.mode == "reach" and f.reach == pytest.approx(1.0)
    aim = f.target_point()
    assert glm.distance(f.tip_of("r_forearm"), aim) < 0.01
    chest = f.pose[f.skeleton.index["chest"]]
    assert math.degrees(angle_of(chest)) <= 25.0 + 4.0  # the spine leaned, within its limit
    w, f = world(ax=2.2, ay=0.0, extra="")
    run(w, 60)
    pos, rot = f.world_pose()
    shoulder = pos[f.skeleton.index["r_upper_arm"]]
    wrist = f.tip_of("r_forearm")
    elbow = f.tip_of("r_upper_arm")
    to = glm.normalize(f.target_point() - shoulder)
    assert glm.dot(glm.normalize(wrist - shoulder), to) > 0.99  # stretched toward it
    assert glm.dot(glm.normalize(elbow - shoulder), to) > 0.99


def test_a_two_part_arm_uses_the_analytic_solution():
    w, f = world(ax=0.7, ay=0.0, extra='arm = ["r_upper_arm", "r_forearm"]')
    run(w, 60)
    assert f.mode == "reach"
    wrist, aim = f.tip_of("r_forearm"), f.target_point()
    shoulder = f.world_pose()[0][f.skeleton.index["r_upper_arm"]]
    want = min(glm.distance(shoulder, aim), villager.UPPER_ARM + villager.FOREARM)
    assert glm.distance(shoulder, wrist) == pytest.approx(want, abs=1e-3)


def test_the_figure_is_deterministic_and_drawn_as_a_tree_on_the_matrix_stack():
    hashes = []
    for _ in range(2):
        w, f = world(hill=1.0, ax=8.0, ay=1.0)
        run(w, 200)
        hashes.append(state_hash(w))
    assert hashes[0] == hashes[1]
    rec = RecordingRenderer(alpha=0.5)
    f.draw(rec)
    names = rec.names()
    assert names.count("push") == names.count("pop")
    shapes = [p.shape for p in f.skeleton.parts]
    assert names.count("box") == shapes.count("box")
    assert names.count("cylinder") == shapes.count("cylinder")
    assert names.count("sphere") == shapes.count("sphere")
    # the forearm is drawn inside the upper arm's push, inside the chest's: a tree
    depth, depths = 0, []
    for name in names:
        depth += {"push": 1, "pop": -1}.get(name, 0)
        if name == "cylinder":
            depths.append(depth)
    assert max(depths) >= 6


def test_custom_parts_and_clips_are_checked_with_the_line_of_the_mistake():
    extra = """parts = [
  { name = "base", joint = [0, 0, 0.5], shape = "cylinder", size = [0.4, 0.4, 1.0] },
  { name = "arm", parent = "bsae", joint = [0, 0, 0.5], shape = "box" },
]
"""
    text = LEVEL.format(hill=0, ax=0, ay=0, wave=0, reach=0, extra=extra, radius=1)
    level, issues = check_text(text, "f.toml")
    assert level is None and "parent 'bsae' is not a part before it" in issues[0].message
    assert issues[0].loc == "objects[3].parts" and text.splitlines()[issues[0].line - 1] \
        .startswith("parts = [")
    good = extra.replace("bsae", "base") + """legs = []
[[objects.clips]]
name = "idle"
duration = 2.0
tracks = [{ part = "arm", keys = [{ time = 0, angles_deg = [0, 0, 0] },
                                  { time = 1, angles_deg = [0, 0, 90] }] }]
"""
    w = parse_level(LEVEL.format(hill=0, ax=-20, ay=0, wave=0, reach=0, extra=good, radius=1),
                    "f.toml").build()
    f = w.find("villager")
    run(w, 30)  # half a second into the idle clip: 45 degrees
    assert math.degrees(angle_of(f.pose[1])) == pytest.approx(45.0, abs=1e-3)
    bad_clip = good.replace('part = "arm"', 'part = "hand"')
    level, issues = check_text(LEVEL.format(hill=0, ax=0, ay=0, wave=0, reach=0,
                                            extra=bad_clip, radius=1), "f.toml")
    assert level is None and "no part is named 'hand'" in issues[0].message


def test_a_figure_stands_in_a_space_level_on_its_own_plane():
    text = """[level]
game = "space"
[[objects]]
kind = "figure"
name = "astronaut"
position = [5.0, 5.0, 12.0]
"""
    w = parse_level(text, "s.toml").build()
    f = w.find("astronaut")
    run(w, 30)
    assert isinstance(f, Figure) and f.position.z == pytest.approx(12.0)
    assert min(f.tip_of(n).z for n in ("l_shin", "r_shin")) == pytest.approx(
        12.0 + villager.ANKLE, abs=1e-4)
    assert euler_deg((0, 0, 0)) == glm.quat()
