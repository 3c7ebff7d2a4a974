"""Continuous particle emitters: Rand draws, rate, motion, life, attachment, determinism."""

import math

import numpy as np
import pytest
from pyglm import glm

from game.common.emitter import Emitter, EmitterSpec, Rand, rand, rgba
from game.core.draw import RecordingRenderer
from game.core.gameobject import GameObject
from game.core.level import check_text, parse_level
from game.core.statehash import state_hash
from game.core.world import World
from game.sim import run
from game.space.effects import EXHAUST
from game.troll.effects import DUST, SMOKE

DT = 1 / 60


def spec(**kw) -> EmitterSpec:
    base = dict(rate=rand(0.0), lifetime=rand(100.0), speed=rand(0.0), spread_deg=rand(0.0),
                size_start=rand(1.0), size_end=rand(1.0))
    base.update(kw)
    return EmitterSpec(**base)


def lone(sp: EmitterSpec, seed=0, position=(0, 0, 0)):
    w = World(seed=seed)
    em = w.join(Emitter(sp, position))
    return w, em


def test_rand_is_uniform_between_mean_minus_and_plus_variance():
    rng = np.random.default_rng(1)
    x = Rand(mean=5.0, variance=2.0).draw(rng, 20000)
    assert x.min() >= 3.0 and x.max() <= 7.0
    assert x.mean() == pytest.approx(5.0, abs=0.05)
    assert x.std() == pytest.approx(4.0 / math.sqrt(12), abs=0.02)  # uniform on a width of 4
    assert (Rand(mean=1.5).draw(rng, 5) == 1.5).all()


def test_the_rate_is_kept_on_average_with_the_fraction_carried_over():
    w, em = lone(spec(rate=rand(30.0)))
    run(w, 120)  # two seconds
    assert em.count == 60
    w, em = lone(spec(rate=rand(30.0, 20.0)))
    run(w, 600)
    assert em.count == pytest.approx(300, abs=25)  # the mean rate, drawn each step
    w, em = lone(spec(rate=rand(0.0), burst=40))
    w.step()
    assert em.count == 40
    run(w, 60)
    assert em.count == 40  # a burst once, at the start


def test_particles_fall_under_gravity_slow_by_drag_and_start_inside_their_cone():
    w, em = lone(spec(burst=1, speed=rand(10.0), direction=(1, 0, 0), gravity=rand(9.81)))
    n = 60
    run(w, n + 1)  # emitted in the first step, then n steps of motion
    t = n * DT
    # the semi-implicit Euler steps: v_k = -g k dt, z = -g dt^2 n (n + 1) / 2
    assert em.pos[0, 2] == pytest.approx(-9.81 * DT * DT * n * (n + 1) / 2, rel=1e-9)
    assert em.pos[0, 2] == pytest.approx(-0.5 * 9.81 * t * t, rel=0.02)
    assert em.pos[0, 0] == pytest.approx(10.0 * t, rel=1e-9)
    w, em = lone(spec(burst=1, speed=rand(10.0), direction=(1, 0, 0), drag=rand(0.5)))
    run(w, n + 1)
    assert em.vel[0, 0] == pytest.approx(10.0 * (1 - 0.5 * DT) ** n, rel=1e-9)
    w, em = lone(spec(burst=500, speed=rand(1.0), direction=(0, 1, 1), spread_deg=rand(20, 10)))
    w.step()
    axis = np.array([0, 1, 1]) / math.sqrt(2)
    angles = np.degrees(np.arccos(np.clip(em.vel @ axis / np.linalg.norm(em.vel, axis=1),
                                          -1, 1)))
    assert angles.max() <= 30.0 + 1e-6 and angles.min() >= 10.0 - 1e-6
    assert np.linalg.norm(em.vel, axis=1) == pytest.approx(1.0)


def test_colour_and_size_go_from_start_to_end_over_each_life():
    sp = spec(burst=1, lifetime=rand(1.0), size_start=rand(0.2), size_end=rand(1.0),
              color_start=rgba((1, 0, 0, 1)), color_end=rgba((0, 0, 1, 0)))
    w, em = lone(sp)
    run(w, 31)  # half a life
    _, sizes, colors = em.look()
    assert sizes[0] == pytest.approx(0.6, abs=1e-6)
    assert colors[0] == pytest.approx([0.5, 0, 0.5, 0.5], abs=1e-6)
    run(w, 31)
    assert em.count == 0  # past its lifetime


def test_look_is_the_float64_blend_rounded_to_float32_once():
    sp = spec(rate=rand(60.0), lifetime=rand(1.0, 0.5), size_start=rand(0.2, 0.1),
              size_end=rand(1.0, 0.3), speed=rand(2.0, 1.0))
    w, em = lone(sp)
    run(w, 40)
    f = em.fields
    k = np.clip(f[3] / f[12], 0.0, 1.0)
    blend = f[13:18] + (f[18:23] - f[13:18]) * k
    back = 0.25 * DT
    positions, sizes, colors = em.look(0.75, DT)
    assert positions.dtype == sizes.dtype == colors.dtype == np.float32
    assert np.array_equal(positions, (f[0:3] - f[4:7] * back).T.astype(np.float32))
    assert np.array_equal(sizes, blend[0].astype(np.float32))
    assert np.array_equal(colors, blend[1:5].T.astype(np.float32))
    assert np.array_equal(em.look()[0], f[0:3].T.astype(np.float32))


def test_an_emitter_with_a_duration_stops_and_leaves_when_its_last_particle_dies():
    w, em = lone(spec(rate=rand(60.0), duration=0.5, lifetime=rand(1.0)))
    run(w, 29)
    assert em.emitting and em.count == 29
    run(w, 10)
    assert not em.emitting and em.alive
    run(w, 70)
    assert not em.alive and em not in w.objects


class Host(GameObject):
    kind = "host"

    def __init__(self):
        super().__init__(position=(10, 0, 0), velocity=(4, 0, 0))
        self.throttle = 1.0

    def animate(self, dt):
        self.position += self.velocity * dt


def test_an_attached_emitter_rides_its_host_turns_with_it_and_outlives_it():
    w = World(seed=2)
    host = w.join(Host())
    host.orientation = glm.angleAxis(math.pi / 2, glm.vec3(0, 0, 1))  # nose along +Y
    em = Emitter.on(host, spec(rate=rand(60.0), speed=rand(2.0), direction=(-1, 0, 0),
                               inherit=1.0), offset=(-1.0, 0.0, 0.0))
    w.step()
    assert glm.distance(em.position, host.position + glm.vec3(0, -1, 0)) < 1e-5
    # out of the tail (-Y in the world) at 2 units/s, plus the host's velocity
    assert em.vel[0] == pytest.approx([4.0, -2.0, 0.0], abs=1e-6)
    host.throttle = 0.25
    before = em.count
    run(w, 60)
    assert em.count - before == 15  # the rate scaled by the throttle
    host.kill()
    run(w, 2)
    assert em.alive and not em.emitting
    left = em.count
    run(w, 6000)
    assert left > 0 and not em.alive


def test_emitters_are_deterministic_from_the_worlds_generator():
    def hashed(seed):
        w, em = lone(spec(rate=rand(40.0, 10.0), speed=rand(3.0, 1.0), spread_deg=rand(40, 20),
                          lifetime=rand(1.0, 0.5)), seed=seed)
        run(w, 200)
        return state_hash(w), em

    (a, em), (b, _), (c, _) = hashed(7), hashed(7), hashed(8)
    assert a == b and a != c
    assert em.count > 10


LEVEL = """[level]
game = "troll"
[[objects]]
kind = "avatar"
name = "player"
[[objects]]
kind = "troll"
position = [30.0, 0.0]
[[objects]]
kind = "emitter"
name = "fire"
position = [5.0, 0.0, 0.2]
rate = {{ mean = 30.0, variance = 5.0 }}
lifetime = {{ mean = {life}, variance = 1.0 }}
color_start = {{ mean = [1.0, 0.6, 0.1, 1.0] }}
{extra}
"""


def test_a_level_places_an_emitter_and_checks_its_ranges_with_the_line():
    w = parse_level(LEVEL.format(life=2.0, extra=""), "e.toml").build()
    run(w, 60)
    fire = w.find("fire")
    assert 20 < fire.count < 40
    rec = RecordingRenderer()
    fire.draw(rec)
    assert rec.calls == [("particles", (fire.count, "glow", "add"))]
    level, issues = check_text(LEVEL.format(life=0.5, extra=""), "e.toml")
    assert level is None and "lifetime: mean - variance" in issues[0].message
    assert issues[0].line == 9
    attached = LEVEL.format(life=2.0, extra='attach = "player"\noffset = [0.0, 0.0, 1.0]')
    w = parse_level(attached, "e.toml").build()
    run(w, 3)
    player = w.find("player")
    assert glm.distance(w.find("fire").position, player.position + glm.vec3(0, 0, 1)) < 1e-5
    level, issues = check_text(attached.replace('attach = "player"', 'attach = "playr"'),
                               "e.toml")
    assert level is None and issues[0].loc == "objects[2].attach"


def test_the_games_attach_exhaust_smoke_and_dust():

    from game.core.level import load_level
    from tests.test_troll_levels import ROOT

    w = load_level(ROOT / "levels" / "space" / "level1.toml").build()
    hosts = {em.host for em in w.objects_of("emitter")}
    assert hosts == set(w.objects_of("ship")) | set(w.objects_of("avatar"))
    assert all(em.spec == EXHAUST for em in w.objects_of("emitter"))
    run(w, 30)
    assert all(em.count > 5 for em in w.objects_of("emitter"))

    w = load_level(ROOT / "levels" / "troll" / "level1.toml").build()
    troll = w.objects_of("troll")[0]
    w.damage(troll, 1e3)
    w.step()
    smoke = [em for em in w.objects_of("emitter") if em.host is troll]
    assert len(smoke) == 1 and smoke[0].spec == SMOKE
    run(w, 30)
    assert smoke[0].count > 5 and (smoke[0].vel[:, 2] > 0).mean() > 0.9  # it rises

    from game.troll.bullet import Bullet

    ground = w.objects_of("terrain")[0].height(3.0, 0.0)
    stone = w.join(Bullet((3.0, 0.0, ground + 0.05), (0.0, 0.0, -5.0)))
    run(w, 2)
    assert stone.landed is not None
    dust = [em for em in w.objects_of("emitter") if em.spec == DUST]
    assert len(dust) == 1 and dust[0].count == DUST.burst
    assert dust[0].position.z == pytest.approx(ground, abs=0.05)


@pytest.mark.parametrize("spec", [EXHAUST, DUST, SMOKE, EmitterSpec(direction=(0.3, -0.2, 0.9),
                                                                   spread_deg=rand(180.0),
                                                                   inherit=0.5, drag=rand(0.0))],
                         ids=["exhaust", "dust", "smoke", "all-round"])
def test_few_particles_made_in_python_floats_equal_the_array_code_bit_for_bit(spec, monkeypatch):
    import game.common.emitter as emitter_module

    def rows_of(small: int) -> np.ndarray:
        monkeypatch.setattr(emitter_module, "SMALL_EMIT", small)
        world = World(seed=9)
        host = world.join(GameObject(position=(1.5, -2.0, 0.25), velocity=(3.0, -1.0, 0.5)))
        host.orientation = glm.angleAxis(0.7, glm.normalize(glm.vec3(0.2, 0.3, 1.0)))
        em = Emitter.on(host, spec, offset=(-1.0, 0.0, 0.2))
        for n in (1, 2, 3, 1, 5):
            em.emit(n, world.np_rng)
        return em.rows

    python_rows, array_rows = rows_of(8), rows_of(0)
    assert python_rows.shape == (12, 20)
    assert python_rows.tobytes() == array_rows.tobytes()


@pytest.mark.parametrize("steps", [[DT] * 90, [1 / 45] * 90, [DT] * 45 + [1 / 45] * 45],
                         ids=["dt", "another dt", "dt changed with particles alive"])
def test_the_particle_buffer_steps_as_rows_that_drop_their_dead_at_once(steps, monkeypatch):
    """Particles keep their dead in place until the buffer fills and count the live off
    the step each dies at (game.common.emitter.Particles): the live rows are those of
    the plain algorithm, bit for bit, through compactions and growth, with particles
    added in Python floats and in arrays, whatever the step."""
    import game.common.emitter as emitter_module

    monkeypatch.setattr(emitter_module, "SMALL_EMIT", 3)
    sp = spec(rate=rand(0.0), burst=0, lifetime=rand(0.4, 0.35), drag=rand(1.5, 1.0),
              gravity=rand(-2.0, 3.0), max_particles=500)
    world = World(seed=4)
    em = world.join(Emitter(sp, (1.0, 2.0, 3.0)))
    reference = np.zeros((0, 20))
    for step, dt in enumerate(steps):
        rows = reference
        rows[:, 3:6] *= 1.0 - rows[:, 18:19] * dt  # the plain step, on (n, 20) rows
        rows[:, 5] -= rows[:, 19] * dt
        rows[:, 0:3] += rows[:, 3:6] * dt
        rows[:, 6] += dt
        reference = rows[rows[:, 6] <= rows[:, 7]]
        em.animate(dt)  # rate 0: it only steps the particles
        assert em.count == len(reference)
        assert em.rows.tobytes() == reference.tobytes()
        if step % 7 == 0:
            k = 1 + step % 11  # below and above SMALL_EMIT
            em.emit(k, world.np_rng)
            reference = np.concatenate([reference, em.rows[-k:]])
    assert em.particles.buf.shape[1] < 200  # it compacted, it did not grow for ever


@pytest.mark.parametrize("look_every", [1, 5, 23, 1000])
def test_particles_stepped_unseen_are_the_ones_stepped_in_view_bit_for_bit(look_every):
    """The steps and births of particles no one looks at wait (Particles.flush): an
    exhaust on a turning host, its particles read only every few steps (or never until
    the end, long after the first ones died), has the rows, count and state hash of one
    read every step, through a change of step and a burst made in arrays."""

    def world_with_exhaust():
        world = World(seed=7)
        host = world.join(GameObject(velocity=(4.0, 1.0, 0.0)))
        host.throttle = 1.0
        em = Emitter.on(host, EXHAUST.model_copy(update={"gravity": rand(1.0, 0.5)}))
        return world, host, em

    seen_world, seen_host, seen = world_with_exhaust()
    unseen_world, unseen_host, unseen = world_with_exhaust()
    for step in range(240):
        for world, host in ((seen_world, seen_host), (unseen_world, unseen_host)):
            host.orientation = glm.angleAxis(0.05 * step, glm.vec3(0.0, 0.0, 1.0))
            host.position = host.position + host.velocity * world.dt
            if step == 150:
                world.dt = 1 / 45
            world.step()
        if step == 100:
            seen.emit(40, seen_world.np_rng)  # above SMALL_EMIT: the array code
            unseen.emit(40, unseen_world.np_rng)
        seen_rows = seen.rows
        assert seen.count == unseen.count == len(seen_rows)
        if step % look_every == 0:
            assert unseen.rows.tobytes() == seen_rows.tobytes()
    assert unseen.rows.tobytes() == seen.rows.tobytes() and seen.count > 10
    assert state_hash(unseen_world) == state_hash(seen_world)


def test_a_full_particle_buffer_holds_a_quarter_more_columns_than_its_limit_at_most():
    """A level's particle budget pays for the buffer's slack (26 float64 rows a column):
    an emitter kept at its max_particles grows its buffer to 1.25x that and no more."""
    from game.common.particles import N_FIELDS, Particles

    dt, limit = 1.0 / 60.0, 400
    rng = np.random.default_rng(3)
    parts, widest = Particles(limit, dt), 0
    for _ in range(300):
        k = limit - parts.live
        new = np.zeros((N_FIELDS, k))
        new[12] = rng.uniform(0.1, 2.0, k)  # life: some die every few steps
        new[[7, 11]] = 1.0
        parts.add(new)
        parts.step(dt, False, False)
        assert len(parts.columns()[0]) == parts.live  # looked at: the buffer is made
        widest = max(widest, parts.buf.shape[1])
    assert limit < widest <= limit + limit // 4
