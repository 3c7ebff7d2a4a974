"""The space shooter: its object kinds, settings, rules, HUD and setup.

Rules: the level is won when every enemy ship is destroyed (shot, crashed into a
planet or rammed into the avatar) and lost when the avatar's health reaches 0; the
outcome is ``world.outcome``. There is no respawn. The score lives on the avatar.
"""

from __future__ import annotations

from pydantic import Field
from pyglm import glm

from game.api import (
    Action,
    Color,
    Controls,
    Direction,
    Emitter,
    Figure,
    GameSpec,
    LevelCamera,
    Light,
    Model,
    RenderSettings,
    TextureRef,
    builtin_levels,
    check_cameras,
    take_view,
)
from game.space.avatar import DEFAULT_KEYS, MOUSE_TURN, Avatar
from game.space.bullet import Bullet
from game.space.effects import EXHAUST
from game.space.explosion import Explosion
from game.space.hud import hud
from game.space.pilot import OBSERVATION, pilot
from game.space.planet import Planet, PlanetParams
from game.space.ship import Ship


class LightParams(Model):
    """A directional light: ``direction`` points from the scene toward the light."""

    direction: Direction = (0.3, -0.5, 0.8)
    color: Color = (1.0, 1.0, 1.0)


class SpaceSettings(Model):
    """The ``[settings]`` table of a space level."""

    skybox: TextureRef = Field("starfield", description="Skybox texture name.")
    skybox_size: float = Field(500.0, gt=1, le=1e5, description="Half-size of the sky cube.")
    ambient: Color = Field((0.15, 0.15, 0.2), description="Ambient light colour.")
    lights: list[LightParams] = Field(
        default_factory=list, max_length=7, description="Directional lights besides suns."
    )
    exhaust: bool = Field(True, description="Every ship and the avatar trail an engine "
                          "exhaust (an emitter scaled by the throttle).")


KINDS = {cls.kind: cls for cls in (Planet, Avatar, Ship, Bullet, Explosion, LevelCamera, Figure,
                                    Emitter)}
# event kind (or "kind:by", tried first) -> sound: the enemies' guns sound unlike the player's
SOUNDS = {"fired": "shot", "fired:ship": "enemy_shot", "hit": "hit", "killed": "explosion"}


class SpaceRules:
    """``world.rules``: won when no enemy ship is left, lost when the avatar dies."""

    def __init__(self, avatar, enemies: int):
        self.avatar = avatar
        self.enemies = enemies  # ships at the start

    def __call__(self, world) -> str:
        if self.avatar is not None and self.avatar.health <= 0.0:
            return "lost"
        if self.enemies and not world.objects_of("ship"):
            return "won"
        return "running"


def check(objects: list, report) -> None:
    """Validation: every planet's parent is a planet (the level checker has refused
    parent loops and chains deeper than MAX_CHAIN_DEPTH already, in linear time)."""
    by_name = {p.name: p for p in objects if p is not None and p.name}
    for i, p in enumerate(objects):
        if isinstance(p, PlanetParams) and p.parent:
            parent = by_name[p.parent]
            if not isinstance(parent, PlanetParams):
                report(("objects", i, "parent"), f"{parent.name!r} is not a planet")
    check_cameras(objects, report)


def setup(world, settings: SpaceSettings, by_name: dict) -> None:
    """Link the planet hierarchy and copy the settings into the world."""
    for obj in world.objects:
        if isinstance(obj, Planet):
            obj.link(by_name)
    if settings.exhaust:  # after every ship, so each exhaust moves after its ship
        for ship in [o for o in world.objects if o.kind in ("ship", "avatar")]:
            Emitter.on(ship, EXHAUST, offset=(-1.05 * ship.radius, 0.0, 0.0))
    avatars = world.objects_of("avatar")
    avatar = avatars[0] if avatars else None
    world.viewer = avatar
    take_view(world, by_name)  # a level's active camera overrides the avatar's
    world.rules = SpaceRules(avatar, len(world.objects_of("ship")))
    world.settings = RenderSettings(
        skybox=settings.skybox,
        skybox_size=settings.skybox_size,
        ambient=settings.ambient,
        lights=[
            Light(glm.vec3(lp.direction), lp.color, directional=True) for lp in settings.lights
        ],
    )


def score(world) -> int:
    """The avatar's score (kept on the avatar, which stays in the rules once it died)."""
    avatar = getattr(world.rules, "avatar", None)
    return int(avatar.score) if avatar is not None else 0


LABELS = {"thrust": "Thrust", "brake": "Brake", "left": "Turn left", "right": "Turn right",
          "climb": "Climb", "dive": "Dive", "fire": "Fire", "lock": "Lock target"}
CONTROLS = Controls(
    actions=tuple(Action(name, LABELS[name], tuple(keys)) for name, keys in DEFAULT_KEYS.items()),
    axes=("move_x", "move_y", "look_y", "mouse_x", "mouse_y"),
    mouse="steer", mouse_turn=MOUSE_TURN,
)

SPEC = GameSpec(name="space", kinds=KINDS, settings=SpaceSettings, setup=setup, hud=hud,
                sounds=SOUNDS, check=check,
                description="A space shooter: destroy every raider ship.",
                title="Space shooter", levels=builtin_levels("space"), score=score,
                controls=CONTROLS, music="music_space",
                palette=("avatar", "ship", "planet", "camera", "figure", "emitter"),
                bots={"pilot": pilot}, observation=OBSERVATION)
