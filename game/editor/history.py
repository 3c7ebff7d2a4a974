"""Undo and redo as differences: one step is the span of text an edit replaced.

:class:`Step` holds what one edit changed (where, the text before, the text after), so
undoing restores the file byte for byte and a step of a 2 MB level costs what the edit
touched, not 2 MB; :func:`trim` keeps the steps within ``MAX_UNDO`` and
``MAX_UNDO_BYTES``. It is apart from :mod:`game.editor.model` because it knows nothing
of levels: plain text in, plain text out.
"""

from __future__ import annotations

from dataclasses import dataclass

MAX_UNDO = 500  # edits kept for undo
MAX_UNDO_BYTES = 100 * 1024 * 1024  # bytes; what the kept undo and redo steps hold at most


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


def trim(steps: list[Step]) -> None:
    """Drop the oldest steps past MAX_UNDO or MAX_UNDO_BYTES (the newest always stays)."""
    del steps[:-MAX_UNDO]
    total = sum(s.size for s in steps)
    while len(steps) > 1 and total > MAX_UNDO_BYTES:
        total -= steps.pop(0).size
