"""Watching a recording in the play window (``play --replay``): its keys, its end, its
window, and ``--exit-at-end`` printing what ``simulate`` prints; offscreen, fake clock."""

from __future__ import annotations

import json

import pygame

from tests.render_util import close_player, frames, key, open_player
from tests.ui_util import SPACE, ev, open_replay


def test_a_replay_with_exit_at_end_prints_what_simulate_prints(tmp_path, monkeypatch):
    """`play --replay FILE --exit-at-end` under the offscreen driver == `simulate --inputs`."""
    from tests.render_util import command_output

    p = open_player(SPACE / "level1.toml", tmp_path, "level1.toml")
    frames(p, 20, [key(pygame.KEYDOWN, "up"), key(pygame.KEYDOWN, "space")])
    frames(p, 25, [key(pygame.KEYUP, "space"), key(pygame.KEYDOWN, "left")])
    ticks = p.world.tick
    p.close()
    rec = tmp_path / "rec.jsonl"
    level = str(tmp_path / "level1.toml")

    printed = command_output(monkeypatch)
    watched = printed("play", level, "--replay", str(rec), "--exit-at-end", "--size", "64x48")
    assert watched == printed("simulate", level, "--inputs", str(rec))  # byte for byte
    assert watched == printed("simulate", level, "--ticks", str(ticks), "--inputs", str(rec))
    summary = json.loads(watched)
    assert summary["ticks"] == ticks and summary["level"] == level
    assert summary["events"].get("fired", 0) >= 2


def test_replay_keys_pause_and_change_speed(tmp_path):
    rec = tmp_path / "r.jsonl"
    rec.write_text('{"format": "retro3d-inputs", "version": 1}\n{"tick": 0, "down": ["up"]}\n'
                   '{"tick": 600}\n')
    p = open_replay(tmp_path, rec)
    try:
        frames(p, 10)
        assert p.world.tick == 10
        frames(p, 10, [key(pygame.KEYDOWN, "space")])
        assert p.world.tick == 10  # paused
        frames(p, 10, [key(pygame.KEYDOWN, "space"), key(pygame.KEYDOWN, "]")])
        assert p.world.tick == 28  # x2, from the frame after the resume
        frames(p, 10, [key(pygame.KEYDOWN, "["), key(pygame.KEYDOWN, "[")])
        assert p.world.tick == 33  # x0.5
        frames(p, 1, [key(pygame.KEYDOWN, "]")] * 4)  # up to x4, the fastest
        frames(p, 200)
        assert p.world.tick == 600 and p.replay.finished  # never past the end
        frames(p, 1, [key(pygame.KEYDOWN, "escape")])
        assert not p.running
    finally:
        close_player(p)


def test_closing_the_window_of_a_replay_just_closes_it(tmp_path):
    rec = tmp_path / "r.jsonl"
    rec.write_text('{"format": "retro3d-inputs", "version": 1}\n{"tick": 60}\n')
    p = open_replay(tmp_path, rec)
    try:
        frames(p, 1, [ev(pygame.QUIT)])
        assert not p.running and p.menu is None
    finally:
        close_player(p)


def test_replay_options_refuse_bad_use_in_one_line(tmp_path, capsys):
    from game.cli import main

    assert main(["play", "--exit-at-end"]) == 2
    assert main(["play", "--replay", str(tmp_path / "none.jsonl")]) == 2
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"format": "something else"}\n')
    assert main(["play", "space/level1", "--replay", str(bad)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 3 and all(line.startswith("error: ") for line in err)
    assert "--exit-at-end" in err[0] and "none.jsonl" in err[1] and "format" in err[2]
