"""The public API of retro3d: everything a game outside this package may use.

A game is a package that registers a :class:`GameSpec` under the entry-point group
``retro3d.games`` and imports only from here; every other module of ``game`` is
internal and may change. ``docs/api.md`` lists these names with their signatures.

* Objects and the world: :class:`GameObject`, :class:`World`, :class:`Event`,
  :data:`HITTABLE`; the step, in order: ``control(dt)`` + ``interact(other)``, then
  ``animate(dt)``; ``draw(renderer)`` per frame.
* A game: :class:`GameSpec`; the shared ``camera`` kind :class:`LevelCamera` and
  :func:`take_view` for a setup that gives the view to the level's active camera.
* Level keys: :class:`ObjectParams` (base of a kind's ``Params``), :class:`Model`
  (base of a settings table), and the range-checked types ``Finite``, ``Positive``, ...
* Drawing: the :class:`Renderer` protocol, :class:`View`, :class:`Light`,
  :class:`RenderSettings` (with :class:`SkySphere`, :class:`Fog`) and the
  :class:`RecordingRenderer` for tests.
* Physics and paths: :func:`euler_step`, :func:`swept_sphere`, :func:`ray_sphere`,
  :func:`rand`; :class:`PathParams`, :class:`PathFollower`, :class:`PathTracker`, ...
* Running levels (tools, tests): :func:`load_level`, :func:`run`, :func:`state_hash`,
  :class:`InputState`, :class:`InputScript`, :func:`registered`, :func:`games`;
  :class:`Assets`, the one resolver of asset names (``world.assets``).
* Bots and headless runs at scale: a game's ``GameSpec.bots`` (``factory(seed) ->
  policy``, ``policy(world) -> InputState``) and its ``GameSpec.observation`` (an
  :class:`Observation`); :func:`make_bot`, :func:`bot_names` and :class:`BotDriver`
  run them (``python -m game sweep``, ``game.gym``).
"""

from __future__ import annotations

from game.common.camera import CameraParams, LevelCamera, take_view
from game.common.emitter import Emitter, EmitterSpec, Rand
from game.common.figure import Figure, FigureParams
from game.common.follow import PathTracker
from game.core.assets import Assets
from game.core.bezier import de_casteljau
from game.core.bots import BotDriver, bot_names, make_bot
from game.core.clock import DT, TICK_RATE
from game.core.draw import (
    Fog,
    Light,
    RecordingRenderer,
    Renderer,
    RenderSettings,
    SkySphere,
    View,
    default_view,
)
from game.core.errors import UserError
from game.core.gameobject import HITTABLE, GameObject
from game.core.inputs import InputScript, InputState
from game.core.level import Level, check_file, load_level, parse_level
from game.core.physics import euler_step, rand, ray_sphere, swept_sphere
from game.core.registry import games, registered
from game.core.schema import (
    AssetRef,
    Color,
    Coord,
    Count,
    Degrees,
    Direction,
    Finite,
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
    Unit,
    Vec3,
)
from game.core.spec import Action, Controls, GameSpec, Observation
from game.core.spline import PathFollower, PathKey, PathParams, Spline
from game.core.statehash import state_hash
from game.core.world import Event, World
from game.sim import run

__all__ = [
    # objects and the world
    "GameObject", "World", "Event", "HITTABLE", "DT", "TICK_RATE",
    # a game
    "GameSpec", "Action", "Controls", "LevelCamera", "CameraParams", "take_view", "UserError",
    # level keys
    "Model", "ObjectParams", "AssetRef", "Color", "Coord", "Count", "Degrees", "Direction",
    "Finite", "GridSize", "Name", "NonNegative", "Positive", "Seconds", "Signed", "Unit",
    "Vec3", "TextureRef", "MeshRef", "ModelRef", "SoundRef", "HeightmapRef",
    # drawing
    "Renderer", "RecordingRenderer", "View", "Light", "RenderSettings", "SkySphere", "Fog",
    "default_view",
    # physics and paths
    "euler_step", "swept_sphere", "ray_sphere", "rand",
    "PathParams", "PathKey", "Spline", "PathFollower", "PathTracker", "de_casteljau",
    # kinds any game may register as they are
    "Figure", "FigureParams", "Emitter", "EmitterSpec", "Rand",
    # running levels
    "Level", "load_level", "parse_level", "check_file", "run", "state_hash", "InputState",
    "InputScript", "games", "registered", "Assets",
    # bots and headless runs at scale
    "Observation", "BotDriver", "bot_names", "make_bot",
]
