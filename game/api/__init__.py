"""The public API of retro3d: everything a game outside this package may use.

A game is a package that registers a :class:`GameSpec` under the entry-point group
``retro3d.games`` and imports only from here (and, in its tests and tools, from
:mod:`game.api.tools`); every other module of ``game`` is internal and may change. The
built-in games (``game.space``, ``game.troll``) are written against it alone, as a
third party must write them (a test checks their imports). ``docs/api.md`` lists these
names with their signatures, and the attributes of objects and the world with units.

* Objects and the world: :class:`GameObject`, :class:`World` (``world.damage``, the one
  damage path), :class:`Event`, :data:`HITTABLE`, :class:`InputState` (``world.input``),
  :class:`Assets` (``world.assets``); the step, in order: ``control(dt)`` +
  ``interact(other)``, then ``animate(dt)``; ``draw(renderer)`` per frame.
* A game: :class:`GameSpec`, :class:`Controls`, :class:`Action`, :class:`Observation`
  (what a headless agent sees of the world; ``GameSpec.bots`` are ``factory(seed) ->
  policy`` with ``policy(world) -> InputState``); the stock ``camera``
  kind :class:`LevelCamera` with :func:`take_view` and :func:`check_cameras`.
* Level keys: :class:`ObjectParams` (base of a kind's ``Params``), :class:`Model`
  (base of a settings table), and the range-checked types ``Finite``, ``Positive``, ...
* Drawing: the :class:`Renderer` protocol, :class:`View`, :class:`Light`,
  :class:`RenderSettings` (with :class:`SkySphere`, :class:`Fog`); :func:`hurt_flash`.
* Physics, paths and the ground: :func:`euler_step`, :func:`swept_sphere`,
  :func:`ray_sphere`, :func:`uniform_about`; :class:`PathParams`, :class:`TimedPath`
  (placed on a path), :class:`PathSteering` (steering toward one); :func:`ground_height`,
  :func:`read_heightmap` (a grayscale PNG's samples).
* MD2 models: :func:`load_model`, :class:`Md2Model`, :class:`Move`, :class:`Animator`.
* Stock kinds any game may register: :class:`Figure`, :class:`Emitter` (with
  :class:`EmitterSpec`, :class:`UniformRange`, :class:`UniformColor`).

Renamed names keep working for one release with a DeprecationWarning (``Unit``,
``rand``, ``Rand``, ``PathFollower``, ``PathTracker``; ``run``, ``registered`` and the other
tools moved to :mod:`game.api.tools`); CHANGELOG.md lists each change.
"""

from __future__ import annotations

import importlib
import warnings
from pathlib import Path

from game.common.camera import CameraParams, LevelCamera, check_cameras, take_view
from game.common.emitter import Emitter, EmitterSpec, UniformColor, UniformRange
from game.common.figure import Figure, FigureParams
from game.common.follow import PathSteering
from game.common.ground import ground_height, ground_of
from game.common.hud import hurt_flash
from game.core.assets import Assets
from game.core.bezier import de_casteljau
from game.core.clock import DT, TICK_RATE
from game.core.draw import (
    PARTICLE_BYTES,
    Fog,
    Light,
    Renderer,
    RenderSettings,
    SkySphere,
    View,
    default_view,
)
from game.core.errors import UserError, warn
from game.core.gameobject import HITTABLE, GameObject
from game.core.heightmap import SAMPLE_BYTES as HEIGHT_SAMPLE_BYTES
from game.core.heightmap import read_gray_png as read_heightmap
from game.core.inputs import InputState
from game.core.physics import euler_step, ray_sphere, swept_sphere, uniform_about
from game.core.schema import (
    AssetRef,
    Color,
    Coord,
    Count,
    Degrees,
    Direction,
    Finite,
    Fraction,
    GridSize,
    HeightmapRef,
    MeshRef,
    Model,
    ModelRef,
    Name,
    NonNegative,
    ObjectParams,
    Positive,
    Seconds,
    Signed,
    SoundRef,
    TextureRef,
    Vec3,
)
from game.core.spec import Action, Controls, GameSpec, Observation
from game.core.spline import PathKey, PathParams, Spline, TimedPath
from game.core.world import Event, World
from game.md2 import Animator, Md2Model, Move, load_model
from game.md2.clips import find_clip


def builtin_levels(game: str) -> Path:
    """The folder of the levels retro3d ships for its own game ``game`` (``GameSpec.levels``).

    ``levels/<game>`` in a checkout, inside the package in a wheel. An installed game
    keeps its levels in its own package instead: ``levels=Path(__file__).parent / "levels"``.
    """
    from game.core.paths import LEVELS_DIR

    return LEVELS_DIR / game


__all__ = [
    # objects and the world
    "GameObject", "World", "Event", "HITTABLE", "DT", "TICK_RATE", "InputState", "Assets",
    # a game
    "GameSpec", "Action", "Controls", "Observation", "LevelCamera", "CameraParams", "take_view",
    "check_cameras", "builtin_levels", "UserError", "warn",
    # level keys
    "Model", "ObjectParams", "AssetRef", "Color", "Coord", "Count", "Degrees", "Direction",
    "Finite", "Fraction", "GridSize", "Name", "NonNegative", "Positive", "Seconds", "Signed",
    "Vec3", "TextureRef", "MeshRef", "ModelRef", "SoundRef", "HeightmapRef",
    # drawing
    "Renderer", "View", "Light", "RenderSettings", "SkySphere", "Fog", "default_view",
    "hurt_flash", "PARTICLE_BYTES",
    # physics, paths and the ground
    "euler_step", "swept_sphere", "ray_sphere", "uniform_about",
    "PathParams", "PathKey", "Spline", "TimedPath", "PathSteering", "de_casteljau",
    "ground_height", "ground_of", "read_heightmap", "HEIGHT_SAMPLE_BYTES",
    # MD2 models
    "load_model", "Md2Model", "Move", "Animator", "find_clip",
    # kinds any game may register as they are
    "Figure", "FigureParams", "Emitter", "EmitterSpec", "UniformRange", "UniformColor",
]

# Old names: each still works for one release and warns (CHANGELOG.md says what changed).
DEPRECATED = {  # old name -> (module that has it now, its name there)
    "Unit": ("game.api", "Fraction"),
    "rand": ("game.api", "uniform_about"),
    "Rand": ("game.api", "UniformRange"),
    "PathFollower": ("game.api", "TimedPath"),
    "PathTracker": ("game.api", "PathSteering"),
    "run": ("game.api.tools", "run_ticks"),
    "registered": ("game.api.tools", "register_games"),
    **{name: ("game.api.tools", name) for name in (
        "Level", "load_level", "parse_level", "check_file", "state_hash", "InputScript",
        "games", "RecordingRenderer")},
}


def __getattr__(name: str):
    """An old name: warn, then give what it names now."""
    if name in DEPRECATED:
        module, new = DEPRECATED[name]
        warnings.warn(f"game.api.{name} is deprecated; use {module}.{new}",
                      DeprecationWarning, stacklevel=2)
        return getattr(importlib.import_module(module), new)
    raise AttributeError(f"module 'game.api' has no attribute {name!r}")
