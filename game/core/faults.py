"""A game's own code failing: one line naming the game, the kind, the object and its line.

The engine calls a game's code at fixed points: a kind's ``from_params``, ``control``,
``interact``, ``animate`` and ``draw``, and the spec's ``setup``, ``check``, ``hud``,
``score`` and rules. A bug there (any exception but a :class:`UserError`, which is a
message already) must not end in a traceback nor look like the engine's fault: it
becomes a :class:`PluginError`, a UserError of one line in the form every level
message has::

    level1.toml: objects[8]: game 'marble', gem 'gem1': control() failed (ZeroDivisionError:
    division by zero, at marble_maze/gem.py:61) (line 52)

so the command line prints it and exits 2, and ``play`` shows it and goes back to the
title. Objects made during play (a bullet) have no line; they are named by kind and id.

Which object failed is read from the traceback, not tracked while stepping: the frame
the engine's loop called into is the object's method (``self``), so the hot loops pay
nothing for this.
"""

from __future__ import annotations

import sys
import traceback
from pathlib import Path

from game.core.errors import UserError


class PluginError(UserError):
    """A game's code raised while the engine ran it; the message is one line."""


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip()
    first = text.splitlines()[0] if text else ""
    return f"{type(exc).__name__}: {first}" if first else type(exc).__name__


def code_place(exc: BaseException, module: str | None) -> str:
    """``package/file.py:LINE`` of the deepest frame in the game's package (else the
    deepest frame): where a developer starts looking."""
    frames = traceback.extract_tb(exc.__traceback__)
    if not frames:
        return ""
    folder = None
    mod = sys.modules.get(module or "")
    if mod is not None and getattr(mod, "__file__", None):
        folder = Path(mod.__file__).resolve().parent
    pick = frames[-1]
    if folder is not None:
        mine = [f for f in frames if Path(f.filename).resolve().is_relative_to(folder)]
        pick = mine[-1] if mine else pick
    path = Path(pick.filename)
    return f"{path.parent.name}/{path.name}:{pick.lineno}"


def level_line(path, index: int) -> int | None:
    """The line of ``[[objects]]`` number ``index`` in the level file, if it can be read."""
    from game.core.levelmsg import key_lines, line_of

    try:
        text = Path(path).read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError, TypeError):
        return None
    try:
        return line_of(key_lines(text), ("objects", index))
    except (ValueError, RecursionError):
        return None


def object_label(params) -> str:
    """``gem 'gem1'``: an object by its kind and level-file name."""
    return f"{params.kind} {params.name!r}" if getattr(params, "name", None) else params.kind


def describe_failure(path, game: str, what: str, phase: str, exc: BaseException,
                     module: str | None, index: int | None = None) -> PluginError:
    """The one-line error for ``phase`` of ``what`` (``"gem 'gem1'"``) failing with ``exc``."""
    from game.core.levelcheck import Issue

    place = code_place(exc, module)
    detail = _first_line(exc) + (f", at {place}" if place else "")
    loc = f"objects[{index}]" if index is not None else ""
    line = level_line(path, index) if index is not None and path is not None else None
    who = f"game {game!r}" + (f", {what}" if what else "")
    issue = Issue(str(path or "<level>"), line, loc, f"{who}: {phase}() failed ({detail})")
    return PluginError(str(issue))


def object_failure(world, obj, phase: str, exc: BaseException) -> PluginError:
    """The error for a kind's ``phase`` method raising ``exc`` on ``obj`` in ``world``."""
    index = None
    levels = getattr(world, "level_objects", None) or []
    for i, o in enumerate(levels):
        if o is obj:
            index = i
            break
    what = object_label(obj) + ("" if index is not None else f" (#{obj.id}, made during play)")
    return describe_failure(getattr(world, "level_path", None), getattr(world, "game", "?"),
                            what, phase, exc, type(obj).__module__, index)


def object_error(world, obj, phase: str, exc: UserError) -> UserError:
    """A UserError raised under a kind's ``phase`` (a texture its ``draw`` names is
    missing), with the object it concerns put first."""
    index = next((i for i, o in enumerate(getattr(world, "level_objects", None) or [])
                  if o is obj), None)
    if index is None:
        return UserError(f"{object_label(obj)} (#{obj.id}, made during play): {phase}(): {exc}")
    from game.core.levelcheck import Issue

    path = getattr(world, "level_path", None)
    issue = Issue(str(path or "<level>"), level_line(path, index) if path else None,
                  f"objects[{index}]", f"{object_label(obj)}: {phase}(): {exc}")
    return UserError(str(issue))


def spec_failure(world, hook: str, exc: BaseException, func=None) -> PluginError:
    """The error for one of the game's spec hooks (``setup``, ``hud``, ``score``, rules)."""
    module = getattr(func, "__module__", None)
    return describe_failure(getattr(world, "level_path", None), getattr(world, "game", "?"),
                            "", hook, exc, module)


def failed_object(exc: BaseException, *loops):
    """(object, method name) of the game object whose method one of the engine's
    ``loops`` (code objects) called when ``exc`` was raised, or (None, None): then the
    fault is the engine's, and its traceback should be seen."""
    from game.core.gameobject import GameObject

    tb, found = exc.__traceback__, None
    while tb is not None:  # the deepest frame that runs one of the loops
        if tb.tb_frame.f_code in loops:
            found = tb
        tb = tb.tb_next
    callee = found.tb_next if found is not None else None
    if callee is None:
        return None, None
    code, local = callee.tb_frame.f_code, callee.tb_frame.f_locals
    first = None  # the method's first argument: the object it was called on
    if code.co_argcount:
        first = local.get(code.co_varnames[0])
    elif code.co_flags & 0x04:  # CO_VARARGS: a wrapper taking *args
        args = local.get(code.co_varnames[code.co_kwonlyargcount])
        first = args[0] if isinstance(args, tuple) and args else None
    if isinstance(first, GameObject):
        return first, code.co_name
    return None, None

def ran(exc: BaseException, func) -> bool:
    """Whether ``func`` (a game's hook) is on ``exc``'s traceback: it raised, or below it."""
    code = getattr(func, "__code__", None)
    if code is None:  # a callable object (rules with state): its __call__
        call = vars(type(func)).get("__call__")
        code = getattr(call, "__code__", None)
    tb = exc.__traceback__
    while tb is not None:
        if tb.tb_frame.f_code is code:
            return True
        tb = tb.tb_next
    return False


def game_failure(world, exc: BaseException, *loops) -> PluginError | None:
    """The PluginError for ``exc`` if a game object's method (called from one of the
    engine's ``loops``) or the spec's HUD raised it; None: the engine's own fault."""
    obj, phase = failed_object(exc, *loops)
    if obj is not None:
        return object_failure(world, obj, phase, exc)
    hud = getattr(getattr(world, "spec", None), "hud", None)
    if hud is not None and ran(exc, hud):
        return spec_failure(world, "hud", exc, hud)
    return None
