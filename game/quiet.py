"""Keep C libraries' own stderr lines (SDL, ALSA, libpng) off the terminal.

Our failures are one line of our own words; a library that prints to file
descriptor 2 from C (ALSA's "cannot find card '0'", SDL's "XDG_RUNTIME_DIR is
invalid") would add lines before it. Python's ``sys.stderr`` is not involved, so
redirecting it is not enough: the descriptor itself is pointed at a temporary file
for the duration of the call, and what was written there is handed back.
"""

from __future__ import annotations

import os
import sys
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager

MAX_KEPT = 4096  # bytes of the library's text kept for our own message


@contextmanager
def c_stderr_captured() -> Iterator[list[str]]:
    """Collect what is written to fd 2 inside the block; the text lands in the list."""
    sys.stderr.flush()
    saved = os.dup(2)
    box: list[str] = []
    with tempfile.TemporaryFile() as tmp:
        os.dup2(tmp.fileno(), 2)
        try:
            yield box
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            tmp.seek(0)
            box.append(tmp.read(MAX_KEPT).decode("utf-8", "replace"))
