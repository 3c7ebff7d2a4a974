"""HUD text as pygame surfaces, laid out with fractional advances (no kerning gaps).

Why not ``Font.render`` at the wanted size: SDL_ttf hints each glyph and rounds its
advance to a whole pixel, and at HUD sizes (16-24 px) those roundings add up into
visible gaps ("HE ALTH", "resta rt"). Here every glyph is drawn at ``SUPERSAMPLE``
times the size, placed at its advance measured at that size (a quarter-pixel
precision at the final size), and the line is scaled down smoothly. Needs
``pygame.font`` only, no display, so tests measure exactly what the HUD shows.
"""

from __future__ import annotations

import math
from functools import lru_cache

import pygame

SUPERSAMPLE = 4  # glyphs are drawn this many times larger, then scaled down
WHITE = (255, 255, 255)


@lru_cache(maxsize=64)
def font(size: int) -> pygame.font.Font:
    """pygame's default font at ``size`` pixels."""
    if not pygame.font.get_init():
        pygame.font.init()
    return pygame.font.Font(None, max(1, int(size)))


def _check_init() -> None:
    """After pygame.font.quit() the cached fonts are dead: start the caches afresh."""
    if not pygame.font.get_init():
        font.cache_clear()
        _glyph.cache_clear()


@lru_cache(maxsize=2048)
def _glyph(ch: str, size: int) -> pygame.Surface:
    return font(size * SUPERSAMPLE).render(ch, True, WHITE)


def _advances(text: str, size: int) -> list[int]:
    """Each glyph's advance in supersampled pixels (0 for a glyph the font lacks)."""
    _check_init()
    metrics = font(size * SUPERSAMPLE).metrics(text) or []
    return [m[4] if m is not None else 0 for m in metrics]


def layout(text: str, size: int) -> list[float]:
    """The pen x of each glyph at the final size, in pixels from the line's start."""
    xs, pen = [], 0
    for adv in _advances(text, size):
        xs.append(pen / SUPERSAMPLE)
        pen += adv
    return xs


def text_size(text: str, size: int) -> tuple[int, int]:
    """(width, height) in pixels of the surface :func:`render` makes."""
    pen = sum(_advances(text or " ", size))
    height = font(size * SUPERSAMPLE).get_height()
    return math.ceil(pen / SUPERSAMPLE) + 1, math.ceil(height / SUPERSAMPLE)


def render(text: str, size: int) -> pygame.Surface:
    """White anti-aliased text on transparent pixels (32-bit with alpha)."""
    try:
        return _render(text or " ", size)
    except pygame.error:  # pygame.quit() since: the cached fonts are gone with the library
        font.cache_clear()
        _glyph.cache_clear()
        return _render(text or " ", size)


def _render(text: str, size: int) -> pygame.Surface:
    w, h = text_size(text, size)
    canvas = pygame.Surface((w * SUPERSAMPLE, h * SUPERSAMPLE), pygame.SRCALPHA, 32)
    pen = 0
    for ch, adv in zip(text, _advances(text, size), strict=True):
        if not ch.isspace():
            canvas.blit(_glyph(ch, size), (pen, 0))
        pen += adv
    return pygame.transform.smoothscale(canvas, (w, h))
