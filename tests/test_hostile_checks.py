"""One check path: a bad asset is the same line, naming its field and level line, from
validate, simulate and the editor, and lines are counted at newlines only (issue 23,
failure 8).

Each failure of issue 23 (the second hardening round) has a test that runs it as
the user did and checks the end with :func:`tests.hostile_util.game`: exit 0 or 2, at
most one stderr line, no traceback, in bounded memory.
"""

from __future__ import annotations

import pytest

from game.commands.bench.hostile import heightmap_png
from game.core.level import check_file, check_text
from tests.hostile_util import ROOT, game


def test_height_map_errors_name_the_field_and_line_in_every_command(tmp_path):
    from game.core.errors import UserError
    from game.editor.model import EditorModel

    (tmp_path / "bad.png").write_bytes(heightmap_png(2000)[:40])  # 2000 a side: too big
    level = tmp_path / "h.toml"
    level.write_text('[level]\ngame = "troll"\n[[objects]]\nkind = "avatar"\n'
                     '[[objects]]\nkind = "terrain"\nheightmap = "bad.png"\n')
    _, issues = check_file(level)
    assert issues[0].loc == "objects[1].heightmap" and issues[0].line == 7
    for command in ("validate", "simulate"):
        proc, _ = game(command, level, *(["--ticks", 1] if command == "simulate" else []))
        assert proc.line == f"error: {issues[0]}"
    with pytest.raises(UserError) as exc:
        EditorModel(level)
    assert str(exc.value) == str(issues[0])


def test_the_editor_refuses_a_bad_model_as_validate_does(tmp_path):
    from game.core.errors import UserError
    from game.editor.model import EditorModel

    data = (ROOT / "assets" / "models" / "troll.md2").read_bytes()
    (tmp_path / "cut.md2").write_bytes(data[: len(data) // 2])
    level = tmp_path / "m.toml"
    level.write_text('[level]\ngame = "troll"\n[[objects]]\nkind = "avatar"\n'
                     '[[objects]]\nkind = "troll"\nmodel = "cut.md2"\n')
    _, issues = check_file(level)
    assert issues and issues[0].loc == "objects[1].model"
    with pytest.raises(UserError, match="objects\\[1\\].model"):
        EditorModel(level)


def test_lines_are_counted_at_newlines_only(tmp_path):
    text = ('[level]\ngame = "space"\n# a comment with \u2028 and \u0085 in it\n'
            '[[objects]]\nkind = "planet"\nradius = -3\n')
    _, issues = check_text(text, tmp_path / "l.toml")
    assert issues[0].line == 6
