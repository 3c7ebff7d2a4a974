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


# pairs the default font (freesansbold) sets gaping, and how much closer they go, in ems
# (of the font size): its kerning moves T and R apart by about 0.05 em, and at title
# sizes the gap reads as a word break ("RET RO3D")
KERN = {("T", "R"): -0.05}


def _pieces(text: str) -> list[str]:
    """``text`` cut between the pairs of :data:`KERN` (one piece when none occurs)."""
    out, start = [], 0
    for i in range(1, len(text)):
        if (text[i - 1], text[i]) in KERN:
            out.append(text[start:i])
            start = i
    return out + [text[start:]]


def _layout(big, text: str, size: int) -> tuple[list[tuple[str, int]], int, int]:
    """(piece, x) of each piece, the width and the height, in big pixels: each piece
    where the font puts it in the whole line, moved by the pairs of KERN before it."""
    width, height = big.size(text)
    pieces = _pieces(text)
    if len(pieces) == 1:
        return [(text, 0)], width, height
    out, start, shift = [], 0, 0
    for k, piece in enumerate(pieces):
        if k:
            shift += round(KERN[(pieces[k - 1][-1], piece[0])] * size * SUPERSAMPLE)
        out.append((piece, _pen(big, text, start) + shift))
        start += len(piece)
    return out, width + shift, height


def _pen(big, text: str, i: int) -> int:
    """Where glyph ``i`` starts in the line as the font sets it (its kerning with the
    glyph before included), in big pixels."""
    if i == 0:
        return 0
    metrics = big.metrics(text[i])[0]
    last = max(metrics[4], metrics[1]) if metrics else 0  # the line's width ends on it
    return big.size(text[:i + 1])[0] - last


def _size(size) -> int:
    return min(MAX_SIZE, max(1, int(size)))


def text_size(text: str, size: int) -> tuple[int, int]:
    """(width, height) in pixels of the surface :func:`render` makes."""
    _, w, h = _layout(_big(_size(size)), shown(text, size), _size(size))
    return math.ceil(w / SUPERSAMPLE), math.ceil(h / SUPERSAMPLE)


def render(text: str, size: int) -> pygame.Surface:
    """White anti-aliased text on transparent pixels (32-bit with alpha)."""
    try:
        text = shown(text, size)
        glyphs = [(_big(_size(size)).render(piece, True, WHITE), x)
                  for piece, x in _layout(_big(_size(size)), text, _size(size))[0]]
    except pygame.error:  # pygame.quit() and init() since: fonts from before are dead
        font.cache_clear()
        text = shown(text, size)
        glyphs = [(_big(_size(size)).render(piece, True, WHITE), x)
                  for piece, x in _layout(_big(_size(size)), text, _size(size))[0]]
    w, h = text_size(text, size)
    canvas = pygame.Surface((w * SUPERSAMPLE, h * SUPERSAMPLE), pygame.SRCALPHA, 32)
    for surface, x in glyphs:
        canvas.blit(surface, (x, 0))
    return pygame.transform.smoothscale(canvas, (w, h))
