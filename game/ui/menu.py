"""Menus as data: a title, items, a selection; drawn with the HUD, driven by commands.

Every device becomes the same few commands (``up``, ``down``, ``left``, ``right``,
``enter``, ``back``): :func:`command_of` maps keys, gamepad hats, sticks and
buttons, and the mouse wheel onto them; the mouse also hovers (selects) and clicks
(enter) through the item rectangles of the last draw. An item is a label (text or
a function giving it) with what Enter, Left and Right do.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

TITLE_SIZE = 44  # pixels
ITEM_SIZE = 26  # pixels
LINE_SIZE = 20  # pixels, the lines under the title
ITEM_GAP = 8  # pixels between items
PANEL_ALPHA = 0.7  # how dark the panel behind a menu is
BORDER = (1.0, 0.85, 0.3, 0.5)
MARGIN = 10  # pixels kept free at the window's sides
MIN_SIZE = 12  # pixels, the smallest a line is shrunk to
TEXT = (0.92, 0.92, 0.92, 1.0)
SELECTED = (1.0, 0.9, 0.35, 1.0)
DISABLED = (0.5, 0.5, 0.5, 1.0)
HIGHLIGHT = (1.0, 0.85, 0.3, 0.18)
STICK_THRESHOLD = 0.6  # a stick past this counts as one press of a direction
ARM_PIXELS = 4  # pixels the mouse must move from where it was when the menu opened
SETTLE_FRAMES = 3  # frames after opening whose motion events only move that anchor

KEYS = {
    "up": "up", "w": "up", "down": "down", "s": "down",
    "left": "left", "a": "left", "right": "right", "d": "right",
    "return": "enter", "enter": "enter", "space": "enter",
    "escape": "back", "backspace": "back",
}
PAD_BUTTONS = {0: "enter", 1: "back", 7: "enter"}  # 7: Start (in the pause menu it resumes)


@dataclass
class Item:
    """One menu line; ``label`` may be a function so values stay current."""

    label: str | Callable[[], str]
    on_enter: Callable | None = None
    on_left: Callable | None = None
    on_right: Callable | None = None
    enabled: bool = True

    def text(self) -> str:
        return self.label() if callable(self.label) else self.label


@dataclass
class Menu:
    """A screen of items; ``on_back`` runs for Esc (none: Esc does nothing)."""

    title: str
    items: list[Item]
    on_back: Callable | None = None
    lines: list[str] | Callable[[], list[str]] = field(default_factory=list)
    selected: int = 0
    rects: list[tuple[float, float, float, float]] = field(default_factory=list)
    on_left: Callable | None = None  # Left and Right on an item that has none of its own
    on_right: Callable | None = None
    anchor: tuple[float, float] | None = None  # the mouse when it opened (pixels)
    opened_frame: int = 0  # the play loop's frame count when it opened
    armed: bool = False  # the mouse moved while it was open: hovering selects

    def __post_init__(self):
        if self.items and not self.items[self.selected].enabled:
            self.move(1)

    def text_lines(self) -> list[str]:
        return self.lines() if callable(self.lines) else list(self.lines)

    def move(self, step: int) -> None:
        """Select the next enabled item up (-1) or down (+1), wrapping."""
        n = len(self.items)
        for k in range(1, n + 1):
            i = (self.selected + step * k) % n
            if self.items[i].enabled:
                self.selected = i
                return

    def command(self, cmd: str) -> None:
        """Carry out one command."""
        if cmd == "up":
            self.move(-1)
        elif cmd == "down":
            self.move(1)
        elif cmd == "back":
            if self.on_back is not None:
                self.on_back()
        elif self.items:
            item = self.items[self.selected]
            if not item.enabled:
                return
            action = {"enter": item.on_enter or item.on_right,
                      "left": item.on_left or self.on_left,
                      "right": item.on_right or self.on_right}.get(cmd)
            if action is not None:
                action()

    def item_at(self, pos) -> int | None:
        x, y = pos
        for i, (rx, ry, rw, rh) in enumerate(self.rects):
            if rx <= x <= rx + rw and ry <= y <= ry + rh and self.items[i].enabled:
                return i
        return None

    def opened(self, mouse_pos, frame: int) -> None:
        """The menu is shown now with the mouse at ``mouse_pos``: hovering waits."""
        self.anchor = tuple(mouse_pos) if mouse_pos is not None else None
        self.opened_frame = frame
        self.armed = False

    def mouse_moved(self, pos, frame: int) -> None:
        """A motion event: select by hovering once the mouse really moved."""
        if not self.armed:
            settling = frame - self.opened_frame < SETTLE_FRAMES
            if self.anchor is None or settling:
                self.anchor = tuple(pos)
                return
            dx, dy = pos[0] - self.anchor[0], pos[1] - self.anchor[1]
            if dx * dx + dy * dy < ARM_PIXELS * ARM_PIXELS:
                return
            self.armed = True
        self.hover(pos)

    def hover(self, pos) -> None:
        i = self.item_at(pos)
        if i is not None:
            self.selected = i

    def click(self, pos) -> bool:
        """A left click: Enter on the item under the mouse."""
        i = self.item_at(pos)
        if i is None:
            return False
        self.selected = i
        self.command("enter")
        return True

    def draw(self, renderer, size, measure=None) -> None:
        """A dark panel, the title, the lines, the items (the selected one lit).

        Every line is centred and shrunk until it fits the window's width.
        ``measure(text, px) -> (w, h)`` defaults to the renderer's.
        """
        w, h = size
        measure = measure or renderer.hud_text_size

        def fit(text, px):
            while px > MIN_SIZE and measure(text, px)[0] > w - 2 * MARGIN:
                px -= 1
            return px

        lines = [(t, fit(t, LINE_SIZE)) for t in self.text_lines()]
        texts = [(it.text(), fit(it.text(), ITEM_SIZE)) for it in self.items]
        title = (self.title, fit(self.title, TITLE_SIZE))
        item_h = measure("Ag", ITEM_SIZE)[1]
        title_h = measure(*title)[1]
        line_h = measure("Ag", LINE_SIZE)[1]
        total = title_h + 16 + len(lines) * (line_h + 4) + 16 + len(texts) * (item_h + ITEM_GAP)
        widest = max([measure(t, px)[0] for t, px in [title, *lines, *texts]] + [200])
        panel_w = min(w, widest + 80)
        top = max(0, (h - total) // 2)
        renderer.hud_rect((w - panel_w) / 2, top - 20, panel_w, min(h, total + 40),
                          (0.0, 0.0, 0.0, PANEL_ALPHA))
        renderer.hud_rect((w - panel_w) / 2, top - 20, panel_w, min(h, total + 40),
                          BORDER, filled=False)

        def centred(text, px, y, color):
            renderer.hud_text(max(0, (w - measure(text, px)[0]) // 2), y, text, color, px)

        centred(*title, top, SELECTED)
        y = top + title_h + 16
        for t, px in lines:
            centred(t, px, y, TEXT)
            y += line_h + 4
        y += 16
        self.rects = []
        for i, (t, px) in enumerate(texts):
            rect = ((w - panel_w) / 2 + 10, y - ITEM_GAP / 2, panel_w - 20, item_h + ITEM_GAP)
            self.rects.append(rect)
            if i == self.selected:
                renderer.hud_rect(*rect, HIGHLIGHT)
            color = SELECTED if i == self.selected else TEXT
            centred(t, px, y, color if self.items[i].enabled else DISABLED)
            y += item_h + ITEM_GAP


def command_of(pygame, event, stick: dict) -> str | None:
    """The menu command an event means, or None. ``stick`` keeps each pad axis's
    last direction so that a held stick is one press, not one per event."""
    if event.type == pygame.KEYDOWN:
        return KEYS.get(pygame.key.name(event.key))
    if event.type == pygame.JOYBUTTONDOWN:
        return PAD_BUTTONS.get(event.button)
    if event.type == pygame.JOYHATMOTION:
        x, y = event.value
        return "up" if y > 0 else "down" if y < 0 else "left" if x < 0 else "right" if x > 0 \
            else None
    if event.type == pygame.JOYAXISMOTION and event.axis in (0, 1):
        side = 0 if abs(event.value) < STICK_THRESHOLD else (1 if event.value > 0 else -1)
        key = (getattr(event, "instance_id", 0), event.axis)
        if side == stick.get(key, 0):
            return None
        stick[key] = side
        if side == 0:
            return None
        if event.axis == 1:
            return "down" if side > 0 else "up"
        return "right" if side > 0 else "left"
    if event.type == pygame.MOUSEWHEEL:
        return "up" if event.y > 0 else "down" if event.y < 0 else None
    return None
