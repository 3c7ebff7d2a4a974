"""The editor's logic, without a window: the level document, edits, undo, redo, save.

The document is the level's TOML text parsed with tomlkit, so comments and layout
survive editing and saving. Every edit is made on a copy of the document, and the
copy's text must validate as a level (``parse_level``) before it replaces the
current one: the editor never holds, shows or saves an invalid level, and a
rejected edit raises the same one-line UserError the loader gives.

Undo and redo keep each edit's difference (the span of text it replaced, and what it
replaced it with), so undoing restores the file exactly, byte for byte, and a step of
a 2 MB level costs what the edit touched, not 2 MB; the steps kept hold at most
``MAX_UNDO_BYTES``. A drag is one gesture: many live moves, one undo step.

Nothing typed can stop the editor: a value that cannot be read or written (330 ``[``,
an integer of 5,000 digits) is refused with one line, and the level stays as it was.
If the editor stops on an unexpected error anyway, the app writes the unsaved text
beside the level (:func:`recovery_path`, ``.NAME.toml.recover``) before it exits,
and the next ``edit`` of that level opens it (see :class:`EditorModel`).
"""

from __future__ import annotations

import functools
import math
import os
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path

import tomlkit
from pyglm import glm

from game.core import schema
from game.core.assets import Assets
from game.core.errors import UserError
from game.core.files import atomic_write_text
from game.core.level import Level, parse_level, raise_issues, read_level_text
from game.core.paths import level_path
from game.core.spline import PathParams, make_curve
from game.core.world import World

MAX_UNDO = 500  # edits kept for undo
MAX_UNDO_BYTES = 100 * 1024 * 1024  # bytes; what the kept undo and redo steps hold at most
MAX_TYPED_CHARS = 1000  # characters of one value typed in the inspector
DIGITS = 3  # decimals kept for coordinates the editor writes (mm in metres)
PATH_SAMPLES = 96  # points drawn per path
PICK_MIN_RADIUS = 0.5  # units; tiny objects can still be picked


def _round(x: float) -> float:
    return float(round(float(x), DIGITS))


def _shown(text: str) -> str:
    return repr(text) if len(text) <= 40 else repr(text[:37]) + "..."


def value_from_text(text: str):
    """A TOML value typed by the user (``3.5``, ``[1, 2, 3]``, ``"sun"``); never eval.

    Anything else is a UserError: not TOML, more than one line, nested deeper than a
    level may be (``[[[[...]]]]``), whatever the parser raises on it.
    """
    from game.core.levelcheck import MAX_DEPTH, shape_of

    text = text.strip()
    shown = _shown(text)
    if "\n" in text or len(text) > MAX_TYPED_CHARS:  # one value, one line; not "1\nx = 2"
        raise UserError(f"{shown}: expected one value on one line")
    if max(text.count("["), text.count("{")) > MAX_DEPTH and shape_of(
            _toml_value(text, shown))[0] > MAX_DEPTH:
        raise UserError(f"{shown}: arrays or tables nested deeper than {MAX_DEPTH} levels")
    return _toml_value(text, shown)


def _toml_value(text: str, shown: str):
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except Exception:  # any error of the parser (RecursionError, 5000 digits): not a value
        raise UserError(f"{shown}: not a TOML value (numbers 3.5, text \"in quotes\")") from None


def recovery_path(level: Path) -> Path:
    """Where unsaved edits of ``level`` are kept after the editor stopped on an error."""
    level = Path(level)
    return level.with_name(f".{level.name}.recover")


def write_recovery(model: EditorModel) -> Path | None:
    """Keep the model's unsaved text beside its level (atomically); the path, or None
    when there was nothing unsaved or it could not be written."""
    if not model.dirty:
        return None
    path = recovery_path(model.path)
    try:
        atomic_write_text(path, model.text())
    except OSError:
        return None
    return path


@dataclass(frozen=True)
class Step:
    """One undo (or redo) step: ``text[start:start + len(new)]`` was ``old`` before it."""

    start: int
    old: str
    new: str
    selection: int | None

    @classmethod
    def between(cls, before: str, after: str, selection) -> Step:
        """The step that turns ``before`` into ``after``: the span between their common
        start and common end (an edit touches one place; found in C-speed slices)."""
        n = min(len(before), len(after))
        lo, hi = 0, n  # the common prefix's length, by halving
        while lo < hi:
            mid = (lo + hi + 1) // 2
            if before[:mid] == after[:mid]:
                lo = mid
            else:
                hi = mid - 1
        start = lo
        lo, hi = 0, n - start  # the common suffix's length, within what is left
        while lo < hi:
            mid = (lo + hi + 1) // 2
            if before[len(before) - mid:] == after[len(after) - mid:]:
                lo = mid
            else:
                hi = mid - 1
        return cls(start, before[start:len(before) - lo], after[start:len(after) - lo],
                   selection)

    def undo(self, text: str) -> str:
        return text[:self.start] + self.old + text[self.start + len(self.new):]

    def redo(self, text: str) -> str:
        return text[:self.start] + self.new + text[self.start + len(self.old):]

    @property
    def size(self) -> int:
        return len(self.old) + len(self.new) + 64


def _trim(steps: list[Step]) -> None:
    """Drop the oldest steps past MAX_UNDO or MAX_UNDO_BYTES (the newest always stays)."""
    del steps[:-MAX_UNDO]
    total = sum(s.size for s in steps)
    while len(steps) > 1 and total > MAX_UNDO_BYTES:
        total -= steps.pop(0).size


def _editable(text: str, path) -> Level:
    """The level, if it validates or only lacks objects the game's rules want.

    A rule broken by the level as a whole (``objects: a troll level needs one avatar,
    has 0``) is work to finish, and the editor is where it is done; a rule broken by
    one object (two avatars, a camera looking at itself) is refused as validate does.
    """
    level = parse_level(text, path, rules=False)
    if any(issue.loc != "objects" for issue in level.unmet):
        parse_level(text, path)  # raises validate's own message
    return level


_OBJECTS_HEADER = re.compile(r"^[ \t]*\[\[[ \t]*objects[ \t]*\]\]", re.MULTILINE)


class _OneObject:
    """Stands for the document in a change of one object: ``doc["objects"][index]`` is
    that object's table, parsed from its own ``[[objects]]`` chunk of the text."""

    def __init__(self, table, index: int):
        self._objects = {index: table}

    def __getitem__(self, key):
        if key != "objects":
            raise KeyError(key)
        return self._objects


@functools.cache
def _fields_of_type(model: type, wanted) -> tuple[str, ...]:
    return tuple(name for name, info in model.model_fields.items()
                 if schema.unwrap(info.annotation, info.metadata)[0] is wanted)


class _Footprint:
    """Where an object stands by its params alone, when even its kind cannot build it."""

    def __init__(self, params):
        pos = tuple(getattr(params, "position", None) or (0.0, 0.0, 0.0))
        self.position = glm.vec3(*pos[:3], *(0.0,) * (3 - len(pos[:3])))
        self.radius = float(getattr(params, "radius", PICK_MIN_RADIUS))


class EditorModel:
    """One level being edited: its document, validated level, selection and history."""

    def __init__(self, path, text: str | None = None, recover: bool = False):
        """Open a level (or ``text`` as if it were the file's).

        With ``recover``, unsaved edits an earlier editor kept after an error
        (:func:`recovery_path`) open as unsaved edits over the file: one undo step
        goes back to the file as saved, and saving (or discarding) them ends the
        recovery. ``self.recovered`` is then that copy's path.
        """
        self.path = level_path(path)  # a file, or a shipped level's name
        if text is None:
            text, issue = read_level_text(self.path)
            if issue:
                raise UserError(str(issue))
        # refuse an invalid level at once; an unfinished one (no avatar yet) opens
        self.level: Level = _editable(text, self.path)
        self._doc = None  # parsed on first use: a screenshot never needs it
        self._text = text  # the document's text, kept with every change
        self.saved_text = text
        self.undo_stack: list[Step] = []
        self.redo_stack: list[Step] = []
        self.selection: int | None = None
        self._gesture: tuple[str, int | None] | None = None
        self._starts: list[int] | None = None  # where each [[objects]] table starts
        self.recovered: Path | None = None
        if recover:
            self._recover()
        # (text, objects as built, why the level does not build or None)
        self._world_cache: tuple[str, list, str | None] | None = None

    def _recover(self) -> None:
        path = recovery_path(self.path)
        if not path.is_file():
            return
        text, issue = read_level_text(path)
        if issue is None and text != self._text:
            try:
                level = _editable(text, self.path)
            except UserError:  # the copy no longer opens: the file as saved, the copy kept
                return
            self.undo_stack.append(Step.between(self._text, text, None))
            self.level, self._text, self._doc = level, text, None
        self.recovered = path

    def forget_recovery(self) -> None:
        """The recovered edits were saved or discarded: remove the copy."""
        if self.recovered is not None:
            try:
                os.unlink(self.recovered)
            except OSError:
                pass
            self.recovered = None

    # -- text, history -----------------------------------------------------------
    @property
    def doc(self) -> tomlkit.TOMLDocument:
        """The level as a tomlkit document (comments and layout kept)."""
        if self._doc is None:
            self._doc = tomlkit.parse(self._text)
        return self._doc

    def text(self) -> str:
        """The level's text now (dumped once per change, not per call: 10,000 objects
        take a second to dump)."""
        return self._text

    def _build(self, level: Level) -> tuple[list, str | None]:
        """(objects at time 0, why the level does not build or None).

        A level that breaks the game's rules between objects (a troll level with no
        avatar yet) or otherwise does not build is drawn from its objects without the
        game's setup, so it can be finished.
        """
        if level.unmet:
            problem = str(level.unmet[0])
        else:
            try:
                return level.build().level_objects, None
            except UserError as exc:
                problem = str(exc)
        try:
            return level.build(setup=False).level_objects, problem
        except UserError:
            return [_Footprint(p) for p in level.objects], problem

    @property
    def problem(self) -> str | None:
        """Why the level as it stands does not build (None when it does)."""
        return self._built()[2]

    @property
    def dirty(self) -> bool:
        return self.text() != self.saved_text

    def _apply(self, change, check=None, index: int | None = None, how: str = "one") -> None:
        """Run ``change(doc)`` on a copy; keep it only if the result validates.

        ``check(world_objects)`` may raise UserError to refuse a valid but useless edit.
        ``index``: the change touches that object's table alone (``doc["objects"]
        [index]``; ``how="add"``: it appends a table after the last, ``index``;
        ``how="delete"``: it deletes table ``index``): then only those ``[[objects]]``
        tables are parsed, written and checked (:func:`~game.core.level.check_edit`), so
        an edit of a 10,000-object level costs what one object costs; anything else goes
        through the whole document.
        """
        before = self.text()
        try:
            found = None
            if index is not None and how == "delete":
                found = self._delete_one(index)
            elif index is not None:
                found = self._one_object(change, index, add=how == "add")
            if found is None:
                doc = tomlkit.parse(before)
                change(doc)
                after = tomlkit.dumps(doc)
                if after == before:
                    return
                level, built, problem = self._checked(after)
                span = None
            else:
                doc, after, level, built, problem, span = found
                if after == before:
                    return
        except UserError:
            raise
        except Exception as exc:  # tomlkit on a value it cannot hold (deep nesting): refused
            raise UserError(f"{self.path}: the edit cannot be written "
                            f"({type(exc).__name__}); the level is unchanged") from None
        if problem and not self.problem:  # a level that builds is never broken by an edit
            raise UserError(problem)
        if check is not None:
            check(built)
        if self._gesture is None:
            self.undo_stack.append(Step.between(before, after, self.selection))
            _trim(self.undo_stack)
        self.redo_stack.clear()
        self._commit(after, level, doc, span)
        self._world_cache = (after, built, problem)  # the drawing needs this very build

    def _checked(self, text: str):
        """(level, objects as built, problem) of a whole text: validated, then built."""
        level = _editable(text, self.path)
        return (level, *self._build(level))

    def _commit(self, text: str, level: Level, doc=None, span=None) -> None:
        """Make ``text`` the document; ``span``: (index, tables removed, where the new
        tables' text starts, that text) when only those object tables changed."""
        starts = self._starts
        if starts and span is not None:  # the later tables move by what the span grew
            index, removed, at, chunk = span
            delta = len(text) - len(self._text)
            self._starts = (starts[:index] + [at + m.start() for m in
                                              _OBJECTS_HEADER.finditer(chunk)]
                            + [p + delta for p in starts[index + removed:]])
        else:
            self._starts = None  # found again when next needed
        self._doc, self.level, self._text = doc, level, text

    # -- a few object tables at a time -------------------------------------------------------
    def _spans(self) -> list[int] | None:
        """Where each ``[[objects]]`` table starts in the text, when the objects are
        written as such tables (not ``objects = [...]``), one per object."""
        if self._starts is None:
            starts = [m.start() for m in _OBJECTS_HEADER.finditer(self._text)]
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

    def begin_gesture(self) -> None:
        """Start a drag: the moves until :meth:`end_gesture` are one undo step."""
        self._gesture = (self.text(), self.selection)

    def end_gesture(self) -> None:
        start, self._gesture = self._gesture, None
        if start is not None and start[0] != self.text():
            self.undo_stack.append(Step.between(start[0], self.text(), start[1]))
            _trim(self.undo_stack)

    def _restore(self, text: str, selection, step: Step | None = None) -> None:
        """Go to ``text`` (an undo or a redo of ``step``): when the step lies inside one
        object's table, only that table is checked again."""
        found = None
        if step is not None and self._spans() is not None:
            import bisect

            i = bisect.bisect_right(self._starts, step.start) - 1
            if i >= 0:
                start, end = self._chunk(i)
                if start < step.start and step.start + max(len(step.old), len(step.new)) < end:
                    delta = len(text) - len(self._text)
                    found = self._check_span(i, 1, start, text[start:end + delta], text)
        if found is None:
            self._commit(text, _editable(text, self.path))
        else:
            _, _, level, built, problem, span = found
            self._commit(text, level, None, span)
            self._world_cache = (text, built, problem)
        count = len(self.level.objects)
        self.selection = selection if selection is not None and selection < count else None

    def undo(self) -> bool:
        if not self.undo_stack:
            return False
        step, now = self.undo_stack[-1], self.selection
        self._restore(step.undo(self.text()), step.selection, step)
        self.undo_stack.pop()
        self.redo_stack.append(Step(step.start, step.old, step.new, now))
        _trim(self.redo_stack)
        return True

    def redo(self) -> bool:
        if not self.redo_stack:
            return False
        step, now = self.redo_stack[-1], self.selection
        self._restore(step.redo(self.text()), step.selection, step)
        self.redo_stack.pop()
        self.undo_stack.append(Step(step.start, step.old, step.new, now))
        _trim(self.undo_stack)
        return True

    def save(self, path=None) -> Path:
        """Write the level atomically (temp file, fsync, rename); comments kept."""
        path = Path(path) if path is not None else self.path
        text = self.text()
        # never write a level that would not load, unless it came unfinished (edits can
        # never make a finished level unfinished) and this saves the work on it so far
        parse_level(text, path, rules=self.problem is None)
        try:
            atomic_write_text(path, text)
        except OSError as exc:  # the edits stay in memory; the user can fix and retry
            raise UserError(f"{path}: cannot save ({exc.strerror or exc})") from None
        if path == self.path:
            self.saved_text = text
            self.forget_recovery()
        return path

    # -- queries -----------------------------------------------------------------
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
        from game.leveldoc import toml_value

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

    def set_param_text(self, index: int, key: str, text: str) -> None:
        """Set a key from typed TOML (``3.5``, ``[1, 0, 0]``, ``"sun"``); empty or
        ``none`` removes it, so it takes its default."""
        if text.strip() in ("", "none"):
            self.remove_param(index, key)
        else:
            self.set_param(index, key, value_from_text(text))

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

    # -- edits -------------------------------------------------------------------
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

    # -- view --------------------------------------------------------------------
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
