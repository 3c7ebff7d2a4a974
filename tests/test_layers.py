"""The layers: game/core imports only game/core; game/render imports no game.

game/render may use the engine and helpers (game.core, game.md2, game.assetgen,
game.quiet) but nothing that is a game (any registered game's package, game.common's
shared kinds) or sits above the renderer (commands, the editor, the API).
"""

from __future__ import annotations

import ast
from pathlib import Path

GAME = Path(__file__).resolve().parents[1] / "game"

ABOVE_RENDER = {"game.common", "game.commands", "game.editor", "game.cli", "game.sim",
                "game.api", "game.apidoc", "game.leveldoc", "game.docimages"}


def game_packages() -> set[str]:
    """The package of every registered game (game.space, game.troll, plugins)."""
    from game.core.registry import entries

    return {e.value.split(":")[0] for e in entries().values()}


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


def within(module: str, packages) -> bool:
    return any(module == p or module.startswith(p + ".") for p in packages)


def offenders(package: str, ok) -> list[str]:
    bad = []
    for path in sorted((GAME / package).rglob("*.py")):
        for line, module in imports_of(path):
            if not ok(module):
                bad.append(f"{path.relative_to(GAME.parent)}:{line}: imports {module}")
    return bad


def test_core_imports_only_core():
    assert offenders("core", lambda m: within(m, {"game.core"})) == []


def test_render_imports_no_game():
    forbidden = game_packages() | ABOVE_RENDER
    assert {"game.space", "game.troll"} <= forbidden
    assert offenders("render", lambda m: not within(m, forbidden)) == []


def test_the_check_sees_lazy_imports_inside_functions(tmp_path):
    src = tmp_path / "m.py"
    src.write_text("def f():\n    from game.registry import games\n    import game.space\n")
    assert imports_of(src) == [(2, "game.registry"), (3, "game.space")]
