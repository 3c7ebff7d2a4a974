"""Golden state hashes of every shipped level: speed work must not move a bit of the state.

Each shipped level runs idle and with seeded random presses of its game's controls
(every action's simulation key, so ships fire, trolls get stones, bullets and
explosions join); the space level 1 win recording runs to its end. The hashes are
in ``golden_hashes.json`` beside this file; a change to the simulation that is meant
to change them is recorded with ``pytest tests/test_golden_levels.py --update-golden``
(and says so in its commit).
"""

from __future__ import annotations

import random
from pathlib import Path

import pytest

from game.core.paths import packaged_levels
from game.core.registry import entries

# retro3d's own levels (an installed plugin game, the marble example, keeps its own hashes)
LEVELS = [name for name, _ in packaged_levels() if entries()[name.split("/")[0]].builtin]
TICKS = 600  # steps of each run: 10 s of play
PRESS_CHANCE = 0.08  # per step, the chance that one action's key changes state
WIN = Path(__file__).resolve().parent.parent / "levels" / "space" / "level1.win.jsonl"


def random_presses(run, seed: int, ticks: int) -> None:
    """Step ``run`` with a seeded random walk over its game's action keys."""
    keys = [action.keys[0] for action in run.world.spec.controls.actions]
    rng = random.Random(seed)
    held: set[str] = set()
    for _ in range(ticks):
        if rng.random() < PRESS_CHANCE:
            key = rng.choice(keys)
            if key in held:
                held.discard(key)
                run.release(key)
            else:
                held.add(key)
                run.press(key)
        run.step(1)


@pytest.mark.parametrize("level", LEVELS)
def test_an_idle_run_keeps_its_golden_hash(retro3d, level):
    retro3d.check_golden(retro3d.run(level, TICKS))


@pytest.mark.parametrize("level", LEVELS)
def test_a_run_with_random_presses_keeps_its_golden_hash(retro3d, level):
    run = retro3d.load(level, seed=3)
    random_presses(run, 17, TICKS)
    retro3d.check_golden(run)


def test_the_space_win_recording_keeps_its_golden_hash(retro3d):
    run = retro3d.load("space/level1", inputs=str(WIN)).run_until_end(3000)
    assert run.outcome == "won"
    retro3d.check_golden(run)
