"""Bullets: swept collision at any step size, teams, owner immunity, lifetime."""

import pytest
from pyglm import glm

from game.core.world import World
from game.space.avatar import Avatar
from game.space.bullet import Bullet
from game.space.ship import Ship


def shoot_at_ship(dt, lateral=0.0, steps=10):
    world = World(dt=dt)
    ship = world.join(Ship(position=(50.0, lateral, 0.0), radius=1.0, hull=1.0))
    bullet = world.join(Bullet(position=(0, 0, 0), velocity=(2000.0, 0, 0)))
    for _ in range(steps):
        world.step()
    return world, ship, bullet


@pytest.mark.parametrize("dt", [1 / 30, 1 / 60, 1 / 120])
def test_fast_bullet_hits_a_small_ship_at_every_step_size(dt):
    # 2000 units/s covers 17 to 67 units a step: far more than the ship's 2-unit width.
    world, ship, bullet = shoot_at_ship(dt)
    assert not ship.alive and not bullet.alive
    assert world.event_counts["hit"] == 1 and world.event_counts["killed"] == 1
    sizes = sorted(e.count for e in world.objects_of("explosion"))
    assert len(sizes) == 2 and sizes[0] < sizes[1], "a spark, and the ship's explosion"


@pytest.mark.parametrize("dt", [1 / 30, 1 / 120])
def test_a_bullet_passing_beside_the_ship_misses(dt):
    world, ship, bullet = shoot_at_ship(dt, lateral=1.5, steps=3)
    assert ship.alive and ship.hull == 1.0
    assert world.event_counts["hit"] == 0


def test_a_bullet_never_hits_its_owner_even_starting_inside_it():
    world = World()
    ship = world.join(Ship(position=(0, 0, 0), radius=2.0, hull=1.0))
    world.join(Bullet(position=(0.5, 0, 0), velocity=(100.0, 0, 0), owner=ship))
    for _ in range(10):
        world.step()
    assert ship.alive and ship.hull == 1.0 and world.event_counts["hit"] == 0


def test_teams_enemy_bullets_hit_the_avatar_not_other_ships():
    world = World()
    shooter = world.join(Ship(position=(-20, 0, 0)))
    friend = world.join(Ship(position=(10, 0, 0), hull=1.0))
    avatar = world.join(Avatar(position=(30, 0, 0)))
    world.join(Bullet(position=(0, 0, 0), velocity=(300.0, 0, 0), owner=shooter, damage=5.0))
    for _ in range(10):
        world.step()
    assert friend.alive and friend.hull == 1.0
    assert avatar.health == pytest.approx(95.0)


def test_a_bullet_dies_at_the_end_of_its_lifetime():
    world = World()
    bullet = world.join(Bullet(velocity=(10, 0, 0), lifetime=0.5))
    for _ in range(29):
        world.step()
    assert bullet.alive
    for _ in range(2):
        world.step()
    assert not bullet.alive and bullet not in world.objects
    assert bullet.position.x == pytest.approx(10 * 29 / 60, abs=0.2)


def test_a_bullet_stops_at_a_planet():
    from game.space.planet import Planet

    world = World()
    world.join(Planet(radius=5.0, position=(40, 0, 0)))
    bullet = world.join(Bullet(velocity=(600, 0, 0)))
    for _ in range(10):
        world.step()
    assert not bullet.alive
    assert glm.length(bullet.position - glm.vec3(35, 0, 0)) < 0.5


def test_interact_keeps_the_hit_that_the_plain_sweep_finds():
    """Bullet.interact and interact_all write out hostile_to, vulnerable, hit_center
    and swept_sphere: on random scenes (teams, no owner, dead targets, kinds that override
    the three) it keeps the same nearest hit, bit for bit, as the plain per-target
    sweep through game.api.swept_sphere."""
    import math
    import random

    from game.api import swept_sphere
    from game.space.planet import Planet

    class Shield(Ship):  # overrides all three
        def vulnerable(self):
            return self.alive and self.id % 2 == 0

        def hit_center(self):
            return self.position + glm.vec3(0.0, 0.0, 0.5)

        def hostile_to(self, other):
            return other.kind != "planet"

    def plain(bullet, others):  # the per-target test, as Bullet.interact first had it
        hit, hit_t = None, math.inf
        for other in others:
            if other is bullet.owner or (bullet.owner is not None
                                         and not bullet.owner.hostile_to(other)):
                continue
            if other is bullet or not other.alive or not other.vulnerable():
                continue
            t = swept_sphere(bullet.position, bullet.velocity, bullet.radius,
                             other.hit_center(), other.velocity, other.radius, bullet.world.dt)
            if t is not None and t < hit_t:
                hit, hit_t = other, t
        return hit, hit_t

    rng = random.Random(5)

    def vec(scale):
        return tuple(rng.uniform(-scale, scale) for _ in range(3))

    hits = 0
    for scene in range(60):
        world = World(seed=scene)
        targets = []
        for _ in range(8):
            cls = rng.choice([Ship, Shield, Avatar])
            obj = world.join(cls(position=vec(20.0), radius=rng.uniform(0.5, 3.0)))
            obj.velocity = glm.vec3(vec(30.0))
            obj.alive = rng.random() > 0.15
            targets.append(obj)
        planet = world.join(Planet(radius=4.0))
        targets.append(planet)
        for _ in range(6):
            owner = rng.choice([None, *targets])
            aim = rng.choice(targets).position  # most fly at a target, closing in a step
            start = glm.vec3(vec(20.0))
            bullet = world.join(Bullet(position=start, owner=owner,
                                       velocity=(aim - start) * rng.uniform(20.0, 90.0)))
            hit, hit_t = plain(bullet, targets)
            bullet._hit, bullet._hit_t = None, math.inf
            for other in targets:
                bullet.interact(other)
            assert bullet._hit is hit and bullet._hit_t == hit_t
            bullet._hit, bullet._hit_t = None, math.inf
            bullet.interact_all(targets)  # what the world calls: the whole kind at once
            assert bullet._hit is hit and bullet._hit_t == hit_t
            hits += hit is not None
    assert hits > 20  # the scenes do hit things


def test_the_far_test_passes_over_no_target_the_sweep_would_hit():
    """Targets placed about as far as a step's closing reaches (reach + |dv| dt, times
    0.5 to 1.5, on lines the bullet closes on, some past the centre): interact_all,
    which passes over the far ones before sweeping, keeps the same nearest hit bit for
    bit as swept_sphere on each, and many of them land."""
    import math
    import random

    from game.api import swept_sphere

    rng = random.Random(11)
    world = World(seed=3)
    hits = 0
    for _ in range(400):
        bullet = world.join(Bullet(position=tuple(rng.uniform(-50, 50) for _ in range(3)),
                                   velocity=tuple(rng.uniform(-90, 90) for _ in range(3)),
                                   radius=rng.uniform(0.0, 0.5)))
        target = world.join(Ship(radius=rng.uniform(0.1, 3.0)))
        target.velocity = glm.vec3(*(rng.uniform(-40, 40) for _ in range(3)))
        dv = bullet.velocity - target.velocity
        reach = bullet.radius + target.radius
        along = glm.normalize(dv)
        side = glm.normalize(glm.cross(along, glm.vec3(0.3, 0.5, 0.8))) * rng.uniform(0, reach)
        ahead = (reach + glm.length(dv) * world.dt) * rng.uniform(0.5, 1.5)
        target.position = bullet.position + along * ahead + side
        t = swept_sphere(bullet.position, bullet.velocity, bullet.radius,
                         target.position, target.velocity, target.radius, world.dt)
        bullet._hit, bullet._hit_t = None, math.inf
        bullet.interact_all((target,))
        assert bullet._hit is (target if t is not None else None)
        assert bullet._hit_t == (t if t is not None else math.inf)
        hits += t is not None
    assert 100 < hits < 350  # both sides of the edge
