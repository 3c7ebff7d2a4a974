"""Level files are bounded before they are parsed: depth, line length, keys, integers.

Each test is a shrunk reproducer of a file that once gave a traceback, gigabytes of
memory or minutes of work (issue 12).
"""

import math
import tracemalloc

from pyglm import glm

from game.core import schema
from game.core.draw import RecordingRenderer
from game.core.level import (
    MAX_DEPTH,
    MAX_KEY_PREFIXES,
    MAX_LINE_CHARS,
    MAX_TABLE_KEYS,
    check_text,
)
from game.space.planet import Planet

HEAD = '[level]\ngame = "space"\n'


def issues_of(text: str) -> list[str]:
    level, issues = check_text(text, "t.toml")
    assert (level is None) == bool(issues)
    return [str(i) for i in issues]


def chain_text(n: int) -> str:
    out = [HEAD, '[[objects]]\nkind = "planet"\nname = "p0"\n']
    for i in range(1, n):
        out.append(f'[[objects]]\nkind = "planet"\nname = "p{i}"\nparent = "p{i - 1}"\n'
                   "distance = 1.0\norbit_period = 10.0\n")
    return "".join(out)


def test_a_parent_chain_deeper_than_the_limit_is_refused_with_its_line():
    deepest = schema.MAX_CHAIN_DEPTH
    assert issues_of(chain_text(deepest + 1)) == []  # p32 has 32 parents: allowed
    # p33 is the first planet with 33 parents: its table starts on line 6 + 6 * 32
    want = ("t.toml: objects[33].parent: 33 parents above this object; a parent chain "
            f"may be at most 32 deep (line {6 + 6 * 32 + 3})")
    assert issues_of(chain_text(deepest + 2)) == [want]
    # 9,999 planets in one chain: once minutes of set-up, now one message (linear walk)
    assert issues_of(chain_text(9999)) == [want]


def test_a_parent_loop_is_named_with_its_line():
    text = HEAD + ''.join(
        f'[[objects]]\nkind = "planet"\nname = "{a}"\nparent = "{b}"\n'
        for a, b in (("a", "b"), ("b", "c"), ("c", "a"))
    )
    assert issues_of(text) == [
        "t.toml: objects[0].parent: parent chain loops (a -> b -> c -> a) (line 6)"
    ]


def test_positions_and_drawing_walk_any_chain_without_recursion():
    planets = [Planet(radius=1.0, position=(1.0, 2.0, 3.0), distance=0.0)]
    for _ in range(5000):  # far past Python's recursion limit
        p = Planet(radius=1.0, distance=2.0, orbit_period=10.0, phase_deg=90.0)
        p.parent = planets[-1]
        planets.append(p)
    # each orbit at phase 90 degrees adds (0, 2, 0) at t = 0
    pos = planets[-1].position_at(0.0)
    assert math.isclose(pos.x, 1.0, abs_tol=1e-2)
    assert math.isclose(pos.y, 2.0 + 2 * 5000, rel_tol=1e-4)
    r = RecordingRenderer()
    planets[-1]._apply_orbit(r, 0.0)
    assert [c[0] for c in r.calls].count("translate") == 1 + 5000 + 1  # root, then one per orbit
    assert r.calls[0] == ("translate", (glm.vec3(1.0, 2.0, 3.0),))


def test_an_integer_of_thousands_of_digits_is_an_issue_with_its_line():
    text = HEAD + "seed = " + "9" * 5000 + "\n"
    assert issues_of(text) == ["t.toml: an integer of more than 4300 digits (line 3)"]


def test_a_dotted_key_of_many_parts_is_refused_before_the_parser_sees_it():
    tracemalloc.start()
    try:
        # 40 KB, one key of 20,000 parts: tomllib alone once took 2.3 GB for it
        long_key = HEAD + "[settings]\n" + ".".join(["a"] * 20_000) + " = 1\n"
        assert issues_of(long_key) == [
            f"t.toml: a line of 40003 characters, at most {MAX_LINE_CHARS} (line 4)"]
        # short enough a line, still too many parts
        deep = HEAD + "[settings]\n" + ".".join(["a"] * (MAX_DEPTH + 1)) + " = 1\n"
        assert issues_of(deep) == [
            f"t.toml: a dotted key of 17 parts or more, at most {MAX_DEPTH} (line 4)"]
        # in an inline table and in a header too
        inline = HEAD + "x = {" + ".".join(["b"] * 40) + " = 1}\n"
        assert "a dotted key of 40 parts" in issues_of(inline)[0]
        header = HEAD + "[" + ".".join(["c"] * 30) + "]\n"
        assert issues_of(header)[0].endswith("(line 3)")
        # many legal keys of 16 parts: tomllib keeps every prefix of every one
        many = HEAD + "[settings]\n" + "\n".join(
            ".".join([f"k{i}"] + ["a"] * 15) + " = 1" for i in range(MAX_KEY_PREFIXES // 15 + 1)
        )
        assert "parts of dotted keys in all" in issues_of(many)[0]
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < 100 * 1024 * 1024  # bytes; the first of these once took 2.3 GB


def test_a_table_of_too_many_keys_is_refused_before_validation():
    text = HEAD + "[settings]\n" + "".join(f"k{i} = 1\n" for i in range(MAX_TABLE_KEYS + 1))
    assert issues_of(text) == [
        f"t.toml: settings: a table of {MAX_TABLE_KEYS + 1} keys, at most {MAX_TABLE_KEYS} (line 3)"
    ]


def test_floats_in_arrays_and_table_headers_are_not_counted_as_deep_keys():
    text = HEAD + "".join(
        f'[[objects]]\nkind = "planet"\nname = "p{i}"\nposition = [1.5, 2.5, 3.5]\n'
        f'color = [0.5, 0.5, 0.5]\n' for i in range(200)
    )
    assert issues_of(text) == []


def test_control_characters_from_key_names_are_escaped_and_lines_stay_whole():
    text = HEAD + '[settings]\n"\\u001b[2J\\u001b[31mHELLO" = 1\n"a\\nb" = 2\n'
    got = issues_of(text)
    assert [g.split(" (expected")[0] for g in got] == [
        't.toml: settings."\\u001b[2J\\u001b[31mHELLO": unknown key \'\\x1b[2J\\x1b[31mHELLO\'',
        't.toml: settings."a\\nb": unknown key \'a\\nb\'',
    ]
    assert got[0].endswith("(line 4)") and got[1].endswith("(line 5)")
    assert all(s.isprintable() for s in got)


def test_quoted_keys_get_their_own_line_not_the_tables():
    text = HEAD + '[settings]\nskybox = "starfield"\n"sky box" = 1\n\'lit\' = 2\n'
    got = issues_of(text)
    assert got[0].startswith('t.toml: settings."sky box": unknown key') and got[0].endswith(
        "(line 5)")
    assert got[1].startswith("t.toml: settings.lit: unknown key") and got[1].endswith("(line 6)")


def test_every_user_error_escapes_what_it_echoes():
    from game.core.errors import UserError

    err = UserError("level.toml: clip 'run\t' \x1b[31m\u2028\x85 ok é")
    assert str(err) == "level.toml: clip 'run\\t' \\x1b[31m\\u2028\\x85 ok é"


def _lowest(meta, tp):
    b = schema.bounds(meta)
    if "ge" in b:
        return tp(b["ge"])
    if "gt" in b:
        return math.nextafter(b["gt"], math.inf) if tp is float else int(b["gt"]) + 1
    return None


def _finite(value) -> bool:
    if isinstance(value, float):
        return math.isfinite(value)
    if isinstance(value, dict):
        return all(map(_finite, value.values()))
    if isinstance(value, list):
        return all(map(_finite, value))
    return True


def test_every_number_at_its_lowest_allowed_value_keeps_the_state_finite():
    """mass = 5e-324 or a hill radius of 5e-324 once put inf and NaN into the state."""
    import warnings
    from pathlib import Path

    import numpy as np
    import tomlkit

    from game.core.errors import UserError
    from game.core.level import parse_level
    from game.core.statehash import world_state
    from game.sim import run

    root = Path(__file__).resolve().parents[1] / "levels"
    tried = 0
    for path in (root / "space" / "level1.toml", root / "troll" / "level1.toml"):
        text = path.read_text()
        level = parse_level(text, path)
        kinds = {}
        for i, p in enumerate(level.objects):
            kinds.setdefault(p.kind, i)
        for i in kinds.values():
            for loc, value, meta in schema.walk(level.objects[i]):
                if isinstance(value, bool) or not isinstance(value, int | float):
                    continue
                low = _lowest(meta, type(value))
                doc = tomlkit.parse(text)
                node = doc["objects"][i]
                try:
                    for part in loc[:-1]:
                        node = node[part]
                    if len(loc) > 1:  # nested: only tables the file writes
                        node[loc[-1]]
                except (KeyError, IndexError, TypeError):
                    continue
                node[loc[-1]] = low
                if loc[:1] == ("hills",):  # the hill's centre on a grid point: d = 0
                    node["x"], node["y"] = 0.0, 0.0
                try:
                    world = parse_level(tomlkit.dumps(doc), path).build()
                except UserError:
                    continue  # refused with a message: fine
                with warnings.catch_warnings(), np.errstate(all="raise"):
                    warnings.simplefilter("error")
                    run(world, 30)
                tried += 1
                state = world_state(world)["objects"]
                assert _finite(state), (path.name, level.objects[i].kind, loc, low)
    assert tried > 60


def test_the_limits_table_lists_every_limit_of_the_readers():
    """A new MAX_ constant in a module that reads files must show in docs/levels.md."""
    import game.core.assetcheck
    import game.core.inputs
    import game.core.level
    import game.core.levelcheck
    import game.md2.format
    from game.limits import limit_rows

    listed = {id(v) for _, rows in limit_rows() for _, v, _ in rows}
    values = {v for _, rows in limit_rows() for _, v, _ in rows}
    missing = []
    for module in (game.core.level, game.core.levelcheck, game.core.inputs,
                   game.core.assetcheck, schema, game.md2.format):
        for name, value in vars(module).items():
            if name.startswith(("MAX_", "MIN_")) and isinstance(value, int | float):
                if id(value) not in listed and value not in values:
                    missing.append(f"{module.__name__}.{name}")
    assert missing == []
