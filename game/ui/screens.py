"""The menus of ``play``: title, pause, options, controls, confirm, result and ending.

Each function builds a :class:`game.ui.menu.Menu` whose items call back into the
:class:`game.ui.player.Player` (``p``); the player keeps a stack of open menus and
the simulation waits while any is open.
"""

from __future__ import annotations

from game.ui.menu import Item, Menu
from game.ui.progress import format_time

MENU_LABELS = {"pause": "Pause"}  # the menu's own actions (every game shares them)
VOLUME_STEP = 0.1  # of full volume per Left/Right
SENSITIVITY_STEPS = (0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0)


def on_off(value: bool) -> str:
    return "on" if value else "off"


def title_games() -> list[str]:
    """The installed games that ship levels (``GameSpec.levels``), by name."""
    from game.core.paths import game_level_dirs

    return list(game_level_dirs())


def game_spec(name: str):
    """The working game called ``name``, or None."""
    from game.core.registry import games

    return games().get(name)


def game_title(name: str) -> str:
    """What the menus call a game: its spec's display title."""
    spec = game_spec(name)
    return spec.display_title() if spec is not None else name.replace("_", " ").capitalize()


def action_label(game: str, action: str) -> str:
    """What the controls menu calls an action: the label the game's spec gives it."""
    if game == "menu":
        return MENU_LABELS.get(action, action)
    spec = game_spec(game)
    found = spec.controls.action(action) if spec is not None else None
    return found.label if found is not None else action.replace("_", " ").capitalize()


def game_levels(game: str) -> list:
    """The levels of ``game`` in play order: each chain of ``next`` from its first level,
    then whatever no chain reached, by file name. Unreadable files are left out."""
    from game.core.errors import UserError
    from game.core.level import load_level
    from game.core.paths import game_level_dirs

    folder = game_level_dirs().get(game)
    loaded = {}
    for path in sorted(folder.glob("*.toml")) if folder is not None else ():
        try:
            loaded[path.stem] = load_level(path)
        except UserError:
            continue
    targets = {lv.header.next for lv in loaded.values() if lv.header.next}
    chains = []
    for stem, level in loaded.items():
        if stem in targets:
            continue
        chain: list = []
        while level is not None and level not in chain:
            chain.append(level)
            level = loaded.get(level.header.next) if level.header.next else None
        chains.append(chain)
    chains.sort(key=lambda c: -len(c))  # the game's campaign first, one-offs after
    order = [lv for chain in chains for lv in chain]
    order += [lv for lv in loaded.values() if lv not in order]
    return order


# -- title -----------------------------------------------------------------------------
def title(p) -> Menu:
    """Game choice, its levels with their best results, options, quit."""
    def game_label():
        return f"Game:  < {game_title(p.title_game)} >"

    items = [Item(game_label, on_left=lambda: p.cycle_game(-1),
                  on_right=lambda: p.cycle_game(1))]
    for level in p.title_levels:
        items.append(Item(_level_label(p, level), on_enter=lambda lv=level: p.choose(lv)))
    if not p.title_levels:
        items.append(Item("(no levels found)", enabled=False))
    items += [Item("Options", on_enter=lambda: p.push(options(p))),
              Item("Quit", on_enter=lambda: p.push(confirm(p, "Quit retro3d?", p.quit)))]
    menu = Menu("RETRO3D", items, on_back=lambda: p.push(confirm(p, "Quit retro3d?", p.quit)),
                lines=["Left/Right: game   Up/Down or mouse: level   Enter: start"],
                on_left=lambda: p.cycle_game(-1), on_right=lambda: p.cycle_game(1))
    menu.selected = min(1, len(items) - 1)
    return menu


def _level_label(p, level) -> str:
    """The level's name and how the player did: its best score and time once won, "not
    won yet" once played, "not played"; a demo (a level with no goal) says so."""
    name = level.header.name or level.path.stem
    if level.header.demo:
        return f"{name}   demo"
    best = p.progress.best(level.path)
    done = [f"best {best['best_score']}"] if "best_score" in best else []
    done += [format_time(best["best_time"])] if "best_time" in best else []
    if not done:
        done = ["not won yet" if best.get("played") else "not played"]
    if "best_score" not in best and "best_time" in best:
        done = [f"best {done[0]}"]
    return f"{name}   " + "  ".join(done)


# -- in a level ------------------------------------------------------------------------
def pause(p) -> Menu:
    """Opens on Resume; whatever loses the run (Restart, Quit to title, Quit game) asks."""
    lost = "The run is lost."
    return Menu("Paused", [
        Item("Resume", on_enter=p.resume),
        Item("Restart", on_enter=lambda: p.push(
            confirm(p, "Restart this level?", p.restart, lost))),
        Item("Options", on_enter=lambda: p.push(options(p))),
        Item("Quit to title", on_enter=lambda: p.push(
            confirm(p, "Leave this level?", p.to_title, lost))),
        Item("Quit game", on_enter=lambda: p.push(confirm(p, "Quit retro3d?", p.quit, lost))),
    ], on_back=p.resume, lines=[p.level_title()])


def result(p, won: bool, lines: list[str]) -> Menu:
    """Opens on Next level after a win that has one, else on Retry (Play again): the
    run is over, so nothing here asks."""
    items = []
    if won and p.level.header.next:
        items.append(Item("Next level", on_enter=p.next_level))
    items += [Item("Play again" if won else "Retry", on_enter=p.restart),
              Item("Quit to title", on_enter=p.to_title)]
    return Menu("You won" if won else "Game over", items, on_back=None, lines=lines)


def ending(p, lines: list[str]) -> Menu:
    return Menu("The end", [Item("Back to title", on_enter=p.to_title),
                            Item("Play again", on_enter=p.play_again)], lines=lines)


def confirm(p, question: str, yes, detail: str = "") -> Menu:
    return Menu(question, [Item("No", on_enter=p.pop), Item("Yes", on_enter=yes)],
                on_back=p.pop, lines=[detail] if detail else [])


# -- options ---------------------------------------------------------------------------
def options(p) -> Menu:
    s = p.store.settings

    def volume(name):
        def label():
            return f"{name.capitalize()} volume:  < {round(getattr(s, name + '_volume') * 100)}% >"

        def step(d):
            value = round(getattr(s, name + "_volume") + d * VOLUME_STEP, 2)
            p.set_option(f"{name}_volume", min(1.0, max(0.0, value)))
        return Item(label, on_left=lambda: step(-1), on_right=lambda: step(1))

    def toggle(field, text):
        return Item(lambda: f"{text}:  < {on_off(getattr(s, field))} >",
                    on_enter=lambda: p.set_option(field, not getattr(s, field)),
                    on_left=lambda: p.set_option(field, not getattr(s, field)),
                    on_right=lambda: p.set_option(field, not getattr(s, field)))

    def sensitivity(d):
        steps = SENSITIVITY_STEPS
        i = min(range(len(steps)), key=lambda k: abs(steps[k] - s.mouse_sensitivity))
        p.set_option("mouse_sensitivity", steps[max(0, min(len(steps) - 1, i + d))])

    items = [volume("master"), volume("music"), volume("effects"), toggle("mute", "Mute"),
             Item(lambda: f"Mouse sensitivity:  < {s.mouse_sensitivity:g} >",
                  on_left=lambda: sensitivity(-1), on_right=lambda: sensitivity(1)),
             toggle("invert_y", "Invert Y")]
    steering = steer_games()
    if steering:  # games whose mouse steers only when the player wants it to
        items.append(toggle("mouse_steers", "Mouse steers (" + ", ".join(steering) + ")"))
    items += [toggle("fullscreen", "Fullscreen (F11)"), toggle("show_fps", "Show FPS (F3)")]
    for name, title in rebindable_games():
        items.append(Item(f"Controls: {title}",
                          on_enter=lambda n=name: p.push(controls(p, n))))
    items += [Item("Reset to defaults", on_enter=p.reset_options),
              Item("Save and back", on_enter=p.leave_options)]

    def lines():
        return [p.options_note or f"Saved in {p.store.path}"]
    return Menu("Options", items, on_back=p.leave_options, lines=lines)


def steer_games() -> list[str]:
    """Titles of the installed games whose mouse steers when the option says so."""
    from game.core.registry import games

    return [spec.display_title() for _, spec in sorted(games().items())
            if spec.controls.mouse == "steer"]


def rebindable_games() -> list[tuple[str, str]]:
    """(name, title) of every installed game with actions to rebind, by title."""
    from game.core.registry import games

    found = [(name, spec.display_title()) for name, spec in games().items()
             if spec.controls.actions]
    return sorted(found, key=lambda g: (g[1], g[0]))


def controls(p, game: str) -> Menu:
    keys = p.store.settings.keys

    def item(group, action):
        def label():
            names = ", ".join(keys[group][action]) or "(none)"
            return f"{action_label(group, action)}:  {names}"
        return Item(label, on_enter=lambda: p.capture(group, action))

    items = [item(game, a) for a in keys.get(game, {})]
    items += [item("menu", a) for a in keys["menu"]]
    items.append(Item("Back", on_enter=p.pop))

    def lines():
        if p.capturing is not None:
            group, action = p.capturing
            return [f"Press a key or button for {action_label(group, action)} "
                    "(Esc cancels)"]
        note = getattr(p, "controls_note", "")
        return ([note] if note else []) + [
            "Enter, then press the new key; a key replaces the keyboard keys,",
            "a pad button the pad buttons"]
    return Menu(f"Controls: {game_title(game)}", items, on_back=p.pop, lines=lines)
