"""The game uses retro3d only through its public API, and its generated assets are current."""

from __future__ import annotations

import ast
from pathlib import Path

import marble_maze
from marble_maze import assetgen

HERE = Path(__file__).resolve().parent
PACKAGE = Path(marble_maze.__file__).resolve().parent
# The one test that opens the play loop imports it from the command that owns it:
# game.api has no play driver (the window is the CLI's business, not a game's).
PLAY_TEST = {"test_play.py": {"game.commands.play"}}
ALLOWED = {"game.api"}  # for the game's own modules
ALLOWED_IN_TESTS = {"game.api", "game.api.tools", "game.testing"}


def game_imports(path: Path) -> set[str]:
    """The modules of retro3d (``game`` and below) a Python file imports."""
    tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names = [node.module]
        else:
            continue
        found |= {n for n in names if n == "game" or n.startswith("game.")}
    return found


def test_the_game_imports_nothing_of_retro3d_but_game_api():
    files = sorted(PACKAGE.glob("*.py"))
    assert len(files) >= 9  # __init__, assetgen and the seven kinds
    used = {f.name: game_imports(f) for f in files}
    assert {name: mods - ALLOWED for name, mods in used.items() if mods - ALLOWED} == {}
    assert used["marble.py"] == {"game.api"}  # the check finds imports where they are


def test_its_tests_import_only_the_api_and_the_test_helpers():
    bad = {}
    for f in sorted(HERE.glob("*.py")):
        extra = game_imports(f) - ALLOWED_IN_TESTS - PLAY_TEST.get(f.name, set())
        if extra:
            bad[f.name] = extra
    assert bad == {}


def test_the_import_check_catches_an_internal_import(tmp_path):
    sneaky = tmp_path / "sneaky.py"
    sneaky.write_text("import os\nfrom game.core.world import World\nimport game.render\n"
                      "from game import api\n")
    assert game_imports(sneaky) == {"game.core.world", "game.render", "game"}


def test_the_committed_assets_are_what_the_generator_makes(tmp_path):
    made = assetgen.generate(tmp_path)
    assert len(made) == len(assetgen.TEXTURES) + len(assetgen.MESHES) + len(assetgen.SOUNDS)
    for path in made:
        rel = path.relative_to(tmp_path)
        shipped = PACKAGE / "assets" / rel
        assert shipped.read_bytes() == path.read_bytes(), (
            f"{rel} is stale: run python -m marble_maze.assetgen and commit")


def test_textures_are_pictures_not_flat_colours():
    import numpy as np

    for name, fn in assetgen.TEXTURES.items():
        img = fn()
        assert img.dtype == np.uint8 and img.ndim == 3, name
        assert img.std() > 10, f"{name} is nearly one colour"
