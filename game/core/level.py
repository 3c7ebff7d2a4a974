"""Level files: TOML with a ``[level]`` table, game settings and ``[[objects]]``.

A minimal example (the level-files documentation describes every key)::

    [level]
    game = "space"         # which game's rules and object kinds
    name = "First light"
    seed = 1               # default random seed; --seed overrides it

    [settings]             # game-wide settings, see the game's Settings model
    skybox = "starfield"

    [[objects]]
    kind = "planet"        # a key of the game's registry
    name = "sun"
    radius = 8.0

Loading validates everything before building anything, so a bad file never gives a
half-loaded level: it raises :class:`~game.core.errors.UserError` with one line
naming the file and the field.
"""

from __future__ import annotations

import os
import tomllib
from pathlib import Path

from pydantic import Field, ValidationError

from game.core.errors import UserError
from game.core.schema import Model, Name
from game.core.world import World

MAX_FILE_BYTES = 4 * 1024 * 1024  # bytes; a level is text written by a person
MAX_OBJECTS = 10_000  # objects a level may place


class LevelHeader(Model):
    """The ``[level]`` table."""

    game: str = Field(description="The game: space or troll.")
    name: str = Field("", max_length=100, description="Title shown to the player.")
    seed: int = Field(0, ge=0, le=2**63 - 1, description="Default random seed.")
    next: Name | None = Field(None, description="File stem of the level that follows.")


def format_validation_error(path, prefix: str, exc: ValidationError) -> str:
    """One line: file, field path, what was expected."""
    err = exc.errors()[0]
    loc = ".".join(str(p) for p in err["loc"])
    where = f"{prefix}.{loc}" if prefix and loc else (prefix or loc)
    msg = err["msg"]
    if err["type"] == "extra_forbidden":
        msg = "unknown key"
    elif err["type"] == "missing":
        msg = "required key is missing"
    return f"{path}: {where}: {msg}"


class Level:
    """A validated level: header, settings and object params, not yet a world."""

    def __init__(self, path: Path, header: LevelHeader, spec, settings, objects: list):
        self.path = path
        self.header = header
        self.spec = spec  # game.registry.GameSpec
        self.settings = settings
        self.objects = objects  # validated Params, in file order

    def build(self, seed: int | None = None) -> World:
        """A fresh world with every object joined and the game's rules installed."""
        seed = self.header.seed if seed is None else seed
        world = World(seed=seed, game=self.header.game)
        world.level_path = self.path
        world.assets_dir = self.path.parent
        by_name = {}
        for params in self.objects:
            cls = self.spec.kinds[params.kind]
            obj = cls.from_params(params, world)
            world.join(obj)
            if params.name:
                by_name[params.name] = obj
        self.spec.setup(world, self.settings, by_name)
        return world


def parse_level(text: str, path) -> Level:
    """Validate level text; raise UserError naming ``path`` and the field."""
    from game.registry import games

    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise UserError(f"{path}: invalid TOML: {exc}") from None
    unknown = set(data) - {"level", "settings", "objects"}
    if unknown:
        raise UserError(f"{path}: {sorted(unknown)[0]}: unknown top-level table")
    if "level" not in data:
        raise UserError(f"{path}: level: required table [level] is missing")
    try:
        header = LevelHeader.model_validate(data["level"])
    except ValidationError as exc:
        raise UserError(format_validation_error(path, "level", exc)) from None
    registry = games()
    if header.game not in registry:
        raise UserError(f"{path}: level.game: expected one of {', '.join(sorted(registry))}")
    spec = registry[header.game]
    try:
        settings = spec.settings.model_validate(data.get("settings", {}))
    except ValidationError as exc:
        raise UserError(format_validation_error(path, "settings", exc)) from None
    entries = data.get("objects", [])
    if not isinstance(entries, list):
        raise UserError(f"{path}: objects: expected [[objects]] tables")
    if len(entries) > MAX_OBJECTS:
        raise UserError(f"{path}: objects: {len(entries)} objects, at most {MAX_OBJECTS}")
    objects, names = [], set()
    for i, entry in enumerate(entries):
        where = f"objects[{i}]"
        if not isinstance(entry, dict):
            raise UserError(f"{path}: {where}: expected a table")
        kind = entry.get("kind")
        if kind not in spec.kinds:
            kinds = ", ".join(sorted(spec.kinds))
            raise UserError(f"{path}: {where}.kind: expected one of {kinds}, got {kind!r}")
        try:
            params = spec.kinds[kind].Params.model_validate(entry)
        except ValidationError as exc:
            raise UserError(format_validation_error(path, where, exc)) from None
        if params.name:
            if params.name in names:
                raise UserError(f"{path}: {where}.name: {params.name!r} is used twice")
            names.add(params.name)
        objects.append(params)
    for i, params in enumerate(objects):  # references to other objects by name
        for key in getattr(params, "references", lambda: ())():
            ref = getattr(params, key)
            if ref is not None and ref not in names:
                raise UserError(f"{path}: objects[{i}].{key}: no object is named {ref!r}")
    return Level(Path(path), header, spec, settings, objects)


def load_level(path: str | os.PathLike) -> Level:
    """Read and validate a level file."""
    path = Path(path)
    try:
        size = path.stat().st_size
    except FileNotFoundError:
        raise UserError(f"{path}: level file not found") from None
    except OSError as exc:
        raise UserError(f"{path}: cannot read level file ({exc.strerror})") from None
    if path.is_dir():
        raise UserError(f"{path}: is a folder, not a level file")
    if size > MAX_FILE_BYTES:
        raise UserError(f"{path}: {size} bytes, a level file may have {MAX_FILE_BYTES}")
    raw = path.read_bytes()
    if not raw.strip():
        raise UserError(f"{path}: empty file (expected a [level] table)")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise UserError(f"{path}: not a text file (invalid UTF-8)") from None
    if "\x00" in text:
        raise UserError(f"{path}: not a text file (contains NUL bytes)")
    return parse_level(text, path)
