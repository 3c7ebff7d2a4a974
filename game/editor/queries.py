"""What the editor asks of a level: its kinds, objects, footprints, keys and paths.

:class:`ModelQueries` is the half of :class:`game.editor.model.EditorModel` that only
reads: the kinds and the palette, the objects as built at time 0 and where they stand
seen from above (picking, the view's bounds), the keys the inspector shows, the spline
paths drawn on the map. It is apart from the model because nothing here changes the
document: the window reads through it, and the edits (:mod:`game.editor.edits`) use it.
"""

from __future__ import annotations

import functools
import math

from pyglm import glm

from game.core import schema
from game.core.spline import PathParams, make_curve

PATH_SAMPLES = 96  # points drawn per path
PICK_MIN_RADIUS = 0.5  # units; tiny objects can still be picked


@functools.cache
def _fields_of_type(model: type, wanted) -> tuple[str, ...]:
    return tuple(name for name, info in model.model_fields.items()
                 if schema.unwrap(info.annotation, info.metadata)[0] is wanted)


class Footprint:
    """Where an object stands by its params alone, when even its kind cannot build it."""

    def __init__(self, params):
        pos = tuple(getattr(params, "position", None) or (0.0, 0.0, 0.0))
        self.position = glm.vec3(*pos[:3], *(0.0,) * (3 - len(pos[:3])))
        self.radius = float(getattr(params, "radius", PICK_MIN_RADIUS))


class ModelQueries:
    """Query methods of the EditorModel (``self.level``, ``self.doc``, ``self._text``,
    ``self._world_cache``, ``self._build``)."""

    @property
    def spec(self):
        return self.level.spec

    def kinds(self) -> list[str]:
        """Every kind of the level's game, sorted."""
        return sorted(self.spec.kinds)

    def palette(self) -> list[str]:
        """The kinds the editor offers to add: the game's ``GameSpec.palette``, in its
        order, or every kind when the game names none."""
        palette = self.spec.palette
        return list(palette) if palette is not None else self.kinds()

    def entries(self):
        """The ``[[objects]]`` tables of the document (empty if there are none)."""
        return self.doc.get("objects", [])

    def params(self, index: int):
        return self.level.objects[index]

    def _built(self) -> tuple[str, list, str | None]:
        text = self._text
        if self._world_cache is None or self._world_cache[0] is not text:
            self._world_cache = (text, *self._build(self.level))
        return self._world_cache

    def world_objects(self) -> list:
        """The objects as built at time 0, in file order (for positions and radii)."""
        return self._built()[1]

    def footprint(self, index: int) -> tuple[float, float, float]:
        """(x, y, radius) of an object seen from above, world units."""
        obj = self.world_objects()[index]
        return float(obj.position.x), float(obj.position.y), max(obj.radius, PICK_MIN_RADIUS)

    def pick(self, x: float, y: float) -> int | None:
        """The object under the world point: smallest footprint containing it (a ray from
        above meeting the bounding circles)."""
        best, best_r = None, math.inf
        for i in range(len(self.level.objects)):
            ox, oy, r = self.footprint(i)
            if (x - ox) ** 2 + (y - oy) ** 2 <= r * r and r < best_r:
                best, best_r = i, r
        return best

    def fields_of_type(self, index: int, wanted) -> list[str]:
        """Keys of the object's Params whose type is ``wanted`` (optional or not)."""
        return list(_fields_of_type(type(self.params(index)), wanted))

    def movable(self, index: int) -> bool:
        return "position" in type(self.params(index)).model_fields

    def param_rows(self, index: int) -> list[tuple[str, str]]:
        """(key, value as TOML) of every key the inspector edits as one line of text.

        Numbers, flags, names, asset references, vectors and colours; paths are edited
        on the map and tables inside tables in the file.
        """
        from game.leveldoc.fields import toml_value

        p = self.params(index)
        out = []
        for name, info in type(p).model_fields.items():
            if name == "kind":
                continue
            tp = schema.unwrap(info.annotation, info.metadata)[0]
            args = [schema.unwrap(a)[0] for a in getattr(tp, "__args__", ())]
            plain = tp in (int, float, bool, str) or (
                getattr(tp, "__origin__", None) is tuple and args
                and all(a in (int, float) for a in args)
            )
            if plain:
                value = getattr(p, name)
                out.append((name, "none" if value is None else toml_value(value)))
        return out

    def path_fields(self, index: int) -> list[str]:
        return self.fields_of_type(index, PathParams)

    def path_of(self, index: int, field: str) -> PathParams | None:
        return getattr(self.params(index), field)

    def path_points(self, index: int, field: str, samples: int = PATH_SAMPLES):
        """The curve as (x, y) points, for drawing it live (any ``curve`` kind)."""
        path = self.path_of(index, field)
        if path is None:
            return []
        return [(p.x, p.y) for p in make_curve(path).sample(samples)]

    def control_polygon(self, index: int, field: str) -> list[tuple[float, float]]:
        """A bezier path's control polygon as (x, y) points (closed when it loops), else []:
        its keys are off the curve, so the editor draws the polygon that pulls it."""
        path = self.path_of(index, field)
        if path is None or path.curve != "bezier":
            return []
        pts = [tuple(k.position[:2]) for k in path.keys]
        return pts + pts[:1] if path.loop else pts

    def bounds(self) -> tuple[float, float, float, float]:
        """World rectangle holding every object and path key."""
        xs, ys = [0.0], [0.0]
        for i in range(len(self.level.objects)):
            x, y, r = self.footprint(i)
            xs += [x - r, x + r]
            ys += [y - r, y + r]
            for field in self.path_fields(i):
                path = self.path_of(i, field)
                keys = [k.position[:2] for k in path.keys] if path is not None else []
                for px, py in self.path_points(i, field, 16) + keys:  # a bezier's keys are
                    xs.append(px)  # off its curve, and must stay in view to be dragged
                    ys.append(py)
        return min(xs), min(ys), max(xs), max(ys)
