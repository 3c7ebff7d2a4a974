"""Where shots go and where damage comes from, as the HUD shows it (no GL needed)."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from pyglm import glm

from game.core.draw import RecordingRenderer
from game.core.inputs import InputState
from game.core.level import load_level

ROOT = Path(__file__).resolve().parents[1]
SPACE1 = ROOT / "levels" / "space" / "level1.toml"
TROLL1 = ROOT / "levels" / "troll" / "level1.toml"
FIRE = InputState(frozenset({"space"}), frozenset({"space"}))


def calls(rec, name, style=None):
    out = [c[1] for c in rec.calls if c[0] == name]
    return [c for c in out if style is None or c[2] == style]


def quiet_space():
    """Level 1 with its avatar alone in the dark: the enemies and planets removed."""
    world = load_level(SPACE1).build()
    for obj in world.objects:
        if obj.kind not in ("avatar",):
            obj.kill()
    world.step(InputState())
    return world, world.objects_of("avatar")[0]


def test_the_reticle_is_where_the_guns_shots_go():
    from game.space.hud import AIM_TIME, aim

    world, avatar = quiet_space()
    avatar.velocity = glm.vec3(10.0, 5.0, 0.0)
    reticle, lead = aim(avatar, None, 1.0)
    assert lead is None
    world.step(FIRE)
    bullet = world.objects_of("bullet")[0]
    start = glm.vec3(bullet.position)
    for _ in range(round(AIM_TIME / world.dt)):
        world.step(InputState())
    flown = bullet.position - start
    expect = reticle - start
    # the shot passes through the reticle point (less the muzzle offset along the nose)
    assert glm.length(glm.cross(glm.normalize(flown), glm.normalize(expect))) < 0.02


def test_aiming_the_reticle_at_the_lead_marker_hits_a_moving_enemy():
    from game.space.hud import aim
    from game.space.ship import Ship

    world, avatar = quiet_space()
    ship = world.join(Ship(position=(60.0, 25.0, 0.0)))
    world.step(InputState())
    ship.velocity = glm.vec3(0.0, -12.0, 0.0)
    ship.think = lambda *a, **k: None  # fly straight on: the lead assumes it
    ship.avoid_planets = lambda: None
    _, lead = aim(avatar, ship, 1.0)
    assert lead is not None
    d = glm.normalize(lead - avatar.position)
    avatar.orientation = glm.quat(glm.vec3(1, 0, 0), d)  # turn the nose onto the diamond
    hp = ship.hull if hasattr(ship, "hull") else None
    world.step(FIRE)
    for _ in range(90):
        ship.velocity = glm.vec3(0.0, -12.0, 0.0)
        world.step(InputState())
    hits = [e for e in world.events if e.kind == "hit" and e.data.get("id") == ship.id]
    assert hits, "the shot aimed at the lead marker missed"
    assert hp is None or not ship.alive or ship.hull < hp


def test_enemy_brackets_hide_behind_a_planet():
    from game.space.hud import hud

    world = load_level(SPACE1).build()
    avatar = world.objects_of("avatar")[0]
    sun = world.find("sun")
    ship = world.objects_of("ship")[0]
    eye = glm.vec3(avatar.view(1.0).eye)
    ship.position = ship.prev_position = sun.position + glm.normalize(sun.position - eye) * (
        sun.radius + 20.0)  # straight behind the sun
    rec = RecordingRenderer(eye=eye)
    hud(world, rec)
    brackets = [c[0] for c in calls(rec, "hud_marker", "bracket")]
    assert all(glm.distance(b, ship.position) > 1.0 for b in brackets)
    ship.position = ship.prev_position = sun.position + glm.vec3(0.0, 0.0, sun.radius + 30.0)
    rec = RecordingRenderer(eye=eye)
    hud(world, rec)  # above the sun, in the open: bracketed again
    assert any(glm.distance(c[0], ship.position) < 1e-3
               for c in calls(rec, "hud_marker", "bracket"))


def test_a_hit_flashes_a_cross_and_damage_a_red_wedge_toward_its_source():
    from game.space.hud import hud

    world = load_level(SPACE1).build()
    avatar = world.objects_of("avatar")[0]
    ship = world.objects_of("ship")[0]
    world.emit("hit", target="ship", id=ship.id, by="avatar")
    world.damage(avatar, 5.0, ship)
    rec = RecordingRenderer(eye=avatar.view(1.0).eye)
    hud(world, rec)
    assert calls(rec, "hud_marker", "hit")
    (source, strength), = calls(rec, "hud_hurt")
    assert source == ship.position and strength == pytest.approx(1.0)
    for _ in range(40):
        world.step(InputState())
    rec = RecordingRenderer(eye=avatar.view(1.0).eye)
    hud(world, rec)
    assert not calls(rec, "hud_hurt") and not calls(rec, "hud_marker", "hit")  # faded


def troll_world():
    world = load_level(TROLL1).build()
    avatar = world.objects_of("avatar")[0]
    troll = world.find("grumble")
    for t in world.objects_of("troll"):
        t.control = lambda dt: None  # stand still: the prediction takes them as they are
    avatar.yaw = math.atan2(troll.position.y - avatar.position.y,
                            troll.position.x - avatar.position.x)
    return world, avatar, troll


@pytest.mark.parametrize("pitch_deg, hits", [(23.0, True), (12.0, False)])
def test_the_throw_arc_names_the_troll_the_stone_will_hit(pitch_deg, hits):
    world, avatar, troll = troll_world()
    avatar.pitch = math.radians(pitch_deg)
    flight = avatar.predict_flight()
    assert (flight.troll is troll) is hits
    assert len(flight.points) > 20 and flight.points[0].z > flight.end.z - 5  # a whole arc
    avatar.throw()
    for _ in range(240):
        world.step(InputState())
        if any(e.kind == "hit" for e in world.events):
            break
    hit = [e for e in world.events if e.kind == "hit"][0]
    assert (hit.data["target"] == "troll" and hit.data["id"] == troll.id) is hits
    if not hits:
        assert hit.data["target"] == "ground"


def test_the_troll_hud_draws_the_arc_and_not_over_the_end():
    from game.troll.hud import hud

    world, avatar, troll = troll_world()
    avatar.pitch = math.radians(23.0)
    rec = RecordingRenderer()
    hud(world, rec)
    assert len(calls(rec, "hud_marker", "dot")) > 5
    assert any(c[0] == troll.hit_center() for c in calls(rec, "hud_marker", "bracket"))
    world.outcome = "won"
    rec = RecordingRenderer()
    rec.hud_info = {"overlay": True}
    hud(world, rec)
    assert not calls(rec, "hud_marker", "dot")  # no aim drawn over the result
    assert not [t for t in calls(rec, "hud_text") if "win" in t[2]]  # said once, by the menu


def test_a_troll_strike_flashes_from_the_trolls_side():
    from game.troll.hud import hud

    world, avatar, troll = troll_world()
    world.damage(avatar, 10.0, troll)
    rec = RecordingRenderer()
    hud(world, rec)
    (source, strength), = calls(rec, "hud_hurt")
    assert source == troll.position and strength > 0.9


def test_a_dead_troll_sinks_before_it_leaves():
    world, avatar, troll = troll_world()
    troll.state_name = "dying"
    troll.corpse_timer = troll.p.corpse_time
    assert troll.sink() == 0.0
    troll.corpse_timer = 0.5 * troll.p.corpse_time
    half = troll.sink()
    troll.corpse_timer = 0.0
    assert 0.0 < half < troll.sink()
    rec = RecordingRenderer()
    troll.draw(rec)
    (moved,) = [c[1][0] for c in rec.calls if c[0] == "translate"][:1]
    assert moved.z == pytest.approx(troll.position.z - troll.sink(), abs=1e-4)


def test_the_throw_arc_keeps_its_dots_apart_when_looking_level():
    from game.troll.hud import ARC_EVERY, ARC_SPACING_DEG, hud

    world, avatar, troll = troll_world()
    troll.kill()  # nothing to stop the stone: its whole flight toward the horizon
    avatar.pitch = 0.0
    eye = avatar.view(1.0).eye
    rec = RecordingRenderer(eye=eye)
    hud(world, rec)
    dots = [c[0] for c in calls(rec, "hud_marker", "dot")]
    assert len(dots) >= 4

    def angle(a, b):
        u, v = glm.normalize(a - eye), glm.normalize(b - eye)
        return math.degrees(math.acos(max(-1.0, min(1.0, glm.dot(u, v)))))

    assert min(angle(a, b) for a, b in zip(dots, dots[1:], strict=False)) >= ARC_SPACING_DEG - 1e-6
    every = avatar.predict_flight().points[ARC_EVERY::ARC_EVERY]  # the dots it had before
    assert min(angle(a, b) for a, b in zip(every, every[1:], strict=False)) < 0.5 * ARC_SPACING_DEG
