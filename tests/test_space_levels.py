"""Space levels: chained, winnable by the recorded input, replayable, drawable."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from game.core.draw import RecordingRenderer
from game.core.inputs import InputScript
from game.core.level import load_level
from game.sim import run

ROOT = Path(__file__).resolve().parents[1]
LEVELS = ROOT / "levels" / "space"
WIN = LEVELS / "level1.win.jsonl"
ALL = sorted(LEVELS.glob("level*.toml"))


def test_levels_chain_from_level1_and_rise_in_difficulty():
    names, path, seen = [], LEVELS / "level1.toml", set()
    while path is not None and path not in seen:
        seen.add(path)
        level = load_level(path)
        names.append(path.stem)
        path = LEVELS / f"{level.header.next}.toml" if level.header.next else None
    assert len(names) >= 3 and names == [p.stem for p in ALL]
    enemies = [[o for o in load_level(LEVELS / f"{n}.toml").objects if o.kind == "ship"]
               for n in names]
    counts = [len(e) for e in enemies]
    hull = [sum(s.hull for s in e) for e in enemies]
    assert counts == sorted(counts) and hull == sorted(hull) and hull[0] < hull[-1]


def simulate_cli(*args, hash_seed="0"):
    env = {**os.environ, "PYTHONHASHSEED": hash_seed}  # set order must not matter
    proc = subprocess.run([sys.executable, "-m", "game", "simulate", *map(str, args)],
                          capture_output=True, text=True, cwd=ROOT, timeout=120, env=env)
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


def test_the_recorded_input_wins_level1_and_replays_to_the_same_hash():
    ticks = InputScript.load(WIN).last_tick + 120
    a = simulate_cli(LEVELS / "level1.toml", "--ticks", ticks, "--inputs", WIN)
    b = simulate_cli(LEVELS / "level1.toml", "--ticks", ticks, "--inputs", WIN, hash_seed="7")
    assert a["outcome"] == "won"
    assert a["events"]["killed"] == 3 and a["events"]["scored"] == 3
    assert a["state_hash"] == b["state_hash"]
    nothing = simulate_cli(LEVELS / "level1.toml", "--ticks", ticks)
    assert nothing["outcome"] != "won"  # the input, not the AI, wins it


class StrictRenderer(RecordingRenderer):
    """Checks the array shapes that the recording renderer only counts."""

    def particles(self, positions, sizes, colors, texture="glow", blend="add"):
        n = len(positions)
        assert np.shape(positions) == (n, 3) and np.shape(sizes) == (n,)
        assert np.shape(colors) == (n, 4) and blend in ("add", "alpha")
        super().particles(positions, sizes, colors, texture, blend)


INTERFACE = {n for n in dir(RecordingRenderer) if not n.startswith("_")} - {"names"}


@pytest.mark.parametrize("path", ALL, ids=lambda p: p.stem)
def test_every_object_draws_only_through_the_drawing_interface(path):
    from game.space.hud import occluded

    level = load_level(path)
    world = level.build()
    script = InputScript.load(WIN) if path.stem == "level1" else None
    kinds_drawn = set()
    for _ in range(12):  # frames at different moments: bullets, explosions appear
        run(world, 50, script)
        r = StrictRenderer(alpha=0.5, eye=world.viewer.view(0.5).eye)
        world.draw(r)
        level.spec.hud(world, r)
        names = r.names()
        assert set(names) <= INTERFACE
        assert names.count("push") == names.count("pop")
        kinds_drawn.update(o.kind for o in world.objects)
        brackets = [c for c in r.calls if c[0] == "hud_marker" and c[1][2] == "bracket"]
        visible = [s for s in world.objects_of("ship")
                   if not occluded(r.eye, s.lerp_position(0.5), world.objects_of("planet"))]
        assert len(brackets) == len(visible)  # one per enemy not hidden behind a planet
    assert {"avatar", "ship", "planet", "bullet"} <= kinds_drawn
    if path.stem == "level1":
        assert "explosion" in kinds_drawn


def test_hud_shows_score_health_enemies_and_the_result():
    level = load_level(LEVELS / "level1.toml")
    world = level.build()
    run(world, 2000, InputScript.load(WIN), stop_on_end=True)
    r = RecordingRenderer()
    level.spec.hud(world, r)
    texts = [c[1][2] for c in r.calls if c[0] == "hud_text"]
    assert "SCORE 300" in texts and "ENEMIES 0" in texts and "ALL ENEMIES DESTROYED" in texts
    assert any(t.startswith("HEALTH ") for t in texts)


def test_sounds_are_named_for_events_the_game_emits():
    spec = load_level(LEVELS / "level1.toml").spec
    world = load_level(LEVELS / "level1.toml").build()
    run(world, 2000, InputScript.load(WIN), stop_on_end=True)
    assert {k.split(":")[0] for k in spec.sounds} <= set(world.event_counts)
    for name in spec.sounds.values():
        assert (ROOT / "assets" / "sounds" / f"{name}.wav").is_file()
