"""The layers: game/core imports no game and no renderer; game/render imports no game."""

from __future__ import annotations

import ast
from pathlib import Path

GAME = Path(__file__).resolve().parents[1] / "game"

# package -> the game packages its modules may import (besides the standard library and
# third-party libraries)
ALLOWED = {
    "core": {"game.core"},
    "render": {"game.core", "game.render", "game.md2", "game.assetgen"},
}


def imports_of(path: Path) -> list[tuple[int, str]]:
    """(line, module) of every import of a game module in one file, lazy ones included."""
    out = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names if a.name.split(".")[0] == "game"]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            if node.module.split(".")[0] == "game":
                names = [f"{node.module}.{a.name}" for a in node.names]
                out += [(node.lineno, n if node.module == "game" else node.module)
                        for n in names]
    return out


def offenders(package: str) -> list[str]:
    allowed = ALLOWED[package]
    bad = []
    for path in sorted((GAME / package).rglob("*.py")):
        for line, module in imports_of(path):
            if not any(module == a or module.startswith(a + ".") for a in allowed):
                bad.append(f"{path.relative_to(GAME.parent)}:{line}: imports {module}")
    return bad


def test_core_imports_only_core():
    assert offenders("core") == []


def test_render_imports_no_game():
    assert offenders("render") == []


def test_the_check_sees_lazy_imports_inside_functions(tmp_path):
    src = tmp_path / "m.py"
    src.write_text("def f():\n    from game.registry import games\n    import game.space\n")
    assert imports_of(src) == [(2, "game.registry"), (3, "game.space")]
