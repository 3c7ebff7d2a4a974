"""Seeded mutations of the shipped levels, input files and MD2 model (issue 12).

Each case is a shipped file changed a few times at random (a fixed seed, so every run
tries the same cases): tokens that broke the readers once (control characters, long
integers, dotted keys, NaN, 5e-324, deep brackets, U+2028), numbers swapped for
extreme ones, spans deleted or doubled, lines swapped, the file cut short, header
fields of the MD2 set to edge values. In process, every reader must answer with its
result or one-line, printable UserErrors, never another exception; levels that still
validate are built and stepped. A few of the worst cases run as commands, checked
for exit code 0 or 2, no traceback, one stderr line and bounded memory.
"""

from __future__ import annotations

import math
import random
import re
import struct
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

from game.core.errors import UserError
from game.core.inputs import InputScript
from game.core.level import check_text
from game.core.statehash import state_hash
from game.md2 import Md2Model, parse_md2

ROOT = Path(__file__).resolve().parents[1]
LEVELS = sorted((ROOT / "levels").rglob("*.toml"))
INPUTS = ROOT / "levels" / "space" / "level1.win.jsonl"
MD2 = ROOT / "assets" / "models" / "troll.md2"
SEED = 12  # the issue's number; change it to try other cases
LEVEL_CASES = 400
INPUT_CASES = 200
MD2_CASES = 300
BUILD_EVERY = 1  # build and step one in this many mutated levels that validate
STEPS = 10  # simulation steps of each built level
MAX_RSS = 500 * 1024 * 1024  # bytes a command may take on any input (issue 12)

TOKENS = [
    "\x1b[2J\x1b[31m", "\n", "\u2028", "\x85", "\x0c", "\x00", "\ufeff", "\t", "\r",
    "9" * 4400, "1" * 4300, ".".join(["a"] * 40), "[[objects]]\n", "[settings]\n", "inf",
    "nan", "-inf", "-1e309", "5e-324", "1e308", "-0.0", "{", "}", "[", "]", "[" * 300,
    "{a=" * 50, '"', "'''", '"""', "=", ",", "#", "true", '"\\u001b[2J"', '"\\n"',
    "18446744073709551616", "0x7fffffff", "1979-05-27T07:32:00Z", "a.b.c.d = 1\n",
    'parent = "sun"\n', 'kind = "planet"\n', 'name = "sun"\n', 'kind = "troll"\n',
    'texture = "../../etc/passwd"\n', 'texture = "sun"\n', 'model = "troll"\n',
    "count = 5000\n", "radius = 5e-324\n", "mass = 5e-324\n", 'clips = {attack = "attak"}\n',
    "x" * 12_000,
]
JSON_TOKENS = [
    "true", "false", "null", "1.0", "-1", "NaN", "Infinity", "-Infinity", "1e999",
    "9" * 4400, '"\\u2028"', "\u2028", "\x85", "\x0c", "\ufeff", "[" * 5000, "{", "}",
    '"tick": 1.0', '"down": ["\\u001b[2J"]', '"axes": {"move_x": 2}', '"version": true',
    '{"tick": -1}\n', '{"tick": 0}\n', "\n", ",", '"' + "k" * 40 + '"', "\x1b",
]
NUMBER = re.compile(r"(?<![\w.])-?\d+(?:\.\d+)?(?:e-?\d+)?(?![\w.])")
EXTREMES = ["0", "-1", "5e-324", "1e308", "-1e308", "1e6", "1000001", "nan", "inf",
            "4097", "100001", "2147483648", "0.0001", "-0.0", "1e-3", "360", "3601",
            "9" * 4400]
MILD = ["0", "0.0", "0.001", "0.01", "0.5", "1", "2", "3", "7", "10", "64", "100", "500",
        "1000", "-1", "-10", "-0.5", "45", "90", "180", "-180", "1e5"]  # mostly in range


def mutate_text(text: str, rng: random.Random, tokens: list[str]) -> str:
    """A few random edits of ``text``."""
    for _ in range(rng.randint(1, 4)):
        op = rng.randrange(7)
        pos = rng.randrange(len(text) + 1)
        if op == 0:
            text = text[:pos] + rng.choice(tokens) + text[pos:]
        elif op == 1:
            text = text[:pos] + text[pos + rng.randint(1, 80):]
        elif op == 2:
            span = text[pos:pos + rng.randint(1, 400)]
            text = text[:pos] + span * rng.randint(2, 30) + text[pos:]
        elif op == 3:
            numbers = list(NUMBER.finditer(text))
            if numbers:
                m = rng.choice(numbers)
                text = text[:m.start()] + rng.choice(EXTREMES) + text[m.end():]
        elif op == 4:
            text = text[:pos]
        elif op == 5:
            lines = text.split("\n")
            i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
            lines[i], lines[j] = lines[j], lines[i]
            text = "\n".join(lines)
        else:
            lines = text.split("\n")
            i = rng.randrange(len(lines))
            lines[i] = lines[i] + rng.choice(tokens)
            text = "\n".join(lines)
    return text


def mutate_md2(data: bytes, rng: random.Random) -> bytes:
    """A few random edits of MD2 bytes: header fields, body bytes, floats, length."""
    b = bytearray(data)
    for _ in range(rng.randint(1, 3)):
        if len(b) < 4:
            break
        op = rng.randrange(5) if len(b) > 128 else 0  # a short file: only its header
        if op == 0:  # one of the 17 header int32s set to an edge value
            field = rng.randrange(min(17, len(b) // 4))
            value = rng.choice([0, 1, -1, 2**31 - 1, -(2**31), len(b), len(b) + 4, 8, 68,
                                4096, 4097, 2049, 513])
            b[field * 4:field * 4 + 4] = struct.pack("<i", value)
        elif op == 1:  # random bytes in the body
            for _ in range(rng.randint(1, 50)):
                b[rng.randrange(68, len(b))] = rng.randrange(256)
        elif op == 2:  # a float somewhere becomes NaN, inf or huge
            pos = rng.randrange(68, len(b) - 4) & ~3
            b[pos:pos + 4] = struct.pack("<f", rng.choice([math.nan, math.inf, 3e38, -0.0]))
        elif op == 3:
            del b[rng.randrange(len(b)):]
        else:  # control characters in a frame or skin name
            pos = rng.randrange(68, len(b) - 16)
            b[pos:pos + 4] = rng.choice([b"\x1b[2J", b"run\t", b"\n\n\n\n", b"\xff\xfe\x00a"])
    return bytes(b)


def one_line(message: str) -> bool:
    return bool(message) and message.isprintable()


def replace_numbers(text: str, rng: random.Random) -> str:
    """One to three numbers of the file swapped for extreme ones: still TOML, so the
    checks past the parser (ranges, builds, the simulation) see them."""
    for _ in range(rng.randint(1, 3)):
        numbers = list(NUMBER.finditer(text))
        m = rng.choice(numbers)
        text = text[:m.start()] + rng.choice(MILD if rng.random() < 0.7 else EXTREMES) + (
            text[m.end():])
    return text


def edit_lines(text: str, rng: random.Random) -> str:
    """Lines of an input file dropped, doubled or given axes: mostly still a good file."""
    lines = text.split("\n")
    for _ in range(rng.randint(1, 5)):
        i = rng.randrange(1, len(lines))
        op = rng.randrange(3)
        if op == 0:
            del lines[i]
        elif op == 1:
            lines.insert(i, lines[i])
        elif lines[i].endswith("}"):
            value = rng.choice(["0.5", "-1", "1", "0", "0.12345678", "1.5", "true", "NaN"])
            lines[i] = lines[i][:-1] + f', "axes": {{"move_x": {value}}}}}'
    return "\n".join(lines)


def level_cases():
    rng = random.Random(SEED)
    texts = {p: p.read_text(encoding="utf-8") for p in LEVELS}
    for n in range(LEVEL_CASES):
        path = LEVELS[n % len(LEVELS)]
        if n % 2:
            yield path, replace_numbers(texts[path], rng)
        else:
            yield path, mutate_text(texts[path], rng, TOKENS)


def test_mutated_levels_validate_or_give_one_line_issues():
    built = valid = 0
    for n, (path, text) in enumerate(level_cases()):
        level, issues = check_text(text, path)  # the shipped level's folder: its assets
        for issue in issues:
            assert one_line(str(issue)), (n, str(issue))
        if level is None:
            assert issues, n
            continue
        valid += 1
        if valid % BUILD_EVERY:
            continue
        with warnings.catch_warnings(), np.errstate(over="raise", divide="raise",
                                                     invalid="raise"):
            warnings.simplefilter("error")  # a numpy or PyGLM warning is a line on stderr
            try:
                world = level.build()
            except UserError as exc:
                assert one_line(str(exc)), (n, str(exc))
                continue
            for _ in range(STEPS):
                world.step()
        assert len(state_hash(world)) == 64
        built += 1
    assert valid >= LEVEL_CASES // 10 and built >= 5  # the mutations reach the builds too


def test_mutated_input_files_load_or_give_one_line_errors():
    from game.core.level import load_level
    from game.sim import run

    base = INPUTS.read_text(encoding="utf-8")
    level = load_level(ROOT / "levels" / "space" / "level1.toml")
    rng = random.Random(SEED + 1)
    loaded = 0
    for n in range(INPUT_CASES):
        text = edit_lines(base, rng) if n % 2 else mutate_text(base, rng, JSON_TOKENS)
        try:
            script = InputScript.parse(text, "rec.jsonl")
        except UserError as exc:
            assert one_line(str(exc)) and str(exc).startswith("rec.jsonl"), (n, str(exc))
            continue
        loaded += 1
        if loaded % 8 == 0:  # some replay, the first ticks
            run(level.build(script.seed), 20, script)
    assert 0 < loaded < INPUT_CASES


def test_mutated_md2_files_read_or_give_one_line_errors():
    data = MD2.read_bytes()
    rng = random.Random(SEED + 2)
    read = 0
    for n in range(MD2_CASES):
        blob = mutate_md2(data, rng)
        try:
            md2 = parse_md2(blob, "m.md2")
        except UserError as exc:
            assert one_line(str(exc)) and str(exc).startswith("m.md2: "), (n, str(exc))
            continue
        model = Md2Model(md2)  # normals, texture coordinates, clips
        assert all(one_line(c) for c in model.clips), (n, list(model.clips))
        read += 1
    assert 0 < read < MD2_CASES


# -- the commands themselves: exit code, one stderr line, bounded memory ------------------
def worst_cases(tmp: Path) -> list[list[str]]:
    """Files that once gave a traceback or gigabytes, each with the command to run."""
    head = '[level]\ngame = "space"\n'
    files = {
        "dotted.toml": head + "[settings]\n" + ".".join(["a"] * 15_000) + " = 1\n",
        "keys.toml": head + "[settings]\n" + "".join(
            f"{'.'.join([f'k{i}'] + ['a'] * 15)} = 1\n" for i in range(50_000)),
        "bigint.toml": head + "seed = " + "9" * 5000 + "\n",
        "chain.toml": head + '[[objects]]\nkind = "planet"\nname = "p0"\n' + "".join(
            f'[[objects]]\nkind = "planet"\nname = "p{i}"\nparent = "p{i - 1}"\n'
            "distance = 1.0\n" for i in range(1, 3000)),
        "ctrl.toml": head + '[settings]\n"\\u001b[2J\\u001b[31mHELLO" = 1\n',
        "line.jsonl": '{"format": "retro3d-inputs", "version": 1}\n{"tick": 1, "down": ["'
                      + "a" * 5_000_000 + '"]}\n',
    }
    for name, text in files.items():
        (tmp / name).write_text(text, encoding="utf-8")
    rng = random.Random(SEED + 3)
    (tmp / "bad.md2").write_bytes(mutate_md2(MD2.read_bytes(), rng))
    level1 = str(ROOT / "levels" / "space" / "level1.toml")
    runs = [["simulate", str(tmp / n), "--ticks", "5"] for n in files if n.endswith(".toml")]
    runs.append(["simulate", level1, "--ticks", "5", "--inputs", str(tmp / "line.jsonl")])
    runs.append(["inspect", str(tmp / "bad.md2")])
    return runs


# runs ``python -m game ARGS`` and writes its peak RSS (KB on Linux) into a file at exit
RSS_WRAPPER = (
    "import atexit, resource, runpy, sys\n"
    "out = sys.argv.pop(1)\n"
    "atexit.register(lambda: open(out, 'w').write(\n"
    "    str(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)))\n"
    "sys.argv[0] = 'game'\n"
    "runpy.run_module('game', run_name='__main__', alter_sys=True)\n"
)


@pytest.mark.parametrize("case", range(7))
def test_commands_on_the_worst_inputs_exit_2_with_one_line_in_bounded_memory(tmp_path, case):
    args = worst_cases(tmp_path)[case]
    rss = tmp_path / "rss"
    proc = subprocess.run([sys.executable, "-c", RSS_WRAPPER, str(rss), *args],
                          capture_output=True, text=True, cwd=ROOT, timeout=60)
    peak = int(rss.read_text()) * 1024
    assert proc.returncode in (0, 2), proc.stderr
    assert "Traceback" not in proc.stderr
    lines = proc.stderr.splitlines()
    if proc.returncode == 2:
        assert len(lines) == 1 and lines[0].startswith("error: ") and lines[0].isprintable()
    else:
        assert all(line.startswith("warning: ") for line in lines)
    assert 0 < peak <= MAX_RSS, peak
