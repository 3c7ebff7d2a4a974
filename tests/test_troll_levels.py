"""Troll levels: they load, play deterministically, can be won and lost, and draw legally."""

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from game.core.bots import make_bot
from game.core.draw import RecordingRenderer
from game.core.errors import UserError
from game.core.inputs import InputState
from game.core.level import load_level, parse_level
from game.troll import rules

ROOT = Path(__file__).resolve().parents[1]
LEVELS = sorted((ROOT / "levels" / "troll").glob("*.toml"))
PUBLIC = {n for n in dir(RecordingRenderer) if not n.startswith("_")} | {"alpha", "eye"}


def test_there_are_at_least_two_troll_levels():
    assert len(LEVELS) >= 2


def aim_pitch(dist, dz, v, g):
    """Elevation of the low arc through (dist, dz) at speed v."""
    disc = v**4 - g * (g * dist * dist + 2 * dz * v * v)
    return math.atan((v * v - math.sqrt(max(disc, 0.0))) / (g * dist))


def bot(world) -> InputState:
    """Turn to the nearest troll, keep about 9 m away, aim the arc, throw."""
    a = world.objects_of("avatar")[0]
    trolls = [t for t in world.objects_of("troll") if t.state_name != "dying"]
    if not trolls:
        return InputState()
    t = min(trolls, key=lambda t: math.dist(t.position.xy, a.position.xy))
    dx, dy = t.position.x - a.position.x, t.position.y - a.position.y
    d = math.atan2(dy, dx) - a.yaw
    d = math.atan2(math.sin(d), math.cos(d))
    dist = math.hypot(dx, dy)
    want = aim_pitch(dist, t.hit_center().z - a.eye().z, a.p.throw_speed, a.p.gravity)
    want -= math.radians(a.p.throw_pitch_deg)
    held = {"left"} if d > 0.03 else ({"right"} if d < -0.03 else set())
    held |= {"r"} if a.pitch < want - 0.02 else ({"f"} if a.pitch > want + 0.02 else set())
    held |= {"w"} if dist > 9 else ({"s"} if dist < 6 else set())
    if abs(d) < 0.05 and abs(a.pitch - want) < 0.04 and dist < 16:
        held.add("space")
    return InputState(frozenset(held), frozenset(held))


@pytest.mark.parametrize("path", LEVELS, ids=[p.stem for p in LEVELS])
def test_a_player_can_win_every_level(path):
    level = load_level(path)
    world = level.build(0)
    policy = make_bot(level.spec, "pilot", 0)  # the game's pilot: stones are counted now
    for _ in range(60 * 90):
        world.step(policy(world))
        if world.outcome != "running":
            break
    assert world.outcome == "won"
    assert world.event_counts["killed"] == world.event_counts["removed"] > 0
    assert world.objects_of("avatar")[0].ammo >= 0


def test_standing_with_its_back_to_a_troll_loses():
    text = (ROOT / "levels" / "troll" / "level1.toml").read_text()
    world = parse_level(text, ROOT / "levels" / "troll" / "level1.toml").build()
    avatar = world.objects_of("avatar")[0]
    troll = world.objects_of("troll")[0]
    avatar.position.x, avatar.position.y = troll.position.x + 8.0, troll.position.y
    avatar.yaw = math.atan2(avatar.position.y - troll.position.y,
                            avatar.position.x - troll.position.x)  # facing away
    for _ in range(60 * 60):
        world.step(InputState())
        if world.outcome != "running":
            break
    assert world.outcome == "lost" and avatar.health == 0.0


INPUTS = "\n".join([
    json.dumps({"format": "retro3d-inputs", "version": 1, "tick_rate": 60}),
    json.dumps({"tick": 0, "down": ["w", "left"]}),
    json.dumps({"tick": 40, "down": ["space"], "up": ["left"]}),
    json.dumps({"tick": 200, "up": ["space", "w"], "down": ["d", "r"]}),
    json.dumps({"tick": 260, "down": ["space"]}),
]) + "\n"


def test_simulate_is_deterministic_across_processes(tmp_path):
    inputs = tmp_path / "in.jsonl"
    inputs.write_text(INPUTS)
    outs = []
    for _ in range(2):
        proc = subprocess.run(
            [sys.executable, "-m", "game", "simulate", str(LEVELS[0]), "--ticks", "600",
             "--inputs", str(inputs)],
            capture_output=True, text=True, cwd=ROOT, timeout=120)
        assert proc.returncode == 0, proc.stderr
        outs.append(json.loads(proc.stdout))
    assert outs[0]["state_hash"] == outs[1]["state_hash"]
    assert outs[0]["events"]["fired"] > 3  # the input did something worth hashing
    from game.sim import simulate

    assert simulate(str(LEVELS[0]), 600, None, str(inputs))["state_hash"] == outs[0]["state_hash"]
    assert simulate(str(LEVELS[0]), 599, None, str(inputs))["state_hash"] != outs[0]["state_hash"]


class StrictRenderer(RecordingRenderer):
    """Fails on any attribute the drawing interface does not have."""

    def __getattribute__(self, name):
        if not name.startswith("_") and name not in PUBLIC and name != "calls":
            raise AssertionError(f"draw() used {name!r}, not part of the drawing interface")
        return super().__getattribute__(name)


def test_every_object_draws_through_the_interface_only():
    world = load_level(LEVELS[0]).build()
    for _ in range(90):
        world.step(InputState(frozenset({"space", "w"})))
    kinds = set()
    for obj in world.objects:
        r = StrictRenderer(alpha=0.5)
        obj.draw(r)
        kinds.add(obj.kind)
        assert r.names().count("push") == r.names().count("pop")
    assert kinds == {"terrain", "avatar", "troll", "bullet", "figure", "emitter", "flag"}
    r = StrictRenderer(alpha=0.25)
    world.draw(r)
    world.viewer.view(0.25)
    md2 = [c for c in r.calls if c[0] == "md2"]
    assert len(md2) == len(world.objects_of("troll"))
    troll = world.objects_of("troll")[0]
    model = troll.model
    for _, (_, a, b, t, _) in md2:
        assert 0 <= a < model.num_frames and 0 <= b < model.num_frames and 0 <= t <= 1
    verts, normals = model.morph(a, b, t)
    k = len(model.texcoords)
    assert verts.shape == normals.shape == (k, 3) and model.texcoords.shape == (k, 2)
    assert verts.dtype == normals.dtype == model.texcoords.dtype == np.float32
    assert (ROOT / "assets" / "textures" / f"{model.skin}.png").is_file()
    terrain = world.objects_of("terrain")[0]
    assert terrain.normals().shape == (*terrain.heights.shape, 3)
    hud = StrictRenderer()
    world.game_spec = None
    from game.troll import hud as draw_hud

    draw_hud(world, hud)
    texts = [c[1][2] for c in hud.calls if c[0] == "hud_text"]
    assert any(t.startswith("Health") for t in texts) and any("Trolls 3" in t for t in texts)


def test_setup_fills_the_world_settings_for_the_renderer():
    world = load_level(LEVELS[0]).build()
    s = world.settings
    assert s.sky_sphere.texture == "sky" and s.sky_sphere.radius > 100
    assert s.fog.end > s.fog.start
    assert len(s.lights) == 1 and s.lights[0].directional
    assert world.viewer is world.objects_of("avatar")[0]
    assert world.rules is rules


@pytest.mark.parametrize("extra, fragment", [
    ('[[objects]]\nkind = "avatar"\n', "needs one avatar, has 2"),
    ('[[objects]]\nkind = "troll"\nai = { notice = 3.0 }\n', "objects[2].ai.notice: unknown key"),
    ('[[objects]]\nkind = "troll"\nai = { attack_angle = 200.0 }\n', "ai.attack_angle"),
    ('[[objects]]\nkind = "terrain"\ncells = 4096\n', "objects[2].cells"),
    ('[[objects]]\nkind = "troll"\nmodel = "nothing"\n', "model: no MD2 model is named 'nothing'"),
    ('[[objects]]\nkind = "troll"\nhit_frame = 30\n', "hit_frame: beyond the attack clip"),
])
def test_bad_troll_levels_are_one_line_errors(extra, fragment):
    text = '[level]\ngame = "troll"\n[[objects]]\nkind = "avatar"\n[[objects]]\nkind = "troll"\n'
    with pytest.raises(UserError) as info:
        parse_level(text + extra, "bad.toml").build()
    assert fragment in str(info.value) and str(info.value).startswith("bad.toml")


def test_a_level_without_trolls_is_refused():
    with pytest.raises(UserError, match="at least one troll"):
        parse_level('[level]\ngame = "troll"\n[[objects]]\nkind = "avatar"\n', "x.toml").build()


def test_the_avatar_cannot_walk_through_a_troll_and_the_hud_marks_the_aim():
    text = ('[level]\ngame = "troll"\n[[objects]]\nkind = "avatar"\n'
            '[[objects]]\nkind = "troll"\nposition = [3.0, 0.0]\nai = { notice_dist = 0.1 }\n')
    world = parse_level(text, "x.toml").build()
    avatar, troll = world.objects_of("avatar")[0], world.objects_of("troll")[0]
    for _ in range(120):
        world.step(InputState(frozenset({"w"})))
        assert avatar.position.x < troll.position.x - 0.9 * (avatar.radius + troll.radius)
    avatar.yaw = avatar.prev_yaw = math.pi  # turn round, away from the troll
    landing = avatar.predict_landing()
    stone = avatar.throw()
    while stone.alive:
        world.step(InputState())
    assert stone.landed is not None
    assert math.dist(stone.landed.xy, landing.xy) < 1e-3
    r = StrictRenderer()
    from game.troll import hud as draw_hud

    draw_hud(world, r)
    marks = [c[1][0] for c in r.calls if c[0] == "hud_marker"]
    assert any(abs(m.z) < 0.5 for m in marks)  # the predicted landing, on the ground


@pytest.mark.parametrize("settings, fragment", [
    ("fog = { start = 200.0, end = 100.0 }", "settings.fog: start (200.0) must be less than end"),
    ("sun = { direction = [0.0, 0.0, 0.0] }", "settings.sun.direction: a direction must not be"),
])
def test_settings_that_would_render_nothing_useful_are_refused(settings, fragment):
    text = (f'[level]\ngame = "troll"\n[settings]\n{settings}\n'
            '[[objects]]\nkind = "avatar"\n[[objects]]\nkind = "troll"\n')
    with pytest.raises(UserError) as info:
        parse_level(text, "bad.toml")
    assert str(info.value).startswith("bad.toml: " + fragment)
