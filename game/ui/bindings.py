"""Physical keys -> the key names the avatar reads, from the player's bindings.

The simulation sees only the avatar's own key names (the first key of each action:
``"up"`` for thrust), whatever the player pressed, so a recording is independent of
the options and replays the same on any machine. A key that belongs to the avatar's
actions but is no longer bound to one (``up`` after thrust moved to ``i``) is
swallowed; any other key passes through unchanged.
"""

from __future__ import annotations


def event_name(pygame, event) -> str | None:
    """The binding name of a press: pygame's key name, ``pad N`` or ``mouse N``."""
    if event.type in (pygame.KEYDOWN, pygame.KEYUP):
        return pygame.key.name(event.key)
    if event.type in (pygame.JOYBUTTONDOWN, pygame.JOYBUTTONUP):
        return f"pad {event.button}"
    if event.type in (pygame.MOUSEBUTTONDOWN, pygame.MOUSEBUTTONUP):
        return f"mouse {event.button}"
    return None


def is_pad(name: str) -> bool:
    return name.startswith("pad ")


def rebind(names: list[str], pressed: str) -> list[str]:
    """The action's keys after the player pressed ``pressed`` for it.

    A keyboard key (or mouse button) replaces the keyboard and mouse keys; a pad
    button replaces the pad buttons, so one rebinding never unbinds the other device.
    """
    keep = [n for n in names if is_pad(n) != is_pad(pressed)]
    return [pressed, *[n for n in keep if n != pressed]]


def holder(keys: dict, group: str, action: str, name: str) -> tuple[str, str] | None:
    """(group, action) of another action that ``name`` is bound to: one of the same
    game, or the menu's (its pause key works in play too); None when it is free."""
    for g in (group, "menu"):
        for other, names in keys.get(g, {}).items():
            if (g, other) != (group, action) and name in names:
                return g, other
    return None


class Binder:
    """Maps a physical key name to the avatar key names it stands for."""

    def __init__(self, avatar_keys: dict[str, list[str]], bound: dict[str, list[str]]):
        self.map: dict[str, list[str]] = {}
        for action, names in avatar_keys.items():
            if not names:
                continue
            canonical = names[0]
            for key in bound.get(action, names):
                self.map.setdefault(key, [])
                if canonical not in self.map[key]:
                    self.map[key].append(canonical)
        self.avatar_keys = {k for names in avatar_keys.values() for k in names}

    def keys_for(self, name: str) -> list[str]:
        """The avatar keys that ``name`` presses (maybe none)."""
        if name in self.map:
            return self.map[name]
        return [] if name in self.avatar_keys else [name]
