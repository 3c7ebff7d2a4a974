"""Clips from frame names, move tables and the animator, inspect on the shipped troll."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from game.md2 import Animator, Md2Model, Move, clips_from_names, frame_stem

ROOT = Path(__file__).resolve().parents[1]
TROLL = ROOT / "assets" / "models" / "troll.md2"


@pytest.mark.parametrize("name, stem", [
    ("Stand01", "stand"), ("stand 1", "stand"), ("run_2", "run"), ("PAIN", "pain"),
    ("death3 ", "death"), ("crouch_walk12", "crouch_walk"), ("007", "frame"),
])
def test_frame_stems(name, stem):
    assert frame_stem(name) == stem


def test_clips_group_consecutive_stems_and_number_recurring_ones():
    names = ["Stand1", "stand02", "run 1", "run_2", "run3", "attack1", "stand1", "run1"]
    assert clips_from_names(names) == {
        "stand": (0, 1), "run": (2, 4), "attack": (5, 5), "stand_2": (6, 6), "run_2": (7, 7),
    }


class Owner:
    def __init__(self):
        self.log = []

    def hit(self):
        self.log.append("hit")

    def done(self):
        self.log.append("done")


def test_animator_runs_frame_events_and_on_end_then_holds():
    owner = Owner()
    move = Move("attack", 10, 13, events={2: "hit"}, on_end="done", loop=False, fps=10)
    anim = Animator(owner, move)
    assert anim.blend() == (10, 11, 0.0)
    frames = []
    for _ in range(60):  # 1 s at 60 Hz: 4 frames of 0.1 s, then hold
        anim.advance(1 / 60)
        frames.append(anim.frame)
    assert frames[5] == 10 and frames[6] == 11  # 0.1 s = 6 steps per frame
    assert owner.log == ["hit", "done"]
    assert anim.finished and anim.blend() == (13, 13, 0.0)


def test_looping_move_wraps_and_a_state_change_is_one_assignment():
    owner = Owner()
    anim = Animator(owner, Move("run", 0, 2, events={0: "hit"}, fps=5))
    for _ in range(3 * 12):  # three frames of 0.2 s: one full cycle
        anim.advance(1 / 60)
    assert anim.frame == 0 and anim.next_frame == 1 and owner.log == ["hit", "hit"]
    anim.move = Move("pain", 5, 6, on_end="done", loop=False)
    assert (anim.frame, anim.phase, anim.finished) == (5, 0.0, False)
    assert anim.next_frame == 6


def test_move_from_clip_checks_its_frames():
    clips = {"death": (26, 33)}
    move = Move.from_clip(clips, "death", events={7: "done"}, loop=False)
    assert (move.first, move.last, move.length) == (26, 33, 8)
    with pytest.raises(ValueError):
        Move("bad", 0, 3, events={4: "x"})


def test_shipped_troll_has_the_clips_and_inspect_lists_them():
    proc = subprocess.run([sys.executable, "-m", "game", "inspect", str(TROLL)],
                          capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert proc.returncode == 0, proc.stderr
    info = json.loads(proc.stdout)
    assert list(info) == ["skin_width", "skin_height", "skins", "num_vertices", "num_st",
                          "num_tris", "num_glcmds", "num_frames", "frames", "clips", "bbox"]
    for clip in ("stand", "run", "attack", "pain", "death"):
        assert clip in info["clips"]
    assert len(info["frames"]) == info["num_frames"]
    assert info["num_glcmds"] == Md2Model.load(TROLL).md2.num_glcmds()  # header = stream
    assert info["clips"]["stand"][0] == 0
    assert info["clips"]["death"][1] == info["num_frames"] - 1
    (lo, hi) = info["bbox"]
    assert all(a < b for a, b in zip(lo, hi, strict=True))
    model = Md2Model.load(TROLL)
    assert model.skin == "troll_skin"
    # closed boxes wound counter-clockwise from outside enclose a positive signed volume
    v = model.vertices.reshape(model.num_frames, -1, 3, 3).astype(np.float64)
    volume = np.einsum("fij,fij->fi", v[:, :, 0], np.cross(v[:, :, 1], v[:, :, 2])).sum(1) / 6
    assert (volume > 0).all()
    assert (ROOT / "assets" / "textures" / "troll_skin.png").is_file()


def test_inspect_bad_file_is_one_line_exit_2(tmp_path):
    bad = tmp_path / "bad.md2"
    bad.write_bytes(b"IDP2" + b"\0" * 10)
    proc = subprocess.run([sys.executable, "-m", "game", "inspect", str(bad)],
                          capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert proc.returncode == 2
    assert proc.stderr.strip().count("\n") == 0 and "header: truncated" in proc.stderr


def test_troll_generator_is_deterministic_and_matches_the_committed_files(tmp_path):
    from game.assetgen import troll

    paths = troll.generate(tmp_path)
    assert [p.name for p in paths] == ["troll.md2", "troll_skin.png"]
    assert paths[0].read_bytes() == TROLL.read_bytes()
    assert paths[1].read_bytes() == (ROOT / "assets" / "textures" / "troll_skin.png").read_bytes()
