"""Gymnasium environments of every level of every installed game (the extra ``gym``).

Importing this package registers ``retro3d/<game>-<level>`` for each level a game
ships (its spec's ``levels`` folder): ``retro3d/space-level1``, ``retro3d/troll-level2``
and so on. Then::

    import gymnasium as gym
    import game.gym  # noqa: F401  (registers the environments)

    env = gym.make("retro3d/space-level1", obs="rgb", size=(80, 60), frame_skip=4)

or, without the import, ``gym.make("game.gym:retro3d/space-level1", ...)``. Any level
file, a level of your own too, is ``game.gym.RetroEnv("my_level.toml", ...)``. The
options and spaces are described in :mod:`game.gym.env`; the environments run in a
``gymnasium.vector.AsyncVectorEnv`` (one GL context per process).
"""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym

from game.gym.env import RetroEnv
from game.gym.wrappers import DiscreteActions

NAMESPACE = "retro3d"


def shipped_levels() -> list[tuple[str, Path]]:
    """(environment id, level file) of every level every working installed game ships."""
    from game.core.registry import games

    out = []
    for spec in games().values():
        if spec.levels is None:
            continue
        for path in sorted(Path(spec.levels).glob("*.toml")):
            out.append((f"{NAMESPACE}/{spec.name}-{path.stem}", path))
    return out


def register_levels() -> list[str]:
    """Register each shipped level (once); the ids."""
    ids = []
    for env_id, path in shipped_levels():
        if env_id not in gym.registry:
            gym.register(id=env_id, entry_point="game.gym.env:RetroEnv",
                         kwargs={"level": str(path)}, disable_env_checker=True)
        ids.append(env_id)
    return ids


ENV_IDS = register_levels()

__all__ = ["ENV_IDS", "NAMESPACE", "DiscreteActions", "RetroEnv", "register_levels",
           "shipped_levels"]
