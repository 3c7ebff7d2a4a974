"""Bots: policies that play a level through the same inputs a player has.

A bot is declared by a game's spec (``GameSpec.bots``: name -> factory) or given by
the engine to every game (``idle``, ``random``). The protocol:

* ``factory(seed) -> policy``: a fresh policy for one run; ``seed`` (an int >= 0)
  is the only source of randomness it may use (draw from ``random.Random(...)``
  seeded from it, never from the global ``random`` or numpy state, never from the
  wall clock), so a sweep gives the same result on any number of workers;
* ``policy(world) -> InputState``: called once before every step with the world as
  it is; it returns the keys to hold (``held``) and the axis values (``axes``) for
  that step. ``pressed``/``released`` are derived from the change in held keys, as
  a keyboard would give them; an axis left out is 0. A policy may keep state
  between calls (a plan, a target) but must depend only on its seed and the worlds
  it was shown.

A bot acts only through the spec's controls: the held keys must be the key names the
simulation reads (``keys[0]`` of each :class:`~game.core.spec.Action`) and the axes
among ``Controls.axes``, each in [-1, 1]. :class:`BotDriver` checks that every step,
turns the answers into the per-tick snapshots the world reads and, with an
:class:`~game.core.inputs.InputRecorder`, writes them as an input file that
``simulate --inputs`` and ``play --replay`` replay bit for bit.
"""

from __future__ import annotations

import math
import random
from collections.abc import Callable

from game.core.errors import UserError
from game.core.inputs import AXIS_DECIMALS, InputRecorder, InputState, InputTracker
from game.core.levelmsg import suggest

HOLD_TICKS = (5, 30)  # ticks; the random bot holds each draw for a span in this range


def idle(seed: int) -> Callable:
    """The engine's ``idle`` bot: presses nothing, ever."""
    nothing = InputState()

    def policy(world) -> InputState:
        return nothing

    return policy


def random_bot(seed: int) -> Callable:
    """The engine's ``random`` bot: random keys and axes of the game's controls.

    Each draw holds every action's key with probability 1/2 and sets every axis
    uniformly in [-1, 1], and lasts a random 5 to 30 ticks (a player does not change
    every key every sixtieth of a second). The draws come from its seed alone.
    """
    rng = random.Random(f"retro3d random bot {int(seed)}")  # not world.rng's stream
    state = {"left": 0, "input": InputState()}

    def policy(world) -> InputState:
        if state["left"] <= 0:
            controls = world.spec.controls if world.spec is not None else None
            actions = controls.actions if controls is not None else ()
            axes = controls.axes if controls is not None else ()
            held = frozenset(a.keys[0] for a in actions if rng.random() < 0.5)
            values = {name: round(rng.uniform(-1.0, 1.0), AXIS_DECIMALS) for name in axes}
            state["input"] = InputState(held=held, axes=values)
            state["left"] = rng.randint(*HOLD_TICKS)
        state["left"] -= 1
        return state["input"]

    return policy


ENGINE_BOTS: dict[str, Callable] = {"idle": idle, "random": random_bot}


def bot_names(spec) -> list[str]:
    """The bots a game has: the engine's, then its own in the spec's order."""
    return [*ENGINE_BOTS, *(spec.bots if spec is not None else {})]


def bot_factory(spec, name: str) -> Callable:
    """The factory of bot ``name`` of ``spec``'s game; UserError naming the choices."""
    bots = {**ENGINE_BOTS, **(spec.bots if spec is not None else {})}
    if name not in bots:
        game = spec.name if spec is not None else "this game"
        raise UserError(f"--bot: {name!r} is not a bot of {game} (its bots: "
                        f"{', '.join(bots)}){suggest(name, bots)}")
    return bots[name]


def make_bot(spec, name: str, seed: int) -> Callable:
    """A fresh policy of bot ``name`` for a run with ``seed``."""
    policy = bot_factory(spec, name)(int(seed))
    if not callable(policy):
        raise TypeError(f"bot {name!r}: its factory returned {type(policy).__name__}, "
                        "expected a policy (a callable world -> InputState)")
    return policy


class BotDriver:
    """Steps a world with a policy's inputs, checked against the game's controls."""

    def __init__(self, world, policy: Callable, recorder: InputRecorder | None = None,
                 name: str = "bot", tracker: InputTracker | None = None):
        """``tracker`` carries on from the key state of an earlier run (a LevelRun's)."""
        self.world = world
        self.policy = policy
        self.recorder = recorder
        self.name = name
        controls = world.spec.controls if world.spec is not None else None
        self.keys = frozenset(a.keys[0] for a in controls.actions) if controls else frozenset()
        self.axes = frozenset(controls.axes) if controls else frozenset()
        self.tracker = tracker if tracker is not None else InputTracker()

    def snapshot(self) -> InputState:
        """Ask the policy, check its answer, and turn it into this tick's snapshot."""
        answer = self.policy(self.world)
        if not isinstance(answer, InputState):
            raise TypeError(f"bot {self.name!r}: expected an InputState, got "
                            f"{type(answer).__name__}")
        held = frozenset(answer.held)
        if not held <= self.keys:
            stray = sorted(held - self.keys)
            raise ValueError(f"bot {self.name!r} held {stray[0]!r}, not a key of the game's "
                             f"controls (they are: {', '.join(sorted(self.keys)) or 'none'})")
        axes = {}
        for axis, value in answer.axes.items():
            if axis not in self.axes:
                raise ValueError(f"bot {self.name!r} set axis {axis!r}, not an axis of the "
                                 f"game's controls ({', '.join(sorted(self.axes)) or 'none'})")
            value = float(value)
            if not (math.isfinite(value) and -1.0 <= value <= 1.0):
                raise ValueError(f"bot {self.name!r} set axis {axis!r} to {value}, expected "
                                 "a value in [-1, 1]")
            axes[axis] = round(value, AXIS_DECIMALS)  # as recordings keep them
        before = self.tracker.held
        down, up = sorted(held - before), sorted(before - held)
        # an axis left out is 0; only the changes are applied (and recorded)
        changed = {}
        if axes or self.tracker.axes:
            now = {a: axes.get(a, 0.0) for a in set(axes) | set(self.tracker.axes)}
            changed = {a: v for a, v in sorted(now.items())
                       if self.tracker.axes.get(a, 0.0) != v}
        if self.recorder is not None:
            self.recorder.record(self.world.tick, down, up, changed)
        self.tracker.apply(down, up, changed)
        return self.tracker.snapshot()

    def step(self) -> None:
        """One step of the world with the policy's inputs."""
        self.world.step(self.snapshot())

    def run(self, ticks: int, stop_at_end: bool = True):
        """Step up to ``ticks`` times (stopping once the level is won or lost); the world."""
        for _ in range(ticks):
            if stop_at_end and self.world.outcome != "running":
                break
            self.step()
        return self.world

