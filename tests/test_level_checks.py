"""Rules between objects fail at validation, with a line, so validate, the editor and F5 agree."""

from __future__ import annotations

import pytest

from game.core.errors import UserError
from game.core.level import check_text
from game.editor.model import EditorModel

TROLL = '[level]\ngame = "troll"\n[[objects]]\nkind = "avatar"\n[[objects]]\nkind = "troll"\n'
SPACE = '[level]\ngame = "space"\n'


@pytest.mark.parametrize("text, issue", [
    (TROLL + '[[objects]]\nkind = "avatar"\n',
     "objects[2]: a troll level needs one avatar, has 2 (line 7)"),
    (TROLL + '[[objects]]\nkind = "terrain"\n[[objects]]\nkind = "terrain"\n',
     "objects[3]: at most one terrain (line 9)"),
    (SPACE + '[[objects]]\nkind = "ship"\nname = "s"\n[[objects]]\nkind = "planet"\n'
     'parent = "s"\n', "objects[1].parent: 's' is not a planet (line 8)"),
    (SPACE + '[[objects]]\nkind = "planet"\nname = "a"\nparent = "b"\n[[objects]]\n'
     'kind = "planet"\nname = "b"\nparent = "a"\n',
     "objects[0].parent: parent chain loops (a -> b -> a) (line 6)"),
    (SPACE + '[[objects]]\nkind = "camera"\nname = "c"\ntarget = "c"\n',
     "objects[0].target: a camera cannot look at itself (line 6)"),
    (TROLL + '[[objects]]\nkind = "camera"\n[[objects]]\nkind = "camera"\n',
     "objects[3].active: only one camera may be active (line 9)"),
])
def test_validate_the_editor_and_a_reload_give_one_message_with_its_line(tmp_path, text, issue):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    level, issues = check_text(text, path)
    assert level is None and [str(i) for i in issues] == [f"{path}: {issue}"]
    with pytest.raises(UserError) as editor:
        EditorModel(path)
    assert str(editor.value) == f"{path}: {issue}"


@pytest.mark.parametrize("text, issue", [
    ('[level]\ngame = "troll"\n[[objects]]\nkind = "troll"\n',
     "objects: a troll level needs one avatar, has 0 (line 3)"),
    ('[level]\ngame = "troll"\n[[objects]]\nkind = "avatar"\n',
     "objects: a troll level needs at least one troll (line 3)"),
])
def test_a_level_that_lacks_objects_fails_validate_and_opens_in_the_editor(tmp_path, text, issue):
    """The editor is where the missing objects are added (issue 12: it refused them all)."""
    path = tmp_path / "unfinished.toml"
    path.write_text(text)
    level, issues = check_text(text, path)
    assert level is None and [str(i) for i in issues] == [f"{path}: {issue}"]
    assert EditorModel(path).problem == f"{path}: {issue}"


def test_a_sound_level_builds_with_what_its_checks_allowed():
    text = (SPACE + '[[objects]]\nkind = "planet"\nname = "sun"\n[[objects]]\nkind = "planet"\n'
            'name = "moon"\nparent = "sun"\ndistance = 20.0\n[[objects]]\nkind = "camera"\n'
            'target = "moon"\n')
    level, issues = check_text(text, "ok.toml")
    assert issues == []
    world = level.build()
    moon, cam = world.find("moon"), world.objects_of("camera")[0]
    assert moon.parent is world.find("sun") and cam.target is moon and world.viewer is cam
