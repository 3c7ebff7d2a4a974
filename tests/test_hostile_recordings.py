"""Hostile recordings: many lines on one tick, every limit at once, a header alone, a huge
tick, a FIFO or a device as the --record target (issue 23, failure 3).

Each failure of issue 23 (the second hardening round) has a test that runs it as
the user did and checks the end with :func:`tests.hostile_util.game`: exit 0 or 2, at
most one stderr line, no traceback, in bounded memory.
"""

from __future__ import annotations

import json
import os
import stat
from pathlib import Path

from game.commands.bench.hostile import recording
from tests.hostile_util import LEVEL1, game


def test_many_lines_on_one_tick_merge_in_linear_time(tmp_path):
    from game.core.inputs import InputScript

    script = InputScript.parse(recording(50_000, 1))
    down, up, _ = script.changes[0]
    assert len(down) == 200 and up == ["j"]  # each key once: pressed once in that tick
    path = tmp_path / "r.jsonl"
    path.write_text(recording(20_000, 1))
    proc, _ = game("simulate", LEVEL1, "--ticks", 5, "--inputs", path)
    assert proc.returncode == 0 and json.loads(proc.stdout)["ticks"] == 5


def test_a_recording_at_every_limit_reads_and_runs(tmp_path):
    from game.core import inputs

    names = [f"key{i:03d}" for i in range(inputs.MAX_NAMES)]
    head = '{"format": "retro3d-inputs", "version": 1}\n'
    line = json.dumps({"tick": 0, "down": names[:4]}) + "\n"
    lines = []
    for i in range(inputs.MAX_LINES - 1):
        lines.append(line.replace('"tick": 0', f'"tick": {i // 4}').replace(
            "key000", names[i % inputs.MAX_NAMES]))
    text = head + "".join(lines)
    assert len(text.encode()) <= inputs.MAX_FILE_BYTES
    path = tmp_path / "big.jsonl"
    path.write_text(text)
    proc, _ = game("simulate", LEVEL1, "--ticks", 60, "--inputs", path)
    assert proc.returncode == 0


def test_replay_reads_the_file_once_and_exit_at_end_ends_on_a_header_alone(tmp_path,
                                                                         monkeypatch):
    import io

    from game.cli import main
    from game.core.inputs import InputScript

    header = tmp_path / "h.jsonl"
    header.write_text('{"format": "retro3d-inputs", "version": 1}\n')
    reads = []
    real = InputScript.load.__func__
    monkeypatch.setattr(InputScript, "load",
                        classmethod(lambda cls, p: reads.append(p) or real(cls, p)))
    out = io.StringIO()
    monkeypatch.setattr("sys.stdout", out)
    assert main(["play", LEVEL1, "--replay", str(header), "--exit-at-end",
                 "--size", "64x48"]) == 0
    summary = json.loads(out.getvalue().strip().splitlines()[-1])
    assert summary["ticks"] == 0 and reads == [str(header)]


def test_a_huge_tick_is_refused_like_simulate_refuses_it(tmp_path):
    rec = tmp_path / "far.jsonl"
    rec.write_text('{"format": "retro3d-inputs", "version": 1}\n'
                   '{"tick": 1000000000000000000, "down": ["up"]}\n')
    for args in (["play", LEVEL1, "--replay", rec, "--exit-at-end"],
                 ["simulate", LEVEL1, "--ticks", 1, "--inputs", rec]):
        proc, _ = game(*args)
        assert proc.returncode == 2
        assert "far.jsonl:2: tick: expected a whole number from 0 to 10000000" in proc.line


def test_record_refuses_a_fifo_or_a_device_up_front(tmp_path):
    fifo = tmp_path / "pipe.jsonl"
    os.mkfifo(fifo)
    for target in (fifo, Path("/dev/full")):
        proc, _ = game("play", LEVEL1, "--record", target, "--size", "64x48")
        assert proc.returncode == 2 and "--record" in proc.line and "regular file" in proc.line
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)  # left as it was
