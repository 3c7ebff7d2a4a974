"""Asset names in code: every texture, mesh and skin a kind's ``draw()`` asks for exists.

A level's own asset keys are checked with the level (:mod:`game.core.levelcheck`), but
a name written in a kind's code (``renderer.sphere(r, "marbel")``) used to pass
``validate`` and ``simulate`` and fail only when drawn, naming no object. ``validate``
now draws the built world on a probe renderer (a :class:`RecordingRenderer` that
notes every asset name asked for) at its first tick and again after one step, so
objects made in the first step are drawn too, and resolves each name as the renderer
would (:class:`~game.core.assets.Assets`). A name that resolves to no file is an issue
with the object, its line and a *did you mean*.

Why a drawn frame and not a list each kind declares: the frame checks the names the
code really asks for, with nothing for a kind's author to keep in step. What it
cannot see is a name drawn only in a state the first ticks never reach (an object's
death frame); such a name still fails, with its object named, when it is drawn.
"""

from __future__ import annotations

import inspect

from game.core.assets import EXTENSIONS, Assets
from game.core.draw import RecordingRenderer
from game.core.levelcheck import Issue
from game.core.levelmsg import suggest

# renderer method -> (its parameter that names an asset, the asset's category)
ASSET_PARAMS = {
    "mesh": ("name", "meshes"),
    "sphere": ("texture", "textures"),
    "skybox": ("texture", "textures"),
    "billboard": ("texture", "textures"),
    "particles": ("texture", "textures"),
    "triangles": ("texture", "textures"),
    "quads": ("texture", "textures"),
    "texture_filter": ("texture", "textures"),
}
NOUNS = {"textures": "texture", "meshes": "mesh"}


class AssetProbe(RecordingRenderer):
    """A recording renderer that also notes ``(category, name)`` of every asset asked for."""

    def __init__(self):
        super().__init__()
        self.asked: list[tuple[str, str]] = []

    def terrain(self, field) -> None:
        texture = getattr(field, "texture", None)
        if isinstance(texture, str) and texture:
            self.asked.append(("textures", texture))
        super().terrain(field)

    def md2(self, model, frame_a: int, frame_b: int, t: float, skin: str | None = None):
        name = skin if skin is not None else getattr(model, "skin", None)
        if isinstance(name, str) and name:
            self.asked.append(("textures", name))
        super().md2(model, frame_a, frame_b, t, skin)


def _noting(method: str, param: str, category: str):
    base = getattr(RecordingRenderer, method)
    sig = inspect.signature(base)

    def noted(self, *args, **kwargs):
        try:
            bound = sig.bind(self, *args, **kwargs)
        except TypeError:  # wrong arguments: the GL renderer would refuse them too
            return base(self, *args, **kwargs)
        bound.apply_defaults()
        value = bound.arguments.get(param)
        if isinstance(value, str) and value:
            self.asked.append((category, value))
        return base(self, *args, **kwargs)

    noted.__name__ = method
    noted.__doc__ = base.__doc__
    return noted


for _method, (_param, _category) in ASSET_PARAMS.items():
    setattr(AssetProbe, _method, _noting(_method, _param, _category))


def known_names(assets: Assets, category: str) -> list[str]:
    """The names of every asset of ``category`` the resolver can find (for suggestions)."""
    names = set()
    exts = EXTENSIONS.get(category, ())
    for _, root in assets.roots:
        for folder in (root / category, root):
            if folder.is_dir():
                names.update(p.stem for p in folder.iterdir() if p.suffix in exts)
    return sorted(names)


def asked_for(world, objects) -> dict[int, tuple[object, list[tuple[str, str]]]]:
    """id(object) -> (object, the asset names its ``draw`` asked for), drawn one by one."""
    out: dict[int, tuple[object, list[tuple[str, str]]]] = {}
    for obj in objects:
        probe = AssetProbe()
        probe.alpha = 1.0
        try:
            obj.draw(probe)
        except Exception as exc:  # a draw that fails is the kind's bug: one line
            from game.core.errors import UserError
            from game.core.faults import object_failure

            if isinstance(exc, UserError):
                raise
            raise object_failure(world, obj, "draw", exc) from exc
        seen = out.setdefault(id(obj), (obj, []))[1]
        seen += [a for a in probe.asked if a not in seen]
    return out


def draw_issues(level, world) -> list[Issue]:
    """Every asset name a kind's ``draw`` asks for that resolves to no file.

    ``world`` is ``level`` built and not yet stepped; it is drawn, stepped once and
    drawn again (a UserError from a kind's bug propagates: it is the level's problem).
    """
    from game.core.assetref import check_asset
    from game.core.faults import level_line, object_label

    asked = asked_for(world, list(world.objects))
    world.step()
    for key, (obj, names) in asked_for(world, list(world.objects)).items():
        mine = asked.setdefault(key, (obj, []))[1]
        mine += [a for a in names if a not in mine]
    index = {id(o): i for i, o in enumerate(world.level_objects)}
    problems: dict[tuple[str, str], str | None] = {}
    out = []
    for key, (obj, names) in asked.items():
        for category, name in names:
            if (category, name) not in problems:
                problems[(category, name)] = check_asset(name, world.assets, category)[0]
            problem = problems[(category, name)]
            if problem is None:
                continue
            i = index.get(key)
            noun = NOUNS.get(category, "asset")
            who = object_label(obj) + ("" if i is not None else " (made during play)")
            hint = suggest(name, known_names(world.assets, category))
            out.append(Issue(str(level.path), level_line(level.path, i) if i is not None
                             else None, f"objects[{i}]" if i is not None else "objects",
                             f"{who}: draw() asks for the {noun} {name!r}: {problem}{hint}"))
    return out
