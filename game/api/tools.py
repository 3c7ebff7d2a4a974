"""The tools' part of the public API: running levels, registering games, state hashes.

What a game's kinds need is in :mod:`game.api`; this module is for the code around a
game: its tests, bots and scripts (an autopilot that records a winning input file),
and tools that load and step levels headless. Like ``game.api`` it is public and
stable (docs/api.md lists it); nothing here imports OpenGL or pygame.

* Levels: :func:`load_level` (a file, checked: a :class:`Level` whose ``build(seed)``
  makes a World), :func:`parse_level`, :func:`check_file` (the problems ``validate``
  prints).
* Stepping: :func:`run_ticks` with an :class:`InputScript` (an input file), or your own
  :class:`InputTracker` snapshots; :class:`InputRecorder` writes an input file;
  :func:`state_hash` is the determinism check ``simulate`` prints.
* Games: :func:`games` (the working ones by name), :func:`register_games` (a game
  made in-process, for the length of a ``with`` block, checked as a plugin is).
* :class:`RecordingRenderer`: the Renderer that records calls, for tests of ``draw``.
"""

from __future__ import annotations

from game.core.draw import RecordingRenderer
from game.core.inputs import InputRecorder, InputScript, InputTracker
from game.core.level import Level, check_file, load_level, parse_level
from game.core.registry import games
from game.core.registry import registered as register_games
from game.core.statehash import state_hash
from game.sim import run as run_ticks

__all__ = [
    # levels
    "Level", "load_level", "parse_level", "check_file",
    # stepping
    "run_ticks", "InputScript", "InputTracker", "InputRecorder", "state_hash",
    # games
    "games", "register_games",
    # tests of drawing
    "RecordingRenderer",
]
