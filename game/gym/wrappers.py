"""Wrappers for agents that want a smaller action space than the game's controls."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces


class DiscreteActions(gym.ActionWrapper):
    """``Discrete(n)`` actions, each a set of the game's actions held together.

    ``combos`` is a list of tuples of action names (the spec's ``Action.name``); the
    default is doing nothing, then each action alone. For the space shooter, say::

        DiscreteActions(env, [(), ("thrust",), ("thrust", "fire"), ("left", "fire"),
                              ("right", "fire")])

    Axes, if the environment has them, stay at 0.
    """

    def __init__(self, env: gym.Env, combos=None):
        super().__init__(env)
        names = list(env.unwrapped.action_names)
        combos = [()] + [(n,) for n in names] if combos is None else [tuple(c) for c in combos]
        if not combos:
            raise ValueError("combos: expected at least one set of actions")
        for combo in combos:
            for name in combo:
                if name not in names:
                    raise ValueError(f"combos: {name!r} is not an action of the game "
                                     f"({', '.join(names)})")
        self.combos = combos
        self._names = names
        self.action_space = spaces.Discrete(len(combos))

    def action(self, action):
        keys = np.zeros(len(self._names), np.int8)
        for name in self.combos[int(action)]:
            keys[self._names.index(name)] = 1
        inner = self.env.action_space
        if isinstance(inner, spaces.Dict):
            return {"keys": keys, "axes": np.zeros(inner["axes"].shape, np.float32)}
        return keys
