"""The troll hunt: a terrain under a sky sphere, trolls with an AI, an avatar on foot.

Rules: the level is won when every troll has died and left the world, lost when the
avatar's health reaches zero. A level needs exactly one avatar and at least one
troll; a terrain is optional (without one the ground is the plane z = 0).
"""

from __future__ import annotations

from pydantic import Field, model_validator
from pyglm import glm

from game.api import (
    Action,
    Color,
    Controls,
    Direction,
    Emitter,
    Figure,
    Fog,
    GameSpec,
    LevelCamera,
    Light,
    Model,
    RenderSettings,
    SkySphere,
    TextureRef,
    builtin_levels,
    check_cameras,
    ground_height,
    take_view,
)
from game.troll.avatar import DEFAULT_KEYS, MOUSE_TURN, Avatar
from game.troll.bullet import Bullet
from game.troll.flag import Flag
from game.troll.hud import HELP, HELP_SECONDS, hud, score  # noqa: F401  (HELP: the key help)
from game.troll.pilot import OBSERVATION, pilot
from game.troll.terrain import MAX_CELLS, MAX_LATTICE, MAX_SIZE, Terrain
from game.troll.troll import Troll


class FogParams(Model):
    """Linear fog from ``start`` to ``end`` metres from the eye."""

    color: Color = (0.62, 0.7, 0.78)
    start: float = Field(30.0, ge=0, le=1e5, description="Fog begins this far from the eye, m.")
    end: float = Field(160.0, gt=0, le=1e5, description="Fog is full this far from the eye, m.")

    @model_validator(mode="after")
    def _start_before_end(self):
        if self.start >= self.end:  # GL would fog everything flat grey
            raise ValueError(f"start ({self.start}) must be less than end ({self.end})")
        return self


class SunParams(Model):
    """A directional light: ``direction`` points from the scene toward the light."""

    direction: Direction = (0.4, 0.3, 0.85)
    color: Color = (1.0, 0.95, 0.85)


class TrollSettings(Model):
    """The ``[settings]`` table of a troll level."""

    sky: TextureRef = Field("sky", description="Sky sphere texture name.")
    sky_radius: float = Field(600.0, gt=1, le=1e5, description="Sky sphere radius, m.")
    clear_color: Color = Field((0.62, 0.7, 0.78), description="Background colour.")
    ambient: Color = Field((0.35, 0.35, 0.4), description="Ambient light colour.")
    fog: FogParams | None = Field(default_factory=FogParams, description="None: no fog.")
    sun: SunParams = Field(default_factory=SunParams)


KINDS = {cls.kind: cls for cls in (Terrain, Avatar, Troll, Bullet, LevelCamera, Figure,
                                    Emitter, Flag)}


def rules(world) -> str:
    """Lost when the avatar is dead; won when no troll is left."""
    avatars = world.objects_of("avatar")
    if not avatars or avatars[0].dead:
        return "lost"
    if not world.objects_of("troll"):
        return "won"
    return "running"


def check(objects: list, report) -> None:
    """Validation: one avatar, at least one troll, at most one terrain; sound cameras."""
    def where(kind):
        return [i for i, p in enumerate(objects) if p is not None and p.kind == kind]

    avatars, terrains = where("avatar"), where("terrain")
    if len(avatars) != 1:
        loc = ("objects", avatars[1]) if avatars else ("objects",)
        report(loc, f"a troll level needs one avatar, has {len(avatars)}")
    if not where("troll"):
        report(("objects",), "a troll level needs at least one troll")
    if len(terrains) > 1:
        report(("objects", terrains[1]), "at most one terrain")
    check_cameras(objects, report)


def setup(world, settings: TrollSettings, by_name: dict) -> None:
    """Aim every troll at the avatar, copy the settings into the world."""
    avatar = world.objects_of("avatar")[0]  # check() made sure there is exactly one
    for obj in world.objects:  # terrain may come after the walkers in the file
        if isinstance(obj, Troll):
            obj.target = avatar
            obj.settle(world)
        elif isinstance(obj, Avatar):
            obj.position.z = ground_height(world, obj.position.x, obj.position.y) + obj.p.leg_length
    world.viewer = avatar
    take_view(world, by_name)  # a level's active camera overrides the avatar's
    world.rules = rules
    fog = settings.fog
    world.settings = RenderSettings(
        clear_color=settings.clear_color,
        ambient=settings.ambient,
        sky_sphere=SkySphere(settings.sky, settings.sky_radius),
        lights=[Light(glm.vec3(settings.sun.direction), settings.sun.color, directional=True)],
        fog=Fog(fog.color, fog.start, fog.end) if fog is not None else None,
    )


LABELS = {"forward": "Walk forward", "back": "Walk back", "strafe_left": "Strafe left",
          "strafe_right": "Strafe right", "turn_left": "Turn left", "turn_right": "Turn right",
          "look_up": "Look up", "look_down": "Look down", "throw": "Throw a stone"}
CONTROLS = Controls(
    actions=tuple(Action(name, LABELS[name], tuple(keys)) for name, keys in DEFAULT_KEYS.items()),
    axes=("move_x", "move_y", "look_x", "look_y", "mouse_x", "mouse_y"),
    mouse="look", mouse_turn=MOUSE_TURN,
)

SPEC = GameSpec(
    name="troll", kinds=KINDS, settings=TrollSettings, setup=setup, hud=hud,
    sounds={"fired": "shot", "hit": "hit", "killed": "explosion", "windup": "growl"},
    check=check,
    description="A troll hunt on foot: stone every troll on the terrain.",
    title="Troll hunt", levels=builtin_levels("troll"), score=score, controls=CONTROLS,
    music="music_troll", palette=("avatar", "troll", "terrain", "camera", "figure", "emitter",
                                  "flag"),
    limits=(("terrain side", MAX_SIZE, "m"), ("terrain cells per side", MAX_CELLS, "cells"),
            ("noise lattice per side, finest octave", MAX_LATTICE, "points")),
    bots={"pilot": pilot}, observation=OBSERVATION,
)
