"""Height samples for the terrain: fractal value noise, Gaussian hills, grayscale PNGs.

The PNG reader is a small pure-Python decoder (zlib and the five row filters) so the
simulation never needs pygame: 8-bit, non-interlaced, grey, grey+alpha, RGB or RGBA;
colour images use their luminance. Anything else is a UserError naming the file.
"""

from __future__ import annotations

import struct
import zlib
from pathlib import Path

import numpy as np

from game.api import UserError

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
MAX_PNG_SIDE = 1025  # pixels; a height map larger than the terrain's sample limit is refused
CHANNELS = {0: 1, 4: 2, 2: 3, 6: 4}  # PNG colour type -> samples per pixel


def value_noise(shape, cell: float, wavelength: float, octaves: int, persistence: float,
                seed: int) -> np.ndarray:
    """(ny, nx) fractal value noise in about [-1, 1]: smoothstep-blended random lattices.

    Octave k has wavelength ``wavelength / 2**k`` (metres) and weight
    ``persistence**k``; the sum is divided by the total weight.
    """
    rng = np.random.default_rng(seed)
    ny, nx = shape
    ys, xs = np.mgrid[0:ny, 0:nx].astype(np.float64) * cell
    total = np.zeros(shape)
    weight_sum = 0.0
    for k in range(octaves):
        wl = wavelength / 2**k
        gx, gy = xs / wl, ys / wl
        lattice = rng.uniform(-1.0, 1.0, (int(gy.max()) + 2, int(gx.max()) + 2))
        i, j = gx.astype(int), gy.astype(int)
        fx, fy = gx - i, gy - j
        fx, fy = fx * fx * (3 - 2 * fx), fy * fy * (3 - 2 * fy)
        top = lattice[j, i] * (1 - fx) + lattice[j, i + 1] * fx
        bottom = lattice[j + 1, i] * (1 - fx) + lattice[j + 1, i + 1] * fx
        w = persistence**k
        total += w * (top * (1 - fy) + bottom * fy)
        weight_sum += w
    return total / weight_sum


def hills(xs: np.ndarray, ys: np.ndarray, specs) -> np.ndarray:
    """Sum of Gaussian hills h * exp(-d^2 / (2 r^2)); ``specs`` have x, y, height, radius."""
    out = np.zeros(np.broadcast(xs, ys).shape)
    for s in specs:
        d2 = (xs - s.x) ** 2 + (ys - s.y) ** 2
        out += s.height * np.exp(-d2 / (2.0 * s.radius**2))
    return out


def read_gray_png(path: str | Path) -> np.ndarray:
    """(h, w) float64 in [0, 1], row 0 the image's top; UserError on anything unsupported."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise UserError(f"{path}: height map not found") from None
    except OSError as exc:
        raise UserError(f"{path}: cannot read height map ({exc.strerror})") from None
    if not data.startswith(PNG_SIGNATURE):
        raise UserError(f"{path}: not a PNG file")
    pos, header, idat = 8, None, []
    while pos + 8 <= len(data):
        length, tag = struct.unpack_from(">I4s", data, pos)
        body = data[pos + 8: pos + 8 + length]
        if len(body) < length:
            raise UserError(f"{path}: {tag.decode('latin-1')} chunk: truncated")
        if tag == b"IHDR":
            if length != 13:
                raise UserError(f"{path}: IHDR chunk: {length} bytes, 13 expected")
            header = struct.unpack(">IIBBBBB", body)
        elif tag == b"IDAT":
            idat.append(body)
        elif tag == b"IEND":
            break
        pos += 12 + length
    if header is None or not idat:
        raise UserError(f"{path}: PNG without IHDR or IDAT")
    w, h, depth, ctype, _, _, interlace = header
    if depth != 8 or ctype not in CHANNELS or interlace:
        raise UserError(f"{path}: height map must be an 8-bit non-interlaced PNG "
                        f"(got depth {depth}, colour type {ctype}, interlace {interlace})")
    if not (2 <= w <= MAX_PNG_SIDE and 2 <= h <= MAX_PNG_SIDE):
        raise UserError(f"{path}: {w}x{h} pixels, a height map may have 2 to {MAX_PNG_SIDE}")
    bpp = CHANNELS[ctype]
    stride = w * bpp
    try:  # inflate only what the image needs: a small IDAT can inflate to gigabytes
        raw = zlib.decompressobj().decompress(b"".join(idat), h * (stride + 1))
    except zlib.error:
        raise UserError(f"{path}: IDAT: corrupt compressed data") from None
    if len(raw) < h * (stride + 1):
        raise UserError(f"{path}: IDAT: {len(raw)} bytes, {h * (stride + 1)} expected")
    img = np.zeros((h, stride), np.uint8)
    prev = np.zeros(stride, np.int32)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = np.frombuffer(raw, np.uint8, stride, y * (stride + 1) + 1).astype(np.int32)
        if f == 0:
            cur = line
        elif f == 2:
            cur = (line + prev) & 255
        elif f in (1, 3, 4):  # these depend on the pixel to the left: go pixel by pixel
            cur = np.zeros(stride, np.int32)
            for i in range(stride):
                a = cur[i - bpp] if i >= bpp else 0
                b, c = prev[i], (prev[i - bpp] if i >= bpp else 0)
                if f == 1:
                    pred = a
                elif f == 3:
                    pred = (a + b) // 2
                else:
                    p = a + b - c
                    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                    pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                cur[i] = (line[i] + pred) & 255
        else:
            raise UserError(f"{path}: row {y}: unknown PNG filter {f}")
        img[y] = cur
        prev = cur
    px = img.reshape(h, w, bpp).astype(np.float64)
    if bpp >= 3:
        gray = 0.299 * px[..., 0] + 0.587 * px[..., 1] + 0.114 * px[..., 2]
    else:
        gray = px[..., 0]
    return gray / 255.0
