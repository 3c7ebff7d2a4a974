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
