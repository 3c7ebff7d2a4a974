"""Height maps: grayscale PNGs of terrain heights, checked from their header, then decoded.

A height map is an 8-bit, non-interlaced PNG, grey, grey+alpha, RGB or RGBA (colour
images use their luminance), checked from its header and then decoded by libpng
through ``pygame.image`` (no display, no window). Anything else is a UserError
naming the file. Every command decodes it the same way: :mod:`game.core.assetcheck`
checks a ``HeightmapRef`` with :func:`check_heightmap_file`, and a kind reads the
samples with :func:`read_gray_png` (``game.api.read_heightmap``).
"""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np

from game.core import assetcheck
from game.core.errors import UserError

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
MAX_PNG_SIDE = 1025  # pixels; a height map larger than a terrain's sample limit is refused
CHANNELS = {0: 1, 4: 2, 2: 3, 6: 4}  # PNG colour type -> samples per pixel


def png_header(data: bytes, name) -> tuple[int, int, int]:
    """(width, height, samples per pixel) from a PNG's IHDR; UserError on any other PNG.

    Read before anything decodes the image, so an oversized or unsupported file is
    refused from its first 33 bytes.
    """
    if not data.startswith(PNG_SIGNATURE):
        raise UserError(f"{name}: not a PNG file")
    if len(data) < 33 or data[12:16] != b"IHDR":
        raise UserError(f"{name}: PNG without an IHDR chunk first")
    length = struct.unpack_from(">I", data, 8)[0]
    if length != 13:
        raise UserError(f"{name}: IHDR chunk: {length} bytes, 13 expected")
    w, h, depth, ctype, _, _, interlace = struct.unpack_from(">IIBBBBB", data, 16)
    if depth != 8 or ctype not in CHANNELS or interlace:
        raise UserError(f"{name}: height map must be an 8-bit non-interlaced PNG "
                        f"(got depth {depth}, colour type {ctype}, interlace {interlace})")
    if not (2 <= w <= MAX_PNG_SIDE and 2 <= h <= MAX_PNG_SIDE):
        raise UserError(f"{name}: {w}x{h} pixels, a height map may have 2 to {MAX_PNG_SIDE}")
    return w, h, CHANNELS[ctype]


def read_gray_png(path: str | Path) -> np.ndarray:
    """(h, w) float64 in [0, 1], row 0 the image's top; UserError on anything unsupported.

    The header is checked first (:func:`png_header`); then libpng decodes the file
    (through ``pygame.image``, which needs no display): a 1025x1025 map takes
    milliseconds. Grey images give their samples, colour ones their luminance.
    """
    import io
    import os

    path = Path(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise UserError(f"{path}: height map not found") from None
    except OSError as exc:
        raise UserError(f"{path}: cannot read height map ({exc.strerror})") from None
    w, h, bpp = png_header(data, path)
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")  # no banner on stdout
    import pygame

    try:
        with assetcheck.quiet_stderr():  # libpng prints its own warnings
            img = pygame.image.load(io.BytesIO(data), "map.png")
        rgb = pygame.image.tobytes(img, "RGB")
    except (pygame.error, ValueError, MemoryError) as exc:
        raise UserError(f"{path}: not a readable PNG ({str(exc).strip() or 'corrupt'})") \
            from None
    if img.get_size() != (w, h):
        raise UserError(f"{path}: decoded {img.get_size()}, the header says {w}x{h}")
    px = np.frombuffer(rgb, np.uint8).reshape(h, w, 3).astype(np.float64)
    if bpp >= 3:
        gray = 0.299 * px[..., 0] + 0.587 * px[..., 1] + 0.114 * px[..., 2]
    else:
        gray = px[..., 0]
    return gray / 255.0


SAMPLE_BYTES = 64  # bytes a terrain holds per height sample: heights, normals, its chunks


def check_heightmap_file(path: Path) -> assetcheck.Checked:
    """What is wrong with a height map (the reader's message without the path), and the
    bytes a terrain made from it holds."""
    try:
        h, w = read_gray_png(path).shape
    except UserError as exc:
        return assetcheck.Checked(str(exc).removeprefix(f"{path}: "))
    return assetcheck.Checked(None, w * h * SAMPLE_BYTES)

