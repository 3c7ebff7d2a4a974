"""The space shooter: its object kinds, settings, rules and setup."""

from __future__ import annotations

from pydantic import Field
from pyglm import glm

from game.core.draw import Light
from game.core.errors import UserError
from game.core.schema import AssetRef, Color, Model, Vec3
from game.registry import GameSpec
from game.space.planet import Planet


class LightParams(Model):
    """A directional light: ``direction`` points from the scene toward the light."""

    direction: Vec3 = (0.3, -0.5, 0.8)
    color: Color = (1.0, 1.0, 1.0)


class SpaceSettings(Model):
    """The ``[settings]`` table of a space level."""

    skybox: AssetRef = Field("starfield", description="Skybox texture name.")
    skybox_size: float = Field(500.0, gt=1, le=1e5, description="Half-size of the sky cube.")
    ambient: Color = Field((0.15, 0.15, 0.2), description="Ambient light colour.")
    lights: list[LightParams] = Field(
        default_factory=list, max_length=7, description="Directional lights besides suns."
    )


KINDS = {cls.kind: cls for cls in (Planet,)}


def setup(world, settings: SpaceSettings, by_name: dict) -> None:
    """Link the planet hierarchy and copy the settings into the world."""
    for obj in world.objects:
        if isinstance(obj, Planet) and obj.parent_name:
            chain, cur = [obj.name], by_name[obj.parent_name]
            while True:
                if not isinstance(cur, Planet):
                    raise UserError(
                        f"{world.level_path}: planet {obj.name!r}: parent "
                        f"{cur.name!r} is not a planet"
                    )
                if cur.name in chain:
                    raise UserError(
                        f"{world.level_path}: planet {obj.name!r}: parent chain "
                        f"loops ({' -> '.join(chain + [cur.name])})"
                    )
                chain.append(cur.name)
                if not cur.parent_name:
                    break
                cur = by_name[cur.parent_name]
    for obj in world.objects:
        if isinstance(obj, Planet):
            obj.link(by_name)
    world.settings.update(
        skybox=settings.skybox,
        skybox_size=settings.skybox_size,
        ambient=settings.ambient,
        lights=[
            Light(glm.vec3(lp.direction), lp.color, directional=True) for lp in settings.lights
        ],
    )


SPEC = GameSpec(name="space", kinds=KINDS, settings=SpaceSettings, setup=setup)
