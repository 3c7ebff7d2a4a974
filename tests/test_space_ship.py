"""Enemy ships: the nose follows the velocity without flipping, and the AI attacks."""

import math

import pytest
from pyglm import glm

from game.core.world import World
from game.space.avatar import Avatar
from game.space.collide import HULL_PER_SPEED
from game.space.planet import Planet
from game.space.ship import Ship, turn_toward

X = glm.vec3(1, 0, 0)


class Pushed(Ship):
    """A ship with the AI replaced by a force the test chooses."""

    push = glm.vec3(0.0)

    def control(self, dt):
        self.force = glm.vec3(self.push)


def angle_deg(a, b):
    c = glm.dot(glm.normalize(a), glm.normalize(b))
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))


def quat_angle_deg(p, q):
    """The rotation angle between two orientations, degrees."""
    d = abs(glm.dot(p, q))
    return math.degrees(2 * math.acos(min(1.0, d)))


def test_nose_settles_within_one_degree_of_the_velocity():
    world = World()
    ship = world.join(Pushed(speed=5.0, heading_deg=0.0))
    ship.push = glm.vec3(0.0, 3.0, 1.0)  # bends the path up and to the left
    for _ in range(240):
        world.step()
    ship.push = glm.vec3(0.0)
    for _ in range(120):
        world.step()
    assert angle_deg(ship.nose(), ship.velocity) < 1.0
    assert angle_deg(X, ship.velocity) > 30.0  # the test really turned it


@pytest.mark.parametrize("sideways", [0.0, 0.3])
def test_reversing_the_velocity_turns_the_nose_smoothly_without_a_flip(sideways):
    # A force straight against the motion (sideways = 0) drives the velocity through
    # zero and makes it exactly antiparallel to the nose: the hardest case.
    world = World()
    ship = world.join(Pushed(speed=10.0, turn_rate_deg=90.0))
    ship.push = glm.vec3(-8.0, sideways, 0.0)
    limit = 90.0 / 60.0 + 0.05  # degrees per step: the turn rate, plus rounding
    steps = []
    for _ in range(600):
        before = glm.quat(ship.orientation)
        world.step()
        steps.append(quat_angle_deg(before, ship.orientation))
    assert max(steps) <= limit
    assert sum(steps) > 170.0  # it did turn (nearly) all the way round
    assert angle_deg(ship.nose(), ship.velocity) < 1.0
    assert ship.velocity.x < 0


def test_turn_toward_handles_the_antiparallel_case_about_the_up_axis():
    q = turn_toward(glm.quat(), glm.vec3(-1, 0, 0), math.radians(10))
    nose = q * X
    assert angle_deg(nose, X) == pytest.approx(10.0, abs=0.01)
    assert abs(nose.z) < 1e-6  # a yaw, not a pitch over the top


def test_ai_facing_away_from_a_stationary_avatar_turns_and_fires_in_bounded_time():
    world = World()
    avatar = world.join(Avatar(position=(0, 0, 0)))
    ship = world.join(Ship(position=(40, 0, 0), heading_deg=0.0, speed=10.0))
    assert angle_deg(ship.nose(), avatar.position - ship.position) > 170
    fired_at = None
    for tick in range(60 * 8):
        world.step()
        if world.event_counts["fired"]:
            fired_at = tick
            break
    assert fired_at is not None, "the ship never fired"
    assert fired_at < 60 * 6
    (bullet,) = world.objects_of("bullet")
    assert bullet.owner is ship
    aim_error = angle_deg(bullet.velocity, avatar.position - bullet.position)
    assert aim_error < math.degrees(ship.fire_angle) + 0.5


def test_ai_avoids_a_planet_between_it_and_a_stationary_avatar():
    world = World()
    world.join(Avatar(position=(-60, 0, 0)))
    world.join(Planet(radius=6.0, position=(0, 0, 0)))
    ship = world.join(Ship(position=(50, 0.5, 0), heading_deg=180.0, speed=16.0))
    for _ in range(60 * 10):
        world.step()
        if not ship.alive:
            break
    assert not any(e.data.get("cause") == "planet" for e in world.events)


def test_a_ship_that_hits_a_planet_hard_explodes_without_scoring():
    world = World()
    world.join(Planet(radius=6.0, position=(0, 0, 0)))
    ship = world.join(Pushed(position=(8.5, 0, 0), heading_deg=180.0, speed=60.0))
    for _ in range(30):
        world.step()
    assert not ship.alive
    assert world.event_counts["killed"] == 1 and world.event_counts["scored"] == 0
    assert [e.data["cause"] for e in world.events if e.kind == "killed"] == ["planet"]
    assert world.objects_of("explosion")


def test_a_ship_that_touches_a_planet_slowly_bounces_off_and_loses_hull_by_its_speed():
    world = World()
    planet = world.join(Planet(radius=6.0, position=(0, 0, 0)))
    ship = world.join(Pushed(position=(7.95, 0, 0), heading_deg=180.0, speed=8.0))
    world.step()
    assert ship.alive and world.event_counts["crashed"] == 1
    # it met the planet at 8 units/s: that costs 0.8 hull, and it leaves at half of it
    # (plus one step of the repulsion, under 1 unit/s)
    assert 3.0 - ship.hull == pytest.approx(8.0 * HULL_PER_SPEED, abs=1e-6)
    assert 4.0 < ship.velocity.x < 5.0
    assert glm.distance(ship.position, planet.position) >= ship.radius + planet.radius
    for _ in range(30):
        world.step()
    assert world.event_counts["crashed"] == 1 and ship.alive  # one touch, one bounce


def test_two_ships_that_collide_bounce_apart_keeping_momentum_and_both_lose_hull():
    world = World()
    a = world.join(Pushed(position=(-1.95, 0, 0), heading_deg=0.0, speed=10.0, mass=1.0))
    b = world.join(Pushed(position=(1.95, 0, 0), heading_deg=180.0, speed=10.0, mass=3.0))
    momentum = a.velocity * a.mass + b.velocity * b.mass
    world.step()
    assert world.event_counts["crashed"] == 1
    assert b.velocity.x - a.velocity.x > 0  # apart
    assert glm.distance(a.velocity * a.mass + b.velocity * b.mass, momentum) < 1e-4
    # they part at half their closing speed (and one step of the wingmen's separation)
    assert (b.velocity.x - a.velocity.x) == pytest.approx(0.5 * 20.0, abs=0.5)
    assert a.hull == pytest.approx(3.0 - 2.0) and b.hull == pytest.approx(3.0 - 2.0)
    assert glm.distance(a.position, b.position) >= a.radius + b.radius
    # at cruise speed, head on, both are destroyed and nobody scores
    world = World()
    c = world.join(Pushed(position=(-2.2, 0, 0), heading_deg=0.0, speed=16.0))
    d = world.join(Pushed(position=(2.2, 0, 0), heading_deg=180.0, speed=16.0))
    world.step()
    world.step()
    assert not c.alive and not d.alive and world.event_counts["scored"] == 0
    assert {e.data["cause"] for e in world.events if e.kind == "killed"} == {"collision"}


def test_with_the_avatar_dead_the_ships_break_off_and_circle_where_they_started():
    from game.core.spline import PathParams

    world = World()
    avatar = world.join(Avatar(position=(0, 0, 0)))
    raider = world.join(Ship(position=(60, 0, 0), heading_deg=180.0, speed=16.0,
                             fire_range=0.0))
    patrol = world.join(Ship(fire_range=0.0, engage_range=500.0))
    path = PathParams.model_validate({"loop": True, "keys": [
        {"position": [0, 150, 0], "time": 0}, {"position": [40, 190, 0], "time": 4},
        {"position": [0, 230, 0], "time": 8}, {"position": [-40, 190, 0], "time": 12}]})
    patrol.follow(path, 0.0)
    for _ in range(120):
        world.step()
    assert raider.mode in ("attack", "break") and patrol.mode == "attack"
    world.damage(avatar, 1e6)  # shot down
    for _ in range(60 * 20):
        world.step()
    assert raider.mode == patrol.mode == "patrol"
    assert world.event_counts["patrolling"] == 2
    home = glm.vec3(60, 0, 0)
    radii = []
    for _ in range(60 * 15):
        world.step()
        radii.append(glm.distance(raider.position, home))
    assert 20.0 < min(radii) and max(radii) < 45.0  # round and round its start
    assert glm.distance(patrol.position, patrol.patrol.point(world.time)[0]) < 2.0


def test_shooting_a_ship_down_scores_for_the_avatar():
    world = World()
    avatar = world.join(Avatar(position=(0, 0, 0)))
    ship = world.join(Ship(position=(20, 0, 0), hull=1.0, score=250))
    from game.space.bullet import Bullet

    world.join(Bullet(position=(3, 0, 0), velocity=(200, 0, 0), owner=avatar))
    for _ in range(10):
        world.step()
    assert not ship.alive and avatar.score == 250
    assert world.event_counts["scored"] == 1


def test_two_ships_placed_on_the_same_spot_separate():
    # with no direction between them the separation force was skipped: identical
    # ships then flew identically, one inside the other, for the rest of the level
    world = World()
    world.join(Avatar(position=(200, 0, 0)))
    a = world.join(Ship(position=(0, 0, 0), fire_range=0.0))
    b = world.join(Ship(position=(0, 0, 0), fire_range=0.0))
    for _ in range(120):
        world.step()
    assert glm.distance(a.position, b.position) > a.radius + b.radius
