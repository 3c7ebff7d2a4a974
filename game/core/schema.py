"""Building blocks for the pydantic models that describe level-file keys.

Every number has a range; every model forbids unknown keys, so a typo is an error.
These models are the single source of truth: ``game.core.level`` validates with
them and ``python -m game docs`` writes ``docs/levels.md`` from them.

Kinds use the typed aliases below rather than bare ``float``/``int``/``str``:

* ``Finite``/``Coord`` (any coordinate), ``Positive`` (at least ``MIN_POSITIVE``, so a
  mass of 5e-324 cannot divide a force into infinity), ``NonNegative``, ``Fraction``
  (0..1), ``Degrees``, ``Seconds``, ``Vec3``, ``Direction`` (not zero), ``Color``;
* ``Count`` for how many things an object makes (particles, debris, enemies): each
  is at most ``MAX_COUNT`` and the level's total at most ``MAX_TOTAL_COUNT``, so a
  level cannot ask for 10^9 particles;
* ``GridSize`` for a side of a grid or height field (at most ``MAX_GRID``);
* ``TextureRef``, ``MeshRef``, ``ModelRef``, ``SoundRef``, ``HeightmapRef`` for a texture,
  mesh, MD2 model, sound or height map: a name or a relative path, resolved as the
  loaders resolve it (:mod:`game.core.assets`: the level's folder, the game's assets,
  the shared ``assets/``); ``AssetRef`` for an asset of no one category.

A field's description is its documentation; put the unit in it ("..., units").
``Field(examples=[...])`` gives the value used in generated examples and templates
when the default is not a good one (a required key has no default).
"""

from __future__ import annotations

import re
from types import UnionType
from typing import Annotated, Union, get_args, get_origin

from pydantic import AfterValidator, BaseModel, ConfigDict, Field
from pydantic.fields import FieldInfo

LIMIT = 1e6  # units; no coordinate or distance in a level may exceed this
MIN_POSITIVE = 1e-3  # units (m, s, t); the least a size, mass or time may be: 1/x stays finite
MAX_COUNT = 100_000  # things one Count field may ask for
MAX_TOTAL_COUNT = 1_000_000  # things all Count fields of a level may ask for together
MAX_GRID = 4097  # cells; a side of a height field or grid (4097^2 floats = 64 MB)
MAX_SECONDS = 1e5  # seconds; about a day
MAX_CHAIN_DEPTH = 32  # objects; a hierarchy by reference (a moon's parent's parent...)


class Marker:
    """Metadata in ``Annotated[...]`` that the level checker looks for (pydantic ignores it)."""

    def __init__(self, name: str):
        self.name = name

    def __repr__(self) -> str:
        return f"Marker({self.name!r})"


ASSET = Marker("asset")  # the value names a file under assets/ or the level's folder
COUNT = Marker("count")  # the value is a number of things to create (summed per level)


class AssetKind(Marker):
    """Metadata of a typed asset reference: the category its file is looked up in."""

    def __init__(self, category: str):
        super().__init__("asset kind")
        self.category = category  # "textures", "meshes", "models", "sounds", "heightmaps"

    def __repr__(self) -> str:
        return f"AssetKind({self.category!r})"

_ASSET_PART = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.\-]*$")


def check_asset_ref(ref: str) -> str:
    """Reject asset references that could leave ``assets/`` or the level's folder.

    Allowed: a name (``sun``) or a relative path of plain parts (``textures/sun.png``).
    Rejected: absolute paths, ``..``, backslashes, drive letters, empty parts, hidden
    files and any character outside letters, digits, ``_ . -``.
    """
    if ref.startswith(("/", "~")) or re.match(r"^[A-Za-z]:", ref):
        raise ValueError("an absolute path is not allowed; use a path relative to assets/")
    if "\\" in ref:
        raise ValueError("use / between folders, not \\")
    parts = ref.split("/")
    if ".." in parts:
        raise ValueError("'..' is not allowed; assets must be inside assets/ or the level folder")
    for part in parts:
        if not _ASSET_PART.match(part):
            raise ValueError(
                f"{part!r} is not a plain file name (letters, digits, _ . - only, no leading .)"
            )
    return ref


Finite = Annotated[float, Field(allow_inf_nan=False, ge=-LIMIT, le=LIMIT)]
Coord = Finite
Positive = Annotated[float, Field(allow_inf_nan=False, ge=MIN_POSITIVE, le=LIMIT)]
NonNegative = Annotated[float, Field(allow_inf_nan=False, ge=0, le=LIMIT)]
Fraction = Annotated[float, Field(allow_inf_nan=False, ge=0, le=1)]  # 0..1: a share, an alpha
Unit = Fraction  # the old name (game.api warns about it): it read as a unit of length
Signed = Annotated[float, Field(allow_inf_nan=False, ge=-1, le=1)]
Degrees = Annotated[float, Field(allow_inf_nan=False, ge=-3600, le=3600)]
Seconds = Annotated[float, Field(allow_inf_nan=False, ge=0, le=MAX_SECONDS)]
Count = Annotated[int, Field(ge=0, le=MAX_COUNT), COUNT]
GridSize = Annotated[int, Field(ge=2, le=MAX_GRID)]
Vec3 = tuple[Coord, Coord, Coord]


def _not_zero(v):
    if not any(v):
        raise ValueError("a direction must not be [0, 0, 0]")
    return v


Direction = Annotated[Vec3, AfterValidator(_not_zero)]  # any length but zero
Color = tuple[Fraction, Fraction, Fraction]
Name = Annotated[str, Field(min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_\-]+$")]
AssetRef = Annotated[
    str, Field(min_length=1, max_length=200), AfterValidator(check_asset_ref), ASSET
]
TextureRef = Annotated[AssetRef, AssetKind("textures")]
MeshRef = Annotated[AssetRef, AssetKind("meshes")]
ModelRef = Annotated[AssetRef, AssetKind("models")]
SoundRef = Annotated[AssetRef, AssetKind("sounds")]
HeightmapRef = Annotated[AssetRef, AssetKind("heightmaps")]


def asset_category(meta) -> str | None:
    """The category of a typed asset reference's metadata, None for a generic one."""
    return next((m.category for m in meta if isinstance(m, AssetKind)), None)


class Model(BaseModel):
    """Base of every level-file table: unknown keys are errors; values are frozen."""

    model_config = ConfigDict(extra="forbid", frozen=True)


class ObjectParams(Model):
    """Keys every object kind accepts."""

    kind: str = Field(description="The object kind, a key of the game's registry.")
    name: Name | None = Field(None, description="Unique name, for references and the editor.")


# -- introspection: the level checker, the docs and the editor walk the models ----------
def flat_metadata(items) -> list:
    """Metadata objects, with the ones nested in FieldInfo objects pulled out."""
    out = []
    for item in items:
        if isinstance(item, FieldInfo):
            out.extend(flat_metadata(item.metadata))
        else:
            out.append(item)
    return out


_UNWRAPPED: dict = {}  # (annotation, metadata) -> unwrap's answer; the schema is fixed


def unwrap(annotation, metadata=()) -> tuple[object, list, bool]:
    """Strip ``Annotated`` and ``X | None``: (inner type, all metadata, optional).

    Remembered per annotation: the level checker asks once per value, and a level
    of 10,000 objects has half a million values.
    """
    try:
        key = (annotation, tuple(metadata))
        found = _UNWRAPPED.get(key)
    except TypeError:  # unhashable metadata: work it out each time
        return _unwrap(annotation, metadata)
    if found is None:
        found = _UNWRAPPED[key] = _unwrap(annotation, metadata)
    return found[0], list(found[1]), found[2]


def _unwrap(annotation, metadata) -> tuple[object, list, bool]:
    meta = flat_metadata(metadata)
    optional = False
    while True:
        origin = get_origin(annotation)
        if origin is Annotated:
            args = get_args(annotation)
            annotation = args[0]
            meta.extend(flat_metadata(args[1:]))
        elif origin in (Union, UnionType):
            args = [a for a in get_args(annotation) if a is not type(None)]
            optional = optional or len(args) < len(get_args(annotation))
            if len(args) != 1:
                return annotation, meta, optional
            annotation = args[0]
        else:
            return annotation, meta, optional


def is_model(tp) -> bool:
    """True for a pydantic model class."""
    return isinstance(tp, type) and issubclass(tp, BaseModel)


_TIGHTER = {"ge": max, "gt": max, "min_length": max, "le": min, "lt": min, "max_length": min}


def bounds(meta) -> dict:
    """The tightest numeric and length bounds in ``meta``: ge, gt, le, lt, min/max_length.

    ``x: Positive = Field(1.0, le=60)`` carries both the alias's ``le=1e6`` and the
    field's ``le=60``, and pydantic lets the alias's win; the level checker enforces
    the tightest of them (what the kind's author meant) and the docs show it.
    """
    out = {}
    for m in meta:
        for key, tighter in _TIGHTER.items():
            value = getattr(m, key, None)
            if value is not None:
                out[key] = tighter(out[key], value) if key in out else value
    return out


def within(value, b: dict) -> bool:
    """True if the number satisfies every bound in ``b`` (from :func:`bounds`)."""
    return not (
        ("ge" in b and value < b["ge"]) or ("gt" in b and value <= b["gt"])
        or ("le" in b and value > b["le"]) or ("lt" in b and value >= b["lt"])
    )


def has_marker(meta, marker: Marker) -> bool:
    """True if ``marker`` is among the metadata."""
    return any(m is marker for m in meta)


def annotation_at(model: type[BaseModel], loc) -> tuple[object, list] | None:
    """The (type, metadata) at a location like ("lights", 0, "color"), or None."""
    tp, meta = model, []
    for part in loc:
        tp, meta, _ = unwrap(tp, meta)
        if isinstance(part, str):
            if not is_model(tp) or part not in tp.model_fields:
                return None
            info = tp.model_fields[part]
            tp, meta = info.annotation, list(info.metadata)
        else:
            origin, args = get_origin(tp), get_args(tp)
            if origin is list and args:
                tp, meta = args[0], []
            elif origin is tuple and args:
                if len(args) == 2 and args[1] is Ellipsis:
                    tp, meta = args[0], []
                elif 0 <= part < len(args):
                    tp, meta = args[part], []
                else:
                    return None
            else:
                return None
    return unwrap(tp, meta)[:2]


def walk(value, annotation=None, metadata=(), loc=()):
    """Yield (loc, value, metadata) for every leaf value of a validated model.

    Generic over any schema: it follows models, lists and tuples by their annotations,
    so the level checker finds asset references, counts and floats in every kind.
    """
    if isinstance(value, BaseModel):
        for name, info in type(value).model_fields.items():
            yield from walk(getattr(value, name), info.annotation, info.metadata, loc + (name,))
        return
    tp, meta, _ = unwrap(annotation, metadata)
    if value is None:
        return
    if isinstance(value, list | tuple):
        args = get_args(tp)
        for i, item in enumerate(value):
            if get_origin(tp) is tuple and args and not (len(args) == 2 and args[1] is Ellipsis):
                sub = args[i] if i < len(args) else None
            else:
                sub = args[0] if args else None
            yield from walk(item, sub, (), loc + (i,))
        return
    if isinstance(value, dict):
        for key, item in value.items():
            yield from walk(item, None, (), loc + (key,))
        return
    yield loc, value, meta
