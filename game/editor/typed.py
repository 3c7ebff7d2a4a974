"""Values the user types in the editor's inspector, read as TOML and never evaluated.

:func:`value_from_text` turns one typed line (``3.5``, ``[1, 2, 3]``, ``"sun"``) into a
value, or refuses it with one UserError line: not TOML, more than a line, nested deeper
than a level may be. It is apart from :mod:`game.editor.model` because it is the one
place text from the keyboard is parsed, with its own bounds (``MAX_TYPED_CHARS``).
"""

from __future__ import annotations

import tomllib

from game.core.errors import UserError

MAX_TYPED_CHARS = 1000  # characters of one value typed in the inspector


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
