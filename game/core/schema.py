"""Building blocks for the pydantic models that describe level-file keys.

Every number has a range; every model forbids unknown keys, so a typo is an error.
"""

from __future__ import annotations

from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field

LIMIT = 1e6  # units; no coordinate or distance in a level may exceed this

Finite = Annotated[float, Field(allow_inf_nan=False, ge=-LIMIT, le=LIMIT)]
Coord = Finite
Positive = Annotated[float, Field(allow_inf_nan=False, gt=0, le=LIMIT)]
NonNegative = Annotated[float, Field(allow_inf_nan=False, ge=0, le=LIMIT)]
Unit = Annotated[float, Field(allow_inf_nan=False, ge=0, le=1)]
Degrees = Annotated[float, Field(allow_inf_nan=False, ge=-3600, le=3600)]
Vec3 = tuple[Coord, Coord, Coord]
Color = tuple[Unit, Unit, Unit]
Name = Annotated[str, Field(min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_\-]+$")]
AssetRef = Annotated[str, Field(min_length=1, max_length=200)]


class Model(BaseModel):
    """Base of every level-file table: unknown keys are errors; values are frozen."""

    model_config = ConfigDict(extra="forbid", frozen=True)


class ObjectParams(Model):
    """Keys every object kind accepts."""

    kind: str = Field(description="The object kind, a key of the game's registry.")
    name: Name | None = Field(None, description="Unique name, for references and the editor.")
