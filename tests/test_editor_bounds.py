"""The editor on big levels and on levels that validate but do not build yet (issue 12)."""

import pytest
import tomlkit

from game.core.errors import UserError
from game.core.level import load_level
from game.editor.model import EditorModel


def many_ships(n: int) -> str:
    return '[level]\ngame = "space"\n' + "".join(
        f'[[objects]]\nkind = "ship"\nname = "s{i}"\nposition = [{3 * i}, 0, 0]\n'
        for i in range(n))


def test_drawing_a_big_level_dumps_and_builds_it_once_not_once_per_object(tmp_path, monkeypatch):
    import pygame

    from game.core.level import Level
    from game.editor.app import SIZE, EditorApp

    path = tmp_path / "big.toml"
    path.write_text(many_ships(200))
    dumps, builds = [], []
    real_dumps, real_build = tomlkit.dumps, Level.build
    monkeypatch.setattr(tomlkit, "dumps", lambda *a, **k: dumps.append(1) or real_dumps(*a, **k))
    monkeypatch.setattr(Level, "build", lambda *a, **k: builds.append(1) or real_build(*a, **k))
    pygame.font.init()
    try:
        model = EditorModel(path)
        app = EditorApp(model, pygame.Surface(SIZE))
        app.draw()
        assert model.pick(3.0 * 17, 0.0) == 17
    finally:
        pygame.quit()
    # 1,000 ships once took 20 s and 10,000 planets over 300 s: a dump per object
    assert dumps == [] and len(builds) == 1


def test_a_troll_level_with_no_objects_can_be_repaired_in_the_editor(tmp_path):
    path = tmp_path / "empty.toml"
    path.write_text('[level]\ngame = "troll"\n')
    model = EditorModel(path)
    assert "needs one avatar, has 0" in model.problem
    model.add("troll", 10.0, 0.0)  # still no avatar: accepted, the level is not done yet
    assert "needs one avatar" in model.problem and len(model.world_objects()) == 1
    model.add("avatar", 0.0, 0.0)
    assert model.problem is None
    with pytest.raises(UserError, match="needs at least one troll"):
        model.delete(0)  # a level that builds is never broken by an edit
    model.save()
    assert [p.kind for p in load_level(path).objects] == ["troll", "avatar"]
    load_level(path).build()
    model.undo()
    assert "needs one avatar" in model.problem  # undo goes back to the unfinished level


@pytest.mark.parametrize("typed", ["9" * 5000, "[" * 900 + "]" * 900, "1\nx = 2", "1" * 2000])
def test_a_typed_value_is_one_bounded_toml_value_or_a_one_line_error(typed):
    from game.editor.model import value_from_text

    with pytest.raises(UserError) as err:
        value_from_text(typed)
    assert "\n" not in str(err.value) and len(str(err.value)) < 120
