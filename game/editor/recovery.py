"""The editor's recovery copy: unsaved edits kept beside the level after an error.

If the editor stops on an unexpected error, the app writes the unsaved text to
:func:`recovery_path` (``.NAME.toml.recover``) before it exits, and the next ``edit`` of
that level opens it (``EditorModel(path, recover=True)``). Apart from
:mod:`game.editor.model` because it is about files beside the level, not the document.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from game.core.files import atomic_write_text

if TYPE_CHECKING:
    from game.editor.model import EditorModel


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
