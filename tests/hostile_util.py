"""The hostile-input tests' one way to run a command: ``python -m game ARGS`` in a child
process, with every check of issue 23's end.

:func:`game` asserts exit 0 or 2, at most one stderr line (``validate`` prints a line per
problem: ``most_lines``), no traceback, a printable ``error: `` line on exit 2, and a
peak RSS (measured in the process itself) under ``MAX_MB``. Shared by the
tests/test_hostile_*.py files and the plugin test of tests/test_plugin_faults.py.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from game.commands.bench.hostile import RSS_WRAPPER

ROOT = Path(__file__).resolve().parents[1]
MAX_MB = 500  # every within-limit input runs in under this
GUARD = 180  # s; a hang guard, not a speed target
LEVEL1 = str(ROOT / "levels" / "space" / "level1.toml")


def game(*args, cwd=ROOT, env=None, timeout=GUARD, most_lines=1):
    """``python -m game ARGS``: (process, peak MB), with every check of the issue's end
    (``validate`` prints a line per problem: ``most_lines``)."""
    proc = subprocess.run([sys.executable, "-c", RSS_WRAPPER, *map(str, args)],
                          capture_output=True, text=True, cwd=cwd, timeout=timeout,
                          env={**os.environ, **(env or {})})
    lines = proc.stderr.splitlines()
    ends = [dict(p.split("=") for p in x.split()) for x in lines if x.startswith("rss_kb=")]
    lines = [x for x in lines if not x.startswith("rss_kb=")]
    mb = int(ends[-1]["rss_kb"]) / 1024
    assert proc.returncode in (0, 2), proc.stderr
    assert "Traceback" not in proc.stderr, proc.stderr
    assert len(lines) <= most_lines, lines
    if proc.returncode == 2:
        assert lines and lines[0].startswith("error: ") and lines[0].isprintable(), lines
    assert mb < MAX_MB, mb
    proc.line = lines[0] if lines else ""
    return proc, mb
