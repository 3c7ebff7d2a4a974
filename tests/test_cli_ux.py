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
