"""Level validation: the broken-file corpus, limits, safety, validate/new-level/docs CLIs."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from game.core.errors import UserError
from game.core.level import check_file, check_text, load_level, parse_level
from tests.fakegame import fake_game  # noqa: F401  (a fixture)

ROOT = Path(__file__).resolve().parents[1]
CORPUS = ROOT / "tests" / "levels_corpus"
LEVEL1 = ROOT / "levels" / "space" / "level1.toml"

# file -> the exact first message (with the corpus folder left out of the path)
EXPECTED = {
    "asset_absolute.toml": 'asset_absolute.toml: objects[0].texture: an absolute path is not '
    'allowed; use a path relative to assets/ (line 8)',
    "asset_backslash.toml": 'asset_backslash.toml: objects[0].texture: use / between folders, '
    'not \\ (line 8)',
    "asset_dotdot.toml": "asset_dotdot.toml: objects[0].texture: '..' is not allowed; assets "
    "must be inside assets/ or the level folder (line 8)",
    "asset_fake_png.toml": "asset_fake_png.toml: objects[0].texture: asset 'fake.png': not a "
    "PNG file (line 8)",
    "asset_hidden.toml": "asset_hidden.toml: objects[0].texture: '.secret' is not a plain file "
    "name (letters, digits, _ . - only, no leading .) (line 8)",
    "asset_huge_png.toml": "asset_huge_png.toml: objects[0].texture: asset 'huge.png': "
    "100000x100000 pixels, at most 8192 a side and 16777216 in all (line 8)",
    "asset_missing.toml": "asset_missing.toml: objects[0].texture: texture 'nowhere.png' not "
    "found in the level folder or assets/ (line 8)",
    "asset_odd_chars.toml": "asset_odd_chars.toml: objects[0].texture: 'sun;rm -rf' is not a "
    "plain file name (letters, digits, _ . - only, no leading .) (line 8)",
    "asset_symlink.toml": "asset_symlink.toml: objects[0].texture: 'escape.png' is a link that "
    "leads outside assets/ and the level folder (line 8)",
    "binary.toml": 'binary.toml: not a text file (contains NUL bytes)',
    "blank.toml": 'blank.toml: empty file (expected a [level] table)',
    "bool_as_text.toml": "bool_as_text.toml: objects[0].emissive: expected true or false, got "
    "'yes' (line 8)",
    "color_out_of_range.toml": 'color_out_of_range.toml: objects[0].color[0]: expected a '
    'number >= 0 and <= 1, got 2.0 (line 8)',
    "date_value.toml": 'date_value.toml: level.name: expected text in quotes, got the date '
    '2026-12-14 (line 3)',
    "dates_in_vector.toml": 'dates_in_vector.toml: objects[0].position[0]: expected a number, '
    'got the date 1979-05-27 (line 6)',
    "deep_nesting.toml": 'deep_nesting.toml: arrays or tables nested deeper than 16 levels',
    "distance_huge.toml": 'distance_huge.toml: objects[0].distance: expected a number >= 0 and '
    '<= 1000000, got 1000000000000.0 (line 8)',
    "duplicate_name.toml": "duplicate_name.toml: objects[1].name: 'sun' is already the name of "
    "objects[0] (line 11)",
    "empty.toml": 'empty.toml: empty file (expected a [level] table)',
    "game_missing.toml": 'game_missing.toml: level.game: required key is missing (line 1)',
    "game_unknown.toml": "game_unknown.toml: level.game: unknown game 'spcae' (did you mean "
    "'space'?) (line 2)",
    "header_unknown_key.toml": "header_unknown_key.toml: level.sed: unknown key 'sed' (did you "
    "mean 'seed'?) (line 3)",
    "inf.toml": 'inf.toml: objects[0].spin_period: expected a number >= -100000 and <= 100000, '
    'got inf (line 8)',
    "kind_missing.toml": 'kind_missing.toml: objects[0].kind: required key is missing '
    '(expected one of: avatar, bullet, camera, emitter, explosion, figure, planet, ship) (line 5)',
    "kind_unknown.toml": "kind_unknown.toml: objects[0].kind: unknown kind 'plant' (did you "
    "mean 'planet'?) (line 6)",
    "latin1.toml": 'latin1.toml: not a text file (invalid UTF-8) (line 3)',
    "name_with_space.toml": "name_with_space.toml: objects[0].name: expected letters, digits, "
    "_ or - only, got 'my sun' (line 7)",
    "nan.toml": 'nan.toml: objects[0].radius: expected a finite number, got nan (line 8)',
    "no_level.toml": 'no_level.toml: required table [level] is missing (it names the game)',
    "number_as_text.toml": "number_as_text.toml: objects[0].radius: expected a number, got '5' "
    "(line 8)",
    "object_not_table.toml": 'object_not_table.toml: objects[0]: expected a table, got 1 (line '
    '1)',
    "objects_not_tables.toml": 'objects_not_tables.toml: objects: expected [[objects]] tables '
    '(line 1)',
    "parent_loop.toml": "parent_loop.toml: objects[0].parent: parent chain loops (a -> b -> a) "
    "(line 8)",
    "particles_huge.toml": 'particles_huge.toml: objects[0].count: expected an integer >= 1 and '
    '<= 5000, got 1000000000 (line 6)',
    "radius_negative.toml": 'radius_negative.toml: objects[0].radius: expected a number >= '
    '0.001 and <= 1000000, got -1.0 (line 8)',
    "seed_float.toml": 'seed_float.toml: level.seed: expected an integer, got 1.5 (line 3)',
    "seed_negative.toml": 'seed_negative.toml: level.seed: expected an integer >= 0 and <= '
    '9223372036854775807, got -1 (line 3)',
    "skybox_empty.toml": 'skybox_empty.toml: settings.skybox: must not be empty (line 6)',
    "syntax_bare_value.toml": 'syntax_bare_value.toml: invalid TOML: Invalid value (at line 8, '
    'column 10)',
    "syntax_duplicate_key.toml": 'syntax_duplicate_key.toml: invalid TOML: Cannot overwrite a '
    'value (at line 9, column 13)',
    "syntax_header.toml": "syntax_header.toml: invalid TOML: Expected ']]' at the end of an "
    "array declaration (at line 5, column 10)",
    "title_too_long.toml": 'title_too_long.toml: level.name: expected at most 100 characters '
    '(line 3)',
    "too_many_lights.toml": 'too_many_lights.toml: settings.lights: expected at most 7 '
    'entries, got 8 (line 6)',
    "troll_cells_huge.toml": 'troll_cells_huge.toml: objects[0].cells: expected an integer >= 2 '
    'and <= 512, got 100000 (line 7)',
    "troll_heightmap_escape.toml": "troll_heightmap_escape.toml: objects[0].heightmap: '..' is "
    "not allowed; assets must be inside assets/ or the level folder (line 6)",
    "troll_heightmap_huge.toml": "troll_heightmap_huge.toml: objects[0].heightmap: asset "
    "'huge.png': 100000x100000 pixels, at most 8192 a side and 16777216 in all (line 6)",
    "troll_position_3d.toml": 'troll_position_3d.toml: objects[0].position: expected at most 2 '
    'values, got 3 (line 6)',
    "truncated.toml": 'truncated.toml: invalid TOML: Unterminated string (at end of document) '
    '(the file may be truncated) (line 8)',
    "unknown_key.toml": "unknown_key.toml: objects[0].radus: unknown key 'radus' (did you mean "
    "'radius'?) (line 8)",
    "unknown_nested_key.toml": "unknown_nested_key.toml: settings.lights[0].colour: unknown "
    "key 'colour' (did you mean 'color'?) (line 8)",
    "unknown_parent.toml": "unknown_parent.toml: objects[1].parent: no object is named 'snu' "
    "(did you mean 'sun'?) (line 11)",
    "unknown_setting.toml": "unknown_setting.toml: settings.skybx: unknown key 'skybx' (did "
    "you mean 'skybox'?) (line 6)",
    "unknown_table.toml": "unknown_table.toml: setings: unknown top-level table (did you mean "
    "'settings'?) (line 5)",
    "vector_as_number.toml": 'vector_as_number.toml: objects[0].position: expected an array '
    '[...], got 5 (line 8)',
    "vector_too_long.toml": 'vector_too_long.toml: objects[0].position: expected at most 3 '
    'values, got 4 (line 8)',
    "vector_too_short.toml": 'vector_too_short.toml: objects[0].position[2]: too few values: '
    'expected 3 (line 8)',
}


def first_message(path: Path) -> str:
    """The message load_level would raise (checks, then a trial build)."""
    with pytest.raises(UserError) as info:
        load_level(path).build()
    return str(info.value).replace(f"{path.parent}/", "")


def corpus_file(name: str, tmp_path: Path) -> Path:
    """The corpus file ``name``; asset_symlink.toml in a folder of its own beside the link
    it needs, made here: an sdist (and git on some systems) keeps no symbolic links."""
    if name != "asset_symlink.toml":
        return CORPUS / name
    outside = tmp_path / "elsewhere" / "secret.png"
    outside.parent.mkdir()
    outside.write_bytes((CORPUS / "fake.png").read_bytes())
    level = tmp_path / "level"
    level.mkdir()
    shutil.copy(CORPUS / name, level / name)
    os.symlink(outside, level / "escape.png")
    return level / name


def test_the_corpus_is_large_and_every_file_has_its_message():
    files = sorted(p.name for p in CORPUS.glob("*.toml"))
    assert len(files) >= 30
    assert files == sorted(EXPECTED)


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_each_broken_file_gives_its_one_line_message(name, tmp_path):
    message = first_message(corpus_file(name, tmp_path))
    assert message.split(" (and ")[0] == EXPECTED[name]
    assert "\n" not in message and "Traceback" not in message


def test_validate_reports_every_problem_not_just_the_first():
    text = (
        '[level]\ngame = "space"\n\n[[objects]]\nkind = "planet"\nradus = 1.0\n'
        '\n[[objects]]\nkind = "planet"\nradius = -2.0\ncolor = [1, 1, "red"]\n'
    )
    level, issues = check_text(text, "x.toml")
    assert level is None
    assert [str(i) for i in issues] == [
        "x.toml: objects[0].radus: unknown key 'radus' (did you mean 'radius'?) (line 6)",
        "x.toml: objects[1].radius: expected a number >= 0.001 and <= 1000000, got -2.0 (line 10)",
        "x.toml: objects[1].color[2]: expected a number, got 'red' (line 11)",
    ]
    with pytest.raises(UserError, match=r"^x.toml: .*\(line 6\) \(and 2 more; run: python -m"):
        parse_level(text, "x.toml")


def test_a_bad_object_does_not_shift_the_others_messages():
    text = (
        '[level]\ngame = "space"\n\n[[objects]]\nkind = "plnet"\n\n'
        '[[objects]]\nkind = "planet"\nparent = "nobody"\n'
    )
    _, issues = check_text(text, "x.toml")
    assert [str(i) for i in issues] == [
        "x.toml: objects[0].kind: unknown kind 'plnet' (did you mean 'planet'?) (line 5)",
        "x.toml: objects[1].parent: no object is named 'nobody' (line 9)",
    ]


@pytest.mark.parametrize("value, shown", [("[]", "an array of 0"), ("{}", "a table"),
                                          ("3", "3")])
def test_a_kind_that_is_not_text_is_an_issue_not_a_traceback(value, shown):
    # an array or a table is unhashable: 'kind not in spec.kinds' raised TypeError
    _, issues = check_text(f'[level]\ngame = "space"\n\n[[objects]]\nkind = {value}\n', "x.toml")
    assert len(issues) == 1
    assert str(issues[0]).startswith("x.toml: objects[0].kind: expected a kind name in quotes")
    assert f"got {shown}" in str(issues[0]) and "(line 5)" in str(issues[0])


def test_a_million_objects_and_a_huge_file_are_refused_quickly(tmp_path):
    many = tmp_path / "many.toml"
    many.write_text("objects = [\n" + '{kind="planet"},\n' * 10_001
                    + ']\n[level]\ngame = "space"\n')
    _, issues = check_file(many)
    want = f"{many}: objects: 10001 objects, a level may have at most 10000 (line 1)"
    assert str(issues[0]) == want
    huge = tmp_path / "huge.toml"
    huge.write_text('[level]\ngame = "space"\n' + "objects = [" + '{kind="planet"},' * 1_000_000)
    _, issues = check_file(huge)
    assert str(issues[0]) == f"{huge}: {huge.stat().st_size} bytes, a level file may have 2097152"


def test_devices_folders_and_missing_files_are_one_line_errors(tmp_path):
    for path, message in (
        ("/dev/zero", "/dev/zero: not a regular file (a device or a pipe?)"),
        (str(tmp_path), f"{tmp_path}: is a folder, not a level file"),
        (str(tmp_path / "nope.toml"), f"{tmp_path}/nope.toml: level file not found"),
    ):
        with pytest.raises(UserError) as info:
            load_level(path)
        assert str(info.value) == message


def test_a_field_bound_narrower_than_its_type_is_enforced():
    # cooldown: NonNegative = Field(0.4, le=60): pydantic keeps the alias's le=1e6
    text = '[level]\ngame = "troll"\n\n[[objects]]\nkind = "avatar"\ncooldown = 100.0\n'
    _, issues = check_text(text, "t.toml")
    assert [str(i) for i in issues] == [
        "t.toml: objects[0].cooldown: expected a number >= 0 and <= 60, got 100.0 (line 6)"
    ]


@pytest.mark.usefixtures("fake_game")
def test_counts_grids_and_paths_are_bounded_for_any_kind():
    head = '[level]\ngame = "fake"\n\n[[objects]]\nkind = "marker"\n'

    def first(extra):
        _, issues = check_text(head + extra, "f.toml")
        return str(issues[0]) if issues else None

    assert first("particles = 1000000000\n") == (
        "f.toml: objects[0].particles: expected an integer >= 0 and <= 100000, got 1000000000 "
        "(line 6)"
    )
    assert first("grid = [100000, 100000]\n") == (
        "f.toml: objects[0].grid[0]: expected an integer >= 2 and <= 4097, got 100000 (line 6)"
    )
    budget = head + "particles = 100000\n" + ('\n[[objects]]\nkind = "marker"\nparticles = 100000\n'
                                                * 10)
    _, issues = check_text(budget, "f.toml")
    assert str(issues[0]) == (
        "f.toml: objects[0].particles: the level asks for 1100000 things in all its counts; "
        "at most 1000000 together (line 6)"
    )
    path = "[objects.path]\nkeys = [{position = [0, 0, 0], time = 2}, {position = [1, 0, 0], "
    path += "time = 1}]\n"
    assert first(path) == "f.toml: objects[0].path: key times must increase: 1 follows 2 (line 6)"
    assert first("[objects.path]\nkeys = [{position = [0, 0, 0], time = 0}]\n").startswith(
        "f.toml: objects[0].path.keys: expected at least 2 entries"
    )
    keys = "[[objects.path.keys]]\nposition = [0, 0, 0]\ntime = 0\n[[objects.path.keys]]\n"
    assert first(keys + "position = [1, 0, 0]\ntime = 1\ntensoin = 0.5\n") == (
        "f.toml: objects[0].path.keys[1].tensoin: unknown key 'tensoin' "
        "(did you mean 'tension'?) (line 12)"
    )
    assert first(keys + "position = [1, 0, 0]\ntime = 1\n") is None


def test_asset_links_inside_the_level_folder_are_fine_and_outside_are_not(tmp_path):
    import pygame

    pygame.image.save(pygame.Surface((1, 1)), str(tmp_path / "skin.png"))  # a real image
    os.symlink(tmp_path / "skin.png", tmp_path / "alias.png")
    outside = tmp_path.parent / f"{tmp_path.name}-outside"
    outside.mkdir()
    (outside / "x.png").write_bytes(b"")
    os.symlink(outside, tmp_path / "linked_dir")
    level = tmp_path / "l.toml"
    for texture, ok in (("alias.png", True), ("skin", True), ("linked_dir/x.png", False)):
        level.write_text(f'[level]\ngame = "space"\n[[objects]]\nkind = "planet"\n'
                         f'texture = "{texture}"\n')
        _, issues = check_file(level)
        assert (not issues) == ok, (texture, issues)


def test_every_number_in_every_schema_has_a_range():
    from game.core import schema
    from game.core.level import LevelHeader
    from game.core.registry import games
    from game.leveldoc.reference import _nested_models

    models = {"LevelHeader": LevelHeader}
    for spec in games().values():
        models[spec.settings.__name__] = spec.settings
        _nested_models(spec.settings, models)
        for cls in spec.kinds.values():
            models[cls.Params.__name__] = cls.Params
            _nested_models(cls.Params, models)
    from game.core.spline import PathParams

    models["PathParams"] = PathParams
    _nested_models(PathParams, models)
    unbounded = []
    for name, model in models.items():
        for key, info in model.model_fields.items():
            stack = [(info.annotation, info.metadata)]
            while stack:
                tp, meta, _ = schema.unwrap(*stack.pop())
                if tp in (int, float):
                    b = schema.bounds(meta)
                    if not ({"ge", "gt"} & set(b) and {"le", "lt"} & set(b)):
                        unbounded.append(f"{name}.{key}")
                for arg in getattr(tp, "__args__", ()):
                    stack.append((arg, ()))
    assert unbounded == []


def cli(*args):
    return subprocess.run(
        [sys.executable, "-m", "game", *map(str, args)],
        capture_output=True, text=True, cwd=ROOT, timeout=120,
    )


def test_validate_exit_codes_and_messages():
    ok = cli("validate", LEVEL1)
    assert ok.returncode == 0 and ok.stdout.strip() == f"{LEVEL1}: ok" and ok.stderr == ""
    bad = cli("validate", LEVEL1, CORPUS / "unknown_key.toml", CORPUS / "parent_loop.toml")
    assert bad.returncode == 2
    assert bad.stderr.splitlines() == [
        f"error: {CORPUS}/{EXPECTED['unknown_key.toml']}",
        f"error: {CORPUS}/{EXPECTED['parent_loop.toml']}",
    ]
    assert "Traceback" not in bad.stderr


def test_simulate_refuses_an_invalid_level_with_the_same_message():
    proc = cli("simulate", CORPUS / "radius_negative.toml", "--ticks", 1)
    assert proc.returncode == 2
    assert proc.stderr.strip() == f"error: {CORPUS}/{EXPECTED['radius_negative.toml']}"


def test_new_level_writes_a_template_that_validates_and_never_overwrites(tmp_path):
    path = tmp_path / "new.toml"
    proc = cli("new-level", "--game", "space", path)
    assert proc.returncode == 0, proc.stderr
    text = path.read_text()
    assert "# " in text and "[[objects]]" in text
    level = load_level(path)
    assert level.header.game == "space" and level.objects
    assert level.build().objects
    path.write_text("mine")
    again = cli("new-level", "--game", "space", path)
    assert again.returncode == 2 and "already exists (use --force" in again.stderr
    assert path.read_text() == "mine"
    assert cli("new-level", "--game", "space", "--force", path).returncode == 0
    assert path.read_text() == text
    wrong = cli("new-level", "--game", "spaec", tmp_path / "w.toml")
    assert wrong.returncode == 2 and "did you mean 'space'?" in wrong.stderr


def test_every_template_and_docs_example_validates():
    import tomllib

    from game.core.registry import games
    from game.core.spline import PathParams
    from game.leveldoc.fields import example_entry
    from game.leveldoc.reference import PATH_EXAMPLE
    from game.leveldoc.template import template

    for name, spec in games().items():
        parse_level(template(name), f"{name}.toml")
        for kind, cls in spec.kinds.items():
            cls.Params.model_validate({"kind": kind, **example_entry(cls.Params)})
    PathParams.model_validate(tomllib.loads(PATH_EXAMPLE)["objects"]["path"])


def test_committed_docs_are_the_generated_ones():
    from game.leveldoc.reference import generate_docs

    committed = (ROOT / "docs" / "levels.md").read_text(encoding="utf-8")
    assert committed == generate_docs(), "docs/levels.md is stale: run python -m game docs"
    check = cli("docs", "--check")
    assert check.returncode == 0 and "levels.md: current" in check.stdout
    for name in ("planet", "skybox", "radius", "PathKey", "tension"):
        assert name in committed


def test_mangled_levels_give_messages_never_exceptions():
    import random

    rng = random.Random(7)
    sources = sorted((ROOT / "levels").glob("*/*.toml"))
    texts = [p.read_text() for p in sources]
    assert texts
    outcomes = {"valid": 0, "invalid": 0}
    for _ in range(300):
        chars = list(rng.choice(texts))
        for _ in range(rng.randint(1, 4)):
            i = rng.randrange(len(chars))
            if rng.random() < 0.5:
                chars[i] = rng.choice('[]{}="\n.,-0123456789aez#\\ ')
            else:
                del chars[i]
        level, issues = check_text("".join(chars), "m.toml")
        if level is not None:
            try:
                level.build()
            except UserError as exc:
                issues = [exc]
        outcomes["invalid" if issues else "valid"] += 1
        for issue in issues:
            assert str(issue).startswith("m.toml") and "\n" not in str(issue)
    assert outcomes["invalid"] > 100  # the mutations do break files


def test_a_bare_asset_name_that_names_no_file_is_caught_by_validation(tmp_path):
    from game.core.level import check_file

    path = tmp_path / "typo.toml"
    path.write_text('[level]\ngame = "space"\n[[objects]]\nkind = "planet"\ntexture = "sunn"\n')
    level, issues = check_file(path)
    assert level is None and len(issues) == 1
    assert issues[0].loc == "objects[0].texture" and issues[0].line == 5
    assert issues[0].message == ("no texture is named 'sunn' (looked for sunn.png in the level "
                                 "folder or assets/)")
    (tmp_path / "sunn.png").write_bytes((ROOT / "assets" / "textures" / "sun.png").read_bytes())
    assert check_file(path)[1] == []  # the level's own folder counts


def test_a_level_saved_with_a_utf8_bom_loads_like_one_without(tmp_path):
    path = tmp_path / "bom.toml"
    path.write_bytes(b"\xef\xbb\xbf" + LEVEL1.read_bytes())
    assert load_level(path).header == load_level(LEVEL1).header


def test_validate_says_when_level_next_names_no_level_beside_it(tmp_path):
    from game.commands.validate import next_issue

    shutil.copy(ROOT / "levels" / "troll" / "level3.toml", tmp_path / "level3.toml")
    text = (ROOT / "levels" / "troll" / "level2.toml").read_text()
    line = text.splitlines().index('next = "level3"') + 1
    (tmp_path / "two.toml").write_text(text.replace('next = "level3"', 'next = "levl3"'))
    bad = cli("validate", tmp_path / "two.toml")
    assert bad.returncode == 2 and bad.stderr.splitlines() == [
        f"error: {tmp_path}/two.toml: level.next: no level 'levl3' in this folder "
        f"(looked for levl3.toml) (did you mean 'level3'?) (line {line})"]
    (tmp_path / "two.toml").write_text(text)  # names level3.toml, which is there
    assert cli("validate", tmp_path / "two.toml").returncode == 0
    assert next_issue(load_level(ROOT / "levels" / "troll" / "level1.toml")) is None
    # play still opens a level whose next is missing: only validate refuses it
    (tmp_path / "two.toml").write_text(text.replace('next = "level3"', 'next = "gone"'))
    assert load_level(tmp_path / "two.toml").header.next == "gone"
