"""The editor's window: pygame 2D drawing over :class:`~game.editor.model.EditorModel`.

Mouse states as in the seed's 2D editor: PICK (press on an object selects it and
starts MOVE; on empty ground starts a pan), ADD (a kind chosen in the palette: the
next click places it) and PATH (clicks append keys to the selected object's path,
dragging a key moves it and the curve follows live). Picking draws every object and
path key in a unique colour into an offscreen surface and reads the pixel under the
cursor, so what is picked is exactly what is drawn.

Keys: Ctrl+Z undo, Ctrl+Y (or Ctrl+Shift+Z) redo, Ctrl+S save, Delete remove the
selection (or a path key under the cursor in PATH mode), P path mode, F fit the
view, wheel zoom, right or middle drag pan, Esc cancel, Ctrl+Q quit.
"""

from __future__ import annotations

import math
import os
import zlib
from pathlib import Path

import pygame

from game.core.errors import UserError
from game.editor.camera import Camera2D
from game.editor.model import EditorModel

SIZE = (1200, 760)  # pixels, the window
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


def kind_color(kind: str) -> tuple[int, int, int]:
    """A stable, bright colour per kind."""
    h = zlib.crc32(kind.encode())
    return 80 + h % 160, 80 + (h >> 8) % 160, 80 + (h >> 16) % 160


def encode_id(n: int) -> tuple[int, int, int]:
    """Pick colour of item n (0 is the background)."""
    return (n >> 16) & 255, (n >> 8) & 255, n & 255


def decode_id(color) -> int:
    return (color[0] << 16) | (color[1] << 8) | color[2]


class EditorApp:
    """The editor's front end; ``handle(event)`` and ``draw()`` work on any surface."""

    def __init__(self, model: EditorModel, surface: pygame.Surface):
        self.model = model
        self.surface = surface
        w, h = surface.get_size()
        self.camera = Camera2D((PALETTE_W, 0, w - PALETTE_W - INSPECTOR_W, h - STATUS_H))
        self.camera.fit(*model.bounds())
        self.font = pygame.font.Font(None, 20)
        self.mode = "pick"  # pick, add, path
        self.adding: str | None = None
        self.drag = None  # ("move", dx, dy) | ("key", i, field, k) | ("pan",)
        self.path_field: str | None = None
        self.editing: tuple[str, str] | None = None  # (key, text typed so far)
        self.edit_fresh = False  # the old value is shown selected: typing replaces it
        self.message = f"{model.path}: {len(model.level.objects)} objects"
        self.message_is_error = False
        self.quit_requested = False
        self.running = True
        self.mouse = (0, 0)
        self._param_rows: list[tuple[pygame.Rect, str]] = []

    # -- helpers -----------------------------------------------------------------
    def say(self, text: str, error: bool = False) -> None:
        self.message, self.message_is_error = text, error

    def attempt(self, action, *args) -> bool:
        """Run an edit; a refused one shows its message instead of changing anything."""
        try:
            action(*args)
            return True
        except UserError as exc:
            self.say(str(exc), error=True)
            return False

    def palette_rect(self, i: int) -> pygame.Rect:
        return pygame.Rect(8, 36 + i * (ROW_H + 4), PALETTE_W - 16, ROW_H)

    def items(self) -> list:
        """Pickable items in drawing order: ("object", i) then ("key", i, field, k)."""
        out = [("object", i) for i in range(len(self.model.level.objects))]
        for i in range(len(self.model.level.objects)):
            for field in self.model.path_fields(i):
                path = self.model.path_of(i, field)
                out += [("key", i, field, k) for k in range(len(path.keys) if path else 0)]
        return out

    def pick_buffer(self) -> tuple[pygame.Surface, list]:
        """The offscreen picking image: item n drawn in colour encode_id(n + 1)."""
        buf = pygame.Surface(self.surface.get_size())
        buf.fill((0, 0, 0))
        items = self.items()
        for n, item in enumerate(items):
            color = encode_id(n + 1)
            if item[0] == "object":
                x, y, r = self.model.footprint(item[1])
                sx, sy = self.camera.world_to_screen(x, y)
                pygame.draw.circle(buf, color, (sx, sy), max(4, r * self.camera.scale))
        for n, item in enumerate(items):  # keys on top of objects
            if item[0] == "key":
                key = self.model.path_of(item[1], item[2]).keys[item[3]]
                sx, sy = self.camera.world_to_screen(*key.position[:2])
                rect = pygame.Rect(0, 0, 2 * KEY_SIZE + 4, 2 * KEY_SIZE + 4)
                rect.center = (int(sx), int(sy))
                pygame.draw.rect(buf, encode_id(n + 1), rect)
        return buf, items

    def pick(self, pos):
        """The item drawn under a screen position, or None."""
        if not self.camera.contains(*pos):
            return None
        buf, items = self.pick_buffer()
        n = decode_id(buf.get_at((int(pos[0]), int(pos[1]))))
        return items[n - 1] if 0 < n <= len(items) else None

    # -- events ------------------------------------------------------------------
    def handle(self, event) -> None:
        if event.type == pygame.QUIT:
            self.request_quit()
        elif event.type == pygame.MOUSEBUTTONDOWN:
            self.mouse_down(event.pos, event.button)
        elif event.type == pygame.MOUSEMOTION:
            self.mouse_move(event.pos, event.rel)
        elif event.type == pygame.MOUSEBUTTONUP:
            self.mouse_up()
        elif event.type == pygame.MOUSEWHEEL:
            self.camera.zoom_at(*self.mouse, 1.15**event.y)
        elif event.type == pygame.TEXTINPUT and self.editing:
            kept = "" if self.edit_fresh else self.editing[1]
            self.editing, self.edit_fresh = (self.editing[0], kept + event.text), False
        elif event.type == pygame.KEYDOWN:
            self.key_down(event.key, event.mod)
        elif event.type == pygame.VIDEORESIZE:
            self.resize(pygame.display.get_surface())

    def resize(self, surface: pygame.Surface) -> None:
        """Follow a new window size: the view takes what the two columns leave."""
        self.surface = surface
        w, h = surface.get_size()
        self.camera.viewport = (PALETTE_W, 0, max(w - PALETTE_W - INSPECTOR_W, 50),
                                max(h - STATUS_H, 50))

    def request_quit(self) -> None:
        if self.model.dirty and not self.quit_requested:
            self.quit_requested = True
            self.say("unsaved changes: Ctrl+S saves; quit again to discard them", error=True)
        else:
            self.running = False

    def mouse_down(self, pos, button) -> None:
        self.mouse = pos
        # a click elsewhere drops an unfinished edit: Enter must not later apply it
        # to whatever the click selected instead
        self.editing = None
        if pos[0] < PALETTE_W:
            for i, kind in enumerate(self.model.kinds()):
                if self.palette_rect(i).collidepoint(pos):
                    self.mode, self.adding = "add", kind
                    self.say(f"click in the view to place a {kind}")
            return
        if not self.camera.contains(*pos):
            self.click_inspector(pos)
            return
        wx, wy = self.camera.screen_to_world(*pos)
        if button in (2, 3):
            hit = self.pick(pos)
            if button == 3 and hit and hit[0] == "key":
                self.attempt(self.model.delete_path_key, *hit[1:])
            else:
                self.drag = ("pan",)
            return
        if button != 1:
            return
        if self.mode == "add":
            if self.attempt(self.model.add, self.adding, wx, wy):
                self.say(f"placed {self.model.params(self.model.selection).name}")
            self.mode, self.adding = "pick", None
            return
        hit = self.pick(pos)
        if hit and hit[0] == "key":
            self.model.select(hit[1])
            self.model.begin_gesture()
            self.drag = ("key", *hit[1:])
        elif self.mode == "path" and self.model.selection is not None and self.path_field:
            self.attempt(self.model.add_path_key, self.model.selection, self.path_field, wx, wy)
        elif hit:
            i = hit[1]
            self.model.select(i)
            self.say(f"selected objects[{i}] ({self.model.params(i).kind})")
            if self.model.movable(i):
                x, y, _ = self.model.footprint(i)
                self.model.begin_gesture()
                self.drag = ("move", x - wx, y - wy)
        else:
            self.model.select(None)
            self.drag = ("pan",)

    def mouse_move(self, pos, rel) -> None:
        self.mouse = pos
        if not self.drag:
            return
        wx, wy = self.camera.screen_to_world(*pos)
        if self.drag[0] == "pan":
            self.camera.pan(*rel)
        elif self.drag[0] == "move":
            self.attempt(self.model.move_to, self.model.selection, wx + self.drag[1],
                         wy + self.drag[2])
        elif self.drag[0] == "key":
            self.attempt(self.model.move_path_key, *self.drag[1:], wx, wy)

    def mouse_up(self) -> None:
        if self.drag and self.drag[0] in ("move", "key"):
            self.model.end_gesture()
        self.drag = None

    def click_inspector(self, pos) -> None:
        for rect, key in self._param_rows:
            if rect.collidepoint(pos) and self.model.selection is not None:
                value = dict(self.model.param_rows(self.model.selection))[key]
                if value in ("true", "false"):  # a flag toggles with one click
                    toggled = "false" if value == "true" else "true"
                    self.attempt(self.model.set_param_text, self.model.selection, key, toggled)
                    return
                self.editing = (key, "" if value == "none" else value)
                self.edit_fresh = True  # as a selected text field: typing replaces
                try:
                    pygame.key.start_text_input()
                except pygame.error:  # no video system (tests draw offscreen)
                    pass
                self.say(f"type a new {key}, Enter to apply, Esc to cancel")

    def key_down(self, key, mod) -> None:
        ctrl = mod & pygame.KMOD_CTRL
        if self.editing:
            name, text = self.editing
            if key in (pygame.K_RETURN, pygame.K_KP_ENTER):
                self.editing = None
                if self.attempt(self.model.set_param_text, self.model.selection, name, text):
                    self.say(f"{name} = {text}")
            elif key == pygame.K_ESCAPE:
                self.editing = None
            elif key == pygame.K_BACKSPACE:  # edit the old value instead of replacing it
                self.editing, self.edit_fresh = (name, text[:-1]), False
            return
        if ctrl and key == pygame.K_z:
            done = self.model.redo() if mod & pygame.KMOD_SHIFT else self.model.undo()
            self.say("undone" if done else "nothing to undo")
        elif ctrl and key == pygame.K_y:
            self.say("redone" if self.model.redo() else "nothing to redo")
        elif ctrl and key == pygame.K_s:
            if self.attempt(self.model.save):
                self.say(f"saved {self.model.path}")
        elif ctrl and key == pygame.K_q:
            self.request_quit()
        elif key in (pygame.K_DELETE, pygame.K_BACKSPACE):
            hit = self.pick(self.mouse) if self.mode == "path" else None
            if hit and hit[0] == "key":
                self.attempt(self.model.delete_path_key, *hit[1:])
            elif self.model.selection is not None:
                self.attempt(self.model.delete, self.model.selection)
        elif key == pygame.K_p:
            self.toggle_path_mode()
        elif key == pygame.K_f:
            self.camera.fit(*self.model.bounds())
        elif key == pygame.K_ESCAPE:
            self.mode, self.adding, self.path_field = "pick", None, None
            self.model.select(None)

    def toggle_path_mode(self) -> None:
        i = self.model.selection
        fields = self.model.path_fields(i) if i is not None else []
        if self.mode == "path" or not fields:
            self.mode, self.path_field = "pick", None
            if not fields:
                self.say("select an object whose kind has a path key first", error=True)
            return
        self.mode, self.path_field = "path", fields[0]
        self.say(f"PATH: click to add keys to {fields[0]}, drag keys, right-click deletes")

    # -- drawing -----------------------------------------------------------------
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
        s.set_clip(None)
        self.draw_palette()
        self.draw_inspector()
        self.draw_status()

    def draw_grid(self) -> None:
        cam = self.camera
        xmin, ymin, xmax, ymax = cam.window
        step = 10 ** math.ceil(math.log10(40 / cam.scale))  # units; lines >= 40 px apart
        vx, vy, w, h = cam.viewport
        for k in range(math.floor(xmin / step), math.ceil(xmax / step) + 1):
            sx, _ = cam.world_to_screen(k * step, 0)
            color = (70, 70, 90) if k == 0 else (38, 41, 54)
            pygame.draw.line(self.surface, color, (sx, vy), (sx, vy + h))
        for k in range(math.floor(ymin / step), math.ceil(ymax / step) + 1):
            _, sy = cam.world_to_screen(0, k * step)
            color = (70, 70, 90) if k == 0 else (38, 41, 54)
            pygame.draw.line(self.surface, color, (vx, sy), (vx + w, sy))
        self.text(f"grid {step:g} units", (vx + 6, vy + h - 20), DIM)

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
        self.text(p.name or p.kind, (sx + radius + 3, sy - 8), TEXT)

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
        for i, kind in enumerate(self.model.kinds()):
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

    # -- the loop ----------------------------------------------------------------
    def run(self, clock_fps: int = 60) -> None:
        clock = pygame.time.Clock()
        while self.running:
            for event in pygame.event.get():
                self.handle(event)
            self.draw()
            pygame.display.flip()
            clock.tick(clock_fps)


def save_screenshot(surface: pygame.Surface, path) -> None:
    """Write ``surface`` as a PNG atomically; a bad path is a UserError naming it."""
    import numpy as np

    from game.assetgen.textures import write_png

    path = Path(path)
    if path.suffix.lower() != ".png":
        raise UserError(f"--screenshot: expected a .png file name, got {str(path)!r}")
    if not path.parent.is_dir():
        raise UserError(f"--screenshot: folder {str(path.parent)!r} does not exist")
    w, h = surface.get_size()
    rgb = np.frombuffer(pygame.image.tobytes(surface, "RGB"), np.uint8).reshape(h, w, 3)
    try:
        write_png(path, rgb)
    except OSError as exc:
        raise UserError(f"{path}: cannot write the image ({exc.strerror})") from None


def main(model: EditorModel, screenshot: str | None = None) -> int:
    """Open the window (or draw one frame into ``screenshot`` and exit)."""
    os.environ.setdefault("SDL_AUDIODRIVER", "dummy")  # the editor makes no sound
    try:
        if screenshot:  # fonts only: no display, so no video driver's complaints
            pygame.font.init()
            surface = pygame.Surface(SIZE)
            app = EditorApp(model, surface)
            app.draw()
            save_screenshot(surface, screenshot)
            return 0
        pygame.init()
        if (os.environ.get("SDL_VIDEODRIVER") != "offscreen"
                and pygame.display.get_driver() in ("offscreen", "dummy")):
            # SDL fell back to no screen: the window would run where nobody sees it
            raise UserError("no display to open the editor on (DISPLAY is not set); "
                            "--screenshot PNG works headless")
        surface = pygame.display.set_mode(SIZE, pygame.RESIZABLE)
        pygame.display.set_caption(f"retro3d editor: {model.path}")
        EditorApp(model, surface).run()
        return 0
    finally:
        pygame.quit()
