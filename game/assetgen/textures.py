"""Procedural textures: planet surfaces from noise, a starfield, a glow sprite, terrain.

Every texture is a pure function of a fixed seed, written with our own tiny PNG
encoder (zlib at a fixed level, no timestamps), so regenerating gives the same
bytes. Planet maps are equirectangular (u = longitude, v = latitude, row 0 is the
north pole) and sample 3D value noise on the unit sphere, so they have no seam at
the date line and no pinching at the poles.
"""

from __future__ import annotations

import struct
import zlib
from pathlib import Path

import numpy as np

PLANET_SIZE = (512, 256)  # texels (width, height), equirectangular
TILE_SIZE = 256  # texels, square tileable terrain textures
SKY_SIZE = (512, 256)  # texels, sky sphere map
STAR_SIZE = 512  # texels, one skybox face (used for all six)
GLOW_SIZE = 64  # texels, the billboard sprite
BANNER_SIZE = (256, 128)  # texels (width, height), the flag's cloth


# -- PNG ------------------------------------------------------------------------------
def png_bytes(rgba: np.ndarray) -> bytes:
    """Encode an (h, w), (h, w, 1), (h, w, 3) or (h, w, 4) uint8 array as PNG bytes.

    Row 0 is the image's top; one channel is a grey image (a height map).
    """
    rgba = np.ascontiguousarray(rgba, dtype=np.uint8)
    if rgba.ndim == 2:
        rgba = rgba[:, :, None]
    h, w, c = rgba.shape
    color_type = {1: 0, 3: 2, 4: 6}[c]
    raw = np.zeros((h, 1 + w * c), dtype=np.uint8)  # filter byte 0 (none) per row
    raw[:, 1:] = rgba.reshape(h, w * c)

    def chunk(tag: bytes, data: bytes) -> bytes:
        return (
            struct.pack(">I", len(data))
            + tag
            + data
            + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
        )

    header = struct.pack(">IIBBBBB", w, h, 8, color_type, 0, 0, 0)
    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", header)
        + chunk(b"IDAT", zlib.compress(raw.tobytes(), 9))
        + chunk(b"IEND", b"")
    )


def write_png(path: Path, rgba: np.ndarray) -> Path:
    """Write an image atomically; returns the path."""
    from game.core.files import atomic_write_bytes

    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_bytes(path, png_bytes(rgba))
    return path


# -- noise ----------------------------------------------------------------------------
def _smooth(t):
    return t * t * (3.0 - 2.0 * t)


def value_noise3(points: np.ndarray, seed: int, octaves: int = 5, base: float = 2.0):
    """Fractal 3D value noise in about [0, 1] at (..., 3) points."""
    rng = np.random.default_rng(seed)
    lattice = rng.random((64, 64, 64)).astype(np.float64)
    total = np.zeros(points.shape[:-1])
    amp, norm, freq = 1.0, 0.0, base
    for octave in range(octaves):
        p = points * freq + 17.31 * octave  # offset so octaves do not share lattice points
        i = np.floor(p).astype(np.int64)
        f = _smooth(p - i)
        acc = 0.0
        for dx in (0, 1):
            for dy in (0, 1):
                for dz in (0, 1):
                    w = (
                        (f[..., 0] if dx else 1 - f[..., 0])
                        * (f[..., 1] if dy else 1 - f[..., 1])
                        * (f[..., 2] if dz else 1 - f[..., 2])
                    )
                    acc = acc + w * lattice[
                        (i[..., 0] + dx) % 64, (i[..., 1] + dy) % 64, (i[..., 2] + dz) % 64
                    ]
        total += amp * acc
        norm += amp
        amp *= 0.5
        freq *= 2.0
    return total / norm


def sphere_points(width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """Unit-sphere points of an equirectangular map, and each row's latitude (radians)."""
    lon = (np.arange(width) + 0.5) / width * 2 * np.pi
    lat = np.pi / 2 - (np.arange(height) + 0.5) / height * np.pi  # row 0 = north
    lon_g, lat_g = np.meshgrid(lon, lat)
    pts = np.stack(
        [np.cos(lat_g) * np.cos(lon_g), np.cos(lat_g) * np.sin(lon_g), np.sin(lat_g)], axis=-1
    )
    return pts, lat_g


def tile_noise(size: int, seed: int, cells: int = 8, octaves: int = 5) -> np.ndarray:
    """Tileable 2D fractal value noise in about [0, 1], (size, size)."""
    rng = np.random.default_rng(seed)
    out = np.zeros((size, size))
    amp, norm = 1.0, 0.0
    for _ in range(octaves):
        lat = rng.random((cells, cells))
        coords = np.arange(size) / size * cells
        i = np.floor(coords).astype(int)
        f = _smooth(coords - i)
        i0, i1 = i % cells, (i + 1) % cells
        top = lat[i0][:, i0] * (1 - f)[None, :] + lat[i0][:, i1] * f[None, :]
        bot = lat[i1][:, i0] * (1 - f)[None, :] + lat[i1][:, i1] * f[None, :]
        out += amp * (top * (1 - f)[:, None] + bot * f[:, None])
        norm += amp
        amp *= 0.5
        cells *= 2
    return out / norm


def ramp(values: np.ndarray, stops: list[tuple[float, tuple[int, int, int]]]) -> np.ndarray:
    """Map values through a colour ramp of (value, (r, g, b)) stops; (..., 3) uint8."""
    xs = [s[0] for s in stops]
    out = np.stack(
        [np.interp(values, xs, [s[1][c] for s in stops]) for c in range(3)], axis=-1
    )
    return np.clip(out, 0, 255).astype(np.uint8)


# -- the textures -----------------------------------------------------------------------
def planet(name: str) -> np.ndarray:
    """An (h, w, 3) planet map by name."""
    w, h = PLANET_SIZE
    pts, lat = sphere_points(w, h)
    seed = sum(map(ord, name))
    n = value_noise3(pts, seed)
    n = (n - n.min()) / (n.max() - n.min())
    if name == "sun":
        return ramp(n, [(0.0, (200, 60, 0)), (0.5, (255, 170, 30)), (1.0, (255, 250, 200))])
    if name == "terra":
        polar = np.abs(lat) > np.radians(72) - 0.15 * n
        img = ramp(n, [(0.0, (10, 30, 110)), (0.5, (30, 80, 170)), (0.52, (200, 190, 120)),
                       (0.58, (50, 140, 50)), (0.8, (30, 90, 30)), (1.0, (130, 110, 90))])
        img[polar] = (235, 240, 245)
        return img
    if name == "luna":
        craters = value_noise3(pts * 3.0, seed + 1, octaves=3)
        n = 0.7 * n + 0.3 * (craters > 0.62)
        return ramp(n, [(0.0, (70, 70, 72)), (1.0, (205, 205, 200))])
    if name == "mars":
        return ramp(n, [(0.0, (90, 30, 15)), (0.5, (180, 80, 40)), (1.0, (230, 160, 110))])
    if name == "gas":
        bands = np.sin(lat * 14 + 4.0 * n)
        return ramp(bands, [(-1.0, (150, 100, 60)), (0.0, (220, 190, 150)),
                            (1.0, (240, 225, 200))])
    if name == "ice":
        return ramp(n, [(0.0, (120, 160, 200)), (0.6, (200, 225, 245)), (1.0, (255, 255, 255))])
    raise ValueError(f"unknown planet texture {name!r}")


PLANETS = ("sun", "terra", "luna", "mars", "gas", "ice")


def starfield() -> np.ndarray:
    """One skybox face: black with a few thousand stars and a faint nebula."""
    rng = np.random.default_rng(7)
    s = STAR_SIZE
    img = np.zeros((s, s, 3))
    neb = tile_noise(s, 8, cells=4)
    img += (np.clip(neb - 0.55, 0, 1) * 80)[..., None] * np.array([0.5, 0.3, 1.0])
    count = 1800
    xs, ys = rng.integers(0, s, count), rng.integers(0, s, count)
    bright = rng.random(count) ** 3 * 200 + 55
    tint = rng.uniform(0.8, 1.0, (count, 3))
    img[ys, xs] = np.maximum(img[ys, xs], bright[:, None] * tint)
    return np.clip(img, 0, 255).astype(np.uint8)


def glow() -> np.ndarray:
    """A white sprite whose alpha falls off from the centre (bullets, sparks)."""
    g = GLOW_SIZE
    c = (np.arange(g) + 0.5) / g * 2 - 1
    r2 = c[None, :] ** 2 + c[:, None] ** 2
    alpha = np.clip(np.exp(-r2 * 4.0) - np.exp(-4.0), 0, 1) / (1 - np.exp(-4.0))
    img = np.full((g, g, 4), 255.0)
    img[..., 3] = alpha * 255
    return np.clip(img, 0, 255).astype(np.uint8)


def puff() -> np.ndarray:
    """A white sprite of soft, lumpy alpha (smoke, dust): a glow broken up by noise."""
    g = GLOW_SIZE
    c = (np.arange(g) + 0.5) / g * 2 - 1
    r2 = c[None, :] ** 2 + c[:, None] ** 2
    body = np.clip(1.0 - r2, 0, 1) ** 1.5
    lumps = tile_noise(g, 61, cells=4, octaves=3)
    alpha = np.clip(body * (0.45 + 0.9 * lumps), 0, 1)
    img = np.full((g, g, 4), 255.0)
    img[..., 3] = alpha * 255
    return np.clip(img, 0, 255).astype(np.uint8)


def grass() -> np.ndarray:
    n = tile_noise(TILE_SIZE, 21)
    fine = tile_noise(TILE_SIZE, 22, cells=32, octaves=2)
    return ramp(0.6 * n + 0.4 * fine, [(0.2, (40, 80, 25)), (0.5, (70, 120, 40)),
                                       (0.8, (110, 150, 60))])


def rock() -> np.ndarray:
    n = tile_noise(TILE_SIZE, 31, cells=4)
    return ramp(n, [(0.2, (70, 65, 60)), (0.5, (120, 115, 105)), (0.8, (170, 165, 155))])


def sky() -> np.ndarray:
    """A sky-sphere map: blue, paler toward the horizon, soft clouds; below it haze."""
    w, h = SKY_SIZE
    pts, lat = sphere_points(w, h)
    clouds = value_noise3(pts * 1.5, 41)
    up = np.clip(lat / (np.pi / 2), 0, 1)
    base = np.stack([120 - 70 * up, 170 - 60 * up, 230 - 20 * up], axis=-1)
    cover = np.clip((clouds - 0.5) * 4, 0, 1) * (lat > 0.05)
    img = base * (1 - cover[..., None]) + 245 * cover[..., None]
    img[lat < 0] = (125, 168, 220)  # below the horizon: the horizon haze, no seam
    return np.clip(img, 0, 255).astype(np.uint8)


def ship() -> np.ndarray:
    """Hull panels for the ship mesh: grey plates with dark seams and a red stripe."""
    s = 128
    n = tile_noise(s, 51, cells=8, octaves=3)
    img = ramp(n, [(0.0, (120, 125, 135)), (1.0, (190, 195, 205))]).astype(np.float64)
    idx = np.arange(s)
    img[(idx % 32) < 2, :] *= 0.5
    img[:, (idx % 32) < 2] *= 0.5
    img[(idx > 56) & (idx < 72), :] = (180, 40, 30)
    return np.clip(img, 0, 255).astype(np.uint8)


def enemy() -> np.ndarray:
    """The enemy hull: the ship panels in dark green."""
    img = ship().astype(np.float64)
    img = img * np.array([0.45, 0.75, 0.45])
    return np.clip(img, 0, 255).astype(np.uint8)


def banner() -> np.ndarray:
    """The flag's cloth: a woven crimson field, a gold hem all round, a cream sleeve at
    the hoist (left, where the pole goes) and a gold mountain under a sun.

    The emblem is mirror-symmetric, so it reads the same from the back of the cloth; it
    points up, so a cloth drawn upside down shows. The hem has one colour on every edge,
    so texels that repeat-wrapping blends in at the borders match.
    """
    w, h = BANNER_SIZE
    sub = 4  # samples per texel a side: the emblem's edges are antialiased
    x = (np.arange(w * sub) + 0.5) / sub
    y = (np.arange(h * sub) + 0.5) / sub  # row 0 is the top of the cloth
    gx, gy = np.meshgrid(x, y)
    cx = (24 + w) / 2  # the emblem's centre line, between the sleeve and the fly edge
    peak = (gy > 44) & (gy < 104) & (np.abs(gx - cx) < (gy - 44) * 0.8)
    snow = peak & (gy < 62)
    sun = (gx - cx) ** 2 + (gy - 28) ** 2 < 12 ** 2

    def cover(mask):
        return mask.reshape(h, sub, w, sub).mean(axis=(1, 3))[..., None]

    weave = tile_noise(w, 71, cells=16, octaves=3)[:h]
    threads = 1.0 - 0.06 * ((np.arange(w)[None, :] + np.arange(h)[:, None]) % 2)
    img = np.array([150.0, 28.0, 36.0]) * ((0.85 + 0.3 * weave) * threads)[..., None]
    gold, cream = np.array([214.0, 170.0, 62.0]), np.array([226.0, 214.0, 186.0])
    img[:, 5:24] = cream * (0.92 + 0.16 * weave[:, 5:24, None])
    for mask, colour in ((sun, gold), (peak, gold), (snow, np.array([245.0, 245.0, 240.0]))):
        a = cover(mask)
        img = img * (1 - a) + colour * a
    hem = np.zeros((h, w), bool)
    hem[:5], hem[-5:], hem[:, :5], hem[:, -5:] = True, True, True, True
    img[hem] = gold * 0.9
    return np.clip(img, 0, 255).astype(np.uint8)


def images() -> dict[str, np.ndarray]:
    """Every texture by name."""
    out = {name: planet(name) for name in PLANETS}
    out.update(starfield=starfield(), glow=glow(), puff=puff(), grass=grass(), rock=rock(),
               sky=sky(), ship=ship(), enemy=enemy(), banner=banner())
    return out


def generate(assets_dir: Path) -> list[Path]:
    """Write ``assets_dir/textures/<name>.png`` for every texture."""
    folder = Path(assets_dir) / "textures"
    return [write_png(folder / f"{name}.png", img) for name, img in images().items()]
