"""The player's options: volumes, bindings, mouse, display; a small TOML file.

Stored as ``settings.toml`` in the user config folder (:func:`game.ui.paths.config_dir`),
written atomically (``game.core.files``). A file that cannot be read as options (not
TOML, a value of the wrong type) gives one warning line and the defaults; it is then
left alone until the player saves from the options menu, so a hand edit with a typo
is not wiped by merely starting the game. Unknown keys are ignored (a newer version
may have written them); numbers out of range are clamped.

Bindings are per game and action (``[keys.space] fire = ["space", "pad 0"]``), plus
the ``menu`` actions both games share. Key names are pygame's, gamepad buttons
``pad N``, mouse buttons ``mouse N``.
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


def default_keys() -> dict[str, dict[str, list[str]]]:
    """Game -> action -> keys: the avatars' own defaults, and the menu's."""
    from game.space.avatar import DEFAULT_KEYS as SPACE
    from game.troll.avatar import DEFAULT_KEYS as TROLL

    def copy(d):
        return {a: list(k) for a, k in d.items()}

    return {"space": copy(SPACE), "troll": copy(TROLL), "menu": copy(MENU_KEYS)}


@dataclass
class Settings:
    """The options; volumes are 0 to 1."""

    master_volume: float = 0.8
    music_volume: float = 0.6
    effects_volume: float = 0.8
    mute: bool = False
    mouse_sensitivity: float = 1.0
    invert_y: bool = False
    space_mouse: bool = True  # the mouse steers the ship
    fullscreen: bool = False
    show_fps: bool = False
    keys: dict[str, dict[str, list[str]]] = field(default_factory=default_keys)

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


class SettingsError(ValueError):
    """A settings file that is not usable; the message names the field."""


def parse(text: str) -> Settings:
    """Options from TOML text; SettingsError on a bad file."""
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
    s = Settings()
    for f in fields(Settings):
        if f.name not in data or f.name == "keys":
            continue
        value, default = data[f.name], getattr(s, f.name)
        if isinstance(default, bool):
            if not isinstance(value, bool):
                raise SettingsError(f"{f.name}: expected true or false, got {value!r}")
        elif isinstance(value, bool) or not isinstance(value, int | float):
            raise SettingsError(f"{f.name}: expected a number, got {value!r}")
        else:
            low, high = SENSITIVITY_RANGE if f.name == "mouse_sensitivity" else (0.0, 1.0)
            value = min(high, max(low, float(value)))
        setattr(s, f.name, value)
    keys = data.get("keys", {})
    if not isinstance(keys, dict):
        raise SettingsError("keys: expected a table of games")
    for game, actions in keys.items():
        if game not in s.keys:
            continue
        if not isinstance(actions, dict):
            raise SettingsError(f"keys.{game}: expected a table of actions")
        for action, names in actions.items():
            if action not in s.keys[game]:
                continue
            if not isinstance(names, list) or not all(
                isinstance(n, str) and 0 < len(n) <= 32 for n in names
            ) or len(names) > 8:
                raise SettingsError(f"keys.{game}.{action}: expected up to 8 key names")
            s.keys[game][action] = list(names)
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
        from game.core.files import read_bounded

        try:
            text = read_bounded(path, MAX_BYTES).decode("utf-8-sig")
        except FileNotFoundError:
            return cls(Settings(), path)
        except (OSError, ValueError) as exc:  # ValueError: too big, a pipe, not UTF-8
            problem = f"cannot read ({exc})"
        else:
            try:
                return cls(parse(text), path)
            except SettingsError as exc:
                problem = str(exc)
        warn(f"warning: {path}: {problem}; using the default options "
             "(the file is kept until you save the options)")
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
