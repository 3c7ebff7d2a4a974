"""The level editor: camera, edits and undo, saving, paths, and the pygame front end."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from game.core.errors import UserError
from game.core.level import load_level
from game.editor.camera import Camera2D
from game.editor.model import EditorModel, value_from_text
from tests.fakegame import fake_game  # noqa: F401  (a fixture)

ROOT = Path(__file__).resolve().parents[1]
SPACE = """# Space level 1: a sun, one planet with a moon.
[level]
game = "space"
name = "First light"
seed = 1

[settings]
skybox = "starfield"

[[objects]]
kind = "planet"
name = "sun"
radius = 12.0
emissive = true
spin_period = 60.0
texture = "sun"
color = [1.0, 0.85, 0.4]

[[objects]]
kind = "planet"
name = "terra"
parent = "sun"
radius = 4.0
distance = 60.0
orbit_period = 90.0
spin_period = 12.0
texture = "terra"

[[objects]]
kind = "planet"
name = "luna"
parent = "terra"
radius = 1.2
distance = 10.0
orbit_period = 15.0
spin_period = 15.0
texture = "luna"
"""
FAKE = """# A fake level with a comment that must survive
[level]
game = "fake"  # the test game

[[objects]]
kind = "marker"
name = "m"
position = [1.0, 2.0, 3.0]  # where
"""


@pytest.fixture
def level1(tmp_path):
    path = tmp_path / "level1.toml"
    path.write_text(SPACE)
    return path


def test_camera_screen_to_world_inverts_world_to_screen_and_zoom_keeps_the_point():
    cam = Camera2D((150, 10, 800, 600), center=(5.0, -3.0), scale=2.5)
    for wx, wy in ((0, 0), (12.5, -7.25), (-100, 40)):
        sx, sy = cam.world_to_screen(wx, wy)
        assert cam.screen_to_world(sx, sy) == pytest.approx((wx, wy))
    assert cam.world_to_screen(5.0, -3.0) == (550, 310)  # the centre is the viewport centre
    assert cam.world_to_screen(5.0, -2.0)[1] < 310  # world +Y is up on screen
    before = cam.screen_to_world(300, 200)
    cam.zoom_at(300, 200, 3.0)
    assert cam.scale == pytest.approx(7.5)
    assert cam.screen_to_world(300, 200) == pytest.approx(before)
    cam.pan(10, 0)
    assert cam.screen_to_world(310, 200) == pytest.approx(before)
    cam.fit(-10, -10, 10, 30)
    xmin, ymin, xmax, ymax = cam.window
    assert xmin <= -10 and ymin <= -10 and xmax >= 10 and ymax >= 30


def test_load_save_load_gives_an_equal_level_and_keeps_comments(level1, tmp_path):
    model = EditorModel(level1)
    out = tmp_path / "copy.toml"
    model.save(out)
    assert out.read_text() == level1.read_text()  # untouched: byte for byte
    assert load_level(out) == load_level(level1)
    model.move_to(0, 12.5, -4.0)
    model.save(out)
    text = out.read_text()
    assert text.startswith("# Space level 1: a sun, one planet with a moon.")
    again = load_level(out)
    assert again == model.level and again != load_level(level1)
    assert again.objects[0].position == (12.5, -4.0, 0.0)


def test_every_edit_then_undo_restores_the_file_exactly(level1):
    model = EditorModel(level1)
    original = model.text()
    states = [original]
    i = model.add("planet", 30.0, 40.0)
    states.append(model.text())
    model.set_param_text(i, "radius", "2.5")
    model.set_param(i, "color", [0.5, 0.5, 1.0])
    model.move_to(0, -5.0, 5.0)
    model.begin_gesture()
    for step in range(1, 11):  # a drag: many live moves, one undo step
        model.move_to(i, 30.0 + step, 40.0 + 0.5 * step)
    model.end_gesture()
    states.append(model.text())
    model.remove_param(i, "radius")
    model.delete(2)
    states.append(model.text())
    assert model.level.objects[-1].position == (40.0, 45.0, 0.0)
    edits = len(model.undo_stack)
    assert edits == 7
    while model.undo():
        pass
    assert model.text() == original and not model.dirty
    assert model.level == load_level(level1)
    for _ in range(edits):
        model.redo()
    assert model.text() == states[-1]


def test_the_inspector_rows_show_every_plain_key_as_toml(level1):
    model = EditorModel(level1)
    rows = dict(model.param_rows(0))
    assert rows["radius"] == "12.0" and rows["emissive"] == "true"
    assert rows["texture"] == '"sun"' and rows["color"] == "[1.0, 0.85, 0.4]"
    assert rows["parent"] == "none" and "kind" not in rows
    model.set_param_text(0, "color", "[0.5, 0.5, 0.5]")
    assert model.params(0).color == (0.5, 0.5, 0.5)
    model.set_param_text(0, "spin_period", "")  # empty: back to the default
    assert "spin_period" not in model.entries()[0] and model.params(0).spin_period == 0.0


def test_refused_edits_change_nothing_and_say_why(level1):
    model = EditorModel(level1)
    text = model.text()
    with pytest.raises(UserError,
                       match=r"objects\[0\]\.radius: expected a number >= 0.001 .*line 13"):
        model.set_param_text(0, "radius", "-1")
    with pytest.raises(UserError, match="did you mean 'radius'"):
        model.set_param(0, "raduis", 3.0)
    with pytest.raises(UserError, match="set by other keys"):
        model.move_to(1, 5.0, 5.0)  # terra's place comes from its parent
    with pytest.raises(UserError, match="parent chain loops"):
        model.set_param(0, "parent", "luna")
    with pytest.raises(UserError, match="not a TOML value"):
        value_from_text("__import__('os')")
    assert model.text() == text and model.undo_stack == []


def test_an_invalid_level_is_refused_before_editing(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('[level]\ngame = "space"\n[[objects]]\nkind = "planet"\nradius = 0\n')
    with pytest.raises(UserError, match=r"bad.toml: objects\[0\].radius: .* \(line 5\)"):
        EditorModel(bad)
    proc = subprocess.run([sys.executable, "-m", "game", "edit", str(bad)], cwd=ROOT,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and "objects[0].radius" in proc.stderr


def test_a_save_interrupted_before_the_rename_leaves_the_old_file(level1, monkeypatch):
    model = EditorModel(level1)
    before = level1.read_bytes()
    model.move_to(0, 99.0, 0.0)

    def crash(src, dst):
        raise OSError("power cut")

    monkeypatch.setattr(os, "replace", crash)
    with pytest.raises(UserError, match="cannot save .power cut."):  # a status line, no crash
        model.save()
    assert level1.read_bytes() == before
    assert sorted(p.name for p in level1.parent.iterdir()) == ["level1.toml"]  # no temp left
    assert model.dirty
    monkeypatch.undo()
    model.save()
    assert load_level(level1).objects[0].position == (99.0, 0.0, 0.0) and not model.dirty


@pytest.mark.usefixtures("fake_game")
def test_paths_are_drawn_and_edited_live_and_undo_cleanly(tmp_path):
    path = tmp_path / "fake.toml"
    path.write_text(FAKE)
    model = EditorModel(path)
    assert model.path_fields(0) == ["path"] and model.path_points(0, "path") == []
    model.add_path_key(0, "path", 10.0, 0.0)  # a new path: the object's place, then the click
    model.add_path_key(0, "path", 10.0, 10.0)
    keys = model.path_of(0, "path").keys
    assert [k.position for k in keys] == [(1.0, 2.0, 3.0), (10.0, 0.0, 3.0), (10.0, 10.0, 3.0)]
    assert [k.time for k in keys] == [0.0, 1.0, 2.0]
    curve = model.path_points(0, "path", 21)
    assert curve[0] == pytest.approx((1.0, 2.0)) and curve[-1] == pytest.approx((10.0, 10.0))
    model.begin_gesture()
    model.move_path_key(0, "path", 1, 20.0, 0.0)
    model.end_gesture()
    moved = model.path_points(0, "path", 21)
    assert moved[10] == pytest.approx((20.0, 0.0)) and moved != curve
    model.delete_path_key(0, "path", 2)
    assert len(model.path_of(0, "path").keys) == 2
    saved = model.save(tmp_path / "out.toml")
    assert load_level(saved) == model.level
    assert "# A fake level with a comment that must survive" in saved.read_text()
    assert "# where" in saved.read_text()
    model.delete_path_key(0, "path", 1)  # below two keys the path goes
    assert model.path_of(0, "path") is None
    while model.undo():
        pass
    assert model.text() == FAKE


@pytest.mark.usefixtures("fake_game")
def test_objects_placed_by_x_y_only_are_added_moved_and_given_3d_paths(tmp_path):
    path = tmp_path / "fake.toml"
    path.write_text(FAKE)
    model = EditorModel(path)
    i = model.add("post", 5.0, 6.0)
    assert model.params(i).position == (5.0, 6.0)
    model.move_to(i, -1.5, 2.25)
    assert model.params(i).position == (-1.5, 2.25) and model.footprint(i)[:2] == (-1.5, 2.25)
    model.add_path_key(i, "path", 10.0, 0.0)
    assert [k.position for k in model.path_of(i, "path").keys] == [
        (-1.5, 2.25, 0.0), (10.0, 0.0, 0.0)]
    assert load_level(model.save()) == model.level


def test_the_editor_builds_a_playable_level_from_the_template(tmp_path):
    from game.leveldoc.template import template
    from game.sim import simulate

    path = tmp_path / "mine.toml"
    path.write_text(template("space"))
    model = EditorModel(path)
    sun = model.add("planet", 0.0, 0.0)
    model.set_param(sun, "emissive", True)
    model.set_param_text(sun, "radius", "10")
    moon = model.add("planet", 40.0, 0.0)
    model.set_param_text(moon, "orbit_period", "30")
    model.save()
    out = simulate(str(path), 120)
    planets = sum(p.kind == "planet" for p in model.level.objects)
    assert out["objects"]["planet"] == planets and planets >= 3
    assert "# A new space level" in path.read_text()


def test_the_editor_logic_imports_no_pygame_or_gl():
    code = ("import sys, json, game.editor.model, game.editor.camera\n"
            "print(json.dumps(sorted(m for m in sys.modules "
            "if m.split('.')[0] in ('pygame', 'OpenGL'))))")
    proc = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout) == []


# -- the pygame front end, driven with synthetic events on an offscreen surface -------------
@pytest.fixture
def app(level1, monkeypatch):
    monkeypatch.setenv("SDL_VIDEODRIVER", "offscreen")
    monkeypatch.setenv("SDL_AUDIODRIVER", "dummy")
    import pygame

    from game.editor.app import SIZE, EditorApp

    pygame.init()
    yield EditorApp(EditorModel(level1), pygame.Surface(SIZE))
    pygame.quit()


def event(kind, **data):
    import pygame

    return pygame.event.Event(getattr(pygame, kind), **data)


def test_colour_picking_finds_what_is_drawn(app):
    cam = app.camera
    sun = cam.world_to_screen(0.0, 0.0)
    luna = cam.world_to_screen(70.0, 0.0)
    assert app.pick(sun) == ("object", 0)
    assert app.pick(luna) == ("object", 2)
    empty = cam.world_to_screen(0.0, 40.0)
    assert app.pick(empty) is None
    assert app.pick((5, 5)) is None  # the palette is not the view


def test_the_app_adds_drags_edits_undoes_and_saves(app):
    import pygame

    model, cam = app.model, app.camera
    original = model.text()
    planet = app.palette().index("planet")
    app.handle(event("MOUSEBUTTONDOWN", pos=app.palette_rect(planet).center, button=1))
    assert app.mode == "add" and app.adding == "planet"
    target = cam.world_to_screen(20.0, 30.0)
    app.handle(event("MOUSEBUTTONDOWN", pos=target, button=1))
    assert len(model.level.objects) == 4 and model.selection == 3
    x, y, _ = model.footprint(3)
    assert (x, y) == pytest.approx((20.0, 30.0), abs=2 / cam.scale)
    start = cam.world_to_screen(x, y)
    app.handle(event("MOUSEBUTTONDOWN", pos=start, button=1))
    for k in range(1, 6):
        pos = (start[0] + 10 * k, start[1])
        app.handle(event("MOUSEMOTION", pos=pos, rel=(10, 0), buttons=(1, 0, 0)))
    app.handle(event("MOUSEBUTTONUP", pos=pos, button=1))
    assert model.footprint(3)[0] == pytest.approx(x + 50 / cam.scale, abs=0.01)
    app.draw()  # the inspector lays out its rows
    rect = dict((key, r) for r, key in app._param_rows)["radius"]
    app.handle(event("MOUSEBUTTONDOWN", pos=rect.center, button=1))
    app.editing = ("radius", "")
    app.handle(event("TEXTINPUT", text="3.5"))
    app.handle(event("KEYDOWN", key=pygame.K_RETURN, mod=0))
    assert model.params(3).radius == 3.5
    app.draw()
    flag = dict((key, r) for r, key in app._param_rows)["emissive"]
    app.handle(event("MOUSEBUTTONDOWN", pos=flag.center, button=1))  # one click toggles
    assert model.params(3).emissive is True
    app.handle(event("KEYDOWN", key=pygame.K_z, mod=pygame.KMOD_CTRL))
    app.handle(event("MOUSEWHEEL", x=0, y=2))
    app.draw()
    for _ in range(3):
        app.handle(event("KEYDOWN", key=pygame.K_z, mod=pygame.KMOD_CTRL))
    assert model.text() == original
    app.handle(event("KEYDOWN", key=pygame.K_y, mod=pygame.KMOD_CTRL))
    app.handle(event("KEYDOWN", key=pygame.K_s, mod=pygame.KMOD_CTRL))
    assert load_level(model.path) == model.level and len(model.level.objects) == 4
    app.handle(event("QUIT"))
    assert not app.running


@pytest.mark.parametrize("text", [
    '[level]\ngame = "space"\n',
    'objects = [{kind = "planet", name = "a"}]\n[level]\ngame = "space"\n',
])
def test_objects_are_added_to_empty_levels_and_inline_arrays(tmp_path, text):
    path = tmp_path / "l.toml"
    path.write_text(text)
    model = EditorModel(path)
    before = len(model.level.objects)
    i = model.add("planet", 1.0, 2.0)
    model.move_to(i, 3.0, 4.0)
    assert len(model.level.objects) == before + 1
    assert load_level(model.save()).objects[i].position == (3.0, 4.0, 0.0)
    while model.undo():
        pass
    assert model.text() == text


def test_typing_into_a_clicked_field_replaces_its_value_and_backspace_edits_it(app):
    import pygame

    app.model.select(0)  # the sun
    app.draw()
    rect = dict((key, r) for r, key in app._param_rows)["radius"]
    app.handle(event("MOUSEBUTTONDOWN", pos=rect.center, button=1))
    app.draw()  # shows the old value selected
    for ch in "12":
        app.handle(event("TEXTINPUT", text=ch))
    app.handle(event("KEYDOWN", key=pygame.K_RETURN, mod=0))
    assert app.model.params(0).radius == 12.0  # not the old value with "12" appended
    app.draw()
    rect = dict((key, r) for r, key in app._param_rows)["radius"]
    app.handle(event("MOUSEBUTTONDOWN", pos=rect.center, button=1))
    app.handle(event("KEYDOWN", key=pygame.K_BACKSPACE, mod=0))  # "12.0" -> "12."
    app.handle(event("TEXTINPUT", text="5"))
    app.handle(event("KEYDOWN", key=pygame.K_RETURN, mod=0))
    assert app.model.params(0).radius == 12.5


def test_clicking_away_drops_an_unfinished_edit_so_it_never_lands_on_another_object(app):
    import pygame

    model, cam = app.model, app.camera
    model.select(0)
    app.draw()
    rect = dict((key, r) for r, key in app._param_rows)["radius"]
    app.handle(event("MOUSEBUTTONDOWN", pos=rect.center, button=1))
    app.handle(event("TEXTINPUT", text="1"))
    luna = cam.world_to_screen(70.0, 0.0)
    app.handle(event("MOUSEBUTTONDOWN", pos=luna, button=1))  # select another object
    app.handle(event("MOUSEBUTTONUP", pos=luna, button=1))
    before = model.text()
    app.handle(event("TEXTINPUT", text="2"))
    app.handle(event("KEYDOWN", key=pygame.K_RETURN, mod=0))
    assert model.selection == 2 and model.text() == before and app.editing is None
