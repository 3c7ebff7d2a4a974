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
