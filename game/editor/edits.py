"""The edits the editor makes to a level: add, delete, move, set keys, draw paths.

:class:`ModelEdits` is the half of :class:`game.editor.model.EditorModel` that changes
the document. Each edit is a small ``change(doc)`` on the level's tomlkit document,
handed to the model's ``_apply``, which keeps it only if the result validates (and
makes it one undo step). It is apart from the model because these are what the user
does, one method per action, while the model is how any change is checked and kept.
"""

from __future__ import annotations

import tomlkit

from game.core.errors import UserError
from game.editor.typed import value_from_text

DIGITS = 3  # decimals kept for coordinates the editor writes (mm in metres)


def _round(x: float) -> float:
    return float(round(float(x), DIGITS))


class ModelEdits:
    """Edit methods of the EditorModel (``self._apply``, ``self.level``, ``self.spec``,
    ``self.selection``, the queries of :class:`~game.editor.queries.ModelQueries`)."""

    def select(self, index: int | None) -> None:
        if index is not None and not 0 <= index < len(self.level.objects):
            raise IndexError(index)
        self.selection = index

    def add(self, kind: str, x: float, y: float) -> int:
        """Place a new object of ``kind`` at (x, y); select and return its index."""
        if kind not in self.spec.kinds:
            raise UserError(f"{self.path}: unknown kind {kind!r}")
        model = self.spec.kinds[kind].Params
        names = {p.name for p in self.level.objects if p.name}
        n = 1
        while f"{kind}{n}" in names:
            n += 1

        def change(doc):
            inline = isinstance(doc.get("objects"), tomlkit.items.Array)  # objects = [{...}]
            table = tomlkit.inline_table() if inline else tomlkit.table()
            table["kind"] = kind
            if "name" in model.model_fields:
                table["name"] = f"{kind}{n}"
            if "position" in model.model_fields:
                default = model.model_fields["position"].default
                extra = list(default[2:]) if isinstance(default, tuple) else [0.0]
                table["position"] = [_round(x), _round(y), *extra]
            if "objects" not in doc:
                doc.add(tomlkit.nl())
                doc["objects"] = tomlkit.aot()
            elif len(doc["objects"]) and not inline:
                doc["objects"][-1].add(tomlkit.nl())  # a blank line between tables
            doc["objects"].append(table)

        last = len(self.level.objects) - 1
        self._apply(change, index=last if last >= 0 else None, how="add")
        self.selection = len(self.level.objects) - 1
        return self.selection

    def delete(self, index: int) -> None:
        def change(doc):
            del doc["objects"][index]
            if not doc["objects"]:
                del doc["objects"]

        self._apply(change, index=index, how="delete")
        self.selection = None

    def move_to(self, index: int, x: float, y: float) -> None:
        """Put an object's centre at (x, y), keeping its height."""
        if not self.movable(index):
            raise UserError(f"objects[{index}]: a {self.params(index).kind} has no position")
        before = self.footprint(index)[:2]
        rest = [float(c) for c in self.params(index).position[2:]]  # height, if it has one

        def change(doc):
            table = doc["objects"][index]
            if "position" in table:
                pos = table["position"]
                pos[0], pos[1] = _round(x), _round(y)
            else:
                table["position"] = [_round(x), _round(y), *rest]

        def check(built):
            pos = built[index].position
            if (float(pos.x), float(pos.y)) == before and (x, y) != before:
                raise UserError(
                    f"objects[{index}]: its place is set by other keys (a parent), not position"
                )

        self._apply(change, check, index)

    def set_param(self, index: int, key: str, value) -> None:
        """Set one key of an object (validated like the file)."""

        def change(doc):
            table = doc["objects"][index]
            if key in table and isinstance(table[key], tomlkit.items.Array) and isinstance(
                value, list
            ) and len(value) == len(table[key]):
                for i, v in enumerate(value):
                    table[key][i] = v
            else:
                table[key] = value

        self._apply(change, index=index)

    def remove_param(self, index: int, key: str) -> None:
        """Remove a key: it goes back to its default."""

        def change(doc):
            table = doc["objects"][index]
            if key in table:
                del table[key]

        self._apply(change, index=index)

    def set_param_text(self, index: int, key: str, text: str) -> None:
        """Set a key from typed TOML (``3.5``, ``[1, 0, 0]``, ``"sun"``); empty or
        ``none`` removes it, so it takes its default."""
        if text.strip() in ("", "none"):
            self.remove_param(index, key)
        else:
            self.set_param(index, key, value_from_text(text))

    # -- paths -------------------------------------------------------------------
    def add_path_key(self, index: int, field: str, x: float, y: float) -> int:
        """Append a key at (x, y) one second after the last; start a path if none."""
        p = self.params(index)
        path = getattr(p, field)
        if path is None:
            start = tuple(p.position) if "position" in type(p).model_fields else (0.0, 0.0)
            start = (*start[:3], *(0.0,) * (3 - len(start[:3])))  # keys are 3D
            keys = [(start, 0.0), ((x, y, start[2]), 1.0)]
        else:
            last = path.keys[-1]
            keys = [((x, y, last.position[2]), last.time + 1.0)]

        def inline(pos, t):
            key = tomlkit.inline_table()
            key["position"] = [_round(c) for c in pos]
            key["time"] = _round(t)
            return key

        def change(doc):
            table = doc["objects"][index]
            if field not in table:
                array = tomlkit.array()
                array.multiline(True)
                path_table = tomlkit.table()
                path_table["keys"] = array
                table[field] = path_table
            for pos, t in keys:
                table[field]["keys"].append(inline(pos, t))

        self._apply(change, index=index)
        return len(self.path_of(index, field).keys) - 1

    def move_path_key(self, index: int, field: str, k: int, x: float, y: float) -> None:
        def change(doc):
            pos = doc["objects"][index][field]["keys"][k]["position"]
            pos[0], pos[1] = _round(x), _round(y)

        self._apply(change, index=index)

    def delete_path_key(self, index: int, field: str, k: int) -> None:
        """Remove a key; a path with fewer than two keys is removed altogether."""

        def change(doc):
            keys = doc["objects"][index][field]["keys"]
            if len(keys) <= 2:
                del doc["objects"][index][field]
            else:
                del keys[k]

        self._apply(change, index=index)
