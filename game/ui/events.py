"""What each pygame event does in ``play``, and the play loop's own HUD lines.

The order of precedence: the window (quit, resize, focus), keys that work
everywhere (F3, F11, Alt+Enter, F12), a replay's keys, the open menu (or a key
being captured for a binding), and only then the game: keys and buttons through
the player's bindings, gamepad sticks as axes, mouse motion as mouse look.
"""

from __future__ import annotations

from game.ui.bindings import event_name
from game.ui.menu import command_of
from game.ui.player import DEAD_ZONE, MARGIN, MESSAGE_COLOR, fit_text

READY_COLOR = (1.0, 0.95, 0.6, 1.0)
DEMO_LINE = "DEMO   Esc: menu"  # under a level with no goal (an attract mode)


def axis_names(count: int) -> dict[int, tuple[str, float]]:
    """Stick axes -> (axis name, sign); y is flipped so up is positive.

    Pads with 5+ axes put the triggers at 2 (and 5) and the right stick at 3, 4.
    """
    right = (3, 4) if count >= 5 else (2, 3)
    return {0: ("move_x", 1.0), 1: ("move_y", -1.0), right[0]: ("look_x", 1.0),
            right[1]: ("look_y", -1.0)}


def sound_for(event, table: dict[str, str]) -> str | None:
    """The sound of a world event: ``kind:by`` first (``fired:ship``), then ``kind``."""
    by = event.data.get("by")
    if isinstance(by, str):
        name = table.get(f"{event.kind}:{by}")
        if name:
            return name
    return table.get(event.kind)


def handle(p, event) -> None:
    pg = p.pygame
    t = event.type
    if t == pg.QUIT:
        # closing the window asks first, as every way of quitting does; a second close quits
        # (a replay has nothing to lose: it just closes)
        if p.replay is not None or (p.menu is not None and p.menu.title == "Quit retro3d?"):
            p.quit()
        else:
            from game.ui import screens

            p.push(screens.confirm(p, "Quit retro3d?", p.quit))
        return
    if t == pg.VIDEORESIZE:
        p.renderer.resize(p.ctx.resize(p.ctx.drawable_size() or event.size))
        return
    if t == getattr(pg, "WINDOWSIZECHANGED", -3):  # also after a fullscreen switch
        p.follow_window()
        return
    if t in (getattr(pg, "WINDOWFOCUSLOST", -1), getattr(pg, "WINDOWFOCUSGAINED", -2)):
        p.focused = t != getattr(pg, "WINDOWFOCUSLOST", -1)
        if not p.focused and p.playing() and p.ended_at is None:
            from game.ui import screens

            p.push(screens.pause(p))  # the window lost focus: pause, don't run unseen
        p.grab_mouse()
        return
    if t == pg.MOUSEMOTION:
        p.mouse_pos = tuple(event.pos)
    if t in (pg.KEYDOWN, pg.MOUSEBUTTONDOWN) and not p.focused:
        # the window gets keys and clicks, so it has the focus, whatever the focus events
        # said: without a window manager a focus-in may never come, and a level that paused
        # on losing the focus would stay frozen after its menu closed
        p.focused = True
        p.grab_mouse()
    if t == pg.JOYDEVICEADDED:
        p._add_joystick(event.device_index)
        return
    if t == pg.JOYDEVICEREMOVED:
        p.joysticks.pop(event.instance_id, None)
        return
    if t == pg.KEYDOWN and global_key(p, event):
        return
    if p.replay is not None:
        if t == pg.KEYDOWN:
            p.replay.key(pg.key.name(event.key))
        return
    if p.capturing is not None:
        capture(p, event)
        return
    if p.menu is not None:
        menu_event(p, event)
        return
    if p.level is None:
        return
    game_event(p, event)


def global_key(p, event) -> bool:
    """F3, F11, Alt+Enter, F12: the same in menus and in play. True when handled."""
    pg = p.pygame
    name = pg.key.name(event.key)
    if name == "f3":
        p.set_option("show_fps", not p.store.settings.show_fps)
    elif name == "f11" or (name in ("return", "enter") and event.mod & pg.KMOD_ALT):
        p.set_fullscreen(not p.is_fullscreen())
    elif name == "f12":
        p.screenshot()
    else:
        return False
    return True


def capture(p, event) -> None:
    """The controls menu waits for a key: the next key or button press is the binding."""
    pg = p.pygame
    if event.type not in (pg.KEYDOWN, pg.JOYBUTTONDOWN, pg.MOUSEBUTTONDOWN):
        return
    name = event_name(pg, event)
    p.captured(None if name == "escape" else name)


def menu_event(p, event) -> None:
    pg = p.pygame
    menu = p.menu
    if event.type == pg.MOUSEMOTION:
        menu.mouse_moved(event.pos, p.frames)
        return
    if event.type == pg.MOUSEBUTTONDOWN:
        if event.button == 1:
            menu.click(event.pos)
        elif event.button == 3:
            menu.command("back")
        return
    if menu.title == "Paused" and event.type in (pg.KEYDOWN, pg.JOYBUTTONDOWN):
        if event_name(pg, event) in p.store.settings.keys["menu"]["pause"]:
            p.resume()  # the pause key again (P, Start) resumes
            return
    if event.type == pg.KEYDOWN and p.level is not None and p.ended_at is not None:
        name = pg.key.name(event.key)
        if name == "r":
            p.restart()
            return
        if name == "n" and p.world.outcome == "won" and p.level.header.next:
            p.next_level()
            return
    cmd = command_of(pg, event, p.stick)
    if cmd is not None:
        menu.command(cmd)


def game_event(p, event) -> None:
    pg = p.pygame
    t = event.type
    if t in (pg.KEYDOWN, pg.JOYBUTTONDOWN, pg.MOUSEBUTTONDOWN):
        name = event_name(pg, event)
        # Esc always pauses (it cannot be bound: it cancels a rebinding), whatever the
        # pause binding became, so there is always a way into the menus
        if name == "escape" or name in p.store.settings.keys["menu"]["pause"]:
            from game.ui import screens

            p.push(screens.pause(p))
            return
        if t == pg.KEYDOWN and p.ended_at is not None:
            if name == "r":
                p.restart()
                return
            if name == "n" and p.world.outcome == "won" and p.level.header.next:
                p.next_level()
                return
        if name == "f5":
            p.reload()
            return
        if t == pg.MOUSEBUTTONDOWN and not p.mouse_look():
            return  # a click that only brought the window to the front
        p.game_key(name, True)
    elif t in (pg.KEYUP, pg.JOYBUTTONUP, pg.MOUSEBUTTONUP):
        p.game_key(event_name(pg, event), False)
    elif t == pg.JOYAXISMOTION:
        js = p.joysticks.get(event.instance_id)
        names = axis_names(js.get_numaxes() if js else 4)
        if event.axis in names:
            name, sign = names[event.axis]
            value = event.value if abs(event.value) >= DEAD_ZONE else 0.0
            if name == "look_y" and p.store.settings.invert_y:
                sign = -sign
            p.live.set_axes({name: max(-1.0, min(1.0, sign * value))})
    elif t == pg.MOUSEMOTION and p.mouse_look():
        mouse_motion(p, *event.rel)


def mouse_motion(p, dx: float, dy: float) -> None:
    """Pixels of motion -> the game's mouse axes: an axis of 1.0 is the spec's
    ``controls.mouse_turn`` radians of turn in one step."""
    s = p.store.settings
    if s.invert_y:
        dy = -dy
    spec = p.world.spec
    if spec is None:
        return
    k = s.mouse_rad_per_pixel() / spec.controls.mouse_turn
    p.input.add(dx * k, dy * k)


def draw_overlay(p, renderer) -> None:
    """Ready, messages, the replay bar and the open menu, over the game's HUD."""
    w, h = p.renderer.size
    now = p.time_source()
    if p.replay is not None:
        p.replay.overlay(renderer)
    elif p.level is not None and not p.menus and now < p.ready_until:
        title = "READY"
        size = fit_text(title, 64, w - 2 * MARGIN, p.text_width)
        renderer.hud_text((w - p.text_width(title, size)) // 2, h // 2 - 60, title,
                          READY_COLOR, size)
        sub = p.level_title()
        if sub:
            size = fit_text(sub, 26, w - 2 * MARGIN, p.text_width)
            renderer.hud_text((w - p.text_width(sub, size)) // 2, h // 2 + 10, sub,
                              (1, 1, 1, 1), size)
    elif p.level is not None and p.level.header.demo and not p.menus:
        size = fit_text(DEMO_LINE, 18, w - 2 * MARGIN, p.text_width)
        renderer.hud_text((w - p.text_width(DEMO_LINE, size)) // 2, h - 80, DEMO_LINE,
                          READY_COLOR, size)
    if p.message and now < p.message_until:
        size = fit_text(p.message, 20, w - 2 * MARGIN, p.text_width)
        above = p.replay.band_height() if p.replay is not None else 0  # over the replay's
        renderer.hud_text(MARGIN, h - 50 - above, p.message, MESSAGE_COLOR, size)
    if p.menu is not None:
        p.menu.draw(renderer, (w, h), p.renderer.hud_text_size)
