"""Every shipped level loads, simulates deterministically and draws through the interface."""

from pathlib import Path

import pytest

from game.core.draw import RecordingRenderer
from game.core.level import load_level
from game.core.statehash import state_hash
from game.sim import run

ROOT = Path(__file__).resolve().parents[1]
LEVELS = sorted((ROOT / "levels").rglob("*.toml"))


def test_there_are_shipped_levels():
    assert any(p.parent.name == "space" for p in LEVELS)


@pytest.mark.parametrize("path", LEVELS, ids=[str(p.relative_to(ROOT)) for p in LEVELS])
def test_shipped_level_is_deterministic_and_drawable(path):
    level = load_level(path)
    hashes = []
    for _ in range(2):
        world = level.build()
        run(world, 240)
        hashes.append(state_hash(world))
    assert hashes[0] == hashes[1]
    assert world.objects, "a shipped level places objects"
    rec = RecordingRenderer(alpha=0.5)
    world.draw(rec)
    names = rec.names()
    assert names.count("push") == names.count("pop")
    assert "begin_transparent" in names
    drawn = [n for n in names if n not in ("push", "pop", "begin_transparent", "end_transparent")]
    assert drawn, "something in the level is visible"
