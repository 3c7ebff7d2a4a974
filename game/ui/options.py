"""The options as the play window applies them: live, saved on leaving the menu.

:class:`PlayerOptions` is the half of :class:`game.ui.player.Player` that changes
settings (volumes, FPS, fullscreen, bindings captured by pressing), turns them into
the level's key mapping (:class:`game.ui.bindings.Binder`), and grabs the mouse
while it steers.
"""

from __future__ import annotations

from game.ui.bindings import Binder, holder, is_pad, rebind

RESERVED_KEYS = ("f3", "f5", "f11", "f12")  # FPS, reload, fullscreen, screenshot: never bound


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
        self.controls_note = ""

    def captured(self, name: str | None) -> None:
        """The key pressed while capturing (None: cancelled).

        A key of the play loop's own (F3, F5, F11, F12) is refused; a key that another
        action of the same game (or the menu's pause) has asks first whether to swap:
        that action then takes this one's old key of the same device.
        """
        from game.ui import screens

        group, action = self.capturing
        self.capturing = None
        if name is None:
            return
        if name in RESERVED_KEYS:
            self.controls_note = f"{name.upper()} is the play loop's own key: choose another"
            return
        other = holder(self.store.settings.keys, group, action, name)
        if other is None:
            self.bind(group, action, name)
            return
        label = screens.action_label(other[0], other[1])
        mine = screens.action_label(group, action)
        self.push(screens.confirm(
            self, f"{name} is {label}'s key: swap?", lambda: self.swap(group, action, name,
                                                                      other),
            f"{label} gets {mine}'s key instead"))

    def bind(self, group: str, action: str, name: str) -> None:
        keys = self.store.settings.keys[group]
        keys[action] = rebind(keys[action], name)
        self.options_dirty = True
        self.apply_options()

    def swap(self, group: str, action: str, name: str, other: tuple[str, str]) -> None:
        """``action`` takes ``name`` and the action that had it takes ``action``'s old key
        of that device (none: it is left without that key)."""
        keys = self.store.settings.keys
        old = [k for k in keys[group][action] if is_pad(k) == is_pad(name) and k != name]
        theirs = [k for k in keys[other[0]][other[1]] if k != name]
        keys[other[0]][other[1]] = ([old[0]] if old else []) + [k for k in theirs
                                                                 if not old or k != old[0]]
        self.pop()  # the question
        self.bind(group, action, name)

    def make_binder(self) -> Binder:
        """The level's key mapping: the player's bindings onto the names the game reads.

        The names the simulation reads are the first key of each action in the game's
        spec (``GameSpec.controls``); an avatar whose level sets its own ``keys`` reads
        those instead.
        """
        game = self.world.game
        spec = self.world.spec
        defaults = spec.controls.default_keys() if spec is not None else {}
        avatars = self.world.objects_of("avatar")
        level_keys = getattr(avatars[0], "keys", None) if avatars else None
        read = {**defaults, **level_keys} if isinstance(level_keys, dict) else defaults
        bound = self.store.settings.keys.get(game, defaults)
        return Binder(read, bound)

    def is_fullscreen(self) -> bool:
        return bool(self.ctx.flags & self.pygame.FULLSCREEN)

    def set_fullscreen(self, on: bool) -> None:
        """F11, Alt+Enter or the option: the window keeps its GL context."""
        if on != self.is_fullscreen():
            if on:
                self.ctx.remember_window()
            try:
                self.pygame.display.toggle_fullscreen()
            except self.pygame.error as exc:
                self.say(f"fullscreen: not available here ({exc})")
                return
            self.ctx.flags ^= self.pygame.FULLSCREEN
            if not on:
                self.ctx.restore_window()
            self.ctx.place_window()  # no window manager to do it: the window itself
            self.follow_window()
        if self.store.settings.fullscreen != on:
            self.store.settings.fullscreen = on
            self.options_dirty = True

    def follow_window(self) -> None:
        """Draw at the window's real size (a fullscreen switch or a size change): the GL
        drawable's, which SDL's idea of the window may not be (no window manager)."""
        size = self.ctx.drawable_size()
        if size is None:
            try:
                size = self.pygame.display.get_window_size()
            except self.pygame.error:
                return
        if size[0] > 0 and size[1] > 0 and tuple(size) != tuple(self.renderer.size):
            self.renderer.resize(self.ctx.resize(size))

    # -- mouse and keys ------------------------------------------------------------
    def mouse_look(self) -> bool:
        """Whether the mouse turns the game now: while playing, always for a game whose
        ``controls.mouse`` is ``"look"``, for ``"steer"`` when the option says so."""
        if not self.playing() or self.world is None or self.world.spec is None:
            return False
        mode = self.world.spec.controls.mouse
        return mode == "look" or (mode == "steer" and self.store.settings.mouse_steers)

    def grab_mouse(self) -> None:
        """Relative mouse mode (hidden and grabbed) while it steers; free in menus."""
        pg = self.pygame
        on = self.mouse_look() and self.focused
        try:
            pg.mouse.set_visible(not on)
            pg.event.set_grab(on)
        except pg.error:
            pass
