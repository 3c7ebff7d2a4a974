"""Helpers of the render tests: an offscreen context and tiny scenes."""

from __future__ import annotations

import numpy as np
from pyglm import glm

from game.core.draw import Camera, Light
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
    world.settings.update(
        camera=Camera(glm.vec3(eye), glm.vec3(target), glm.vec3(up), fov_deg=60, near=0.1,
                      far=100),
        lights=list(lights),
        ambient=ambient,
        **settings,
    )
    return world


def sun_from(direction) -> Light:
    return Light(glm.vec3(direction), (1, 1, 1), directional=True)


def lum(img: np.ndarray) -> np.ndarray:
    return img.astype(np.float64).mean(axis=-1)
