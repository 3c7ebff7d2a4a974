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

from game.core.gameobject import HITTABLE, GameObject
from game.core.levelmsg import suggest
from game.core.schema import ObjectParams

NAME = re.compile(r"^[a-z][a-z0-9_]{0,31}$")  # game and kind names: level files spell them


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


def spec_problems(spec) -> list[str]:
    """Why ``spec`` cannot be registered (an empty list: it can)."""
    if not isinstance(spec, GameSpec):
        return [f"expected a game.api.GameSpec, got {type(spec).__name__}"]
    out = []
    if not isinstance(spec.name, str) or not NAME.match(spec.name):
        out.append(f"name {spec.name!r}: expected lower-case letters, digits and _ "
                   "(at most 32, a letter first)")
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
    return out


def _kind_problems(key, cls, kinds: dict) -> list[str]:
    if not isinstance(key, str) or not NAME.match(key):
        return ["expected a lower-case name (letters, digits, _)"]
    if not (inspect.isclass(cls) and issubclass(cls, GameObject)):
        return [f"expected a GameObject subclass, got {cls!r}"]
    out = []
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
