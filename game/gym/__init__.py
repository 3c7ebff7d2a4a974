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

import re
from pathlib import Path

import gymnasium as gym

from game.gym.env import RetroEnv
from game.gym.wrappers import DiscreteActions

NAMESPACE = "retro3d"


def env_id(game: str, stem: str) -> str:
    """The environment id of a game's level file ``stem``: ``retro3d/<game>-<stem>``.

    Gymnasium's ids allow letters, digits, ``_ : . -`` and read a final ``-vN`` as a
    version, so other characters become ``_`` and a name that would end in a version
    (a level ``v2``: ``retro3d/space-v2``) gets an explicit ``-v0``
    (``retro3d/space-v2-v0``); every file a game ships then is an environment.
    """
    name = re.sub(r"[^\w:.-]", "_", f"{game}-{stem}", flags=re.ASCII)
    if re.search(r"-v\d+$", name):
        name += "-v0"
    return f"{NAMESPACE}/{name}"


def shipped_levels() -> list[tuple[str, Path]]:
    """(environment id, level file) of every level every working installed game ships.

    Two files whose ids come out the same (``a b.toml`` and ``a_b.toml``): the first
    by name keeps it and the other is left out, with a warning.
    """
    from game.core.errors import warn
    from game.core.registry import games

    out, taken = [], {}
    for spec in games().values():
        if spec.levels is None:
            continue
        for path in sorted(Path(spec.levels).glob("*.toml")):
            env = env_id(spec.name, path.stem)
            if env in taken:
                warn(f"{path}: no Gymnasium environment (its id {env} is {taken[env].name}'s)")
                continue
            taken[env] = path
            out.append((env, path))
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

__all__ = ["ENV_IDS", "NAMESPACE", "DiscreteActions", "RetroEnv", "env_id", "register_levels",
           "shipped_levels"]
