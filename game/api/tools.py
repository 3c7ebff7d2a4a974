"""The tools' part of the public API: running levels, registering games, state hashes.

What a game's kinds need is in :mod:`game.api`; this module is for the code around a
game: its tests, bots and scripts (a bot that records a winning input file),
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
* Bots: :func:`make_bot` (a game's bot, or the engine's ``idle`` and ``random``, by
  name), :func:`bot_names`, :class:`BotDriver` (steps a world with a bot, held to the
  spec's controls), as ``python -m game sweep`` and ``game.gym`` run them.
* Testing: :class:`LevelRun`, a level stepped headless with keys pressed in Python
  (what the pytest plugin's fixtures give), and :class:`HeadlessPlay`, the real play
  loop (menus, bindings, HUD) in an offscreen window, one frame one step (it loads
  pygame and opens a GL context only when a session starts).
"""

from __future__ import annotations

from game.core.bots import BotDriver, bot_names, make_bot
from game.core.draw import RecordingRenderer
from game.core.inputs import InputRecorder, InputScript, InputTracker
from game.core.level import Level, check_file, load_level, parse_level
from game.core.registry import games
from game.core.registry import registered as register_games
from game.core.statehash import state_hash
from game.sim import run as run_ticks
from game.testing import LevelRun
from game.ui.headless import HeadlessPlay

__all__ = [
    # levels
    "Level", "load_level", "parse_level", "check_file",
    # stepping
    "run_ticks", "InputScript", "InputTracker", "InputRecorder", "state_hash",
    # games
    "games", "register_games",
    # tests of drawing
    "RecordingRenderer",
    # bots
    "make_bot", "bot_names", "BotDriver",
    # testing
    "LevelRun", "HeadlessPlay",
]
