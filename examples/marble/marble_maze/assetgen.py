"""The marble game's assets, made by code: textures (PNG), meshes (OBJ), sounds and music (WAV).

Run ``python -m marble_maze.assetgen`` to regenerate ``marble_maze/assets/``. The
files are committed (and installed with the package), so players and tests never
run this; a test regenerates them into a temporary folder and checks the bytes are
the committed ones. Every asset is a pure function of fixed seeds, and the PNG
and WAV writers add no timestamps, so the output is the same on every machine.

Meshes face +X with +Z up and are unit-sized, as the engine's conventions say;
the kinds scale them. A texture named like a mesh skins it (``block.png`` skins
``block.obj``).
"""

from __future__ import annotations

import math
import struct
import sys
import wave
import zlib
from pathlib import Path

import numpy as np

ASSETS = Path(__file__).resolve().parent / "assets"
RATE = 22050  # Hz, sample rate of the sounds
MUSIC_RATE = 11025  # Hz, sample rate of the music loop (soft tones need no more)
SEED = 7  # seed of every random pattern here


# -- writers ----------------------------------------------------------------------------
def png_bytes(rgb: np.ndarray) -> bytes:
    """An (h, w, 3|4) uint8 array, row 0 at the top, as PNG bytes (no timestamps)."""
    rgb = np.ascontiguousarray(rgb, dtype=np.uint8)
    h, w, c = rgb.shape
    raw = np.zeros((h, 1 + w * c), np.uint8)  # filter byte 0 (none) on every row
    raw[:, 1:] = rgb.reshape(h, w * c)

    def chunk(tag: bytes, data: bytes) -> bytes:
        crc = zlib.crc32(tag + data) & 0xFFFFFFFF
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", crc)

    header = struct.pack(">IIBBBBB", w, h, 8, {3: 2, 4: 6}[c], 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
            + chunk(b"IDAT", zlib.compress(raw.tobytes(), 9)) + chunk(b"IEND", b""))


def obj_text(vertices, normals, uvs, faces, comment: str) -> str:
    """A Wavefront OBJ with one normal and one texture coordinate per vertex."""
    lines = [f"# {comment}", "# made by marble_maze/assetgen.py"]
    lines += [f"v {x:.5f} {y:.5f} {z:.5f}" for x, y, z in vertices]
    lines += [f"vt {u:.5f} {v:.5f}" for u, v in uvs]
    lines += [f"vn {x:.5f} {y:.5f} {z:.5f}" for x, y, z in normals]
    lines += ["f " + " ".join(f"{i + 1}/{i + 1}/{i + 1}" for i in face) for face in faces]
    return "\n".join(lines) + "\n"


def wav_bytes(samples: np.ndarray, rate: int = RATE) -> bytes:
    """Mono 16-bit samples in [-1, 1] as a WAV file at ``rate`` Hz."""
    import io

    pcm = (np.clip(samples, -1.0, 1.0) * 32000).astype("<i2").tobytes()
    buf = io.BytesIO()
    with wave.open(buf, "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(rate)
        w.writeframes(pcm)
    return buf.getvalue()


# -- textures ---------------------------------------------------------------------------
def _noise(rng, size: int, cells: int) -> np.ndarray:
    """Smooth tileable value noise in [0, 1]: a random lattice, bicubic-ish upsampled."""
    lattice = rng.random((cells, cells))
    t = np.arange(size) * cells / size
    i0 = np.floor(t).astype(int)
    f = t - i0
    f = f * f * (3 - 2 * f)  # smoothstep between lattice points
    i1 = (i0 + 1) % cells
    rows = lattice[i0] * (1 - f)[:, None] + lattice[i1] * f[:, None]
    return rows[:, i0] * (1 - f)[None, :] + rows[:, i1] * f[None, :]


def _mix(a, b, t) -> np.ndarray:
    """Colours a and b (r, g, b in 0..255) blended by t in [0, 1], per texel."""
    t = np.asarray(t)[..., None]
    return np.asarray(a, float) * (1 - t) + np.asarray(b, float) * t


def marble_texture() -> np.ndarray:
    """The marble: blue and white bands swirling round it (equirectangular, 128x64)."""
    h, w = 64, 128
    lat = (np.arange(h)[:, None] + 0.5) / h * math.pi - math.pi / 2
    lon = (np.arange(w)[None, :] + 0.5) / w * 2 * math.pi
    band = 0.5 + 0.5 * np.sin(3 * lon + 4.0 * np.sin(2 * lat) + 2.0 * np.cos(lon) * lat)
    img = _mix((20, 60, 170), (235, 240, 255), band ** 3)
    return img.astype(np.uint8)


def floor_texture() -> np.ndarray:
    """A 2x2 checker of cream and teal tiles with grout and a little grain (64x64)."""
    rng = np.random.default_rng(SEED)
    n = 64
    ij = np.arange(n)
    checker = ((ij[:, None] // 32) + (ij[None, :] // 32)) % 2
    img = np.where(checker[..., None] == 0, np.array([222, 214, 190.0]),
                   np.array([60, 130, 140.0]))
    img = img * (0.9 + 0.1 * _noise(rng, n, 8))[..., None]
    edge = (ij % 32 == 0) | (ij % 32 == 31)
    img[edge, :] *= 0.6
    img[:, edge] *= 0.6
    return np.clip(img, 0, 255).astype(np.uint8)


def block_texture() -> np.ndarray:
    """Warm sandstone with darker edges, so a wall's corners read (64x64)."""
    rng = np.random.default_rng(SEED + 1)
    n = 64
    grain = 0.6 * _noise(rng, n, 4) + 0.4 * _noise(rng, n, 16)
    img = _mix((150, 95, 60), (205, 160, 110), grain)
    d = np.minimum(np.arange(n), n - 1 - np.arange(n))
    edge = np.minimum(d[:, None], d[None, :])
    img *= (0.65 + 0.35 * np.clip(edge / 4.0, 0, 1))[..., None]
    return np.clip(img, 0, 255).astype(np.uint8)


def hole_texture() -> np.ndarray:
    """A pit seen from above: black in the middle, a shaded funnel, a light rim (64x64)."""
    n = 64
    c = (np.arange(n) + 0.5) / n * 2 - 1
    r = np.hypot(c[:, None], c[None, :])
    shade = np.clip((r - 0.45) / 0.5, 0, 1) ** 1.5
    img = _mix((5, 5, 10), (120, 110, 100), shade)
    img[r > 0.93] = (200, 190, 170)
    return img.astype(np.uint8)


def gem_texture() -> np.ndarray:
    """Pale facets with bright sparkles; the gem's colour tints it (32x32)."""
    rng = np.random.default_rng(SEED + 2)
    img = _mix((170, 170, 180), (255, 255, 255), _noise(rng, 32, 4))
    return img.astype(np.uint8)


def ring_texture() -> np.ndarray:
    """Gold bands round the goal ring (64x16)."""
    u = np.arange(64) / 64.0
    band = np.tile(0.5 + 0.5 * np.cos(2 * math.pi * 8 * u), (16, 1))
    img = _mix((200, 140, 30), (255, 230, 120), band)
    return img.astype(np.uint8)


def post_texture() -> np.ndarray:
    """Red and white bands round a bumper (64x32)."""
    v = np.arange(32)[:, None] // 8 % 2
    img = np.where(v[..., None] == 0, np.array([210, 40, 40.0]), np.array([240, 235, 230.0]))
    return np.repeat(img, 64, axis=1).astype(np.uint8)


TEXTURES = {"marble": marble_texture, "floor": floor_texture, "block": block_texture,
            "hole": hole_texture, "gem": gem_texture, "ring": ring_texture, "post": post_texture}


# -- meshes -----------------------------------------------------------------------------
def block_mesh():
    """A unit box: x and y in [-0.5, 0.5], z in [0, 1]; four vertices per face (flat)."""
    verts, norms, uvs, faces = [], [], [], []
    for axis in range(3):
        for sign in (-1.0, 1.0):
            n = [0.0, 0.0, 0.0]
            n[axis] = sign
            a, b = [(1, 2), (2, 0), (0, 1)][axis]  # the face's two in-plane axes
            if sign < 0:
                a, b = b, a  # keep the corners counter-clockwise seen from outside
            base = len(verts)
            for du, dv in ((0, 0), (1, 0), (1, 1), (0, 1)):
                p = [0.0, 0.0, 0.0]
                p[axis] = 0.5 * sign
                p[a], p[b] = du - 0.5, dv - 0.5
                verts.append((p[0], p[1], p[2] + 0.5))
                norms.append(tuple(n))
                uvs.append((du, dv))
            faces += [(base, base + 1, base + 2), (base, base + 2, base + 3)]
    return verts, norms, uvs, faces


def disc_mesh(segments: int = 32):
    """A flat disc of radius 1 at z = 0 facing +Z; the texture spans its square."""
    verts, uvs = [(0.0, 0.0, 0.0)], [(0.5, 0.5)]
    for i in range(segments + 1):
        a = 2 * math.pi * i / segments
        verts.append((math.cos(a), math.sin(a), 0.0))
        uvs.append((0.5 + 0.5 * math.cos(a), 0.5 + 0.5 * math.sin(a)))
    faces = [(0, i, i + 1) for i in range(1, segments + 1)]
    return verts, [(0.0, 0.0, 1.0)] * len(verts), uvs, faces


def gem_mesh():
    """An octahedron 1 tall and 1.2 wide (z in [-0.5, 0.5]), flat-shaded facets."""
    top, bottom = (0.0, 0.0, 0.5), (0.0, 0.0, -0.5)
    ring = [(0.6 * math.cos(a), 0.6 * math.sin(a), 0.0)
            for a in (0, math.pi / 2, math.pi, 3 * math.pi / 2)]
    verts, norms, uvs, faces = [], [], [], []
    for i in range(4):
        p, q = ring[i], ring[(i + 1) % 4]
        for tri in ((p, q, top), (q, p, bottom)):
            e1, e2 = np.subtract(tri[1], tri[0]), np.subtract(tri[2], tri[0])
            n = np.cross(e1, e2)
            n = tuple(n / np.linalg.norm(n))
            base = len(verts)
            verts += list(tri)
            norms += [n] * 3
            uvs += [(0.0, 0.0), (1.0, 0.0), (0.5, 1.0)]
            faces.append((base, base + 1, base + 2))
    return verts, norms, uvs, faces


def ring_mesh(major: int = 32, minor: int = 8, thickness: float = 0.12):
    """A torus round +Z of radius 1 and tube radius ``thickness``, smooth-shaded."""
    verts, norms, uvs, faces = [], [], [], []
    for i in range(major + 1):
        a = 2 * math.pi * i / major
        ca, sa = math.cos(a), math.sin(a)
        for j in range(minor + 1):
            b = 2 * math.pi * j / minor
            cb, sb = math.cos(b), math.sin(b)
            verts.append(((1 + thickness * cb) * ca, (1 + thickness * cb) * sa, thickness * sb))
            norms.append((cb * ca, cb * sa, sb))
            uvs.append((i / major, j / minor))
    for i in range(major):
        for j in range(minor):
            a, b = i * (minor + 1) + j, (i + 1) * (minor + 1) + j
            faces += [(a, b, b + 1), (a, b + 1, a + 1)]
    return verts, norms, uvs, faces


def post_mesh(segments: int = 24):
    """A cylinder of radius 1 from z = 0 to z = 1 with a top cap."""
    verts, norms, uvs, faces = [], [], [], []
    for i in range(segments + 1):
        a = 2 * math.pi * i / segments
        c, s = math.cos(a), math.sin(a)
        verts += [(c, s, 0.0), (c, s, 1.0)]
        norms += [(c, s, 0.0), (c, s, 0.0)]
        uvs += [(i / segments, 0.0), (i / segments, 1.0)]
    for i in range(segments):
        a = 2 * i
        faces += [(a, a + 2, a + 3), (a, a + 3, a + 1)]
    centre = len(verts)
    verts.append((0.0, 0.0, 1.0))
    norms.append((0.0, 0.0, 1.0))
    uvs.append((0.5, 0.9))
    for i in range(segments + 1):
        a = 2 * math.pi * i / segments
        verts.append((math.cos(a), math.sin(a), 1.0))
        norms.append((0.0, 0.0, 1.0))
        uvs.append((i / segments, 0.95))
    faces += [(centre, centre + 1 + i, centre + 2 + i) for i in range(segments)]
    return verts, norms, uvs, faces


MESHES = {"block": block_mesh, "hole": disc_mesh, "gem": gem_mesh, "ring": ring_mesh,
          "post": post_mesh}


# -- sounds -----------------------------------------------------------------------------
def _t(seconds: float) -> np.ndarray:
    return np.arange(int(RATE * seconds)) / RATE


def pickup_sound() -> np.ndarray:
    """Two quick rising chimes (a gem)."""
    t = _t(0.22)
    f = np.where(t < 0.09, 880.0, 1320.0)  # Hz
    return 0.6 * np.sin(2 * math.pi * f * t) * np.exp(-t * 14)


def bump_sound() -> np.ndarray:
    """A short low knock (the marble hits a wall or a bumper)."""
    rng = np.random.default_rng(SEED + 3)
    t = _t(0.09)
    knock = np.sin(2 * math.pi * 140 * t) + 0.3 * rng.standard_normal(len(t))
    return 0.7 * knock * np.exp(-t * 45)


def fall_sound() -> np.ndarray:
    """A falling whistle (the marble drops into a hole or off the board)."""
    t = _t(0.7)
    phase = 2 * math.pi * np.cumsum(900 * np.exp(-t * 2.5)) / RATE
    return 0.5 * np.sin(phase) * np.clip(1.5 - t * 2, 0, 1)


def win_sound() -> np.ndarray:
    """A rising major arpeggio (the goal)."""
    t = _t(0.6)
    notes = np.array([523.25, 659.25, 783.99, 1046.5])  # Hz, C major
    f = notes[np.minimum((t / 0.15).astype(int), 3)]
    return 0.5 * np.sin(2 * math.pi * f * t) * np.exp(-(t % 0.15) * 8)


SOUNDS = {"pickup": pickup_sound, "bump": bump_sound, "fall": fall_sound, "win": win_sound}


# -- music ------------------------------------------------------------------------------
BPM = 112  # beats per minute of the theme
THEME = [  # (bar's chord root, Hz; the melody's notes in eighths: semitones over the root)
    (130.81, [12, 16, 19, 16, 24, 19, 16, 19]),  # C
    (110.00, [12, 15, 19, 15, 24, 19, 15, 12]),  # Am
    (87.31, [12, 16, 19, 24, 19, 16, 12, 16]),  # F
    (98.00, [12, 16, 19, 16, 23, 19, 14, 19]),  # G
]


def theme_music() -> np.ndarray:
    """The board's theme: a looping arpeggio over C - Am - F - G, a soft bass under it.

    Four bars of 4/4 at ``BPM``; every note starts and ends at zero, so the loop's
    seam does not click.
    """
    eighth = 60.0 / BPM / 2
    out = []
    for root, notes in THEME:
        for k, step in enumerate(notes):
            t = np.arange(int(MUSIC_RATE * eighth)) / MUSIC_RATE
            f = root * 2 ** (step / 12)
            env = np.minimum(1.0, t / 0.01) * np.exp(-t * 5.0) * (1 - t / eighth)
            tone = np.sin(2 * math.pi * f * t) + 0.3 * np.sin(4 * math.pi * f * t)
            bass = np.sin(2 * math.pi * root * (t + k * eighth)) * (0.6 if k % 2 == 0 else 0.4)
            out.append(0.28 * tone * env + 0.18 * bass * np.minimum(1.0, (eighth - t) / 0.01))
    return np.concatenate(out)


MUSIC = {"theme": theme_music}  # GameSpec(music="theme") loops it


def generate(out: Path = ASSETS) -> list[Path]:
    """Write every asset under ``out``; returns the files written."""
    written = []

    def put(path: Path, data: bytes) -> None:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(data)
        written.append(path)

    for name, fn in TEXTURES.items():
        put(out / "textures" / f"{name}.png", png_bytes(fn()))
    for name, fn in MESHES.items():
        put(out / "meshes" / f"{name}.obj", obj_text(*fn(), f"{name}: {fn.__doc__}")
            .encode("utf-8"))
    for name, fn in SOUNDS.items():
        put(out / "sounds" / f"{name}.wav", wav_bytes(fn()))
    for name, fn in MUSIC.items():
        put(out / "sounds" / f"{name}.wav", wav_bytes(fn(), MUSIC_RATE))
    return written


if __name__ == "__main__":
    target = Path(sys.argv[1]) if len(sys.argv) > 1 else ASSETS
    for path in generate(target):
        print(path)
