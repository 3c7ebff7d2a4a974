"""The play window's menu stack and its title screen.

:class:`PlayerMenus` is the half of :class:`game.ui.player.Player` that says which
screen shows: the stack of open menus (the top one last; opening one lets go of held
keys and frees the mouse), the title over the first level of the chosen game as a
backdrop, cycling the title's game, and the way back to it. The menus themselves are
data made in :mod:`game.ui.screens`; this is apart from the loop
(:mod:`game.ui.player`) because it is what is on screen, not how a frame runs.
"""

from __future__ import annotations

from game.ui import screens


class PlayerMenus:
    """Menu-stack methods of the Player (``self.menus``, ``self.title_game``,
    ``self.world``, ``self.audio``, ``self.frames``, ``self.pygame``)."""

    @property
    def menu(self):
        return self.menus[-1] if self.menus else None

    def push(self, menu) -> None:
        self.release_keys()
        self.menus.append(menu)
        self.grab_mouse()
        self.opened(menu)

    def opened(self, menu) -> None:
        """A menu shows from now: it acts only on what the player chooses from here."""
        pos = self.mouse_pos
        if pos is None:
            try:
                pos = self.pygame.mouse.get_pos()
            except self.pygame.error:
                pos = None
        menu.opened(pos, self.frames)

    def pop(self) -> None:
        if self.menus:
            self.menus.pop()
        self.grab_mouse()

    def open_title(self) -> None:
        """The title screen over the first level of the chosen game (not running)."""
        from game.core.errors import UserError

        self.title_levels = screens.game_levels(self.title_game)
        self.level = None
        if self.title_levels:
            try:
                self.show(self.title_levels[0])
            except UserError as exc:  # its game cannot build it: no backdrop
                self.world = None
                self.say(str(exc))
        self.level = None  # a backdrop only: no run, no game HUD
        self.menus = [screens.title(self)]
        self.opened(self.menu)
        spec = screens.game_spec(self.title_game)
        self.audio.music(spec.music_track() if spec is not None else None)
        self.grab_mouse()

    def cycle_game(self, step: int) -> None:
        names = screens.title_games()
        if self.title_game not in names:
            names.append(self.title_game)
        self.title_game = names[(names.index(self.title_game) + step) % len(names)]
        row = self.menu.selected if self.menu is not None else 1
        self.open_title()
        if row == 0:
            self.menu.selected = 0  # stay on the game line, to cycle on

    def to_title(self) -> None:
        self.save_recording(quiet=True)  # the run left: its recording is kept
        game = self.world.game if self.world is not None else None
        self.title_game = game if game in screens.title_games() else first_game()
        self.carried, self.chain_scores = 0, []
        self.open_title()
        self.set_caption("retro3d")

    def resume(self) -> None:
        self.menus = []
        try:  # the window has the keyboard (a focus-in event may never have come)
            if self.pygame.key.get_focused():
                self.focused = True
        except self.pygame.error:
            pass
        self.grab_mouse()

    def quit(self) -> None:
        self.running = False

    def level_title(self) -> str:
        return self.level.header.name or self.level.path.stem if self.level else ""


def first_game() -> str:
    """The game the title screen opens on: the first installed game that ships levels."""
    names = screens.title_games()
    return names[0] if names else ""
