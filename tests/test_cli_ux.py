"""User-facing command errors: a bad path or file is one line and exit 2, never a traceback."""

from __future__ import annotations

from pathlib import Path

from game.cli import main

ROOT = Path(__file__).resolve().parents[1]
SPACE1 = ROOT / "levels" / "space" / "level1.toml"


def run_cli(capsys, *args):
    code = main([str(a) for a in args])
    out, err = capsys.readouterr()
    return code, out, err


def one_line_error(err: str, *words: str) -> bool:
    lines = err.strip().splitlines()
    return len(lines) == 1 and lines[0].startswith("error: ") and all(w in lines[0] for w in words)


def test_new_level_and_docs_onto_a_folder_are_one_line_errors(tmp_path, capsys):
    folder = tmp_path / "taken.toml"
    folder.mkdir()
    code, _, err = run_cli(capsys, "new-level", "--game", "space", "--force", folder)
    assert code == 2 and one_line_error(err, str(folder), "cannot write")
    code, _, err = run_cli(capsys, "docs", "--out", folder)
    assert code == 2 and one_line_error(err, str(folder), "cannot write")
    assert folder.is_dir() and not list(folder.iterdir())
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]  # no temp left


def test_play_refuses_an_unwritable_record_path_before_opening_a_window(tmp_path, capsys):
    folder = tmp_path / "rec.jsonl"
    folder.mkdir()
    code, _, err = run_cli(capsys, "play", "--record", folder)
    assert code == 2 and one_line_error(err, "--record", "is a folder")
    code, _, err = run_cli(capsys, "play", "--record", tmp_path / "no" / "rec.jsonl")
    assert code == 2 and one_line_error(err, "--record", "does not exist")


def test_f12_into_an_unwritable_folder_is_a_hud_message_and_play_goes_on(tmp_path):
    import pygame

    from tests.render_util import close_player, frames, open_player

    p = open_player(SPACE1, tmp_path)
    try:
        (tmp_path / "shots").write_text("a file where the folder should be")
        f12 = pygame.event.Event(pygame.KEYDOWN, key=pygame.key.key_code("f12"), mod=0)
        frames(p, 1, [f12])
        frames(p, 2)
        assert p.running and p.world.tick == 3
        assert "cannot save a screenshot" in p.message and "shots" in p.message
    finally:
        close_player(p)


def test_a_recording_that_cannot_be_saved_is_one_error_and_the_window_still_closes(tmp_path):
    import pygame
    import pytest

    from game.core.errors import UserError
    from tests.render_util import frames, open_player

    p = open_player(SPACE1, tmp_path)
    frames(p, 2)
    (tmp_path / "rec.jsonl").mkdir()  # the folder changed under the running game
    with pytest.raises(UserError, match="--record: cannot write"):
        p.close()
    assert not pygame.display.get_init()


def test_edit_screenshot_checks_its_path_and_writes_an_opaque_png(tmp_path, capsys):
    import pygame

    code, _, err = run_cli(capsys, "edit", SPACE1, "--screenshot", tmp_path / "no" / "e.png")
    assert code == 2 and one_line_error(err, "--screenshot", "does not exist")
    code, _, err = run_cli(capsys, "edit", SPACE1, "--screenshot", tmp_path / "e.txt")
    assert code == 2 and one_line_error(err, "--screenshot", ".png")
    assert not (tmp_path / "e.txt").exists()
    shot = tmp_path / "e.png"
    assert run_cli(capsys, "edit", SPACE1, "--screenshot", shot)[0] == 0
    img = pygame.image.load(str(shot))
    assert img.get_size() == (1200, 760)
    assert img.get_at((600, 380))[:3] != (255, 255, 255)


def test_an_editor_save_that_cannot_be_written_is_refused_and_keeps_the_edits(tmp_path):
    import pytest

    from game.core.errors import UserError
    from game.editor.model import EditorModel

    level = tmp_path / "l.toml"
    level.write_text(SPACE1.read_text())
    model = EditorModel(level)
    model.move_to(0, 12.0, 3.0)
    with pytest.raises(UserError, match="cannot save"):
        model.save(tmp_path)  # a folder: the Ctrl+S path when the file became one
    assert model.dirty
    assert model.save() == level and not model.dirty


def test_edit_without_a_display_says_so_instead_of_an_invisible_window(tmp_path):
    import os
    import subprocess
    import sys

    env = {k: v for k, v in os.environ.items()
           if k not in ("DISPLAY", "WAYLAND_DISPLAY", "SDL_VIDEODRIVER", "PYOPENGL_PLATFORM")}
    proc = subprocess.run([sys.executable, "-m", "game", "edit", str(SPACE1)], env=env,
                          capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert proc.returncode == 2 and "no display" in proc.stderr
    assert "Traceback" not in proc.stderr and "pygame" not in proc.stdout


def test_the_editor_opens_an_empty_level_at_a_usable_zoom(tmp_path):
    from game.editor.camera import Camera2D
    from game.editor.model import EditorModel

    level = tmp_path / "bare.toml"
    level.write_text('[level]\ngame = "space"\n')
    cam = Camera2D(viewport=(150, 0, 750, 736))
    cam.fit(*EditorModel(level).bounds())
    xmin, ymin, xmax, ymax = cam.window
    assert xmax - xmin >= 40 and ymax - ymin >= 40  # a planet of radius 5 fits, not 0.1 units


def test_assets_into_a_blocked_folder_is_a_one_line_error(tmp_path, capsys):
    out = tmp_path / "out"
    out.mkdir()
    (out / "textures").write_text("a file where the folder should be")
    code, _, err = run_cli(capsys, "assets", "--out", out, "--only", "textures")
    assert code == 2 and one_line_error(err, "--out", "textures")


def test_output_into_a_closed_pipe_stops_quietly():
    import subprocess
    import sys

    proc = subprocess.Popen([sys.executable, "-m", "game", "validate", str(SPACE1), str(SPACE1)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=ROOT)
    proc.stdout.close()  # as `| head -0` would, before the command prints
    err = proc.stderr.read().decode()
    proc.wait(timeout=60)
    assert "Traceback" not in err and "BrokenPipe" not in err
    assert proc.returncode == 141


def test_the_result_screen_is_centred_and_fits_a_narrow_window(tmp_path):
    from game.core.draw import RecordingRenderer
    from tests.render_util import close_player, frames, open_player

    level = tmp_path / "l.toml"
    level.write_text(SPACE1.read_text())  # level1 names a next level: the longest menu
    for w in (960, 300):
        p = open_player(level, tmp_path)
        try:
            p.renderer.resize((w, 600))
            p.world.rules = lambda world: "won"
            frames(p, 120)
            assert p.menu.title == "You won"
            p.say("level.toml: objects[1].radius: expected a number > 0, got -3 (line 12)")
            rec = RecordingRenderer()
            p.overlay(rec)
            texts = [c[1] for c in rec.calls if c[0] == "hud_text"]
            assert {"You won", "Next level", "Play again"} <= {t[2] for t in texts}
            for x, _, text, _, size in texts:
                tw = p.text_width(text, size)
                assert x >= 0 and x + tw <= w, (w, text)
                if text in ("You won", "Next level"):
                    assert abs(x + tw / 2 - w / 2) <= 2, (w, text)
        finally:
            close_player(p)


def test_a_window_with_pyopengl_on_egl_asks_sdl_for_an_egl_context_too():
    from game.render.context import match_sdl_to_pyopengl

    env = {"PYOPENGL_PLATFORM": "egl", "DISPLAY": ":0"}
    match_sdl_to_pyopengl(env)
    assert env["SDL_VIDEO_X11_FORCE_EGL"] == "1"  # else GLX window, EGL calls: no context
    env = {"DISPLAY": ":0"}
    match_sdl_to_pyopengl(env)
    assert "SDL_VIDEO_X11_FORCE_EGL" not in env  # the usual GLX path is left alone
