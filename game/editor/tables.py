"""Edits of a few ``[[objects]]`` tables at a time: what keeps a 10,000-object level fast.

When a level writes its objects as ``[[objects]]`` tables, one per object, an edit of
one object (a move, a key, an added or deleted object, an undo inside one table) parses,
writes, checks (:func:`~game.core.level.check_edit`) and builds only the tables it
touched, and gives what checking the whole document would (a test holds the two
equal). :class:`ObjectTables` is that half of :class:`game.editor.model.EditorModel`;
it is apart because it is an optimisation with its own bookkeeping (where each table
starts), and the model's logic reads the same without it.
"""

from __future__ import annotations

import re

import tomlkit

from game.core.assets import Assets
from game.core.level import Level, parse_level, raise_issues
from game.core.world import World

OBJECTS_HEADER = re.compile(r"^[ \t]*\[\[[ \t]*objects[ \t]*\]\]", re.MULTILINE)


class _OneObject:
    """Stands for the document in a change of one object: ``doc["objects"][index]`` is
    that object's table, parsed from its own ``[[objects]]`` chunk of the text."""

    def __init__(self, table, index: int):
        self._objects = {index: table}

    def __getitem__(self, key):
        if key != "objects":
            raise KeyError(key)
        return self._objects


class ObjectTables:
    """One-table methods of the EditorModel (``self._text``, ``self.level``,
    ``self._starts``, ``self._world_cache``, ``self._build``)."""

    def _spans(self) -> list[int] | None:
        """Where each ``[[objects]]`` table starts in the text, when the objects are
        written as such tables (not ``objects = [...]``), one per object."""
        if self._starts is None:
            starts = [m.start() for m in OBJECTS_HEADER.finditer(self._text)]
            self._starts = starts if len(starts) == len(self.level.objects) else []
        return self._starts or None

    def _chunk(self, index: int) -> tuple[int, int]:
        """(start, end) of object ``index``'s table in the text (the last runs to the end)."""
        starts = self._starts
        return starts[index], starts[index + 1] if index + 1 < len(starts) else len(self._text)

    def _one_object(self, change, index: int, add: bool = False):
        """(doc, text, level, built, problem, span) after ``change`` made on object
        ``index``'s table alone (``add``: on the last table, to which the change appends
        one), or None when that cannot be done (then the whole document is)."""
        spans = self._spans()
        if spans is None or not 0 <= index < len(spans):
            return None
        start, end = self._chunk(index)
        doc = tomlkit.parse(self._text[start:end])
        objects = doc.get("objects")
        if not isinstance(objects, tomlkit.items.AoT) or len(objects) != 1:
            return None
        change(doc if add else _OneObject(objects[0], index))
        new = tomlkit.dumps(doc)
        return self._check_span(index, 1, start, new, self._text[:start] + new
                                + self._text[end:])

    def _delete_one(self, index: int):
        """As :meth:`_one_object`, for deleting object ``index``'s table."""
        spans = self._spans()
        if spans is None or not 0 <= index < len(spans) or len(spans) < 2:
            return None
        start, end = self._chunk(index)
        return self._check_span(index, 1, start, "", self._text[:start] + self._text[end:])

    def _check_span(self, index: int, removed: int, start: int, chunk: str, after: str):
        """The level after ``removed`` tables from ``index`` became ``chunk`` (at
        ``start`` of ``after``), checked and built by those tables alone; or None."""
        from game.core.level import NotOneObject, check_edit

        try:
            level, issues = check_edit(self.level, index, chunk, after, rules=False,
                                       removed=removed)
        except NotOneObject:
            return None
        if issues:
            raise_issues(issues)
        if any(issue.loc != "objects" for issue in level.unmet):
            parse_level(after, self.path)  # raises validate's own message
        added = len(level.objects) - len(self.level.objects) + removed
        built, problem = self._build_span(level, index, removed, added)
        return None, after, level, built, problem, (index, removed, start, chunk)

    def _build_span(self, level: Level, index: int, removed: int,
                    added: int) -> tuple[list, str | None]:
        """The objects as built, with only the ``added`` new ones made (for ``removed``
        old ones) when nothing else can depend on them (no references to or from them);
        else every object again."""
        old = self._world_cache
        if old is None or old[0] is not self._text or old[2] is not None or level.unmet:
            return self._build(level)
        fresh = level.objects[index:index + added]
        gone = self.level.objects[index:index + removed]

        def refs(p):
            return (*getattr(p, "references", lambda: ())(), *getattr(p, "chains", lambda: ())())

        named = {p.name for p in (*fresh, *gone)} - {None}
        if any(getattr(p, key, None) is not None for p in (*fresh, *gone) for key in refs(p)) \
                or (named and any(getattr(p, key, None) in named for p in level.objects
                                  for key in refs(p))):
            return self._build(level)
        world = World(seed=level.header.seed, game=level.header.game)
        world.spec, world.level_path = level.spec, level.path
        world.assets = Assets(level.path.parent, level.spec.assets)
        try:
            made = [level.spec.kinds[p.kind].from_params(p, world) for p in fresh]
        except (ValueError, ArithmeticError):
            return self._build(level)
        return old[1][:index] + made + old[1][index + removed:], None
