"""The game plays: the real play loop on an offscreen window, driven by posted key events."""

from __future__ import annotations

import shutil
from pathlib import Path

import pygame
import pytest

from game.commands.play import Player

LEVELS = Path(__file__).resolve().parents[1] / "levels"
TICK = 1 / 60  # s


class FakeTime:
    """A clock the test moves by hand, so every frame runs exactly one step."""

    def __init__(self):
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


@pytest.fixture
def player(tmp_path):
    shutil.copy(LEVELS / "level1.toml", tmp_path / "level1.toml")
    clock = FakeTime()
    p = Player(tmp_path / "level1.toml", record=tmp_path / "rec.jsonl", size=(160, 96),
               time_source=clock, screenshots=tmp_path / "shots", max_fps=0,
               ready_seconds=0.0)  # no "ready" moment: every frame is a step
    p.clock_for_test = clock
    yield p
    if p.ctx.surface is not None and pygame.display.get_init():
        p.close()


def frames(p, n: int, *events) -> None:
    for e in events:
        pygame.event.post(e)
    for _ in range(n):
        p.clock_for_test.now += TICK
        p.frame()


def key(kind, name: str):
    return pygame.event.Event(kind, key=pygame.key.key_code(name), mod=0)


def test_arrow_keys_roll_the_marble_and_the_recording_replays(player, tmp_path, retro3d):
    marble = player.world.find("player")
    start = marble.position.y
    frames(player, 40, key(pygame.KEYDOWN, "up"))
    frames(player, 20, key(pygame.KEYUP, "up"))
    assert marble.position.y > start + 0.3 and marble.tilt.y == 0.0
    ticks, where = player.world.tick, tuple(marble.position)
    frames(player, 1, key(pygame.KEYDOWN, "escape"))
    assert player.menu.title == "Paused" and player.world.tick == ticks  # Esc pauses
    player.quit()
    player.close()
    replay = retro3d.run(player.level.path, ticks, inputs=tmp_path / "rec.jsonl")
    assert tuple(replay.find("player").position) == where


def test_f12_saves_a_picture_of_the_board(player, tmp_path):
    frames(player, 5)
    frames(player, 1, key(pygame.KEYDOWN, "f12"))
    shots = list((tmp_path / "shots").glob("*.png"))
    assert len(shots) == 1
    img = pygame.surfarray.array3d(pygame.image.load(str(shots[0]))).astype(float)
    assert img.std() > 20  # the board, not a flat clear colour


def test_the_games_own_sounds_are_found_for_its_events(player):
    from marble_maze import SOUNDS

    assert set(SOUNDS.values()) == {"pickup", "bump", "fall", "win"}
    for name in SOUNDS.values():  # from marble_maze/assets/sounds, not the shared assets/
        assert player.sounds.play(name) is player.sounds.ok, name
    assert player.sounds.play("no_such_sound") is False
