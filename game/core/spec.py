"""GameSpec: what a game contributes, and the checks it must pass to be registered.

A game is a package that registers its spec under the entry-point group
``retro3d.games`` (see :mod:`game.core.registry`); the two built-in games register
exactly so. The spec names the game's object kinds (level key -> class), its
``[settings]`` model, a setup hook and, optionally, a HUD, sounds, its own assets
folder and level checks.

:func:`spec_problems` is what registration checks: every kind is a GameObject with a
Params model whose ``kind`` is its key, every kind named in ``interacts_with`` is a
kind of the same game (or :data:`~game.core.gameobject.HITTABLE`), and so on. A
typo in ``interacts_with`` used to fail silently; now the game does not register.
"""

from __future__ import annotations

import inspect
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from pydantic import BaseModel

from game.core.errors import UserError
from game.core.gameobject import HITTABLE, GameObject, shadowed_attributes
from game.core.levelmsg import suggest
from game.core.schema import ObjectParams

NAME = re.compile(r"^[a-z][a-z0-9_]{0,31}$")  # game and kind names: level files spell them


RESERVED_NAMES = {"menu": "the player's settings keep the menus' keys under it"}
MOUSE_MODES = ("none", "look", "steer")  # how the mouse turns a game (Controls.mouse)


@dataclass(frozen=True)
class Action:
    """One thing the player does: the name the kinds read, its label, its default keys.

    ``keys[0]`` is the key name the simulation sees whatever the player bound (a
    recording replays the same on any machine); the rest are further default
    bindings. Key names are pygame's (``"up"``, ``"space"``), ``"pad N"`` for a
    gamepad button and ``"mouse N"`` for a mouse button.
    """

    name: str  # "thrust": the settings file's [keys.<game>] key
    label: str  # "Thrust": what the controls menu shows
    keys: tuple[str, ...]  # default bindings; keys[0] is what the simulation reads


@dataclass(frozen=True)
class Controls:
    """The player's inputs: actions, the axes the kinds read, and how the mouse turns.

    ``axes`` are named floats in [-1, 1] in ``world.input`` (``"move_x"``,
    ``"look_y"``: a gamepad's sticks; ``"mouse_x"``, ``"mouse_y"``: one step's mouse
    motion). ``mouse`` is ``"look"`` (the mouse always turns while playing),
    ``"steer"`` (it turns when the player's option says so) or ``"none"``;
    ``mouse_turn`` is the turn, in radians in one step, that a mouse axis of 1.0 means.
    """

    actions: tuple[Action, ...] = ()
    axes: tuple[str, ...] = ()  # the axis names the kinds read
    mouse: str = "none"  # one of MOUSE_MODES
    mouse_turn: float = 0.25  # rad of turn in one step that a mouse axis of 1.0 means

    def default_keys(self) -> dict[str, list[str]]:
        """Action name -> its default bindings (a fresh, mutable copy)."""
        return {a.name: list(a.keys) for a in self.actions}

    def action(self, name: str) -> Action | None:
        """The action called ``name``, or None."""
        return next((a for a in self.actions if a.name == name), None)


@dataclass(frozen=True)
class Observation:
    """What a game's ``state`` observation holds: named vectors of floats off the world.

    ``fields`` maps each name to ``(size, low, high)``: how many floats it has and the
    bounds every one of them stays within (``-inf``/``inf`` for none; a Gymnasium
    ``Box`` is made of each). ``read(world)`` returns ``{name: float or sequence of
    size floats}`` for every field, from the world alone (it must not change it).
    """

    fields: dict[str, tuple[int, float, float]]  # name -> (size, low, high)
    read: Callable  # read(world) -> {name: float | sequence of floats}


def _viewer_state(world) -> dict:
    """The default observation: what the view follows (or zeros), and the tick."""
    v = world.viewer
    pos = tuple(getattr(v, "position", (0.0, 0.0, 0.0)))[:3]
    vel = tuple(getattr(v, "velocity", (0.0, 0.0, 0.0)))[:3]
    return {"position": pos, "velocity": vel, "tick": float(world.tick)}


INF = float("inf")
DEFAULT_OBSERVATION = Observation(
    fields={"position": (3, -INF, INF), "velocity": (3, -INF, INF), "tick": (1, 0.0, INF)},
    read=_viewer_state,
)
MAX_OBSERVATION = 4096  # floats in one observation field
RESERVED_FIELDS = ("rgb",)  # obs="both" puts the picture beside the fields under this name


@dataclass(frozen=True)
class GameSpec:
    """What a game contributes.

    * ``name``: what level files put in ``[level] game = ...``; also the entry-point name.
    * ``kinds``: level key -> GameObject subclass (one kind per file, named after its key).
    * ``settings``: the pydantic model of the level's ``[settings]`` table.
    * ``setup(world, settings, by_name)``: runs after every object joined; installs
      ``world.rules`` (``callable(world) -> "running" | "won" | "lost"``), gives the view
      to an object (``world.viewer``) and fills ``world.settings`` (a
      :class:`~game.core.draw.RenderSettings`). ``by_name`` maps object names to objects.
    * ``hud(world, renderer)``: draws the game's overlay with ``hud_text``/``hud_marker``.
    * ``sounds``: event kind -> sound name, played by ``play`` when such an event is emitted.
    * ``assets``: the game's own assets folder (``textures/``, ``meshes/``, ``models/``,
      ``sounds/``), searched after the level's folder and before the shared ``assets/``.
    * ``check(objects, report)``: rules between objects, checked at validation (so
      ``validate``, the editor and F5 agree) before anything is built: ``objects`` is the
      list of validated Params in file order; call ``report(loc, message)`` per problem,
      ``loc`` a tuple such as ``("objects", 3, "parent")`` or ``("objects",)`` (the line
      is found from it). Build (``from_params``, ``setup``) should then not fail.
    * ``description``: one line for ``python -m game games``.

    What the player side reads (each has a default that works):

    * ``title``: the display title ("Space shooter"); "" means the name, capitalised.
    * ``levels``: the folder of the game's shipped levels, inside its package (a wheel
      carries it); each ``*.toml`` in it is the level ``<name>/<file stem>``.
    * ``score(world) -> int``: the level's score so far (best scores, the result
      screen); None scores every level 0.
    * ``controls``: the player's :class:`Controls`: actions with their menu labels and
      default keys, the gamepad and mouse axes the kinds read, how the mouse turns.
    * ``music``: the sound name of the game's music; None looks for ``music_<name>``.
    * ``palette``: the kinds the level editor offers to add, in order; None: every kind.
    * ``limits``: the bounds the game's own kinds keep on what they read, as ``(what,
      value, unit)`` rows (``("terrain side", MAX_SIZE, "m")``); ``docs/levels.md``
      lists them with the engine's.

    What headless runs at scale read (``game.core.bots``, ``python -m game sweep``,
    ``game.gym``):

    * ``bots``: bot name -> factory, the game's own bots (a ``pilot`` that plays its
      levels well, say). ``factory(seed) -> policy`` and ``policy(world) ->
      InputState`` (the keys to hold and the axes, only the controls' ``keys[0]`` and
      ``axes``), deterministic in the seed and the worlds shown; see
      :mod:`game.core.bots`. Every game also has the engine's ``idle`` and ``random``
      without declaring them (a game may not reuse those two names).
    * ``observation``: the ``state`` observation of a Gymnasium environment, an
      :class:`Observation` (named float vectors read off the world); None: the
      default, :data:`DEFAULT_OBSERVATION` (the viewer's position and velocity, the
      tick), which works for any game.
    """

    name: str  # [level] game = "name"; the entry point's name
    kinds: dict[str, type]  # level key -> GameObject subclass
    settings: type  # pydantic model of [settings]
    setup: Callable  # setup(world, settings, by_name) after every object joined
    hud: Callable | None = None  # hud(world, renderer): the overlay
    sounds: dict[str, str] = field(default_factory=dict)  # event kind -> sound name
    assets: Path | None = None  # the game's own assets folder
    check: Callable | None = None  # check(objects, report): rules between objects
    description: str = ""  # one line for python -m game games
    title: str = ""  # display title; "" -> the name, capitalised
    levels: Path | None = None  # folder of shipped levels (inside the game's package)
    score: Callable | None = None  # score(world) -> int; None: always 0
    controls: Controls = field(default_factory=Controls)  # the player's inputs
    music: str | None = None  # sound name of the music; None: "music_<name>" if it exists
    palette: tuple[str, ...] | None = None  # kinds the editor offers; None: every kind
    limits: tuple[tuple[str, int | float, str], ...] = ()  # (what, value, unit) for the docs
    bots: dict[str, Callable] = field(default_factory=dict)  # name -> factory(seed) -> policy
    observation: Observation | None = None  # the gym `state` observation; None: the default

    def display_title(self) -> str:
        """What menus call the game."""
        return self.title or self.name.replace("_", " ").capitalize()

    def level_score(self, world) -> int:
        """The score of ``world`` by the game's ``score`` hook (0 without one); a hook
        that raises is one PluginError line naming the game."""
        if self.score is None:
            return 0
        try:
            return int(self.score(world))
        except UserError:
            raise
        except Exception as exc:
            from game.core.faults import spec_failure

            raise spec_failure(world, "score", exc, self.score) from exc

    def music_track(self) -> str:
        """The sound name of the music to loop: ``music``, else ``music_<name>``."""
        return self.music or f"music_{self.name}"

    def state_observation(self) -> Observation:
        """The game's ``state`` observation, or the default one."""
        return self.observation if self.observation is not None else DEFAULT_OBSERVATION


def spec_problems(spec) -> list[str]:
    """Why ``spec`` cannot be registered (an empty list: it can)."""
    if not isinstance(spec, GameSpec):
        return [f"expected a game.api.GameSpec, got {type(spec).__name__}"]
    out = []
    if not isinstance(spec.name, str) or not NAME.match(spec.name):
        out.append(f"name {spec.name!r}: expected lower-case letters, digits and _ "
                   "(at most 32, a letter first)")
    elif spec.name in RESERVED_NAMES:
        out.append(f"name {spec.name!r}: reserved ({RESERVED_NAMES[spec.name]})")
    if not isinstance(spec.kinds, dict) or not spec.kinds:
        return out + ["kinds: expected a dict of kind name -> GameObject subclass"]
    for key, cls in spec.kinds.items():
        out += [f"kind {key!r}: {p}" for p in _kind_problems(key, cls, spec.kinds)]
    if not (isinstance(spec.settings, type) and issubclass(spec.settings, BaseModel)):
        out.append("settings: expected a pydantic model class (game.api.Model)")
    for attr in ("setup", "hud", "check"):
        value = getattr(spec, attr)
        if (value is not None or attr == "setup") and not callable(value):
            out.append(f"{attr}: expected a function, got {type(value).__name__}")
    if not isinstance(spec.sounds, dict) or not all(
            isinstance(k, str) and isinstance(v, str) for k, v in spec.sounds.items()):
        out.append("sounds: expected a dict of event kind -> sound name")
    if spec.assets is not None and not Path(spec.assets).is_dir():
        out.append(f"assets: {spec.assets} is not a folder")
    if not isinstance(spec.title, str) or len(spec.title) > 40 or not spec.title.isprintable():
        out.append("title: expected printable text of at most 40 characters")
    if spec.levels is not None and not Path(spec.levels).is_dir():
        out.append(f"levels: {spec.levels} is not a folder")
    if spec.score is not None and not callable(spec.score):
        out.append(f"score: expected a function, got {type(spec.score).__name__}")
    if spec.music is not None and not (isinstance(spec.music, str) and NAME.match(spec.music)):
        out.append(f"music: expected a sound name, got {spec.music!r}")
    out += _controls_problems(spec.controls)
    if isinstance(spec.limits, str) or not all(
            isinstance(r, tuple) and len(r) == 3 and isinstance(r[0], str)
            and isinstance(r[1], int | float) and not isinstance(r[1], bool)
            and isinstance(r[2], str) for r in spec.limits):
        out.append("limits: expected (what, number, unit) tuples")
    if spec.palette is not None:
        if isinstance(spec.palette, str) or not all(isinstance(k, str) for k in spec.palette):
            out.append("palette: expected a tuple of kind names")
        else:
            out += [f"palette names {k!r}, not a kind of this game{suggest(k, spec.kinds)}"
                    for k in spec.palette if k not in spec.kinds]
    out += _bots_problems(spec.bots)
    if spec.observation is not None:
        out += _observation_problems(spec.observation)
    return out


def _bots_problems(bots) -> list[str]:
    from game.core.bots import ENGINE_BOTS

    if not isinstance(bots, dict):
        return [f"bots: expected a dict of bot name -> factory, got {type(bots).__name__}"]
    out = []
    for name, factory in bots.items():
        if not isinstance(name, str) or not NAME.match(name):
            out.append(f"bots: {name!r}: expected a lower-case name (letters, digits, _)")
        elif name in ENGINE_BOTS:
            out.append(f"bots: {name!r} is the engine's bot, every game has it already")
        elif not callable(factory):
            out.append(f"bots: {name!r}: expected a factory(seed) -> policy, got "
                       f"{type(factory).__name__}")
    return out


def _observation_problems(obs) -> list[str]:
    if not isinstance(obs, Observation):
        return [f"observation: expected a game.api.Observation, got {type(obs).__name__}"]
    out = [] if callable(obs.read) else ["observation.read: expected a function read(world)"]
    if not isinstance(obs.fields, dict) or not obs.fields:
        return out + ["observation.fields: expected a dict of name -> (size, low, high)"]
    for name, entry in obs.fields.items():
        where = f"observation field {name!r}"
        if not isinstance(name, str) or not NAME.match(name) or name in RESERVED_FIELDS:
            out.append(f"{where}: expected a lower-case name other than "
                       f"{', '.join(RESERVED_FIELDS)}")
            continue
        ok = isinstance(entry, tuple) and len(entry) == 3
        size, low, high = entry if ok else (None, None, None)
        if not (ok and isinstance(size, int) and not isinstance(size, bool)
                and 1 <= size <= MAX_OBSERVATION and all(
                    isinstance(b, int | float) and not isinstance(b, bool) for b in (low, high))
                and low < high):
            out.append(f"{where}: expected (size 1 to {MAX_OBSERVATION}, low, high) with "
                       "low < high")
    return out


def _controls_problems(controls) -> list[str]:
    if not isinstance(controls, Controls):
        return [f"controls: expected a game.api.Controls, got {type(controls).__name__}"]
    out = []
    if controls.mouse not in MOUSE_MODES:
        out.append(f"controls.mouse: expected one of {', '.join(MOUSE_MODES)}, "
                   f"got {controls.mouse!r}")
    turn = controls.mouse_turn
    if isinstance(turn, bool) or not isinstance(turn, int | float) or not 0 < turn <= 10:
        out.append(f"controls.mouse_turn: expected radians in (0, 10], got {turn!r}")
    if isinstance(controls.axes, str) or not all(
            isinstance(a, str) and NAME.match(a) for a in controls.axes):
        out.append("controls.axes: expected a tuple of axis names (move_x, look_y, ...)")
    seen = set()
    for a in controls.actions:
        if not isinstance(a, Action):
            out.append(f"controls.actions: expected game.api.Action, got {type(a).__name__}")
            continue
        where = f"controls action {a.name!r}"
        if not isinstance(a.name, str) or not NAME.match(a.name):
            out.append(f"{where}: expected a lower-case name (letters, digits, _)")
        elif a.name in seen:
            out.append(f"{where}: named twice")
        seen.add(a.name)
        if not isinstance(a.label, str) or not a.label or len(a.label) > 32:
            out.append(f"{where}: label: expected 1 to 32 characters")
        if isinstance(a.keys, str) or not a.keys or len(a.keys) > 8 or not all(
                isinstance(k, str) and 0 < len(k) <= 32 for k in a.keys):
            out.append(f"{where}: keys: expected 1 to 8 key names")
    return out


def _kind_problems(key, cls, kinds: dict) -> list[str]:
    if not isinstance(key, str) or not NAME.match(key):
        return ["expected a lower-case name (letters, digits, _)"]
    if not (inspect.isclass(cls) and issubclass(cls, GameObject)):
        return [f"expected a GameObject subclass, got {cls!r}"]
    out = [f"{owner.__name__}.{attr} shadows the engine's instance attribute "
           f"GameObject.{attr} (docs/api.md lists them); rename it"
           for owner, attr in shadowed_attributes(cls)]
    if cls.kind != key:
        out.append(f"{cls.__name__}.kind is {cls.kind!r}, not the key it is registered under")
    params = cls.Params
    if not (inspect.isclass(params) and issubclass(params, ObjectParams)):
        out.append(f"{cls.__name__}.Params: expected an ObjectParams subclass")
    elif params.model_fields["kind"].default != key:
        out.append(f"{params.__name__}.kind defaults to {params.model_fields['kind'].default!r}, "
                   f"expected {key!r}")
    if isinstance(cls.interacts_with, str) or not all(
            isinstance(k, str) for k in cls.interacts_with):
        return out + ["interacts_with: expected a tuple of kind names"]
    for other in cls.interacts_with:
        if other != HITTABLE and other not in kinds:
            out.append(f"interacts_with names {other!r}, not a kind of this game"
                       f"{suggest(other, kinds)}")
    if cls.team is not None and not isinstance(cls.team, str):
        out.append(f"team: expected a name or None, got {cls.team!r}")
    return out
