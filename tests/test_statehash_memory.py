"""The state hash streams: a world of many particles is hashed in bounded memory."""

import hashlib
import json
import tracemalloc

from game.core.statehash import state_hash, world_state
from game.core.world import World
from game.space.explosion import Explosion


def reference_hash(world) -> str:
    """The definition: SHA-256 of the whole canonical state as one compact JSON text."""
    data = json.dumps(world_state(world), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(data.encode("utf-8")).hexdigest()


def test_the_streamed_hash_is_the_hash_of_the_json_and_needs_little_memory():
    world = World(seed=3, game="space")
    for i in range(4):  # 20,000 particles, 17 floats each
        world.join(Explosion((i, 0.0, 0.0), world.np_rng, count=5000))
    for _ in range(3):
        world.step()
    assert state_hash(world) == reference_hash(world)
    tracemalloc.start()
    try:
        state_hash(world)
        _, streamed = tracemalloc.get_traced_memory()
        tracemalloc.reset_peak()
        reference_hash(world)
        _, whole = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    # 200 explosions of 5,000 once took 500 MB more to hash than to simulate; streamed,
    # the hash holds one object's canonical form at a time
    assert streamed < whole / 2
