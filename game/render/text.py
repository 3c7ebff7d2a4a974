"""HUD text as pygame surfaces, drawn large and scaled down (no 'HE ALTH' gaps).

Why not ``Font.render`` at the wanted size: SDL_ttf hints each glyph and rounds its
advance (and kerning) to whole pixels, and at HUD sizes (16-24 px) those roundings
add up into visible gaps ("HE ALTH", "resta rt"). Here the line is laid out and
drawn at ``SUPERSAMPLE`` times the size, where a rounding is a quarter of a final
pixel, and scaled down smoothly: glyphs land within a fraction of a pixel of where
the font's advances and kerning put them. Needs ``pygame.font`` only, no display, so
tests measure exactly what the HUD shows.
"""

from __future__ import annotations

import math
from functools import lru_cache

from game.render import load_pygame

pygame = load_pygame()


SUPERSAMPLE = 4  # lines are drawn this many times larger, then scaled down
WHITE = (255, 255, 255)


@lru_cache(maxsize=64)
def font(size: int) -> pygame.font.Font:
    """pygame's default font at ``size`` pixels."""
    if not pygame.font.get_init():
        pygame.font.init()
    return pygame.font.Font(None, max(1, int(size)))


def _big(size: int) -> pygame.font.Font:
    if not pygame.font.get_init():  # quit since: the cached fonts died with the library
        font.cache_clear()
    return font(size * SUPERSAMPLE)


def text_size(text: str, size: int) -> tuple[int, int]:
    """(width, height) in pixels of the surface :func:`render` makes."""
    w, h = _big(size).size(text or " ")
    return math.ceil(w / SUPERSAMPLE), math.ceil(h / SUPERSAMPLE)


def render(text: str, size: int) -> pygame.Surface:
    """White anti-aliased text on transparent pixels (32-bit with alpha)."""
    text = text or " "
    try:
        big = _big(size).render(text, True, WHITE)
    except pygame.error:  # pygame.quit() and init() since: fonts from before are dead
        font.cache_clear()
        big = _big(size).render(text, True, WHITE)
    w, h = text_size(text, size)
    canvas = pygame.Surface((w * SUPERSAMPLE, h * SUPERSAMPLE), pygame.SRCALPHA, 32)
    canvas.blit(big, (0, 0))
    return pygame.transform.smoothscale(canvas, (w, h))
