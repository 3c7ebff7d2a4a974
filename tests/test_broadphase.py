"""The broad phase finds every pair that can interact, and changes no result.

Random scenes are stepped twice, once with the broad phase and once visiting all
pairs; the state hash must agree after every step. The candidate search itself is
compared with brute force on random point sets, outliers and degenerate ones.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from pyglm import glm

from game.core.broadphase import MIN_OBJECTS, candidate_pairs, near_lists
from game.core.gameobject import GameObject
from game.core.statehash import state_hash
from game.core.world import World


def brute(pq, rq, pt, bt):
    d = np.sqrt(((pq[:, None, :] - pt[None, :, :]) ** 2).sum(-1))
    return set(zip(*np.nonzero(d <= rq[:, None] + bt[None, :]), strict=True))


@pytest.mark.parametrize("seed", range(6))
def test_candidate_pairs_hold_every_pair_within_reach_in_order(seed):
    rng = np.random.default_rng(seed)
    m, n = rng.integers(50, 400, 2)
    spread = [1.0, 50.0, 1e4][seed % 3]
    pq, pt = rng.uniform(-spread, spread, (m, 3)), rng.uniform(-spread, spread, (n, 3))
    rq, bt = rng.uniform(0, spread / 10, m), rng.uniform(0, spread / 20, n)
    rq[: seed + 1] *= 50  # a few far-reaching queriers and huge targets: the brute-force path
    bt[: seed] *= 80
    qi, ti = candidate_pairs(pq, rq, pt, bt)
    got = set(zip(qi.tolist(), ti.tolist(), strict=True))
    assert brute(pq, rq, pt, bt) <= got
    key = qi * n + ti
    assert (np.diff(key) > 0).all()  # sorted by querier, then target order: no repeats
    # a superset, but a small one: the grid prunes
    assert len(got) <= 2 * len(brute(pq, rq * 1.01, pt, bt * 1.01)) + 10 * (m + n)


def test_candidate_pairs_of_degenerate_scenes():
    same = np.zeros((40, 3))
    qi, _ = candidate_pairs(same, np.zeros(40), same, np.zeros(40))
    assert len(qi) == 40 * 40  # all on one spot, zero reach: every pair touches
    far = np.array([[1e9, -1e9, 3.0]] * 30 + [[0.0, 0.0, 0.0]] * 30)
    qi, ti = candidate_pairs(far, np.ones(60), far, np.ones(60))
    assert set(zip(qi.tolist(), ti.tolist(), strict=True)) == brute(far, np.ones(60), far,
                                                                    np.ones(60))
    empty = np.zeros((0, 3))
    assert len(candidate_pairs(empty, np.zeros(0), far, np.ones(60))[0]) == 0


def space_scene(seed: int, ships: int, bullets: int, broad: bool, spread=40.0) -> World:
    """A crowded space fight: ships close enough to push apart, ram and shoot."""
    from game.space.avatar import Avatar
    from game.space.bullet import Bullet
    from game.space.planet import Planet
    from game.space.ship import Ship

    rng = np.random.default_rng(seed)
    world = World(seed=seed, game="space")
    world.broad_phase = broad
    world.join(Planet(position=(60.0, 0.0, 0.0), radius=6.0))
    avatar = world.join(Avatar(position=(0.0, 0.0, 0.0), health=1e6))
    world.viewer = avatar
    placed = []
    for _ in range(ships):
        p = rng.uniform(-spread, spread, 3)
        placed.append(p)
        world.join(Ship(position=tuple(p), heading_deg=float(rng.uniform(0, 360)),
                        speed=float(rng.uniform(0, 16)), fire_cooldown=0.3, hull=1.0,
                        radius=float(rng.uniform(0.5, 3.0))))
    for k in range(bullets):  # most aimed at a ship from 10-30 units away
        aim = placed[rng.integers(ships)] + rng.normal(size=3)
        p = aim + rng.normal(size=3) * 10.0
        v = (aim - p) * rng.uniform(1.0, 4.0)
        owner = avatar if k % 3 == 0 else None
        world.join(Bullet(tuple(p), tuple(v), owner, radius=float(rng.uniform(0.1, 1.0))))
    return world


@pytest.mark.parametrize("seed", range(3))
def test_a_random_space_fight_has_the_same_state_hash_with_and_without_the_broad_phase(seed):
    a = space_scene(seed, 40, 30, broad=True, spread=14.0)  # crowded: ships collide
    b = space_scene(seed, 40, 30, broad=False, spread=14.0)
    assert state_hash(a) == state_hash(b)
    for tick in range(90):
        a.step()
        b.step()
        if tick % 4 == 3:
            assert state_hash(a) == state_hash(b), f"diverged by tick {tick}"
    kinds = a.event_counts
    assert kinds["hit"] > 0 and kinds["killed"] > 0  # the scene really fights
    assert kinds["crashed"] > 0  # and ships bounce: interact moves both of a pair
    assert a.event_counts == b.event_counts


def test_the_broad_phase_prunes_the_ship_pairs():
    world = space_scene(1, 200, 0, broad=True)
    world.step()
    near = near_lists(world)
    ships = world.objects_of("ship")
    pairs = sum(len(near[(id(s), "ship")]) for s in ships)
    assert 0 < pairs < len(ships) ** 2 / 4


class Counter_(GameObject):
    """A kind with a finite reach that records whom it met."""

    kind = "dot"
    interacts_with = ("dot",)

    def __init__(self, position, reach):
        super().__init__(position=position, radius=0.0)
        self._reach = reach
        self.met = []

    def reach(self, kind):
        return self._reach

    def interact(self, other):
        if glm.distance(self.position, other.position) <= self._reach:
            self.met.append(other.id)


def test_small_kinds_and_infinite_reaches_visit_every_object():
    world = World()
    dots = [world.join(Counter_((float(i), 0.0, 0.0), math.inf)) for i in range(MIN_OBJECTS)]
    world.step()
    assert near_lists(world) == {}  # infinite reach: nothing pruned
    assert all(len(d.met) == MIN_OBJECTS - 1 for d in dots)
    world = World()
    few = [world.join(Counter_((float(i), 0.0, 0.0), 1.0)) for i in range(MIN_OBJECTS - 1)]
    assert near_lists(world) == {}  # too few to be worth arrays
    world.step()
    assert [d.met for d in few[:2]] == [[2], [1, 3]]


def test_pruned_neighbours_come_in_join_order():
    world = World()
    rng = np.random.default_rng(3)
    dots = [world.join(Counter_(tuple(rng.uniform(0, 5, 3)), 1.5)) for _ in range(100)]
    world.step()
    for d in dots:
        expect = [o.id for o in dots
                  if o is not d and glm.distance(o.position, d.position) <= 1.5]
        assert d.met == expect


@pytest.mark.parametrize("seed", range(3))
def test_ray_queries_agree_with_and_without_the_broad_phase(seed):
    rng = np.random.default_rng(seed)
    a = space_scene(seed, 80, 10, broad=True)
    b = space_scene(seed, 80, 10, broad=False)
    hits = 0
    objs = a.objects
    for _ in range(200):
        o = rng.uniform(-50, 50, 3)
        aim = np.array(tuple(objs[rng.integers(len(objs))].position))  # near misses too
        d = aim - o + rng.normal(size=3) * 2.0
        max_t = float(rng.choice([math.inf, 20.0, 5.0]))
        ra = a.intersect(tuple(o), tuple(d), max_t)
        rb = b.intersect(tuple(o), tuple(d), max_t)
        assert (getattr(ra[0], "id", None), ra[1]) == (getattr(rb[0], "id", None), rb[1])
        hits += ra[0] is not None
    assert hits > 50


def troll_crowd(seed: int, count: int, broad: bool) -> World:
    """Troll level 1 with a crowd of trolls packed close together, pushing apart."""
    from game.commands.bench.trolls import LEVEL
    from game.core.level import parse_level

    rng = np.random.default_rng(seed)
    text = LEVEL.read_text(encoding="utf-8")
    for k in range(count):
        x, y = rng.uniform(-6, 6, 2) + (14.0, 0.0)
        text += (f'\n[[objects]]\nkind = "troll"\nname = "crowd{k}"\n'
                 f'position = [{x:.3f}, {y:.3f}]\nyaw_deg = {rng.uniform(0, 360):.1f}\n')
    world = parse_level(text, LEVEL).build(seed)
    world.broad_phase = broad
    return world


def test_a_crowd_of_trolls_has_the_same_state_hash_with_and_without_the_broad_phase():
    a, b = troll_crowd(4, 40, True), troll_crowd(4, 40, False)
    trolls = a.objects_of("troll")
    assert len(trolls) >= MIN_OBJECTS
    start = [glm.vec3(t.position) for t in trolls]
    for tick in range(60):
        a.step()
        b.step()
        if tick % 6 == 5:
            assert state_hash(a) == state_hash(b), f"diverged by tick {tick}"
    moved = sum(glm.distance(t.position, p) > 0.05 for t, p in zip(trolls, start, strict=True))
    assert moved > 10  # they pushed apart (and walked)
    near = near_lists(a)
    pairs = sum(len(near[(id(t), "troll")]) for t in a.objects_of("troll"))
    assert pairs < len(trolls) ** 2 / 4  # and the broad phase pruned the pairs


class Shover(GameObject):
    """A kind whose interact throws the other far away: the broad phase must follow it."""

    kind = "shover"
    interacts_with = ("shover",)

    def __init__(self, position, log):
        super().__init__(position=position, radius=0.1)
        self.log = log

    def reach(self, kind):
        return 1.0

    def interact(self, other):
        if glm.distance(self.position, other.position) <= 1.0 + 0.2:
            self.log.append((self.id, other.id))
            other.position = other.position + glm.vec3(0.0, 3.0, 0.0)  # far past the margin
            other.velocity = other.velocity + glm.vec3(0.0, 0.0, 50.0)


def shover_world(broad: bool, log: list) -> World:
    world = World()
    world.broad_phase = broad
    rng = np.random.default_rng(9)
    for _ in range(80):  # a cloud dense enough that thrown ones land by others
        world.join(Shover(tuple(rng.uniform(0, 6, 3) * (1.0, 1.0, 0.2)), log))
    return world


def test_objects_thrown_far_by_an_interaction_are_met_where_they_landed():
    pruned, full = [], []
    a, b = shover_world(True, pruned), shover_world(False, full)
    for _ in range(5):
        a.step()
        b.step()
    assert pruned == full and len(full) > 100
    assert state_hash(a) == state_hash(b)


def test_ray_queries_for_some_kinds_agree_with_and_without_the_broad_phase():
    a, b = troll_crowd(5, 40, True), troll_crowd(5, 40, False)
    rng = np.random.default_rng(2)
    trolls = a.objects_of("troll")
    hits = 0
    for _ in range(150):
        aim = np.array(tuple(trolls[rng.integers(len(trolls))].hit_center()))
        o = aim + rng.normal(size=3) * (6.0, 6.0, 1.0) + (0.0, 0.0, 1.5)
        d = aim - o + rng.normal(size=3) * 0.4
        for kinds in (("troll",), ("troll", "avatar"), None):
            ra = a.intersect(tuple(o), tuple(d), 3.0, (), kinds)
            rb = b.intersect(tuple(o), tuple(d), 3.0, (), kinds)
            assert (getattr(ra[0], "id", None), ra[1]) == (getattr(rb[0], "id", None), rb[1])
            hits += ra[0] is not None
    assert hits > 100


def segment_by_segment(world, points, kinds):
    """intersect_path's meaning: intersect each segment in turn, the first hit wins."""
    for i in range(len(points) - 1):
        origin = glm.vec3(points[i])
        obj, t = world.intersect(origin, glm.vec3(points[i + 1]) - origin, 1.0, (), kinds)
        if obj is not None:
            return obj.id, i, t
    return None, None, None


@pytest.mark.parametrize("broad", [True, False])
def test_a_path_query_meets_what_its_segments_meet_one_by_one(broad):
    world = troll_crowd(6, 40, broad)
    rng = np.random.default_rng(7)
    trolls = world.objects_of("troll")
    hits = misses = 0
    for _ in range(120):
        aim = np.array(tuple(trolls[rng.integers(len(trolls))].hit_center()))
        start = aim + rng.normal(size=3) * (8.0, 8.0, 1.0) + (0.0, 0.0, 2.0)
        velocity = (aim - start) / 0.6 + rng.normal(size=3) * 2.0
        points, p, v = [], start.copy(), velocity.copy()
        for _ in range(int(rng.integers(2, 60))):  # a ballistic flight, as a stone's
            points.append(tuple(p))
            v[2] -= 9.81 / 60
            p = p + v / 60
        for kinds in (("troll",), None):
            obj, i, t = world.intersect_path(points, (), kinds)
            assert (getattr(obj, "id", None), i, t) == segment_by_segment(world, points, kinds)
            hits += obj is not None
            misses += obj is None
    assert hits > 40 and misses > 40  # both ends of the question were asked
