"""The troll's state machine: every transition at and around its thresholds, then in a world."""

import math

import pytest

from game.core.inputs import InputState
from game.core.level import parse_level
from game.troll.troll import STATES, TRANSITIONS, AIParams, angle_between, next_state

AI = AIParams()  # the seed's thresholds: 4, 6, 40, 60, 1, 20
EPS = 1e-6


def measures(dist=100.0, avatar_angle=90.0, facing_angle=0.0, swing_done=0, alerted=0.0,
             health_frac=1.0):
    return {"dist": dist, "avatar_angle": avatar_angle, "facing_angle": facing_angle,
            "swing_done": swing_done, "alerted": alerted, "health_frac": health_frac}


HIT = {"alerted": 1.0}  # a stone hit it within alert_time


# (state, measures, expected next state): below, at and above each threshold
TABLE = [
    # Don't care -> Escape: dist < 4 and avatar_angle < 40
    ("dont_care", measures(4 - EPS, 40 - EPS), "escape"),
    ("dont_care", measures(4.0, 40 - EPS), "dont_care"),
    ("dont_care", measures(4 + EPS, 10), "dont_care"),
    ("dont_care", measures(2, 40.0), "dont_care"),
    ("dont_care", measures(2, 40 + EPS), "dont_care"),
    ("dont_care", measures(2, 0.0), "escape"),
    # Don't care -> Chase: dist < 4 and avatar_angle > 60
    ("dont_care", measures(4 - EPS, 60 + EPS), "chase"),
    ("dont_care", measures(4.0, 60 + EPS), "dont_care"),
    ("dont_care", measures(3, 60.0), "dont_care"),
    ("dont_care", measures(3, 60 - EPS), "dont_care"),
    ("dont_care", measures(3, 180.0), "chase"),
    ("dont_care", measures(4 + EPS, 180.0), "dont_care"),
    # a hit troll goes for the thrower from any distance, or flees once badly hurt (0.34)
    ("dont_care", measures(100, 0, **HIT), "chase"),
    ("dont_care", measures(100, 0, **HIT, health_frac=0.34), "escape"),
    ("dont_care", measures(100, 0, **HIT, health_frac=0.34 + EPS), "chase"),
    ("dont_care", measures(100, 0, alerted=0.0, health_frac=0.1), "dont_care"),
    ("chase", measures(100, 0, **HIT, health_frac=0.34), "escape"),
    ("chase", measures(100, 0, **HIT, health_frac=0.5), "chase"),  # alerted: no calming
    ("escape", measures(100, 0, **HIT, health_frac=0.2), "escape"),
    # Escape -> Don't care: dist > 6
    ("escape", measures(6 + EPS, 0), "dont_care"),
    ("escape", measures(6.0, 0), "escape"),
    ("escape", measures(6 - EPS, 180), "escape"),
    ("escape", measures(1, 180), "escape"),  # escape never turns straight into chase
    # Chase -> Don't care: dist > 6
    ("chase", measures(6 + EPS, 180), "dont_care"),
    ("chase", measures(6.0, 180), "chase"),
    ("chase", measures(5, 0), "chase"),
    # Chase -> Attack: dist < 1 and facing_angle < 20
    ("chase", measures(1 - EPS, 90, 20 - EPS), "attack"),
    ("chase", measures(1.0, 90, 0), "chase"),
    ("chase", measures(1 + EPS, 90, 0), "chase"),
    ("chase", measures(0.5, 90, 20.0), "chase"),
    ("chase", measures(0.5, 90, 20 + EPS), "chase"),
    # Attack -> Chase: only when a swing has ended, and the avatar is out of reach
    ("attack", measures(1.0, 90, 0, swing_done=1), "chase"),
    ("attack", measures(1 + EPS, 90, 0, swing_done=1), "chase"),
    ("attack", measures(1 - EPS, 90, 0, swing_done=1), "attack"),
    ("attack", measures(50, 90, 0, swing_done=0), "attack"),
    # Dying is entered by a bullet only and never left
    ("dying", measures(0.1, 0, 0, 1), "dying"),
    ("dying", measures(100, 180, 180, 1), "dying"),
]


@pytest.mark.parametrize("state, m, expected", TABLE)
def test_every_transition_at_and_around_its_threshold(state, m, expected):
    assert next_state(state, m, AI) == expected


def test_the_table_covers_every_transition_and_state():
    covered = {(s, e) for s, _, e in TABLE if s != e}
    assert covered == {(src, dst) for src, dst, _ in TRANSITIONS}
    assert {s for s, _, _ in TABLE} == set(STATES)


def test_a_level_overrides_the_thresholds():
    ai = AIParams(notice_dist=12, forget_dist=15, chase_angle=30)
    assert next_state("dont_care", measures(11, 50), ai) == "chase"
    assert next_state("dont_care", measures(11, 50), AI) == "dont_care"


def test_angle_between():
    assert angle_between(0.0, 1.0, 0.0) == 0.0
    assert angle_between(0.0, -1.0, 0.0) == pytest.approx(180.0)
    assert angle_between(math.pi / 2, 1.0, 1.0) == pytest.approx(45.0)
    assert angle_between(-math.pi, 1.0, -1.0) == pytest.approx(135.0)


FLAT = """
[level]
game = "troll"
[[objects]]
kind = "terrain"
size = 100.0
cells = 10
amplitude = 0.0
[[objects]]
kind = "avatar"
position = [0.0, 0.0]
yaw_deg = {yaw}
health = {health}
[[objects]]
kind = "troll"
position = [{tx}, 0.0]
yaw_deg = {tyaw}
health = {thealth}
ai = {{ {ai} }}
"""


def ai_table(notice: float, alert: float) -> str:
    return (f"notice_dist = {notice}, forget_dist = 20.0, attack_dist = 1.8, hit_dist = 2.4, "
            f"alert_time = {alert}")


def world_for(yaw=0.0, health=100.0, tx=-8.0, tyaw=0.0, thealth=3.0, notice=12.0,
              alert=8.0):
    text = FLAT.format(yaw=yaw, health=health, tx=tx, tyaw=tyaw, thealth=thealth,
                       ai=ai_table(notice, alert))
    return parse_level(text, "flat.toml").build()


def run(world, ticks, held=()):
    for _ in range(ticks):
        world.step(InputState(frozenset(held)))


def test_unseen_troll_chases_attacks_on_the_hit_frame_and_wins():
    world = world_for(yaw=0.0, tx=-8.0)  # the troll is behind the avatar
    troll, avatar = world.objects_of("troll")[0], world.objects_of("avatar")[0]
    run(world, 1)
    assert troll.state_name == "chase"
    x0 = troll.position.x
    run(world, 30)
    assert troll.position.x > x0 + 1.0  # runs toward the avatar at +x
    assert troll.anim.move.name == "run"
    for _ in range(600):
        run(world, 1)
        if troll.state_name == "attack":
            break
    # it squares up first (the wind-up), then swings
    assert troll.state_name == "attack" and troll.anim.move.name == "stand"
    assert any(e.kind == "windup" and e.data["behind"] for e in world.events)
    run(world, round(troll.ai.windup * 60))
    assert troll.anim.move.name == "attack"
    hits = []
    for _ in range(200):
        before = avatar.health
        run(world, 1)
        if avatar.health < before:
            hits.append((troll.anim.frame - troll.anim.move.first, before - avatar.health))
            break
    assert hits == [(troll.p.hit_frame, troll.p.damage)]  # damage lands on the hit frame only
    run(world, 60 * 30)
    assert avatar.dead and world.outcome == "lost"


def test_looked_at_troll_escapes_away_from_the_avatar():
    world = world_for(yaw=180.0, tx=-8.0)  # the avatar looks at the troll
    troll = world.objects_of("troll")[0]
    run(world, 1)
    assert troll.state_name == "escape"
    run(world, 180)
    assert troll.position.x < -13.0  # turned round and ran away along -x
    run(world, 240)
    assert troll.state_name == "dont_care"  # farther than forget_dist: it calms down
    assert troll.anim.move.name == "stand"


def test_bullets_cause_pain_then_dying_then_the_troll_leaves_and_the_level_is_won():
    # a troll that notices nothing closer than 1 m, and no alert after a hit, stands
    # still to be hit (tests/test_troll_reactions.py: a hit troll goes for the thrower)
    world = world_for(yaw=0.0, tx=9.0, tyaw=180.0, thealth=2.0, notice=1.0, alert=0.0)
    troll, avatar = world.objects_of("troll")[0], world.objects_of("avatar")[0]
    avatar.pitch = math.radians(-6.0)  # the avatar's eye is above the troll's middle
    world.step(InputState(frozenset({"space"})))
    for _ in range(120):
        world.step(InputState())
        if troll.in_pain:
            break
    assert troll.in_pain and troll.anim.move.name == "pain" and troll.health == 1.0
    assert troll.state_name == "dont_care"  # pain is an animation, not a state
    run(world, 30)
    assert not troll.in_pain and troll.anim.move.name == "stand"
    for _ in range(200):  # throw again until the second stone lands
        world.step(InputState(frozenset({"space"})))
        if troll.state_name == "dying":
            break
    assert troll.state_name == "dying" and troll.anim.move.name == "death"
    assert world.event_counts["killed"] == 1
    run(world, 60 * 3)
    assert not troll.alive and world.outcome == "won"


def test_chasing_trolls_do_not_merge_into_one():
    text = FLAT.format(yaw=0.0, health=1000.0, tx=-8.0, tyaw=0.0, thealth=3.0,
                       ai=ai_table(12.0, 8.0))
    text += ('[[objects]]\nkind = "troll"\nposition = [-8.0, 0.3]\n'
             'ai = { notice_dist = 12.0, forget_dist = 20.0, attack_dist = 1.8 }\n')
    world = parse_level(text, "two.toml").build()
    a, b = world.objects_of("troll")
    for _ in range(300):
        world.step(InputState())
        assert math.dist(a.position.xy, b.position.xy) > 0.8 * (a.radius + b.radius)
    assert {a.state_name, b.state_name} <= {"chase", "attack"}


def test_a_troll_with_the_default_thresholds_reaches_its_target_and_attacks():
    # the seed's attack_dist (1 m) is less than where the bodies touch (0.75 + 0.4 m);
    # the avatar keeps the troll out of its body, so a troll once chased it forever
    text = ('[level]\ngame = "troll"\n[[objects]]\nkind = "avatar"\nposition = [0.0, 0.0]\n'
            '[[objects]]\nkind = "troll"\nposition = [-3.0, 0.0]\nyaw_deg = 0.0\n')
    world = parse_level(text, "defaults.toml").build()
    troll, avatar = world.objects_of("troll")[0], world.objects_of("avatar")[0]
    assert troll.ai.attack_dist < troll.radius + avatar.radius
    states = set()
    for _ in range(600):
        run(world, 1)
        states.add(troll.state_name)
    assert "attack" in states and avatar.health < 100.0


def test_a_swing_that_just_ended_is_part_of_the_state_hash():
    from game.core.statehash import state_hash

    world = world_for(yaw=0.0, tx=-8.0)
    troll = world.objects_of("troll")[0]
    for _ in range(1200):
        run(world, 1)
        if troll.swing:  # the attack clip just ended: the next decision depends on it
            break
    assert troll.swing == 1
    ended = state_hash(world)
    troll.swing = 0
    assert state_hash(world) != ended


def test_two_trolls_placed_on_the_same_spot_come_apart():
    # both at the default position: with no direction between them, nothing pushed
    text = ('[level]\ngame = "troll"\n[[objects]]\nkind = "avatar"\nposition = [-20.0, 0.0]\n'
            '[[objects]]\nkind = "troll"\n[[objects]]\nkind = "troll"\n')
    world = parse_level(text, "same.toml").build()
    a, b = world.objects_of("troll")
    assert a.position == b.position
    run(world, 60)
    assert math.dist(a.position.xy, b.position.xy) > 0.8 * (a.radius + b.radius)


@pytest.mark.parametrize("ai, fragment", [
    ("{ forget_dist = 3.0 }", "forget_dist (3.0) must be at least notice_dist (4.0)"),
    ("{ notice_dist = 12.0 }", "forget_dist (6.0) must be at least notice_dist (12.0)"),
])
def test_thresholds_that_would_flip_states_every_tick_are_refused(ai, fragment):
    from game.core.errors import UserError
    from game.core.level import parse_level

    text = ('[level]\ngame = "troll"\n[[objects]]\nkind = "avatar"\n'
            f'[[objects]]\nkind = "troll"\nai = {ai}\n')
    with pytest.raises(UserError, match=r"bad.toml: objects\[1\].ai: ") as info:
        parse_level(text, "bad.toml")
    assert fragment in str(info.value)
