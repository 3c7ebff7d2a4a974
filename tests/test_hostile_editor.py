"""The editor never loses work: a typed value it cannot hold is a message, an unexpected
error leaves a recovery copy the next edit opens, undo keeps differences, and one-object
edits give what checking the whole level gives (issue 23, failure 7).
"""

from __future__ import annotations

import pytest

from game.commands.bench.hostile import crowd_level
from tests.hostile_util import ROOT

NESTED = "[" * 330 + "]" * 330  # under the 1000 characters a typed value may have


def test_a_deeply_nested_typed_value_is_a_message_and_the_edits_stay(tmp_path):
    import pygame

    from game.editor.app import EditorApp

    level = tmp_path / "l.toml"
    level.write_text((ROOT / "levels" / "space" / "level1.toml").read_text())
    from game.editor.model import EditorModel

    model = EditorModel(level)
    pygame.font.init()
    app = EditorApp(model, pygame.Surface((900, 600)))
    ship = [p.kind for p in model.level.objects].index("ship")
    model.move_to(ship, 12.0, 34.0)  # an unsaved edit
    edited = model.text()
    for value in (NESTED, "[" * 900, "9" * 999, "{a = " * 150 + "1" + "}" * 150):
        assert not app.attempt(model.set_param_text, ship, "speed", value)
        assert app.message_is_error and app.message.isprintable()
        assert model.text() == edited and model.dirty
    app.draw()

    def broken(*_):
        raise KeyError("radius")  # any bug met by one edit

    assert not app.attempt(broken)
    assert "KeyError" in app.message and model.text() == edited


def test_an_unexpected_error_keeps_a_recovery_copy_that_the_next_edit_opens(tmp_path,
                                                                          monkeypatch,
                                                                          capsys):
    from game.editor import app as editor_app
    from game.editor.model import EditorModel
    from game.editor.recovery import recovery_path

    level = tmp_path / "l.toml"
    saved = (ROOT / "levels" / "space" / "level1.toml").read_text()
    level.write_text(saved)
    model = EditorModel(level, recover=True)

    def crash(self, clock_fps=60, stop=None):
        self.model.move_to([p.kind for p in model.level.objects].index("ship"), 5.0, 6.0)
        raise RuntimeError("a bug")

    monkeypatch.setattr(editor_app.EditorApp, "run", crash)
    with pytest.raises(RuntimeError):
        editor_app.main(model)
    edited = model.text()
    copy = recovery_path(level)
    assert copy.name == ".l.toml.recover" and copy.read_text() == edited
    assert level.read_text() == saved
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and ".l.toml.recover" in err[0]
    again = EditorModel(level, recover=True)  # what `edit` opens next
    assert again.text() == edited and again.dirty and again.recovered == copy
    again.undo()  # back to the file as saved
    assert again.text() == saved
    again.redo()
    again.save()
    assert level.read_text() == edited and not copy.exists()


def test_undo_keeps_differences_not_copies_of_the_level(tmp_path):
    from game.editor import history
    from game.editor.history import Step
    from game.editor.model import EditorModel

    level = tmp_path / "big.toml"
    level.write_text(crowd_level("space", "planet", 2000))
    model = EditorModel(level)
    text = model.text()
    for i in range(20):
        model.move_to(100 + i, float(i), 1.0)
    held = sum(step.size for step in model.undo_stack)
    assert held < 20 * 200 < len(text)  # each step holds what it changed
    while model.undo():
        pass
    assert model.text() == text
    steps = [Step(0, "x" * (30 * 1024 * 1024), "", None) for _ in range(5)]
    history.trim(steps)
    assert sum(s.size for s in steps) <= history.MAX_UNDO_BYTES and len(steps) == 3


def test_one_object_edits_give_what_checking_the_whole_level_gives(tmp_path):
    import random

    from game.core.level import parse_level
    from game.editor.model import EditorModel

    level = tmp_path / "l.toml"
    level.write_text((ROOT / "levels" / "space" / "level3.toml").read_text()
                     + "".join(f'[[objects]]\nkind = "planet"\nname = "extra{i}"\n'
                               f"position = [{i * 9.0}, 40.0, 0.0]\n" for i in range(30)))
    model = EditorModel(level)
    rng = random.Random(5)
    for _ in range(40):
        movable = [i for i in range(len(model.level.objects)) if model.movable(i)]
        i = rng.choice(movable)
        action = rng.choice(("move", "radius", "name", "undo", "redo", "add", "delete"))
        if action == "move":
            try:
                model.move_to(i, rng.uniform(-50, 50), rng.uniform(-50, 50))
            except Exception:
                pass
        elif action == "radius" and "radius" in type(model.params(i)).model_fields:
            model.set_param_text(i, "radius", str(round(rng.uniform(0.5, 5), 2)))
        elif action == "name":
            try:
                model.set_param_text(i, "name", rng.choice(['"extra3"', '"fresh"', "none"]))
            except Exception:
                pass
        elif action == "add":
            model.add(rng.choice(("planet", "ship", "emitter")), rng.uniform(-50, 50), 3.0)
        elif action == "delete":
            try:
                model.delete(rng.randrange(len(model.level.objects)))
            except Exception:  # one another object names: refused
                pass
        else:
            getattr(model, action)()
        whole = parse_level(model.text(), level, rules=False)
        assert model.level == whole
        full = whole.build(setup=not whole.unmet).level_objects
        assert [(o.position.x, o.position.y, o.radius) for o in model.world_objects()] == \
            [(o.position.x, o.position.y, o.radius) for o in full]
