"""A small test-only game whose kind uses every schema type (counts, grids, paths)."""

from __future__ import annotations

import pytest
from pydantic import Field

from game.core.gameobject import GameObject
from game.core.schema import (
    AssetRef,
    Count,
    Finite,
    GridSize,
    Model,
    ObjectParams,
    Positive,
    Vec3,
)
from game.core.spec import GameSpec
from game.core.spline import PathFollower, PathParams


class FakeSettings(Model):
    """Settings of the fake game."""

    gravity: Positive = Field(9.81, description="Downward acceleration, m/s^2.")


class MarkerParams(ObjectParams):
    """Keys of a marker."""

    kind: str = "marker"
    position: Vec3 = Field((0.0, 0.0, 0.0), description="Where it is, units.")
    radius: Positive = Field(1.0, description="Size, units.")
    particles: Count = Field(0, description="Particles it makes.")
    grid: tuple[GridSize, GridSize] = Field((2, 2), description="Height-field cells.")
    texture: AssetRef | None = Field(None, description="Texture.")
    path: PathParams | None = Field(None, description="A path it follows.")


class Marker(GameObject):
    """A marker that may follow a path."""

    kind = "marker"
    Params = MarkerParams

    @classmethod
    def from_params(cls, p, world):
        obj = cls(position=p.position, radius=p.radius, name=p.name)
        obj.follower = PathFollower(p.path) if p.path else None
        return obj

    def animate(self, dt):
        """On a path: pose from the path at the next tick's time (no drift)."""
        if self.follower:
            t = (self.world.tick + 1) * dt
            self.position = self.follower.position_at(t)
            self.velocity = self.follower.velocity_at(t)
            self.orientation = self.follower.orientation_at(t)


class PostParams(ObjectParams):
    """Keys of a post: placed on the ground by (x, y) only, as the troll game's kinds are."""

    kind: str = "post"
    position: tuple[Finite, Finite] = Field((0.0, 0.0), description="(x, y), units.")
    path: PathParams | None = Field(None, description="A path it follows.")


class Post(GameObject):
    """A post on the ground."""

    kind = "post"
    Params = PostParams

    @classmethod
    def from_params(cls, p, world):
        return cls(position=(*p.position, 0.0), name=p.name)


SPEC = GameSpec(
    name="fake",
    kinds={"marker": Marker, "post": Post},
    settings=FakeSettings,
    setup=lambda w, s, b: None,
)


@pytest.fixture
def fake_game():
    """Register the fake game next to the installed ones."""
    from game.core.registry import registered

    with registered(SPEC):
        yield SPEC
