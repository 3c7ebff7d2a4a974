"""Helpers of the render tests: an offscreen context and tiny scenes."""

from __future__ import annotations

import numpy as np
from pyglm import glm

from game.core.draw import Light, RenderSettings, View
from game.core.gameobject import GameObject
from game.core.world import World

SIZE = (160, 120)  # pixels; small keeps llvmpipe fast


class Drawer(GameObject):
    """A test object whose draw(renderer) is a given function."""

    kind = "drawer"

    def __init__(self, fn, position=(0, 0, 0), transparent=False):
        super().__init__(position=position)
        self.fn = fn
        self.transparent = transparent

    def draw(self, renderer):
        self.fn(renderer)


def scene(*fns, eye=(0, -6, 0), target=(0, 0, 0), up=(0, 0, 1), lights=(), ambient=(0, 0, 0),
          transparent=False, **settings) -> World:
    """A world drawing ``fns`` seen from ``eye``; no sky unless given."""
    world = World(seed=0)
    for fn in fns:
        world.join(Drawer(fn, transparent=transparent))
    world.viewer = View(glm.vec3(eye), glm.vec3(target), glm.vec3(up), fov_deg=60, near=0.1,
                        far=100)
    world.settings = RenderSettings(lights=list(lights), ambient=ambient, **settings)
    return world


def sun_from(direction) -> Light:
    return Light(glm.vec3(direction), (1, 1, 1), directional=True)


def lum(img: np.ndarray) -> np.ndarray:
    return img.astype(np.float64).mean(axis=-1)


def offscreen_renderer(size=SIZE):
    """Generator for a module fixture: a GLRenderer on a fresh offscreen context."""
    from game.render.context import Context
    from game.render.renderer import GLRenderer

    ctx = Context(size, resizable=False)
    renderer = GLRenderer(ctx.size)
    yield renderer
    renderer.close()
    ctx.close()


class FakeTime:
    """A time source the test moves by hand (seconds)."""

    def __init__(self, now: float = 100.0):
        self.now = now

    def __call__(self) -> float:
        return self.now


TICK = 1 / 60  # s, one simulation step


def command_output(monkeypatch):
    """A function that runs the command line in-process and returns what it printed,
    with play's wall clock moving a frame per call (a replay runs as fast as it draws)."""
    import io

    import game.ui.player as player_mod
    from game.cli import main

    fake = FakeTime()

    def ticking():
        fake.now += TICK
        return fake.now

    monkeypatch.setattr(player_mod, "clock_source", lambda: ticking)

    def printed(*args) -> str:
        out = io.StringIO()
        monkeypatch.setattr("sys.stdout", out)
        assert main([str(a) for a in args]) == 0
        return out.getvalue()

    return printed


def open_player(level_src, tmp_path, name: str = "level.toml", ready: float = 0.0,
                size=(96, 64)):
    """The real play loop on a copy of ``level_src``, offscreen, with a fake clock.

    ``ready`` is the ready moment in seconds (none by default, so step counts are
    frame counts); options and best scores live in ``tmp_path``.
    """
    import shutil

    from game.ui.player import Player
    from game.ui.progress import Progress
    from game.ui.settings import Store

    level = tmp_path / name
    shutil.copy(level_src, level)
    clock = FakeTime()
    p = Player(level, record=tmp_path / "rec.jsonl", size=size, time_source=clock,
               screenshots=tmp_path / "shots", max_fps=0, ready_seconds=ready,
               store=Store.load(tmp_path / "settings.toml"),
               progress=Progress.load(tmp_path / "progress.json"))
    p.fake_time = clock
    return p


def close_player(p) -> None:
    """Close a player that a test has not closed itself."""
    import pygame

    if p.ctx.surface is not None and pygame.display.get_init():
        p.close()


def frames(p, n: int, events=()) -> None:
    """Post ``events``, then run ``n`` frames one tick apart."""
    import pygame

    for e in events:
        pygame.event.post(e)
    for _ in range(n):
        p.fake_time.now += TICK
        p.frame()


def key(kind, name: str):
    """A pygame KEYDOWN/KEYUP event for the key called ``name``."""
    import pygame

    return pygame.event.Event(kind, key=pygame.key.key_code(name), mod=0)
