"""The code base keeps the guide's mechanical standards: it passes ruff (style and common
bugs), and every module under game/ is small enough to read in one sitting."""

import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
GAME = ROOT / "game"
MAX_MODULE_LINES = 500  # lines; the developers' guide: "under ~500 lines"
KNOWN_LONG = {  # module (relative to game/) -> why it may be over MAX_MODULE_LINES for now
    "core/draw.py": "503 lines; another engineer works in and near game/core/ now, so its "
                    "split waits until that work has landed",
}


def test_ruff_check_passes():
    ruff = shutil.which("ruff")
    cmd = [ruff] if ruff else [sys.executable, "-m", "ruff"]
    args = [*cmd, "check", "game", "tests"]
    proc = subprocess.run(args, capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def long_modules(root: Path, limit: int = MAX_MODULE_LINES) -> dict[str, int]:
    """Module path relative to ``root`` -> its line count, for every ``.py`` file under
    ``root`` over ``limit`` lines (a wheel's copied ``_data`` left out)."""
    found = {}
    for path in sorted(root.rglob("*.py")):
        if "_data" in path.relative_to(root).parts:
            continue
        lines = len(path.read_text(encoding="utf-8").splitlines())
        if lines > limit:
            found[path.relative_to(root).as_posix()] = lines
    return found


def test_no_module_under_game_is_over_500_lines():
    """Split a module that grows past the limit along its seams (one concern per module)."""
    offenders = {p: n for p, n in long_modules(GAME).items() if p not in KNOWN_LONG}
    listed = ", ".join(f"game/{p} ({n} lines)" for p, n in offenders.items())
    assert not offenders, f"modules over {MAX_MODULE_LINES} lines: {listed}"


def test_every_known_long_module_is_still_long():
    """An exception whose module was split (or shrank) is taken off the list."""
    stale = sorted(set(KNOWN_LONG) - set(long_modules(GAME)))
    assert not stale, f"within {MAX_MODULE_LINES} lines now, drop from KNOWN_LONG: {stale}"


def test_the_line_count_lists_each_module_over_the_limit_with_its_count(tmp_path):
    (tmp_path / "pkg").mkdir()
    (tmp_path / "pkg" / "long.py").write_text("x = 1\n" * 501)
    (tmp_path / "pkg" / "just.py").write_text("x = 1\n" * 500)
    (tmp_path / "_data").mkdir()
    (tmp_path / "_data" / "copy.py").write_text("x = 1\n" * 900)
    assert long_modules(tmp_path) == {"pkg/long.py": 501}


MOVED = {  # old module -> {public name: the module it lives in now}, from the splits for size
    "game.editor.model": {
        "value_from_text": "game.editor.typed", "MAX_TYPED_CHARS": "game.editor.typed",
        "recovery_path": "game.editor.recovery", "write_recovery": "game.editor.recovery",
        "Step": "game.editor.history", "MAX_UNDO": "game.editor.history",
        "MAX_UNDO_BYTES": "game.editor.history", "DIGITS": "game.editor.edits",
        "PATH_SAMPLES": "game.editor.queries", "PICK_MIN_RADIUS": "game.editor.queries",
    },
    "game.leveldoc": {
        **dict.fromkeys(["num", "type_text", "range_text", "unit_text", "default_of",
                         "toml_value", "default_text", "example_value", "example_entry",
                         "first_line", "key_table", "toml_block"], "game.leveldoc.fields"),
        **dict.fromkeys(["HEADER_NOTE", "PATH_EXAMPLE", "generate_docs", "level_titles",
                         "level_pictures"], "game.leveldoc.reference"),
        **dict.fromkeys(["TEMPLATE_SPACING", "shipped_kinds", "template"],
                        "game.leveldoc.template"),
    },
    "game.ui.player": {"mtime": "game.ui.runs", "watched_files": "game.ui.runs",
                       "first_game": "game.ui.menustack"},
}


def test_names_moved_by_a_split_are_still_importable_where_they_were():
    import importlib

    wrong = [f"{old}.{name}" for old, names in MOVED.items() for name, new in names.items()
             if getattr(importlib.import_module(old), name, None)
             is not getattr(importlib.import_module(new), name)]
    assert wrong == []
    model = importlib.import_module("game.editor.model")
    assert set(MOVED["game.editor.model"]) | {"EditorModel"} == set(model.__all__)
    assert set(MOVED["game.leveldoc"]) == set(importlib.import_module("game.leveldoc").__all__)
