"""User-facing errors and warnings: one clear line, exit code 2, never a traceback.

Messages echo what files hold (key names, clip names, asset names), so every message
passes through :func:`escape_controls` before it reaches a terminal: an ESC from a
level cannot clear or recolour the screen and a newline cannot split the line.
"""

from __future__ import annotations

import sys
from pathlib import Path


def program() -> str:
    """The command the user ran, for usage lines and hints: ``retro3d`` or ``python -m game``.

    Read from ``sys.argv[0]``: the console script (pip's or pipx's ``retro3d``, or
    ``retro3d.exe``) is ``retro3d``; ``python -m game``, and any other program that calls
    in (pytest, a script of yours), is ``python -m game``, which works wherever the
    package can be imported.
    """
    name = Path(sys.argv[0]).name if sys.argv and sys.argv[0] else ""
    return "retro3d" if name.removesuffix(".exe") in ("retro3d", "retro3d-script.py") \
        else "python -m game"


def escape_controls(text: str) -> str:
    """``text`` with every non-printable character written as an escape (``\\x1b``).

    Printable text (letters of any script, spaces) is kept; control characters,
    line and paragraph separators (U+2028, U+0085), bidirectional overrides and the
    like become ``\\x1b``, ``\\n``, ``\\u2028``, as Python's ``repr`` writes them.
    """
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)


class UserError(Exception):
    """Bad input from a user (a level, an input file, an asset, an argument).

    The message is one line that names the file and, where there is one, the field.
    The command line prints it and exits with code 2.
    """

    exit_code = 2

    def __init__(self, message: str):
        super().__init__(escape_controls(str(message)))


_WARNED: set[str] = set()


def warn(message: str) -> None:
    """Print ``warning: message`` as one line on stderr, once per message per process.

    For problems that have a safe fallback (a missing skin drawn with a default one):
    the game goes on and the user learns why it looks as it does.
    """
    line = escape_controls(str(message))
    if line in _WARNED:
        return
    _WARNED.add(line)
    print(f"warning: {line}", file=sys.stderr)
