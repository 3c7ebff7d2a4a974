"""The editor's window: pygame 2D drawing over :class:`~game.editor.model.EditorModel`.

Mouse states as in the seed's 2D editor: PICK (press on an object selects it and
starts MOVE; on empty ground starts a pan), ADD (a kind chosen in the palette: the
next click places it) and PATH (clicks append keys to the selected object's path,
dragging a key moves it and the curve follows live). Picking draws every object and
path key in a unique colour into an offscreen surface and reads the pixel under the
cursor, so what is picked is exactly what is drawn.

Keys: Ctrl+Z undo, Ctrl+Y (or Ctrl+Shift+Z) redo, Ctrl+S save, Delete remove the
selection (or a path key under the cursor in PATH mode), P path mode, F fit the
view, G grid snapping (placing, moving and path keys land on the grid drawn), F5
play-test (the level as edited, saved or not, opens in a game window; the editor
waits and carries on when it closes), wheel zoom, right or middle drag pan, Esc
cancel, Ctrl+Q quit.

The palette offers the kinds the game's spec names (``GameSpec.palette``: what a
level places, leaving out what the game spawns while playing), else every kind.
Object labels are placed beside their objects where they overlap no other label
(right, left, above, below), else left out.
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

import pygame

from game.core.errors import UserError
from game.editor.camera import Camera2D
from game.editor.model import EditorModel
from game.editor.recovery import write_recovery
from game.editor.tools import grid_step, run_game, snap
from game.editor.view import (
    INSPECTOR_W,
    KEY_SIZE,
    PALETTE_W,
    ROW_H,
    STATUS_H,
    EditorView,
)

SIZE = (1200, 760)  # pixels, the window


def encode_id(n: int) -> tuple[int, int, int]:
    """Pick colour of item n (0 is the background)."""
    return (n >> 16) & 255, (n >> 8) & 255, n & 255


def decode_id(color) -> int:
    return (color[0] << 16) | (color[1] << 8) | color[2]


class EditorApp(EditorView):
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
        self.message = model.problem or f"{model.path}: {len(model.level.objects)} objects"
        self.message_is_error = model.problem is not None  # e.g. a troll level to finish
        if model.recovered is not None:
            self.message = (f"opened the unsaved edits kept in {model.recovered.name} after "
                            "an error: Ctrl+S saves them, Ctrl+Z goes back to the file")
            self.message_is_error = True
        self.quit_requested = False
        self.running = True
        self.mouse = (0, 0)
        self._param_rows: list[tuple[pygame.Rect, str]] = []
        self.snapping = False
        self.stop = None  # the StopSignals of the window's loop (main sets it)
        # how F5 starts the game (tests replace it); a signal reaches that game too
        self.run_game = lambda command: run_game(command, self.stop)

    # -- helpers -----------------------------------------------------------------
    def say(self, text: str, error: bool = False) -> None:
        self.message, self.message_is_error = text, error

    def attempt(self, action, *args) -> bool:
        """Run an edit; a refused one shows its message instead of changing anything.

        Any exception is a message: an edit is checked whole before it replaces the
        level, so a failed one has changed nothing, and the unsaved work goes on.
        """
        try:
            action(*args)
            return True
        except UserError as exc:
            self.say(str(exc), error=True)
        except Exception as exc:  # a bug met by one edit must not lose the others
            from game.core.errors import escape_controls

            text = str(exc).strip().split("\n")[0][:160]
            self.say(escape_controls(f"that edit failed ({type(exc).__name__}"
                                     f"{': ' + text if text else ''}); the level is "
                                     "unchanged"), error=True)
        return False

    def palette_rect(self, i: int) -> pygame.Rect:
        return pygame.Rect(8, 36 + i * (ROW_H + 4), PALETTE_W - 16, ROW_H)

    def palette(self) -> list[str]:
        """The kinds a level author places: the game's ``GameSpec.palette`` in its order
        (kinds made during play, such as bullets, are left out there), else every kind."""
        return self.model.palette()

    def to_world(self, pos) -> tuple[float, float]:
        """A screen position in world units, on the grid when snapping is on."""
        wx, wy = self.camera.screen_to_world(*pos)
        if self.snapping:
            step = grid_step(self.camera.scale)
            wx, wy = snap(wx, step), snap(wy, step)
        return wx, wy

    def play_test(self) -> None:
        """F5: the level as it stands now, in a game window; back here when it closes."""
        fd, name = tempfile.mkstemp(prefix=".playtest-", suffix=".toml",
                                    dir=self.model.path.parent)
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as f:
                f.write(self.model.text())  # next to the level: its relative assets resolve
            self.say(f"play-testing {self.model.path.name}: close the game window to return")
            self.draw()
            code = self.run_game([sys.executable, "-m", "game", "play", "--playtest", name])
            take_focus()  # keys reach the editor again without a click on it
            self.say(f"back from play-testing {self.model.path.name}" if code == 0 else
                     f"the play-test ended with exit code {code}", error=code != 0)
        finally:
            try:
                os.unlink(name)
            except OSError:
                pass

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
            for i, kind in enumerate(self.palette()):
                if self.palette_rect(i).collidepoint(pos):
                    self.mode, self.adding = "add", kind
                    self.say(f"click in the view to place a {kind}")
            return
        if not self.camera.contains(*pos):
            self.click_inspector(pos)
            return
        wx, wy = self.to_world(pos)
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
                # snapping moves the object itself onto the grid, not its offset from the mouse
                self.drag = ("move", 0.0, 0.0) if self.snapping else ("move", x - wx, y - wy)
        else:
            self.model.select(None)
            self.drag = ("pan",)

    def mouse_move(self, pos, rel) -> None:
        self.mouse = pos
        if not self.drag:
            return
        wx, wy = self.to_world(pos)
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
                warnings = self.warnings()
                self.say(f"saved {self.model.path}" + (f"; warning: {warnings[0]}"
                                                       if warnings else ""))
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
        elif key == pygame.K_g:
            self.snapping = not self.snapping
            self.say(f"grid snapping {'on' if self.snapping else 'off'}"
                     + (f" ({grid_step(self.camera.scale):g} units)" if self.snapping else ""))
        elif key == pygame.K_F5:
            self.play_test()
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

    def warnings(self) -> list[str]:
        """What ``validate`` would warn about in the level as edited."""
        from game.core.advice import path_warnings

        out = []
        kinds = self.model.spec.kinds
        for i in range(len(self.model.level.objects)):
            params = self.model.params(i)
            out += path_warnings(i, params, kinds[params.kind])
        return out

    # -- the loop ----------------------------------------------------------------
    def run(self, clock_fps: int = 60, stop=None) -> None:
        """The loop until quit, or until SIGTERM or SIGINT came (``stop``, a
        :class:`~game.ui.signals.StopSignals`): then it ends at once, without asking."""
        clock = pygame.time.Clock()
        while self.running and (stop is None or stop.signum is None):
            for event in pygame.event.get():
                self.handle(event)
            self.draw()
            pygame.display.flip()
            clock.tick(clock_fps)


_WINDOWS: dict = {}  # the display's window -> pygame's Window object of it


def take_focus() -> None:
    """Raise the editor's window and give it the keyboard (SDL_RaiseWindow and
    SDL_SetWindowInputFocus), as after a play-test's window closed: without a window
    manager nothing else hands the focus back. Stale events of the meantime go."""
    try:
        from pygame._sdl2.video import Window

        key = pygame.display.get_wm_info().get("window", 0)
        if key not in _WINDOWS:  # kept: SDL holds a pointer to it while the window lives
            _WINDOWS[key] = Window.from_display_module()
        _WINDOWS[key].focus(input_only=False)
    except Exception:  # noqa: BLE001  (pygame._sdl2's errors are its own class; a driver
        pass           # that cannot raise a window leaves it where it is)
    pygame.event.clear((pygame.KEYDOWN, pygame.KEYUP, pygame.MOUSEBUTTONDOWN,
                        pygame.MOUSEBUTTONUP))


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
        from game.render.context import start_display
        from game.ui.signals import StopSignals

        with StopSignals() as stop:  # before SDL starts: SDL then leaves them to us
            start_display(hint="--screenshot PNG works headless")  # fails as play's does
            pygame.init()
            surface = pygame.display.set_mode(SIZE, pygame.RESIZABLE)
            pygame.display.set_caption(f"retro3d editor: {model.path}")
            app = EditorApp(model, surface)
            app.stop = stop
            try:
                app.run(stop=stop)
            except BaseException as exc:  # unexpected: keep the unsaved work before exiting
                kept = write_recovery(model)
                if kept is not None:
                    print(f"error: the editor stopped ({type(exc).__name__}); the unsaved "
                          f"edits are kept in {kept}, and the next edit of {model.path.name} "
                          "opens them", file=sys.stderr)
                raise
            if stop.signum is not None and model.dirty:
                print(f"note: {model.path}: unsaved changes not saved ({stop.name()} ended "
                      "the editor)", file=sys.stderr)
            else:
                model.forget_recovery()  # offered and then saved or discarded
        return stop.exit_code()
    finally:
        pygame.quit()
