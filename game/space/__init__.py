"""The space shooter: its object kinds, settings, rules, HUD and setup.

Rules: the level is won when every enemy ship is destroyed (shot, crashed into a
planet or rammed into the avatar) and lost when the avatar's health reaches 0; the
outcome is ``world.outcome``. There is no respawn. The score lives on the avatar.
"""

from __future__ import annotations

from pydantic import Field
from pyglm import glm

from game.common.camera import LevelCamera, check_cameras, take_view
from game.common.effects import EXHAUST
from game.common.emitter import Emitter
from game.common.figure import Figure
from game.core.draw import Light, RenderSettings
from game.core.schema import Color, Direction, Model, TextureRef
from game.core.spec import GameSpec
from game.space.avatar import Avatar
from game.space.bullet import Bullet
from game.space.explosion import Explosion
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
SOUNDS = {"fired": "shot", "hit": "hit", "killed": "explosion"}  # event kind -> sound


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
    """Validation: every planet's parent is a planet and no parent chain loops."""
    by_name = {p.name: p for p in objects if p is not None and p.name}
    looped: set[str] = set()  # a loop is reported once, at its first planet in the file
    for i, p in enumerate(objects):
        if not isinstance(p, PlanetParams) or not p.parent or p.name in looped:
            continue
        chain, cur = [p.name], by_name[p.parent]
        while True:
            if not isinstance(cur, PlanetParams):
                report(("objects", i, "parent"), f"{cur.name!r} is not a planet")
                break
            if cur.name in chain:
                report(("objects", i, "parent"),
                       f"parent chain loops ({' -> '.join(chain + [cur.name])})")
                looped.update(chain)
                break
            chain.append(cur.name)
            if not cur.parent:
                break
            cur = by_name[cur.parent]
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


HUD_COLOR = (0.7, 1.0, 0.8, 1.0)
LOW_HEALTH_COLOR = (1.0, 0.35, 0.25, 1.0)
MARKER_COLOR = (1.0, 0.3, 0.2, 1.0)
LOCK_COLOR = (1.0, 0.9, 0.2, 1.0)  # the locked ship's marker and its line


def hud(world, renderer) -> None:
    """Score, health, enemies left, a marker per enemy, and the result when it ends."""
    rules = world.rules if isinstance(world.rules, SpaceRules) else None
    avatar = rules.avatar if rules else None
    ships = world.objects_of("ship")
    if avatar is not None:
        low = avatar.health < 0.3 * avatar.max_health
        renderer.hud_text(16, 12, f"SCORE {avatar.score}", HUD_COLOR, 22)
        renderer.hud_text(16, 40, f"HEALTH {avatar.health:.0f}",
                          LOW_HEALTH_COLOR if low else HUD_COLOR, 22)
    renderer.hud_text(16, 68, f"ENEMIES {len(ships)}", HUD_COLOR, 22)
    locked = avatar.lock.target if avatar is not None else None
    for ship in ships:
        renderer.hud_marker(ship.lerp_position(renderer.alpha),
                            LOCK_COLOR if ship is locked else MARKER_COLOR)
    if locked is not None and avatar.alive:
        dist = glm.distance(locked.position, avatar.position)
        renderer.hud_text(16, 124, f"LOCK {locked.name or 'ship'} {dist:.0f}", LOCK_COLOR, 22)
    if world.outcome != "running":  # the play loop draws the big result screen
        text = "ALL ENEMIES DESTROYED" if world.outcome == "won" else "SHIP LOST"
        renderer.hud_text(16, 96, text, HUD_COLOR if world.outcome == "won" else
                          LOW_HEALTH_COLOR, 22)


SPEC = GameSpec(name="space", kinds=KINDS, settings=SpaceSettings, setup=setup, hud=hud,
                sounds=SOUNDS, check=check,
                description="A space shooter: destroy every raider ship.")
