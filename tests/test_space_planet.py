"""Planets: periodic hierarchical orbits and the repulsion zone."""

import pytest
from pyglm import glm

from game.core.level import load_level
from game.core.world import World
from game.space.planet import REPULSION_ACCEL, Planet

LEVEL = "levels/space/level1.toml"


def test_every_planet_is_back_at_its_start_after_one_orbital_period():
    world = load_level(LEVEL).build()
    luna = world.find("luna")
    terra = world.find("terra")
    start = {p.name: glm.vec3(p.position) for p in (terra, luna)}
    half = round(terra.orbit_period / world.dt / 2)
    for _ in range(half):
        world.step()
    assert glm.distance(terra.position, start["terra"]) > 100.0  # half an orbit away
    for _ in range(round(terra.orbit_period / world.dt) - half):
        world.step()
    assert glm.distance(terra.position, start["terra"]) < 1e-3
    # 90 s is six of luna's 15 s periods: luna is back too, terra's motion included
    assert glm.distance(luna.position, start["luna"]) < 1e-3


def test_the_repulsion_zone_pushes_outward_and_fades_at_its_edge():
    planet = Planet(radius=4.0, position=(0, 0, 0))
    zone = planet.zone_radius()
    assert zone > planet.radius
    near = planet.repulsion(glm.vec3(0, planet.radius, 0))
    assert near.y == pytest.approx(REPULSION_ACCEL)
    mid = planet.repulsion(glm.vec3((planet.radius + zone) / 2, 0, 0))
    assert 0 < mid.x < REPULSION_ACCEL and mid.y == 0
    assert glm.length(planet.repulsion(glm.vec3(zone + 0.1, 0, 0))) == 0.0


def test_an_avatar_flying_into_a_planet_bounces_off_and_loses_health():
    from game.space.avatar import PLANET_DAMAGE, Avatar

    world = World()
    world.join(Planet(radius=5.0, position=(20, 0, 0)))
    avatar = world.join(Avatar(position=(0, 0, 0), speed=60.0))
    for _ in range(60):
        world.step()
    assert avatar.health == pytest.approx(100.0 - PLANET_DAMAGE)
    assert avatar.velocity.x < 0  # bounced back
    assert glm.distance(avatar.position, glm.vec3(20, 0, 0)) > 5.0 + avatar.radius


@pytest.mark.parametrize("period", [1e-311, -1e-311, 1e-300])
def test_a_tiny_period_in_the_allowed_range_steps_without_error(period):
    # t / period overflowed to inf and math.fmod(inf, 1) raised: a traceback in simulate
    world = World()
    sun = world.join(Planet(radius=2.0))
    moon = world.join(Planet(radius=1.0, distance=5.0, orbit_period=period,
                             spin_period=period))
    moon.parent = sun
    for _ in range(3):
        world.step()
    assert glm.length(moon.position) == pytest.approx(5.0)
    assert 0.0 <= abs(moon.rev_angle) < 2 * 3.1416 and abs(moon.rot_angle) < 2 * 3.1416


def test_a_moon_placed_off_its_parents_pose_is_where_its_whole_chain_puts_it():
    """update_pose reuses the parent's sums of the same t: the same float32 numbers as
    walking the whole chain (position_at), however the parent was made to move."""
    from game.core.world import World
    from game.space.planet import Planet

    world = World()
    sun = world.join(Planet(radius=5.0, position=(3.0, -2.0, 1.0)))
    earth = world.join(Planet(radius=2.0, distance=40.0, orbit_period=30.0, phase_deg=20.0))
    moon = world.join(Planet(radius=0.5, distance=6.0, orbit_period=4.0, phase_deg=-70.0))
    earth.parent, moon.parent = sun, earth
    for tick in range(1, 400, 7):
        t = tick / 60
        for planet in (sun, earth, moon):
            planet.update_pose(t)
        earth.position += glm.vec3(1.0)  # in place: the pose kept for the moon is a copy
        assert tuple(moon.position) == tuple(moon.position_at(t))
        assert moon.velocity == (moon.position_at(t + 1e-3) - moon.position_at(t)) * 1e3


def test_pushes_says_where_the_repulsion_is_not_zero():
    """Ships and the avatar skip repulsion where pushes() says it is zero: on both sides
    of the zone's edge, at the centre and inside, the two agree; a kind with its own
    repulsion is always asked."""
    planet = Planet(radius=4.0, position=(1.0, 2.0, 3.0))
    zone = planet.zone_radius()
    for dist in (0.0, 5e-7, 0.5, 4.0, zone - 1e-3, zone, zone + 1e-3, 3 * zone):
        body = planet.position + glm.normalize(glm.vec3(0.3, -0.4, 0.5)) * dist
        measured = glm.length(body - planet.position)
        assert planet.pushes(measured) == (planet.repulsion(body) != glm.vec3(0.0))

    class Windy(Planet):
        def repulsion(self, position):
            return glm.vec3(1.0, 0.0, 0.0)

    assert Windy(radius=4.0).pushes(1e6)
