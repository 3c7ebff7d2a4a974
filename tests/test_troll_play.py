"""A troll level in the real play loop (offscreen window, posted key events, a fake clock)."""

from __future__ import annotations

from pathlib import Path

import pygame
import pytest

from tests.render_util import close_player, frames, key, open_player

ROOT = Path(__file__).resolve().parents[1]
LEVEL = ROOT / "levels" / "troll" / "level1.toml"


@pytest.fixture
def player(tmp_path):
    p = open_player(LEVEL, tmp_path, "level1.toml")
    yield p
    close_player(p)


def test_keys_walk_turn_and_throw_in_the_play_loop(player):
    avatar = player.world.objects_of("avatar")[0]
    x0, yaw0 = avatar.position.x, avatar.yaw
    frames(player, 30, [key(pygame.KEYDOWN, "w")])
    assert avatar.position.x > x0 + 1.5  # 5 m/s for half a second, along +x
    frames(player, 20, [key(pygame.KEYUP, "w"), key(pygame.KEYDOWN, "left")])
    assert avatar.yaw > yaw0 + 0.5
    frames(player, 30, [key(pygame.KEYUP, "left"), key(pygame.KEYDOWN, "space")])
    assert player.world.event_counts["fired"] >= 2  # the cooldown allows one per 0.4 s
    assert avatar.ammo == avatar.p.ammo - player.world.event_counts["fired"]
    assert player.world.outcome == "running"
