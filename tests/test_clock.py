"""The fixed-step clock and loop: ticks from time, clamping, alpha, determinism."""

import pytest
from pyglm import glm

from game.core.clock import DT, FixedClock
from game.core.gameobject import GameObject
from game.core.inputs import InputScript
from game.core.loop import GameLoop
from game.core.statehash import state_hash
from game.core.world import World


class FakeTime:
    def __init__(self, t=100.0):
        self.t = t

    def __call__(self):
        return self.t


def test_ticks_follow_time_and_alpha_is_the_remainder():
    now = FakeTime()
    clock = FixedClock(now)
    now.t += 2.5 * DT
    steps, alpha = clock.advance()
    assert steps == 2
    assert alpha == pytest.approx(0.5, abs=1e-6)
    now.t += 0.6 * DT
    steps, alpha = clock.advance()
    assert steps == 1
    assert alpha == pytest.approx(0.1, abs=1e-6)


def test_long_frame_is_clamped_and_backlog_dropped():
    now = FakeTime()
    clock = FixedClock(now, max_steps=5)
    now.t += 10.0  # a ten-second hitch
    steps, alpha = clock.advance()
    assert steps == 5
    assert clock.dropped_ticks == 600 - 5
    now.t += DT  # afterwards the clock runs normally again
    assert clock.advance()[0] == 1


def test_a_clamped_frame_reads_the_time_source_once():
    # a time source that advances on every read (a trace, a real clock): a second read
    # in one frame would count time that belongs to the next frame
    times = iter([100.0, 110.0 + 0.5 * DT, 110.0 + 1.5 * DT])
    clock = FixedClock(lambda: next(times), max_steps=5)
    steps, alpha = clock.advance()
    assert steps == 5 and alpha == pytest.approx(0.5, abs=1e-6)
    assert clock.advance()[0] == 1


def test_time_going_backwards_never_unsteps():
    now = FakeTime()
    clock = FixedClock(now)
    now.t += 3 * DT
    clock.advance()
    now.t -= 2 * DT
    assert clock.advance()[0] == 0


class Drifter(GameObject):
    """Accelerates randomly: exercises the world RNG and the Euler step."""

    kind = "drifter"

    def control(self, dt):
        r = self.world.rng
        self.acceleration = glm.vec3(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1))

    def animate(self, dt):
        self.velocity += self.acceleration * dt
        self.position += self.velocity * dt


def run_with_frames(frames, seed=3):
    world = World(seed=seed)
    for i in range(5):
        world.join(Drifter(position=(i, 0, 0)))
    now = FakeTime(0.0)
    loop = GameLoop(world, FixedClock(now, max_steps=1000), InputScript())
    for frame in frames:
        now.t += frame
        loop.frame()
    return world


def test_same_total_time_in_different_frame_sizes_gives_identical_state():
    total = 3.0
    even = run_with_frames([total / 180] * 180)
    coarse = run_with_frames([total / 7] * 7)
    ragged = run_with_frames([0.001, 0.2, 0.033, 0.9, 0.0166, 0.5, total - 1.6506])
    assert even.tick == coarse.tick == ragged.tick == 180
    assert state_hash(even) == state_hash(coarse) == state_hash(ragged)
    assert state_hash(run_with_frames([total], seed=4)) != state_hash(even)
