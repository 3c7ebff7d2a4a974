"""The options as the play window applies them: live, saved on leaving the menu.

:class:`PlayerOptions` is the half of :class:`game.ui.player.Player` that changes
settings (volumes, FPS, fullscreen, bindings captured by pressing), turns them into
the level's key mapping (:class:`game.ui.bindings.Binder`), and grabs the mouse
while it steers.
"""

from __future__ import annotations

from game.ui.bindings import Binder, rebind
from game.ui.settings import default_keys


class PlayerOptions:
    """Options methods of the Player (``self.store``, ``self.renderer``, ``self.audio``)."""

    def set_option(self, name: str, value) -> None:
        setattr(self.store.settings, name, value)
        self.options_dirty = True
        self.apply_options()

    def apply_options(self) -> None:
        s = self.store.settings
        self.audio.set_volumes(s)
        self.renderer.show_fps = s.show_fps
        if s.fullscreen != self.is_fullscreen():
            self.set_fullscreen(s.fullscreen)
        if self.world is not None and self.replay is None and self.level is not None:
            self.binder = self.make_binder()

    def reset_options(self) -> None:
        from game.ui.settings import Settings

        self.store.settings = Settings()
        self.options_dirty = True
        self.apply_options()

    def leave_options(self) -> None:
        """Back from the options: save them if anything changed (the only write)."""
        if self.options_dirty:
            problem = self.store.save()
            self.options_note = problem or f"Saved in {self.store.path}"
            self.options_dirty = bool(problem)
        self.pop()

    def capture(self, group: str, action: str) -> None:
        self.capturing = (group, action)

    def captured(self, name: str | None) -> None:
        """The key pressed while capturing (None: cancelled)."""
        group, action = self.capturing
        self.capturing = None
        if name is None:
            return
        keys = self.store.settings.keys[group]
        keys[action] = rebind(keys[action], name)
        self.options_dirty = True
        self.apply_options()

    def make_binder(self) -> Binder:
        game = self.world.game
        avatars = self.world.objects_of("avatar")
        avatar_keys = getattr(avatars[0], "keys", None) if avatars else None
        defaults = default_keys().get(game, {})
        bound = self.store.settings.keys.get(game, defaults)
        return Binder(avatar_keys or defaults, bound)

    def is_fullscreen(self) -> bool:
        return bool(self.ctx.flags & self.pygame.FULLSCREEN)

    def set_fullscreen(self, on: bool) -> None:
        """F11, Alt+Enter or the option: the window keeps its GL context."""
        if on != self.is_fullscreen():
            try:
                self.pygame.display.toggle_fullscreen()
            except self.pygame.error as exc:
                self.say(f"fullscreen: not available here ({exc})")
                return
            self.ctx.flags ^= self.pygame.FULLSCREEN
            self.follow_window()
        if self.store.settings.fullscreen != on:
            self.store.settings.fullscreen = on
            self.options_dirty = True

    def follow_window(self) -> None:
        """Draw at the window's real size (a fullscreen switch or a size change)."""
        try:
            size = self.pygame.display.get_window_size()
        except self.pygame.error:
            return
        if size[0] > 0 and size[1] > 0 and tuple(size) != tuple(self.renderer.size):
            self.renderer.resize(self.ctx.resize(size))

    # -- mouse and keys ------------------------------------------------------------
    def mouse_look(self) -> bool:
        """Whether the mouse steers now: while playing, in the troll game always, in
        the space game when the option says so."""
        if not self.playing() or self.world is None:
            return False
        return self.world.game == "troll" or self.store.settings.space_mouse

    def grab_mouse(self) -> None:
        """Relative mouse mode (hidden and grabbed) while it steers; free in menus."""
        pg = self.pygame
        on = self.mouse_look() and self.focused
        try:
            pg.mouse.set_visible(not on)
            pg.event.set_grab(on)
        except pg.error:
            pass
