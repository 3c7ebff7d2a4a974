"""The layers: game/core imports only game/core; game/render imports no game; no engine
module names a game.

game/render may use the engine and helpers (game.core, game.md2, game.assetgen,
game.quiet) but nothing that is a game (any registered game's package, game.common's
shared kinds) or sits above the renderer (commands, the editor, the API).

Outside the built-in games' own packages (game/space, game/troll) nothing in game/
imports a game or compares a game's name with a literal: the engine asks a game's
spec (its title, levels, score, controls, music, palette, limits) instead.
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


# -- nothing outside a game names a game -------------------------------------------------
def built_in_games() -> dict[str, str]:
    """Game name -> package of every game that retro3d itself registers (space, troll)."""
    from game.core.registry import entries

    found = {name: e.value.split(":")[0] for name, e in entries().items()
             if e.value.startswith("game.")}
    assert {"space", "troll"} <= set(found)
    return found


def engine_files() -> list[Path]:
    """Every module of the engine: all of game/ but the built-in games' own packages."""
    games = {pkg.split(".")[1] for pkg in built_in_games().values()}
    return [p for p in sorted(GAME.rglob("*.py"))
            if p.relative_to(GAME).parts[0] not in games and "_data" not in p.parts]


def _mentions_game(node: ast.AST) -> bool:
    """The expression reads something called a game (``world.game``, ``title_game``)."""
    return any(("game" in n.id.lower()) if isinstance(n, ast.Name)
               else ("game" in n.attr.lower()) if isinstance(n, ast.Attribute) else False
               for n in ast.walk(node))


def _literals(node: ast.AST) -> list[str]:
    """The strings a comparison operand spells out: a constant, or a tuple/list/set of them."""
    items = node.elts if isinstance(node, ast.Tuple | ast.List | ast.Set) else [node]
    return [n.value for n in items if isinstance(n, ast.Constant) and isinstance(n.value, str)]


def names_a_game(path: Path, names) -> list[str]:
    """Lines of ``path`` that compare a game's name with a literal or pass one as ``game=``."""
    out = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Compare):
            operands = [node.left, *node.comparators]
            for i, operand in enumerate(operands):
                spelt = set(_literals(operand)) & names
                others = operands[:i] + operands[i + 1:]
                if spelt and any(_mentions_game(o) for o in others):
                    out.append(f"{node.lineno}: compares a game's name with {sorted(spelt)}")
        elif isinstance(node, ast.keyword) and node.arg == "game":
            spelt = set(_literals(node.value)) & names
            if spelt:
                out.append(f"{node.value.lineno}: game={sorted(spelt)[0]!r}")
    return out


def test_no_engine_module_imports_a_game():
    """game/core, render, ui, editor, commands, limits.py and the rest import no game."""
    forbidden = game_packages()
    bad = []
    for path in engine_files():
        for line, module in imports_of(path):
            if within(module, forbidden):
                bad.append(f"{path.relative_to(GAME.parent)}:{line}: imports {module}")
    assert bad == []


def test_no_engine_module_compares_a_game_name_with_a_literal():
    """The engine asks the spec (title, levels, score, controls ...), never a game's name."""
    names = set(built_in_games())
    bad = [f"{path.relative_to(GAME.parent)}:{line}" for path in engine_files()
           for line in names_a_game(path, names)]
    assert bad == []


def test_the_game_name_check_sees_comparisons_and_keywords(tmp_path):
    src = tmp_path / "m.py"
    src.write_text("def f(world, p, name):\n"
                   "    if world.game == 'troll': pass\n"
                   "    if p.title_game in ('space', 'x'): pass\n"
                   "    if name in ('space', 'p'): pass\n"  # a key name, not a game
                   "    World(game='space')\n")
    found = names_a_game(src, {"space", "troll"})
    assert [line.split(":")[0] for line in found] == ["2", "3", "5"]
    assert engine_files() and not any("space" in p.parts for p in engine_files())
