"""The game plays: the real play loop on an offscreen window (game.api.tools.HeadlessPlay)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pygame
import pytest

from game.api.tools import HeadlessPlay

LEVELS = Path(__file__).resolve().parents[1] / "marble_maze" / "levels"


@pytest.fixture
def play(tmp_path):
    shutil.copy(LEVELS / "level1.toml", tmp_path / "level1.toml")
    session = HeadlessPlay(tmp_path / "level1.toml", record=tmp_path / "rec.jsonl",
                           user_dir=tmp_path)  # no "ready" moment: every frame is a step
    yield session
    session.close()


def test_arrow_keys_roll_the_marble_and_the_recording_replays(play, tmp_path, retro3d):
    marble = play.world.find("player")
    start = marble.position.y
    play.press("up").frames(40).release("up").frames(20)
    assert marble.position.y > start + 0.3 and marble.tilt.y == 0.0
    ticks, where = play.world.tick, tuple(marble.position)
    play.tap("escape")
    assert play.menu.title == "Paused" and play.world.tick == ticks  # Esc pauses
    level = play.player.level.path
    play.close()
    replay = retro3d.run(level, ticks, inputs=tmp_path / "rec.jsonl")
    assert tuple(replay.find("player").position) == where


def test_f12_saves_a_picture_of_the_board(play, tmp_path):
    play.frames(5)
    shot = play.screenshot()
    assert shot is not None and shot.parent == tmp_path / "screenshots"
    img = pygame.surfarray.array3d(pygame.image.load(str(shot))).astype(float)
    assert img.std() > 20  # the board, not a flat clear colour


def test_the_games_own_sounds_and_music_are_found(play):
    from marble_maze import SOUNDS, SPEC

    assert set(SOUNDS.values()) == {"pickup", "bump", "fall", "win"}
    audio = play.player.audio
    for name in SOUNDS.values():  # from marble_maze/assets/sounds, not the shared assets/
        assert audio.play(name) is audio.ok, name
    assert audio.play("no_such_sound") is False
    assert SPEC.music_track() == "theme"
    if audio.ok:  # the dummy driver still runs the mixer: the theme loops in play
        assert audio.track == "theme" and pygame.mixer.music.get_busy()
