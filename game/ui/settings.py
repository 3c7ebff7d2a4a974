"""The player's options: volumes, bindings, mouse, display; a small TOML file.

Stored as ``settings.toml`` in the user config folder (:func:`game.ui.paths.config_dir`),
written atomically (``game.core.files``). A file that cannot be read as options (not
TOML, too big, not a file) gives one warning line and the defaults; a file with bad
values (a wrong type, a number that is not finite or past a million, an odd key name)
gives one warning line and the default for each bad option, the others as written.
Either way the file is left alone until the player saves from the options menu, so
a hand edit with a typo is not wiped by merely starting the game. Unknown keys are
ignored (a newer version may have written them); numbers out of range are clamped.

Bindings are per game and action (``[keys.space] fire = ["space", "pad 0"]``), plus
the ``menu`` actions every game shares; each game's actions and default keys come
from its spec (``GameSpec.controls``), so an installed game's controls are rebound
like the built-in games'. The bindings of a game that is not installed now are kept
as they were written, so uninstalling a game for a while loses nothing. Key names
are pygame's, gamepad buttons ``pad N``, mouse buttons ``mouse N``.

``mouse_steers`` (the mouse turns games whose ``controls.mouse`` is ``"steer"``) was
called ``space_mouse`` before; a file that says ``space_mouse`` still works.
"""

from __future__ import annotations

import sys
import tomllib
from dataclasses import dataclass, field, fields
from pathlib import Path

from game.ui.paths import config_dir

FILE_NAME = "settings.toml"
MAX_BYTES = 256 * 1024  # bytes; an options file the game writes is under 2 KB
SENSITIVITY_RANGE = (0.1, 5.0)  # multiples of the default mouse speed
MOUSE_RAD_PER_PIXEL = 0.0025  # rad of view turn per pixel of mouse motion at sensitivity 1
MENU_KEYS = {"pause": ["escape", "p", "pad 7"]}  # pad 7: Start on XInput-style pads


OLD_NAMES = {"space_mouse": "mouse_steers"}  # option names older files may use


def default_keys() -> dict[str, dict[str, list[str]]]:
    """Game -> action -> keys: every installed game's defaults (its spec's controls),
    and the menu's."""
    from game.core.registry import games

    out = {name: spec.controls.default_keys() for name, spec in sorted(games().items())
           if spec.controls.actions}
    out["menu"] = {a: list(k) for a, k in MENU_KEYS.items()}
    return out


@dataclass
class Settings:
    """The options; volumes are 0 to 1."""

    master_volume: float = 0.8
    music_volume: float = 0.6
    effects_volume: float = 0.8
    mute: bool = False
    mouse_sensitivity: float = 1.0
    invert_y: bool = False
    mouse_steers: bool = True  # the mouse turns the games whose controls.mouse is "steer"
    fullscreen: bool = False
    show_fps: bool = False
    keys: dict[str, dict[str, list[str]]] = field(default_factory=default_keys)

    @property
    def space_mouse(self) -> bool:
        """Deprecated name of :attr:`mouse_steers`."""
        _deprecated("space_mouse")
        return self.mouse_steers

    @space_mouse.setter
    def space_mouse(self, value: bool) -> None:
        _deprecated("space_mouse")
        self.mouse_steers = value

    # -- derived -------------------------------------------------------------------
    def volume(self, channel: str) -> float:
        """Effective volume of ``"music"`` or ``"effects"``: 0 when muted."""
        if self.mute:
            return 0.0
        return self.master_volume * getattr(self, f"{channel}_volume")

    def mouse_rad_per_pixel(self) -> float:
        return MOUSE_RAD_PER_PIXEL * self.mouse_sensitivity

    def to_toml(self) -> str:
        import tomlkit

        doc = tomlkit.document()
        doc.add(tomlkit.comment("retro3d options; the game rewrites this file when you save"))
        for f in fields(self):
            if f.name != "keys":
                doc[f.name] = getattr(self, f.name)
        keys = tomlkit.table()
        for game, actions in self.keys.items():
            t = tomlkit.table()
            for action, names in actions.items():
                t[action] = list(names)
            keys[game] = t
        doc["keys"] = keys
        return tomlkit.dumps(doc)


def _deprecated(old: str) -> None:
    import warnings

    warnings.warn(f"Settings.{old} is deprecated; use Settings.{OLD_NAMES[old]}",
                  DeprecationWarning, stacklevel=3)


class SettingsError(ValueError):
    """A settings file that is not usable; the message names the field."""


HUGE = 1e6  # a number past this (or not finite) is not a slider pushed too far: it is bad
MAX_KEY_NAMES = 8  # keys bound to one action
MAX_KEY_CHARS = 32  # characters of one key name ("left shift", "pad 10")


def _number(name: str, value, low: float, high: float) -> float:
    """A number clamped into [low, high]; SettingsError for what is no usable number.

    Compared before any float(): an integer of 400 digits would overflow it.
    """
    from game.core.levelmsg import show

    if isinstance(value, bool) or not isinstance(value, int | float):
        raise SettingsError(f"{name}: expected a number, got {show(value)}")
    if not -HUGE <= value <= HUGE:  # also false for nan
        raise SettingsError(f"{name}: expected a number from {low:g} to {high:g}, "
                            f"got {show(value)}")
    return min(high, max(low, float(value)))


def _key_names(where: str, names) -> list[str]:
    if not isinstance(names, list) or len(names) > MAX_KEY_NAMES or not all(
        isinstance(n, str) and 0 < len(n) <= MAX_KEY_CHARS and n.isprintable() for n in names
    ):
        raise SettingsError(f"{where}: expected up to {MAX_KEY_NAMES} key names")
    return list(names)


def parse(text: str, problems: list[str] | None = None) -> Settings:
    """Options from TOML text.

    Text that is not TOML raises SettingsError. A bad field (a wrong type, a number
    that is huge or not finite, an odd key name) raises it too, unless ``problems``
    is a list: then the field keeps its default, its problem is appended, and every
    other field is read.
    """
    from game.core.levelmsg import scan_keys

    scan = scan_keys(text, 10_000, 8, 10_000)  # tomllib itself would take gigabytes
    if scan.long_line or scan.deep_key or scan.prefixes_line:
        raise SettingsError("a line or a dotted key too long for an options file")
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise SettingsError(f"not TOML ({exc})") from None
    except (RecursionError, ValueError):  # [[[[... or an integer of 5,000 digits
        raise SettingsError("not TOML (nested too deeply, or a number too long)") from None

    def bad(exc: SettingsError) -> None:
        if problems is None:
            raise exc
        problems.append(str(exc))

    s = Settings()
    for old, new in OLD_NAMES.items():
        if old in data and new not in data:
            data[new] = data[old]
    for f in fields(Settings):
        if f.name not in data or f.name == "keys":
            continue
        value, default = data[f.name], getattr(s, f.name)
        try:
            if isinstance(default, bool):
                if not isinstance(value, bool):
                    from game.core.levelmsg import show

                    raise SettingsError(f"{f.name}: expected true or false, got {show(value)}")
            else:
                low, high = SENSITIVITY_RANGE if f.name == "mouse_sensitivity" else (0.0, 1.0)
                value = _number(f.name, value, low, high)
        except SettingsError as exc:
            bad(exc)
            continue
        setattr(s, f.name, value)
    keys = data.get("keys", {})
    if not isinstance(keys, dict):
        bad(SettingsError("keys: expected a table of games"))
        keys = {}
    for game, actions in keys.items():
        if not isinstance(actions, dict):
            bad(SettingsError(f"keys.{game}: expected a table of actions"))
            continue
        known = game in s.keys  # a game not installed now: its bindings are kept as written
        for action, names in actions.items():
            if known and action not in s.keys[game]:
                continue
            try:
                s.keys.setdefault(game, {})[action] = _key_names(f"keys.{game}.{action}", names)
            except SettingsError as exc:
                bad(exc)
    return s


@dataclass
class Store:
    """The settings and the file they came from; ``save()`` writes them back atomically."""

    settings: Settings
    path: Path
    problem: str | None = None  # why the file was not used, if it was not

    @classmethod
    def load(cls, path: Path | None = None, warn=None) -> Store:
        """Read the file; missing means defaults, bad means defaults and one warning line."""
        path = Path(path) if path is not None else config_dir() / FILE_NAME
        warn = warn or (lambda line: print(line, file=sys.stderr))
        from game.core.errors import escape_controls
        from game.core.files import read_bounded

        try:
            text = read_bounded(path, MAX_BYTES).decode("utf-8-sig")
        except FileNotFoundError:
            return cls(Settings(), path)
        except (OSError, ValueError) as exc:  # ValueError: too big, a pipe, not UTF-8
            problem = f"cannot read ({exc})"
        else:
            bad: list[str] = []
            try:
                found = parse(text, bad)
            except SettingsError as exc:
                problem = str(exc)
            else:
                if not bad:
                    return cls(found, path)
                more = f" (and {len(bad) - 1} more)" if len(bad) > 1 else ""
                warn(escape_controls(f"warning: {path}: {bad[0]}{more}; using the default "
                                     "for each bad option (the file is kept until you "
                                     "save the options)"))
                return cls(found, path, bad[0])
        warn(escape_controls(f"warning: {path}: {problem}; using the default options "
                             "(the file is kept until you save the options)"))
        return cls(Settings(), path, problem)

    def save(self) -> str | None:
        """Write the options; returns an error line instead of raising (a menu shows it)."""
        from game.core.files import atomic_write_text

        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            atomic_write_text(self.path, self.settings.to_toml())
        except OSError as exc:
            return f"{self.path}: cannot save the options ({exc.strerror or exc})"
        self.problem = None
        return None
