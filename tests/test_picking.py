"""Picking in 3D with the world's ray query: the space lock and the troll query."""

import math

import pytest
from pyglm import glm

from game.core.draw import RecordingRenderer
from game.core.inputs import InputState
from game.core.level import parse_level
from game.space import lock
from game.troll.troll import troll_on_ray

SPACE = """[level]
game = "space"
[settings]
exhaust = false
[[objects]]
kind = "avatar"
name = "me"
[[objects]]
kind = "planet"
name = "rock"
position = [{px}, {py}, 0.0]
radius = 10.0
{ships}
"""
SHIP = """[[objects]]
kind = "ship"
name = "{name}"
position = [{x}, {y}, {z}]
fire_range = 0.0
"""


def space(planet=(100.0, 40.0), **ships):
    text = SPACE.format(px=planet[0], py=planet[1],
                        ships="".join(SHIP.format(name=n, x=p[0], y=p[1], z=p[2])
                                      for n, p in ships.items()))
    w = parse_level(text, "lock.toml").build()
    return w, w.find("me")


def press(w, key="t"):
    w.step(InputState(held=frozenset({key}), pressed=frozenset({key})))


def test_the_lock_takes_the_ship_under_the_reticle_then_cycles_by_angle_skipping_hidden_ones():
    w, me = space(ahead=(200, 0, 0), right=(40, -30, 0), near=(30, 5, 0), hidden=(150, 60, 0))
    names = []
    for _ in range(4):
        press(w)
        names.append(me.lock.target.name)
        w.step()
    # the boresight ray meets "ahead" (far, but on the ray), then "near" (9 degrees off),
    # "right" (37 degrees); "hidden" sits behind the planet; then round again
    assert names == ["ahead", "near", "right", "ahead"]
    assert [e.data["name"] for e in w.events if e.kind == "locked"] == names


def test_a_planet_in_front_hides_the_ship_behind_it_from_the_reticle():
    w, me = space(planet=(100.0, 0.0), behind=(150, 0, 0), off=(50, 20, 0))
    assert lock.under_reticle(me) is None
    press(w)
    assert me.lock.target.name == "off"
    assert not lock.in_sight(me, w.find("behind"))


def test_a_lock_is_lost_when_its_ship_dies_and_drawn_in_the_hud():
    w, me = space(ahead=(80, 0, 0))
    press(w)
    target = me.lock.target
    assert target.name == "ahead"
    rec = RecordingRenderer()
    from game.space import hud

    hud(w, rec)
    texts = [c[1][2] for c in rec.calls if c[0] == "hud_text"]
    assert any(t.startswith("LOCK ahead") for t in texts)
    marks = [c[1][1] for c in rec.calls if c[0] == "hud_marker" and c[1][2] == "bracket"]
    assert marks == [(1.0, 0.9, 0.2, 1.0)]  # (the reticle and lead diamond come besides)
    target.destroy()
    w.step()
    w.step()
    assert me.lock.target is None and w.event_counts["lock_lost"] == 1
    assert me.state()["lock"] is None


def test_the_lock_key_comes_from_the_level_and_an_empty_sky_locks_nothing():
    w, me = space()
    press(w)
    assert me.lock.target is None and w.event_counts["locked"] == 0
    text = SPACE.format(px=100, py=40, ships=SHIP.format(name="a", x=60, y=0, z=0)).replace(
        'name = "me"', 'name = "me"\nkeys = { lock = ["l"] }')
    w = parse_level(text, "k.toml").build()
    press(w, "t")
    assert w.find("me").lock.target is None
    press(w, "l")
    assert w.find("me").lock.target.name == "a"


def test_the_ray_query_can_be_restricted_to_kinds():
    w, me = space(ahead=(60, 0, 0))
    from game.space.bullet import Bullet

    w.join(Bullet((20, 0, 0), (0, 0, 0), radius=1.0))
    hit, _ = w.intersect(me.position, (1, 0, 0), ignore=(me,))
    assert hit.kind == "bullet"
    hit, t = w.intersect(me.position, (1, 0, 0), ignore=(me,), kinds=("ship",))
    assert hit.name == "ahead" and t == pytest.approx(60 - hit.radius, abs=1e-4)


TROLLS = """[level]
game = "troll"
[[objects]]
kind = "avatar"
position = [0.0, 0.0]
[[objects]]
kind = "figure"
name = "villager"
position = [5.0, 0.0, 0.0]
wave_dist = 0.0
[[objects]]
kind = "emitter"
position = [7.0, 0.0, 1.0]
[[objects]]
kind = "troll"
name = "near"
position = [10.0, 0.0]
[[objects]]
kind = "troll"
name = "far"
position = [20.0, 0.0]
"""


def test_the_troll_query_sees_through_villagers_and_smoke_and_skips_the_dying():
    w = parse_level(TROLLS, "t.toml").build()
    near, far = w.find("near"), w.find("far")
    eye = glm.vec3(0.0, 0.0, near.hit_center().z)
    hit, t = troll_on_ray(w, eye, (1, 0, 0))
    assert hit is near and t == pytest.approx(10.0 - near.radius, abs=1e-3)
    anything, _ = w.intersect(eye, (1, 0, 0), ignore=(w.objects_of("avatar")[0],))
    assert anything.kind == "figure"  # the unrestricted query stops at the villager
    assert troll_on_ray(w, eye, (1, 0, 0), max_t=5.0) == (None, None)
    w.damage(near, near.health)  # dying: no longer a target
    hit, _ = troll_on_ray(w, eye, (1, 0, 0))
    assert hit is far
    assert troll_on_ray(w, eye, (0, 1, 0)) == (None, None)


def test_a_flight_stepped_with_the_troll_query_names_the_troll_a_real_stone_hits():
    w = parse_level(TROLLS.replace("[10.0, 0.0]", "[9.0, 1.0]"), "t.toml").build()
    avatar = w.objects_of("avatar")[0]
    avatar.yaw = math.atan2(1.0, 9.0)
    start, velocity = avatar.launch()
    accel = glm.vec3(0, 0, -avatar.p.gravity)
    position, predicted = glm.vec3(start), None
    for _ in range(240):  # as the stone will be stepped: velocity first, then position
        velocity = velocity + accel * w.dt
        hit, _ = troll_on_ray(w, position, velocity * w.dt, 1.0)
        if hit is not None:
            predicted = hit
            break
        position = position + velocity * w.dt
    assert predicted is w.find("near")
    avatar.throw()
    for _ in range(240):
        w.step()
        hits = [e for e in w.events if e.kind == "hit" and e.data.get("target") == "troll"]
        if hits:
            break
    assert hits and hits[0].data["id"] == predicted.id
