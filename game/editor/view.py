"""How the editor draws: the grid, objects and their labels, paths, palette, inspector.

:class:`EditorView` is the drawing half of :class:`game.editor.app.EditorApp` (which
adds the events); it reads the app's model, camera and state and draws into its
surface with pygame's 2D calls.
"""

from __future__ import annotations

import math
import zlib

import pygame

from game.editor.tools import grid_step, place_labels

PALETTE_W = 150  # pixels, the kinds column on the left
INSPECTOR_W = 300  # pixels, the parameters column on the right
STATUS_H = 24  # pixels, the bottom line
ROW_H = 22  # pixels, one palette or inspector row
KEY_SIZE = 5  # pixels, half the side of a path key's square
BG = (18, 20, 28)
PANEL = (34, 37, 48)
TEXT = (220, 222, 230)
DIM = (140, 144, 160)
SELECT = (255, 220, 60)
PATH = (90, 200, 255)
HULL = (110, 120, 150)  # a bezier path's control polygon
ERROR = (255, 110, 100)
WARN = (255, 190, 90)
def kind_color(kind: str) -> tuple[int, int, int]:
    """A stable, bright colour per kind."""
    h = zlib.crc32(kind.encode())
    return 80 + h % 160, 80 + (h >> 8) % 160, 80 + (h >> 16) % 160


class EditorView:
    """Drawing methods over ``self.model``, ``self.camera`` and ``self.surface``."""

    def text(self, text, pos, color=TEXT) -> None:
        self.surface.blit(self.font.render(text, True, color), pos)

    def draw(self) -> None:
        s, cam = self.surface, self.camera
        s.fill(BG)
        s.set_clip(pygame.Rect(cam.viewport))
        self.draw_grid()
        for i in range(len(self.model.level.objects)):
            self.draw_object(i)
        for i in range(len(self.model.level.objects)):
            for field in self.model.path_fields(i):
                self.draw_path(i, field)
        self.draw_labels()
        s.set_clip(None)
        self.draw_palette()
        self.draw_inspector()
        self.draw_status()

    def draw_grid(self) -> None:
        cam = self.camera
        xmin, ymin, xmax, ymax = cam.window
        step = grid_step(cam.scale)  # units; lines >= GRID_PX apart
        vx, vy, w, h = cam.viewport
        for k in range(math.floor(xmin / step), math.ceil(xmax / step) + 1):
            sx, _ = cam.world_to_screen(k * step, 0)
            color = (70, 70, 90) if k == 0 else (38, 41, 54)
            pygame.draw.line(self.surface, color, (sx, vy), (sx, vy + h))
        for k in range(math.floor(ymin / step), math.ceil(ymax / step) + 1):
            _, sy = cam.world_to_screen(0, k * step)
            color = (70, 70, 90) if k == 0 else (38, 41, 54)
            pygame.draw.line(self.surface, color, (vx, sy), (vx + w, sy))
        snapping = "  snap on (G)" if self.snapping else ""
        self.text(f"grid {step:g} units{snapping}", (vx + 6, vy + h - 20),
                  SELECT if self.snapping else DIM)

    def draw_object(self, i: int) -> None:
        p = self.model.params(i)
        x, y, r = self.model.footprint(i)
        sx, sy = self.camera.world_to_screen(x, y)
        radius = max(4, r * self.camera.scale)
        color = kind_color(p.kind)
        tint = getattr(p, "color", None)  # the object's own colour, where its kind has one
        if isinstance(tint, tuple) and len(tint) == 3 and all(0 <= c <= 1 for c in tint):
            color = tuple(int(60 + 195 * c) for c in tint)
        pygame.draw.circle(self.surface, tuple(c // 3 for c in color), (sx, sy), radius)
        pygame.draw.circle(self.surface, color, (sx, sy), radius, 2)
        if i == self.model.selection:
            pygame.draw.circle(self.surface, SELECT, (sx, sy), radius + 4, 2)

    def label_rects(self) -> list[tuple[int, str, pygame.Rect | None]]:
        """(object index, label, where it goes or None), the selection's placed first."""
        n = len(self.model.level.objects)
        order = sorted(range(n), key=lambda i: i != self.model.selection)
        boxes, sizes, texts = [], [], []
        for i in order:
            p = self.model.params(i)
            x, y, r = self.model.footprint(i)
            sx, sy = self.camera.world_to_screen(x, y)
            boxes.append((sx, sy, max(4, r * self.camera.scale)))
            texts.append(p.name or p.kind)
            sizes.append(self.font.size(texts[-1]))
        rects = place_labels(boxes, sizes)
        return list(zip(order, texts, rects, strict=True))

    def draw_labels(self) -> None:
        for i, label, rect in self.label_rects():
            if rect is not None:
                self.text(label, rect.topleft, SELECT if i == self.model.selection else TEXT)

    def draw_path(self, i: int, field: str) -> None:
        points = self.model.path_points(i, field)
        if len(points) < 2:
            return
        screen = [self.camera.world_to_screen(x, y) for x, y in points]
        selected = i == self.model.selection
        hull = [self.camera.world_to_screen(x, y) for x, y in self.model.control_polygon(i, field)]
        if len(hull) >= 2:  # a bezier's keys pull the curve from off it: show what pulls
            pygame.draw.lines(self.surface, HULL if selected else (50, 60, 80), False, hull, 1)
        pygame.draw.lines(self.surface, PATH if selected else (60, 110, 140), False, screen, 2)
        path = self.model.path_of(i, field)
        if selected:
            self.text(path.curve, (screen[0][0] + 7, screen[0][1] - 16), DIM)
        for k, key in enumerate(path.keys):
            sx, sy = self.camera.world_to_screen(*key.position[:2])
            rect = pygame.Rect(0, 0, 2 * KEY_SIZE, 2 * KEY_SIZE)
            rect.center = (int(sx), int(sy))
            pygame.draw.rect(self.surface, SELECT if selected else PATH, rect, 0 if k else 2)
            if selected:
                self.text(f"{key.time:g}s", (sx + 7, sy + 2), DIM)

    def draw_palette(self) -> None:
        pygame.draw.rect(self.surface, PANEL, (0, 0, PALETTE_W, self.surface.get_height()))
        self.text(f"{self.model.level.header.game}: add", (10, 12), DIM)
        for i, kind in enumerate(self.palette()):
            rect = self.palette_rect(i)
            active = self.mode == "add" and self.adding == kind
            pygame.draw.rect(self.surface, SELECT if active else kind_color(kind), rect, 2)
            self.text(kind, (rect.x + 8, rect.y + 4))

    def draw_inspector(self) -> None:
        w, h = self.surface.get_size()
        x0 = w - INSPECTOR_W
        pygame.draw.rect(self.surface, PANEL, (x0, 0, INSPECTOR_W, h))
        self._param_rows = []
        i = self.model.selection
        y = 12
        if i is None:
            self.text("nothing selected", (x0 + 10, y), DIM)
        else:
            p = self.model.params(i)
            self.text(f"objects[{i}]  {p.kind}  {p.name or ''}", (x0 + 10, y), SELECT)
            y += ROW_H + 6
            for key, value in self.model.param_rows(i):
                rect = pygame.Rect(x0 + 6, y - 2, INSPECTOR_W - 12, ROW_H)
                self._param_rows.append((rect, key))
                if self.editing and self.editing[0] == key:
                    pygame.draw.rect(self.surface, SELECT, rect, 1)
                    if self.edit_fresh:  # selected: the first key typed replaces it
                        label = f"{key}  "
                        lx = x0 + 10 + self.font.size(label)[0]
                        sel = pygame.Rect(lx - 1, y - 1, self.font.size(self.editing[1])[0] + 2,
                                          ROW_H - 4)
                        pygame.draw.rect(self.surface, (70, 80, 120), sel)
                    self.text(f"{key}  {self.editing[1]}_", (x0 + 10, y), SELECT)
                else:
                    shown = value if len(value) < 28 else value[:25] + "..."
                    self.text(f"{key}  {shown}", (x0 + 10, y), DIM if value == "none" else TEXT)
                y += ROW_H
            for field in self.model.path_fields(i):
                path = self.model.path_of(i, field)
                n = len(path.keys) if path else 0
                self.text(f"{field}: {n} keys (P: edit)", (x0 + 10, y), PATH)
                y += ROW_H
        help_lines = [
            "click: select / drag: move",
            "click a key above to edit it",
            "palette, then click: add",
            "P: path mode, right-click key: delete",
            "wheel: zoom  right-drag: pan  F: fit",
            "G: grid snap  F5: play-test",
            "Del: delete  Ctrl+Z/Y: undo/redo",
            "Ctrl+S: save  Ctrl+Q: quit",
        ]
        for k, line in enumerate(help_lines):
            self.text(line, (x0 + 10, h - STATUS_H - 10 - (len(help_lines) - k) * 18), DIM)

    def draw_status(self) -> None:
        w, h = self.surface.get_size()
        pygame.draw.rect(self.surface, (10, 11, 16), (0, h - STATUS_H, w, STATUS_H))
        flag = " *" if self.model.dirty else ""
        mode = self.mode.upper() + (f" {self.adding}" if self.adding else "")
        self.text(f"{mode}{flag}", (8, h - STATUS_H + 4), SELECT)
        color = ERROR if self.message_is_error else TEXT
        message = self.message if len(self.message) < 150 else self.message[:147] + "..."
        self.text(message, (110, h - STATUS_H + 4), color)
