"""Game specs for the plugin tests: one that works and several that are broken."""

from __future__ import annotations

from pydantic import Field

from game.api import (
    HITTABLE,
    GameObject,
    GameSpec,
    Model,
    ObjectParams,
    Positive,
    RenderSettings,
    TextureRef,
    Vec3,
)


class RocksSettings(Model):
    """Settings of the rocks game."""

    drift: Positive = Field(1.0, description="How fast rocks drift, units/s.")


class RockParams(ObjectParams):
    """Level keys of a rock."""

    kind: str = "rock"
    position: Vec3 = Field((0.0, 0.0, 0.0), description="Centre, units.")
    radius: Positive = Field(2.0, description="Size, units.")
    health: Positive = Field(3.0, description="Hits it takes.")
    skin: TextureRef | None = Field(None, description="Surface texture.")


class Rock(GameObject):
    """A rock that breaks after a few hits."""

    kind = "rock"
    Params = RockParams
    hittable = True

    def __init__(self, p: RockParams):
        super().__init__(position=p.position, radius=p.radius, name=p.name)
        self.health = p.health
        self.hits = []  # (amount, source) per hit, for the tests

    @classmethod
    def from_params(cls, p, world):
        return cls(p)

    def pain(self, amount, source, cause):  # world.damage lowered health; it lives on
        self.hits.append((amount, source))


class PebbleParams(ObjectParams):
    """Level keys of a pebble."""

    kind: str = "pebble"
    position: Vec3 = (0.0, 0.0, 0.0)
    velocity: Vec3 = (0.0, 0.0, 0.0)


class Pebble(GameObject):
    """A shot that hits whatever is hittable."""

    kind = "pebble"
    Params = PebbleParams
    interacts_with = (HITTABLE,)

    @classmethod
    def from_params(cls, p, world):
        return cls(position=p.position, velocity=p.velocity, radius=0.5, name=p.name)

    def interact(self, other):
        self.world.damage(other, 1.0, self)  # it checks the team and vulnerable()


def setup(world, settings, by_name):
    world.settings = RenderSettings(clear_color=(0.0, 0.0, 0.1))
    world.rules = lambda w: "won" if not w.objects_of("rock") else "running"


SPEC = GameSpec(name="rocks", kinds={"rock": Rock, "pebble": Pebble}, settings=RocksSettings,
                setup=setup, description="Rocks to break.")


class Typo(GameObject):
    """A kind that interacts with a kind its game does not have."""

    kind = "typo"
    Params = type("TypoParams", (ObjectParams,), {"__annotations__": {"kind": str},
                                                   "kind": "typo"})
    interacts_with = ("rok",)


TYPO = GameSpec(name="typo", kinds={"typo": Typo, "rock": Rock}, settings=RocksSettings,
                setup=setup)
MISNAMED = GameSpec(name="other", kinds={"rock": Rock}, settings=RocksSettings, setup=setup)
NOT_A_SPEC = {"name": "dict", "kinds": {}}
