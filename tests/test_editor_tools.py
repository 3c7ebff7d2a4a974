"""Editor: labels that do not overlap, the palette, grid snapping, play-test, path warnings."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pygame
import pytest

from game.editor.model import EditorModel
from game.editor.tools import grid_step, place_labels, snap
from tests.test_editor import SPACE, event

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def app(tmp_path, monkeypatch):
    monkeypatch.setenv("SDL_VIDEODRIVER", "offscreen")
    monkeypatch.setenv("SDL_AUDIODRIVER", "dummy")
    from game.editor.app import SIZE, EditorApp

    path = tmp_path / "level1.toml"
    path.write_text(SPACE)
    pygame.init()
    yield EditorApp(EditorModel(path), pygame.Surface(SIZE))
    pygame.quit()


def test_labels_of_crowded_objects_never_overlap():
    boxes = [(100, 100, 6), (112, 100, 6), (100, 112, 6), (300, 300, 6)]
    sizes = [(40, 14)] * 4
    rects = place_labels(boxes, sizes)
    placed = [r for r in rects if r is not None]
    assert all(a.colliderect(b) is False for i, a in enumerate(placed) for b in placed[i + 1:])
    for rect, (x, y, _r) in zip(rects, boxes, strict=True):  # nor over another's circle
        others = [pygame.Rect(bx - br, by - br, 2 * br, 2 * br) for bx, by, br in boxes
                  if (bx, by) != (x, y)]
        assert rect is None or rect.collidelist(others) < 0
    assert rects[0] is not None and rects[3] is not None  # first come and the loner: placed
    assert rects[3].left == 300 + 6 + 3  # with room, the label sits at the right


def test_the_editor_labels_a_moon_beside_its_planet_without_running_together(app):
    app.camera.fit(-100, -100, 100, 100)
    app.camera.zoom_at(*app.camera.world_to_screen(0, 0), 0.2)  # far out: objects crowd
    labelled = app.label_rects()
    rects = [r for _, _, r in labelled if r is not None]
    assert len(rects) >= 2
    assert not any(a.colliderect(b) for i, a in enumerate(rects) for b in rects[i + 1:])
    app.model.select(2)
    assert app.label_rects()[0][0] == 2 and app.label_rects()[0][2] is not None


def test_the_palette_offers_no_bullets_or_explosions(app):
    assert "bullet" in app.model.kinds() and "explosion" in app.model.kinds()
    assert "bullet" not in app.palette() and "explosion" not in app.palette()
    assert {"planet", "ship", "avatar"} <= set(app.palette())


def test_grid_snapping_places_and_moves_on_the_grid(app):
    step = grid_step(app.camera.scale)
    assert snap(12.4, 10.0) == 10.0 and snap(-0.2, 1.0) == 0.0
    app.handle(event("KEYDOWN", key=pygame.K_g, mod=0))
    assert app.snapping and "snapping on" in app.message
    ship = app.palette().index("ship")
    app.handle(event("MOUSEBUTTONDOWN", pos=app.palette_rect(ship).center, button=1))
    pos = app.camera.world_to_screen(2.3 * step, 3.4 * step)
    app.handle(event("MOUSEBUTTONDOWN", pos=pos, button=1))
    i = app.model.selection
    assert i is not None, app.message
    x, y, _ = app.model.footprint(i)
    assert (x, y) == pytest.approx((2 * step, 3 * step))
    start = app.camera.world_to_screen(x, y)
    app.handle(event("MOUSEBUTTONDOWN", pos=start, button=1))
    end = app.camera.world_to_screen(x + 2.4 * step, y + 0.7 * step)
    app.handle(event("MOUSEMOTION", pos=end, rel=(1, 1), buttons=(1, 0, 0)))
    app.handle(event("MOUSEBUTTONUP", pos=end, button=1))
    assert app.model.footprint(i)[:2] == pytest.approx((x + 2 * step, y + step))


def test_f5_play_tests_the_level_as_edited_and_comes_back(app):
    seen = []

    def fake_run(command):
        seen.append((command, Path(command[-1]).read_text()))
        return 0

    app.run_game = fake_run
    app.model.set_param_text(0, "radius", "13.5")  # unsaved
    app.handle(event("KEYDOWN", key=pygame.K_F5, mod=0))
    (command, text), = seen
    assert command[:5] == [sys.executable, "-m", "game", "play", "--playtest"]  # no bests
    assert Path(command[-1]).parent == app.model.path.parent  # relative assets resolve
    assert text == app.model.text() and "13.5" in text  # the edited level, not the saved one
    assert not Path(command[-1]).exists()  # cleaned up after
    assert "back from play-testing" in app.message and app.running


FAST = SPACE + """
[[objects]]
kind = "ship"
name = "dart"
max_speed = 16.0
[objects.path]
keys = [{ position = [0, 40, 0], time = 0 }, { position = [45, 40, 0], time = 1 },
        { position = [45, 60, 0], time = 8 }]
"""


def test_validate_warns_when_a_path_asks_more_than_a_kinds_top_speed(tmp_path):
    from game.core.advice import level_warnings
    from game.core.level import load_level

    path = tmp_path / "fast.toml"
    path.write_text(FAST)
    warnings = level_warnings(load_level(path))
    # 45 units in 1 s; the curve keeps some of that speed into the next stretch, too
    assert 1 <= len(warnings) <= 2 and all("max_speed 16" in w for w in warnings)
    assert "objects[3].path.keys[1]" in warnings[0]
    speed = float(warnings[0].split("moves ")[1].split(" units/s")[0])
    assert 45 <= speed <= 80  # at least the chord's 45 units/s, as the curve runs
    assert str(path) in warnings[0]
    slow = tmp_path / "slow.toml"
    slow.write_text(FAST.replace("time = 1 }", "time = 4 }"))  # 45 units in 4 s: 11 units/s
    assert level_warnings(load_level(slow)) == []
    proc = subprocess.run([sys.executable, "-m", "game", "validate", str(path)],
                          capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert proc.returncode == 0  # a warning, not an error
    assert proc.stderr.startswith("warning: ") and "fall behind its path" in proc.stderr
    for shipped in sorted((ROOT / "levels").glob("*/*.toml")):  # a Bezier's control points
        assert level_warnings(load_level(shipped)) == [], shipped  # (flyby) are no stretches
