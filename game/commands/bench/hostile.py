"""``bench hostile``: the worst inputs within the limits, each run as a user would, timed.

Every input a limit lets through must run in under 10 s on the machines this project
is built on (issue 23). This case makes, for every kind of every installed game, the
level that places as many objects of that kind as the kind's ``max_count`` allows
(with every count key as large as the level-wide count budget leaves), and runs
``simulate LEVEL --ticks 60`` on it in a process of its own; then a few worst files
of other kinds: a 1025x1025 RGBA height map whose rows use the Paeth filter, a level
of 9,998 emitters naming missing textures, and recordings of 20,000 and 250,000
lines. It prints each run's wall and CPU time, peak memory, exit code and first stderr line;
CPU time is what is held against the target (wall time grows on a busy machine).
The figures are printed, never asserted: the tests only check that the worst levels
finish.
"""

from __future__ import annotations

import math
import subprocess
import sys
import tempfile
import time
from pathlib import Path

TICKS = 60  # steps each level runs
HANG_GUARD = 300  # s; a run still going then is stopped and reported as such
TARGET_S = 10.0  # s; what every run must stay under

# runs ``python -m game ARGS`` and prints its peak RSS (KB on Linux) and CPU seconds
# last on stderr (CPU time, unlike wall time, hardly grows when the machine is busy)
RSS_WRAPPER = (
    "import atexit, resource, runpy, sys\n"
    "def done():\n"
    "    u = resource.getrusage(resource.RUSAGE_SELF)\n"
    "    sys.stderr.write(f'rss_kb={u.ru_maxrss} cpu_s={u.ru_utime + u.ru_stime}\\n')\n"
    "atexit.register(done)\n"
    "sys.argv[0] = 'game'\n"
    "runpy.run_module('game', run_name='__main__', alter_sys=True)\n"
)


def crowd_level(game: str, kind: str, count: int | None = None) -> str:
    """The game's template level plus ``count`` objects of ``kind`` (default: as many
    as the kind's ``max_count`` and the level's object limit allow) on a grid 3 units
    apart, every count key of theirs as large as the level-wide count budget and the
    memory budget leave."""
    import tomllib

    from game.core import registry, schema
    from game.core.level import check_text
    from game.core.levelcheck import MAX_OBJECTS
    from game.leveldoc.fields import example_entry
    from game.leveldoc.template import template

    spec = registry.get(game)
    cls = spec.kinds[kind]
    text = template(game)
    placed = tomllib.loads(text).get("objects", [])
    same = sum(1 for e in placed if e.get("kind") == kind)
    n = count if count is not None else min(cls.max_count - same, MAX_OBJECTS - len(placed))
    fields = cls.Params.model_fields
    entry = {"kind": kind}
    counts = []
    for key, value in example_entry(cls.Params).items():
        info = fields[key]
        meta = schema.unwrap(info.annotation, info.metadata)[1]
        if info.is_required() or key == "position":
            entry[key] = value
        if isinstance(value, int) and schema.has_marker(meta, schema.COUNT):
            counts.append((key, schema.bounds(meta)))
    share = schema.MAX_TOTAL_COUNT // max(1, (n + len(placed)) * max(1, len(counts)))
    while True:  # the count budget shared out, then as much as the memory budget leaves
        for key, b in counts:
            entry[key] = max(b.get("ge", 0), min(b.get("le", share), share))
        out = _crowd_text(text, entry, n)
        if not counts or share <= 1 or "once loaded" not in " ".join(
                str(i) for i in check_text(out, "crowd.toml")[1][:1]):
            return out
        share = share * 9 // 10


def _crowd_text(text: str, entry: dict, n: int) -> str:
    from game.leveldoc.fields import toml_value

    side = max(1, math.ceil(math.sqrt(max(n, 1))))
    lines = [text]
    for i in range(n):
        e = dict(entry)
        if isinstance(e.get("position"), list | tuple):
            p = list(e["position"])
            p[0] = (i % side - side / 2) * 3.0
            p[1] = (i // side - side / 2) * 3.0
            e["position"] = p
        lines.append("[[objects]]")
        lines += [f"{k} = {toml_value(v)}" for k, v in e.items()]
    return "\n".join(lines) + "\n"


def run_command(args: list[str], cwd=None) -> dict:
    """``python -m game ARGS`` in a process of its own: seconds, MB, exit code, stderr."""
    t0 = time.perf_counter()
    try:
        proc = subprocess.run([sys.executable, "-c", RSS_WRAPPER, *args], capture_output=True,
                              text=True, timeout=HANG_GUARD, cwd=cwd)
    except subprocess.TimeoutExpired:
        return {"seconds": HANG_GUARD, "cpu_s": None, "mb": None, "exit": None,
                "stderr": f"still running after {HANG_GUARD} s (stopped)"}
    seconds = time.perf_counter() - t0
    lines = proc.stderr.splitlines()
    ends = [dict(p.split("=") for p in x.split()) for x in lines if x.startswith("rss_kb=")]
    lines = [x for x in lines if not x.startswith("rss_kb=")]
    return {"seconds": round(seconds, 2),
            "cpu_s": round(float(ends[-1]["cpu_s"]), 2) if ends else None,
            "mb": round(int(ends[-1]["rss_kb"]) / 1024) if ends else None,
            "exit": proc.returncode, "lines": len(lines),
            "stderr": lines[0] if lines else ""}


def heightmap_png(side: int = 1025) -> bytes:
    """An RGBA PNG of side x side random pixels, every row Paeth-filtered."""
    import random
    import struct
    import zlib

    rng = random.Random(23)
    raw = b"".join(b"\x04" + rng.randbytes(side * 4) for _ in range(side))

    def chunk(tag: bytes, body: bytes) -> bytes:
        return (struct.pack(">I", len(body)) + tag + body
                + struct.pack(">I", zlib.crc32(tag + body) & 0xFFFFFFFF))

    header = struct.pack(">IIBBBBB", side, side, 8, 6, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw))
            + chunk(b"IEND", b""))


def recording(lines: int, ticks: int = 1) -> str:
    """An input file of ``lines`` changes spread over ``ticks`` ticks."""
    head = '{"format": "retro3d-inputs", "version": 1}\n'
    per = max(1, lines // ticks)
    return head + "".join(f'{{"tick": {i // per}, "down": ["k{i % 200}"], "up": ["j"]}}\n'
                          for i in range(lines))


def cases(folder: Path) -> list[tuple[str, list[str]]]:
    """(label, command) of every worst input, the files written into ``folder``."""
    from game.core import registry
    from game.core.inputs import MAX_LINES
    from game.core.levelcheck import MAX_OBJECTS

    out = []
    for game, spec in sorted(registry.games().items()):
        for kind in sorted(spec.kinds):
            path = folder / f"{game}-{kind}.toml"
            path.write_text(crowd_level(game, kind), encoding="utf-8")
            label = f"{game} {kind} x{spec.kinds[kind].max_count}"
            out.append((label, ["simulate", str(path), "--ticks", str(TICKS)]))
    (folder / "paeth.png").write_bytes(heightmap_png())
    troll = crowd_level("troll", "troll", 0).replace(
        'kind = "terrain"', 'kind = "terrain"\nheightmap = "paeth.png"', 1)
    (folder / "paeth.toml").write_text(troll, encoding="utf-8")
    out.append(("troll 1025x1025 Paeth RGBA height map",
                ["simulate", str(folder / "paeth.toml"), "--ticks", str(TICKS)]))
    missing = "".join(f'[[objects]]\nkind = "emitter"\ntexture = "none{i}"\n'
                      for i in range(MAX_OBJECTS - 2))
    (folder / "missing.toml").write_text('[level]\ngame = "space"\n' + missing)
    out.append((f"space {MAX_OBJECTS - 2} emitters naming missing textures",
                ["simulate", str(folder / "missing.toml"), "--ticks", "1"]))
    level1 = "space/level1"
    for n in (20_000, MAX_LINES - 1):  # the header is a line too
        (folder / f"rec{n}.jsonl").write_text(recording(n, 1 if n == 20_000 else 3600))
        out.append((f"simulate --inputs of {n} lines",
                    ["simulate", level1, "--ticks", str(TICKS), "--inputs",
                     str(folder / f"rec{n}.jsonl")]))
    return out


def run_hostile(only: str | None = None, show=None) -> list[dict]:
    """Run every case (or those whose label contains ``only``); one dict each, each
    passed to ``show`` as it is done."""
    results = []
    with tempfile.TemporaryDirectory(prefix="retro3d-hostile-") as tmp:
        for label, args in cases(Path(tmp)):
            if only and only not in label:
                continue
            r = {"case": "hostile", "input": label, **run_command(args)}
            r["within"] = bool(r["exit"] in (0, 2) and r["cpu_s"] is not None
                               and r["cpu_s"] < TARGET_S and r.get("lines", 2) <= 1)
            results.append(r)
            if show is not None:
                show(r)
    return results


def describe(r: dict) -> str:
    mb = f"{r['mb']} MB" if r["mb"] is not None else "?"
    cpu = f"{r['cpu_s']:.2f}" if r["cpu_s"] is not None else "?"
    mark = "ok  " if r["within"] else "OVER"
    return (f"{mark} {r['input']:44s} {r['seconds']:7.2f} s (cpu {cpu:>6s} s) {mb:>7s}  "
            f"exit {r['exit']}  {r['stderr'][:80]}")
