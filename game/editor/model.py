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

This module holds :class:`EditorModel`'s core: opening, the text, how a change is
checked, kept and undone, and saving. Its other parts live beside it, each one concern:
:mod:`game.editor.queries` (what the window reads), :mod:`game.editor.edits` (one
method per user action), :mod:`game.editor.tables` (edits of one ``[[objects]]`` table
at a time, for big levels), :mod:`game.editor.history` (undo steps as differences),
:mod:`game.editor.typed` (typed values) and :mod:`game.editor.recovery` (the recovery
copy). Their public names are importable from here as before.
"""

from __future__ import annotations

import os
from pathlib import Path

import tomlkit

from game.core.errors import UserError
from game.core.files import atomic_write_text
from game.core.level import Level, parse_level, read_level_text
from game.core.paths import level_path
from game.editor.edits import DIGITS, ModelEdits
from game.editor.history import MAX_UNDO, MAX_UNDO_BYTES, Step, trim
from game.editor.queries import PATH_SAMPLES, PICK_MIN_RADIUS, Footprint, ModelQueries
from game.editor.recovery import recovery_path, write_recovery
from game.editor.tables import OBJECTS_HEADER, ObjectTables
from game.editor.typed import MAX_TYPED_CHARS, value_from_text

__all__ = ["DIGITS", "MAX_TYPED_CHARS", "MAX_UNDO", "MAX_UNDO_BYTES", "PATH_SAMPLES",
           "PICK_MIN_RADIUS", "EditorModel", "Step", "recovery_path", "value_from_text",
           "write_recovery"]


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


class EditorModel(ModelQueries, ModelEdits, ObjectTables):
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
            return [Footprint(p) for p in level.objects], problem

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
            trim(self.undo_stack)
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
                                              OBJECTS_HEADER.finditer(chunk)]
                            + [p + delta for p in starts[index + removed:]])
        else:
            self._starts = None  # found again when next needed
        self._doc, self.level, self._text = doc, level, text

    def begin_gesture(self) -> None:
        """Start a drag: the moves until :meth:`end_gesture` are one undo step."""
        self._gesture = (self.text(), self.selection)

    def end_gesture(self) -> None:
        start, self._gesture = self._gesture, None
        if start is not None and start[0] != self.text():
            self.undo_stack.append(Step.between(start[0], self.text(), start[1]))
            trim(self.undo_stack)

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
        trim(self.redo_stack)
        return True

    def redo(self) -> bool:
        if not self.redo_stack:
            return False
        step, now = self.redo_stack[-1], self.selection
        self._restore(step.redo(self.text()), step.selection, step)
        self.redo_stack.pop()
        self.undo_stack.append(Step(step.start, step.old, step.new, now))
        trim(self.undo_stack)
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
