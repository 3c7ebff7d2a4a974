"""RetroEnv: one retro3d level as a Gymnasium environment.

* Observations (``obs``): ``"rgb"``, the frame (``size`` w x h, uint8 ``(h, w, 3)``,
  offscreen EGL, no HUD unless ``hud=True``); ``"state"``, a ``Dict`` of float32
  ``Box`` fields the game describes in its spec (``GameSpec.observation``, or the
  default: the viewer's position and velocity and the tick); ``"both"``, the fields
  and the frame under ``"rgb"`` in one ``Dict``.
* Actions: the game's controls. ``MultiBinary(n)``, one entry per action of the spec
  (held while 1); with ``axes=True`` a ``Dict`` of ``keys`` (that MultiBinary) and
  ``axes``, a ``Box`` in [-1, 1] per axis the spec lists (or give the axis names).
  :class:`game.gym.wrappers.DiscreteActions` makes a ``Discrete`` space of them.
* One step is ``frame_skip`` simulation ticks with the action held (fewer if the level
  ends). Reward: the score's change (``spec.level_score``) plus ``win_bonus`` when
  the level is won and minus ``loss_penalty`` when it is lost. ``terminated`` once
  the level is won or lost; ``truncated`` once ``max_ticks`` ticks have run.
* ``reset(seed=S)`` builds the level with seed S (without a seed, one drawn from the
  environment's generator, itself seeded by the last seed given): the same seed and
  actions give the same observations. ``info`` has ``tick``, ``outcome`` and
  ``score``, and the world's ``state_hash`` after a reset and at the end of an
  episode (``state_hash()`` gives it at any time; it costs a hash of every object).
* ``sphere_error_px`` (pixels, default :data:`SPHERE_ERROR_PX`): in ``rgb`` frames
  round shapes (spheres, cylinders, the sky sphere) a few pixels across are drawn
  with fewer slices and stacks, their picture within that many pixels of the one
  asked for (``GLRenderer.sphere_error_px``, :mod:`game.render.detail`). At 80x60
  that is 28% of a space level's frame and 6% of a troll level's. The picture
  differs from ``render``'s at the rims of small spheres and in the shading inside
  them (space level 1: 87 of 4,800 pixels, 14 by more than 8 of 255) and where the
  sky's texture slides by a fraction of a pixel (troll level 1: 1,480 pixels, 52 by
  more than 8, at cloud edges).
  None draws every shape as authored.

The simulation never imports OpenGL: ``obs="state"`` runs without a GL context.
"""

from __future__ import annotations

import math
from itertools import compress

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from game.core.inputs import InputState

OBS_MODES = ("rgb", "state", "both")
DEFAULT_SIZE = (80, 60)  # pixels, w x h
DEFAULT_MAX_TICKS = 3 * 60 * 60  # ticks: three minutes of game time
MAX_SEED = 2**31 - 1  # seeds drawn when reset() is given none
SPHERE_ERROR_PX = 0.25  # px: how far a coarser small sphere's outline may stray


def _box(size: int, low: float, high: float) -> spaces.Box:
    return spaces.Box(np.float32(low), np.float32(high), (size,), np.float32)


class RetroEnv(gym.Env):
    """A level (a file or a shipped name such as ``space/level1``) as an environment."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 60}

    def __init__(self, level: str, obs: str = "rgb", size=DEFAULT_SIZE, frame_skip: int = 1,
                 max_ticks: int = DEFAULT_MAX_TICKS, win_bonus: float = 100.0,
                 loss_penalty: float = 100.0, axes=False, hud: bool = False,
                 render_mode: str | None = None,
                 sphere_error_px: float | None = SPHERE_ERROR_PX):
        from game.core.level import load_level
        from game.core.paths import level_path

        if obs not in OBS_MODES:
            raise ValueError(f"obs: expected one of {', '.join(OBS_MODES)}, got {obs!r}")
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode: expected None or 'rgb_array', got {render_mode!r}")
        w, h = (int(v) for v in size)
        if not (1 <= w <= 4096 and 1 <= h <= 4096):
            raise ValueError(f"size: expected (w, h) of 1 to 4096 pixels, got {size!r}")
        if int(frame_skip) < 1 or int(max_ticks) < 1:
            raise ValueError("frame_skip and max_ticks: expected 1 or more")
        if sphere_error_px is not None and not 0.0 < float(sphere_error_px) <= 100.0:
            raise ValueError(f"sphere_error_px: expected None or pixels in (0, 100], "
                             f"got {sphere_error_px!r}")
        self.sphere_error_px = None if sphere_error_px is None else float(sphere_error_px)
        self.level = load_level(level_path(level))
        self.spec_game = self.level.spec  # the GameSpec (``spec`` is Gymnasium's EnvSpec)
        self.obs_mode, self.size, self.hud = obs, (w, h), bool(hud)
        self.frame_skip, self.max_ticks = int(frame_skip), int(max_ticks)
        self.win_bonus, self.loss_penalty = float(win_bonus), float(loss_penalty)
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_fps": 60 / self.frame_skip}
        controls = self.spec_game.controls
        self.action_names = [a.name for a in controls.actions]
        self._keys = [a.keys[0] for a in controls.actions]
        if axes is True:
            axes = tuple(controls.axes)
        self.axis_names = list(axes or ())
        unknown = [a for a in self.axis_names if a not in controls.axes]
        if unknown:
            raise ValueError(f"axes: {unknown[0]!r} is not an axis of the game "
                             f"({', '.join(controls.axes) or 'none'})")
        if not self._keys and not self.axis_names:
            raise ValueError(f"{self.spec_game.name}: the game's controls have no actions; "
                             "give axes=True to act through its axes")
        keys = spaces.MultiBinary(max(1, len(self._keys)))
        if self.axis_names:
            box = spaces.Box(-1.0, 1.0, (len(self.axis_names),), np.float32)
            self.action_space = spaces.Dict({"keys": keys, "axes": box})
        else:
            self.action_space = keys
        self._observation = self.spec_game.state_observation()
        fields = {name: _box(*entry) for name, entry in self._observation.fields.items()}
        # (name, size) and (name, its slice of the flat array), in the fields' order
        self._sizes = [(name, size) for name, (size, _, _) in self._observation.fields.items()]
        ends = np.cumsum([size for _, size in self._sizes]).tolist()
        self._slices = [(name, slice(end - size, end))
                        for (name, size), end in zip(self._sizes, ends, strict=True)]
        picture = spaces.Box(0, 255, (h, w, 3), np.uint8)
        self.observation_space = (picture if obs == "rgb" else spaces.Dict(fields)
                                  if obs == "state" else spaces.Dict({"rgb": picture, **fields}))
        self.world = None
        self._driver = None
        self._input = InputState()
        self._score = 0

    # -- the episode -------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        from game.core.bots import BotDriver

        super().reset(seed=seed)
        world_seed = int(seed) if seed is not None else int(self.np_random.integers(MAX_SEED))
        self.world = self.level.build(world_seed)
        self._input = InputState()
        self._driver = BotDriver(self.world, lambda world: self._input, name="action")
        self._score = self.spec_game.level_score(self.world)
        if self.obs_mode != "state":
            from game.gym.frames import host

            host(self.size, self).forget()  # a new world: the last one's GL names go
        return self._observe(), {**self._info(), "state_hash": self.state_hash()}

    def step(self, action):
        if self.world is None:
            raise RuntimeError("step() before reset()")
        self._input = self._to_input(action)
        world = self.world
        for _ in range(self.frame_skip):
            self._driver.step()
            if world.outcome != "running" or world.tick >= self.max_ticks:
                break
        score = self.spec_game.level_score(world)
        reward = float(score - self._score)
        self._score = score
        terminated = world.outcome != "running"
        if world.outcome == "won":
            reward += self.win_bonus
        elif world.outcome == "lost":
            reward -= self.loss_penalty
        truncated = not terminated and world.tick >= self.max_ticks
        info = self._info()
        if terminated or truncated:
            info["state_hash"] = self.state_hash()
        return self._observe(), reward, terminated, truncated, info

    def render(self):
        if self.render_mode != "rgb_array" or self.world is None:
            return None
        return self._frame()

    def close(self):
        """Let go of the process's GL context (the last environment to close frees it)."""
        if self.obs_mode != "state" or self.render_mode is not None:
            from game.gym.frames import release

            release(self)
        super().close()

    def state_hash(self) -> str:
        """The state hash of the world now (what ``simulate`` prints)."""
        from game.core.statehash import state_hash

        return state_hash(self.world)

    # -- conversions -------------------------------------------------------------------
    def _to_input(self, action) -> InputState:
        if self.axis_names:
            keys, values = action["keys"], action["axes"]
        else:
            keys, values = action, ()
        if type(keys) is not np.ndarray or keys.ndim != 1:  # a sample is already flat
            keys = np.asarray(keys).reshape(-1)
        held = frozenset(compress(self._keys, keys.tolist()))  # the keys whose entry is set
        axes = {}
        if self.axis_names:
            for name, v in zip(self.axis_names,
                               np.asarray(values, np.float64).reshape(-1).tolist(), strict=True):
                axes[name] = max(-1.0, min(1.0, v)) if math.isfinite(v) else 0.0
        return InputState(held=held, axes=axes)

    def _frame(self) -> np.ndarray:
        from game.gym.frames import host

        return host(self.size, self).frame(self.world, self.size, self.hud,
                                           self.sphere_error_px)

    def _fields(self) -> dict:
        values = self._observation.read(self.world)
        fast = self._flat_fields(values)
        if fast is not None:
            return fast
        out = {}
        for name, (size, _, _) in self._observation.fields.items():
            arr = np.asarray(values[name], np.float32).reshape(-1)
            if arr.shape != (size,):
                raise ValueError(f"{self.spec_game.name} observation field {name!r}: "
                                 f"expected {size} floats, got {arr.size}")
            out[name] = arr
        return out

    def _flat_fields(self, values: dict) -> dict | None:
        """The fields as views of one float32 array when every value is a float or a
        tuple of its size (the usual case: one conversion instead of one a field), else
        None. The same float32 numbers as converting each on its own."""
        flat = []
        for name, size in self._sizes:
            v = values[name]
            if type(v) is tuple and len(v) == size:
                flat += v
            elif type(v) is float and size == 1:
                flat.append(v)
            else:
                return None
        try:
            whole = np.array(flat, np.float32)
        except (TypeError, ValueError):  # a tuple holding something else: field by field
            return None
        if whole.shape != (len(flat),):
            return None
        return {name: whole[at] for name, at in self._slices}

    def _observe(self):
        if self.obs_mode == "rgb":
            return self._frame()
        if self.obs_mode == "state":
            return self._fields()
        return {"rgb": self._frame(), **self._fields()}

    def _info(self) -> dict:
        w = self.world
        return {"tick": w.tick, "outcome": w.outcome, "score": self._score}
