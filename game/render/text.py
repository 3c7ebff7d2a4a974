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
MAX_CHARS = 200  # characters of one line drawn; longer text is cut with "..."
MAX_WIDTH = 4096  # pixels of one line drawn (GL textures may be 8192 wide at most)
MAX_SIZE = 256  # pixels, the largest font size drawn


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


def shown(text: str, size: int) -> str:
    """The line as it is drawn: control characters escaped (a NUL would stop SDL_ttf),
    at most ``MAX_CHARS`` characters and ``MAX_WIDTH`` pixels, else cut with "..."."""
    from game.core.errors import escape_controls

    text = escape_controls(str(text)) or " "
    if len(text) > MAX_CHARS:
        text = text[: MAX_CHARS - 3] + "..."
    big = _big(_size(size))
    if big.size(text)[0] <= MAX_WIDTH * SUPERSAMPLE:
        return text
    lo, hi = 0, len(text)  # the longest prefix that fits, with the dots
    while lo < hi:
        mid = (lo + hi + 1) // 2
        if big.size(text[:mid] + "...")[0] <= MAX_WIDTH * SUPERSAMPLE:
            lo = mid
        else:
            hi = mid - 1
    return text[:lo] + "..."


def _size(size) -> int:
    return min(MAX_SIZE, max(1, int(size)))


def text_size(text: str, size: int) -> tuple[int, int]:
    """(width, height) in pixels of the surface :func:`render` makes."""
    w, h = _big(_size(size)).size(shown(text, size))
    return math.ceil(w / SUPERSAMPLE), math.ceil(h / SUPERSAMPLE)


def render(text: str, size: int) -> pygame.Surface:
    """White anti-aliased text on transparent pixels (32-bit with alpha)."""
    try:
        text = shown(text, size)
        big = _big(_size(size)).render(text, True, WHITE)
    except pygame.error:  # pygame.quit() and init() since: fonts from before are dead
        font.cache_clear()
        text = shown(text, size)
        big = _big(_size(size)).render(text, True, WHITE)
    w, h = text_size(text, size)
    canvas = pygame.Surface((w * SUPERSAMPLE, h * SUPERSAMPLE), pygame.SRCALPHA, 32)
    canvas.blit(big, (0, 0))
    return pygame.transform.smoothscale(canvas, (w, h))
