"""The shipped levels: each can be won, and each run is pinned by a golden state hash."""

from __future__ import annotations

import pytest

LEVELS = ("level1", "level2")


@pytest.mark.parametrize("name", LEVELS)
def test_the_level_can_be_won_and_the_win_is_golden(retro3d, name, tmp_path):
    run = retro3d.load(f"../marble_maze/levels/{name}.toml")
    gems = len(run.objects("gem"))
    run.play("pilot", 60 * 90)  # the game's own bot, declared by its spec
    assert run.outcome == "won", f"stuck at {run.find('player').position} after {run.tick}"
    assert run.event_counts["collected"] == gems and not run.objects("gem")
    marble = run.find("player")
    assert marble.lives == marble.p.lives  # won without a fall
    retro3d.check_golden(run)


@pytest.mark.level("../marble_maze/levels/level2.toml", ticks=360,
                   inputs="inputs/level2_bridge.jsonl")
def test_a_scripted_push_rolls_onto_the_bridge_and_takes_its_gem(level_run, retro3d):
    m = level_run.find("player")
    assert -4.0 < m.position.x < 2.0 and abs(m.position.y) < 0.75  # on the bridge
    assert [e.data["gem"] for e in level_run.events("collected")] == ["gem2"]
    assert "fell" not in level_run.event_counts
    retro3d.check_golden(level_run)


def test_idle_levels_stay_put(retro3d):
    for name in LEVELS:
        run = retro3d.run(f"../marble_maze/levels/{name}.toml", 120)
        m = run.find("player")
        assert m.position == m.start and m.velocity.x == m.velocity.y == 0.0
        assert run.outcome == "running" and run.event_counts == {}
