"""The Quake 2 MD2 file format: a validating reader and a writer.

Layout (id Software's qfiles.h, little-endian): a 68-byte header of 17 int32
(ident "IDP2", version 8, skinwidth, skinheight, framesize, num_skins, num_xyz,
num_st, num_tris, num_glcmds, num_frames, ofs_skins, ofs_st, ofs_tris, ofs_frames,
ofs_glcmds, ofs_end), then the sections: skins (64-byte names), st (2 int16, skin
pixels), triangles (3 int16 vertex indices, 3 int16 st indices), frames (float
scale[3], float translate[3], char name[16], num_xyz x {uint8 v[3], uint8
lightnormalindex}) and glcmds (an int32 stream: +n starts a strip, -n a fan, 0 ends;
each vertex is float s, float t, int32 index).

Everything here is in the file's own conventions (clockwise triangles, file units);
``game.md2.model`` converts to the engine's. Every count and offset is checked against
the format's limits and the file size before it is used, so a truncated or corrupt
file raises :class:`~game.core.errors.UserError` naming the file and the field.
"""

from __future__ import annotations

import os
import struct
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from game.core import assetcheck
from game.core.errors import UserError

IDENT = b"IDP2"
VERSION = 8
HEADER_SIZE = 68  # bytes, 17 int32
MAX_TRIANGLES = 4096
MAX_VERTS = 2048
MAX_FRAMES = 512
MAX_SKINS = 32
MAX_ST = 3 * MAX_TRIANGLES  # texture coordinates; qfiles.h has no own limit, 3 per triangle
MAX_GLCMDS = 16 * MAX_TRIANGLES + 1  # int32s: a fan per triangle costs 1 + 3*3, plus the 0
MAX_SKIN_SIZE = 4096  # pixels per side; a sanity bound, real skins are 64-512
SKIN_NAME = 64  # bytes per skin name
FRAME_NAME = 16  # bytes per frame name
FRAME_HEADER = 40  # bytes: scale[3], translate[3], name[16]
MAX_FILE_BYTES = 64 * 1024 * 1024  # bytes; far above the largest legal MD2
MAX_COORD = 1e6  # file units; a frame's scale and translate beyond this are corrupt

HEADER_FIELDS = (
    "ident", "version", "skinwidth", "skinheight", "framesize", "num_skins", "num_xyz",
    "num_st", "num_tris", "num_glcmds", "num_frames", "ofs_skins", "ofs_st", "ofs_tris",
    "ofs_frames", "ofs_glcmds", "ofs_end",
)


@dataclass
class Frame:
    """One keyframe: quantised vertices; position = verts * scale + translate."""

    name: str
    scale: np.ndarray  # (3,) float32
    translate: np.ndarray  # (3,) float32
    verts: np.ndarray  # (num_xyz, 3) uint8
    normal_index: np.ndarray  # (num_xyz,) uint8, into Quake's 162-entry table

    def positions(self) -> np.ndarray:
        """(num_xyz, 3) float32 vertex positions in file units."""
        return self.verts.astype(np.float32) * self.scale + self.translate


@dataclass
class GlCmd:
    """One glcmd: a triangle strip or fan of (s, t, vertex index) corners."""

    fan: bool
    s: np.ndarray  # (n,) float32, 0..1 across the skin
    t: np.ndarray  # (n,) float32, 0..1 down the skin
    index: np.ndarray  # (n,) int32 vertex indices


@dataclass
class Md2:
    """The whole content of an MD2 file, in the file's conventions."""

    skin_width: int
    skin_height: int
    skins: list[str]
    st: np.ndarray  # (num_st, 2) int16, skin pixels
    tri_xyz: np.ndarray  # (num_tris, 3) int16 vertex indices, clockwise from outside
    tri_st: np.ndarray  # (num_tris, 3) int16 st indices
    frames: list[Frame]
    glcmds: list[GlCmd] = field(default_factory=list)
    header: dict | None = None  # the header fields as read (None for a model made in code)

    @property
    def num_xyz(self) -> int:
        return len(self.frames[0].verts) if self.frames else 0

    def num_glcmds(self) -> int:
        """int32 words the glcmd stream takes, with its closing 0 (0 when there is none)."""
        if not self.glcmds:
            return 0
        return sum(1 + 3 * len(c.index) for c in self.glcmds) + 1


# -- reading ----------------------------------------------------------------------------
def read_md2(path: str | os.PathLike) -> Md2:
    """Read and validate an MD2 file; raise UserError naming the file and the field."""
    path = Path(path)
    try:
        size = path.stat().st_size
        if path.is_dir():
            raise UserError(f"{path}: is a folder, not an MD2 file")
        if not path.is_file():  # a device or a pipe: /dev/zero would never end
            raise UserError(f"{path}: not a regular file (a device or a pipe?)")
        if size > MAX_FILE_BYTES:
            raise UserError(f"{path}: {size} bytes, an MD2 file may have {MAX_FILE_BYTES}")
        with open(path, "rb") as f:
            data = f.read(MAX_FILE_BYTES + 1)  # the file may grow while we read it
        if len(data) > MAX_FILE_BYTES:
            raise UserError(f"{path}: over {MAX_FILE_BYTES} bytes, too large for an MD2 file")
    except FileNotFoundError:
        raise UserError(f"{path}: MD2 file not found") from None
    except OSError as exc:
        raise UserError(f"{path}: cannot read MD2 file ({exc.strerror})") from None
    return parse_md2(data, str(path))


def parse_md2(data: bytes, name: str = "<md2>") -> Md2:
    """Parse MD2 bytes; ``name`` is the file name used in error messages."""

    def fail(where: str, msg: str):
        raise UserError(f"{name}: {where}: {msg}")

    size = len(data)
    if size < HEADER_SIZE:
        fail("header", f"truncated: the file has {size} bytes, the header needs {HEADER_SIZE}")
    if data[:4] != IDENT:
        fail("ident", f"expected {IDENT.decode()!r}, got {data[:4]!r} (not an MD2 file)")
    h = dict(zip(HEADER_FIELDS, struct.unpack_from("<4s16i", data, 0), strict=True))
    if h["version"] != VERSION:
        fail("version", f"expected {VERSION}, got {h['version']}")
    limits = {
        "skinwidth": (1, MAX_SKIN_SIZE), "skinheight": (1, MAX_SKIN_SIZE),
        "num_skins": (0, MAX_SKINS), "num_xyz": (1, MAX_VERTS), "num_st": (1, MAX_ST),
        "num_tris": (1, MAX_TRIANGLES), "num_glcmds": (0, MAX_GLCMDS),
        "num_frames": (1, MAX_FRAMES),
    }
    for key, (lo, hi) in limits.items():
        if not lo <= h[key] <= hi:
            fail(key, f"expected {lo} to {hi}, got {h[key]}")
    nxyz = h["num_xyz"]
    if h["framesize"] != FRAME_HEADER + 4 * nxyz:
        fail("framesize", f"expected {FRAME_HEADER + 4 * nxyz} for {nxyz} vertices, "
             f"got {h['framesize']}")
    sections = [  # in the order the sections usually lie in a file
        ("skins", "ofs_skins", h["num_skins"] * SKIN_NAME),
        ("st", "ofs_st", h["num_st"] * 4),
        ("tris", "ofs_tris", h["num_tris"] * 12),
        ("frames", "ofs_frames", h["num_frames"] * h["framesize"]),
        ("glcmds", "ofs_glcmds", h["num_glcmds"] * 4),
    ]
    for section, ofs_key, length in sections:
        ofs = h[ofs_key]
        if length and not HEADER_SIZE <= ofs <= size:
            fail(ofs_key, f"offset {ofs} lies outside the file ({HEADER_SIZE} to {size})")
        if length and ofs + length > size:
            fail(section, f"truncated: {length} bytes at offset {ofs} run past the end "
                 f"of the file ({size} bytes)")
    if not HEADER_SIZE <= h["ofs_end"] <= size:
        fail("ofs_end", f"expected {HEADER_SIZE} to the file size {size}, got {h['ofs_end']}")

    skins = []
    for i in range(h["num_skins"]):
        raw = data[h["ofs_skins"] + i * SKIN_NAME: h["ofs_skins"] + (i + 1) * SKIN_NAME]
        skins.append(raw.split(b"\0", 1)[0].decode("latin-1"))
    st = np.frombuffer(data, "<i2", h["num_st"] * 2, h["ofs_st"]).reshape(-1, 2).astype(np.int16)
    tris = np.frombuffer(data, "<i2", h["num_tris"] * 6, h["ofs_tris"]).reshape(-1, 6)
    tri_xyz, tri_st = tris[:, :3].astype(np.int16), tris[:, 3:].astype(np.int16)
    for arr, count, what in ((tri_xyz, nxyz, "vertex"), (tri_st, h["num_st"], "st")):
        bad = np.argwhere((arr < 0) | (arr >= count))
        if len(bad):
            t, c = bad[0]
            fail(f"tris[{t}]", f"{what} index {arr[t, c]} out of range 0 to {count - 1}")

    frames = []
    for i in range(h["num_frames"]):
        ofs = h["ofs_frames"] + i * h["framesize"]
        vals = struct.unpack_from("<6f", data, ofs)
        if not all(abs(v) <= MAX_COORD for v in vals):  # also false for NaN
            fail(f"frames[{i}]", f"scale or translate is not a number within +-{MAX_COORD:g}")
        fname = data[ofs + 24: ofs + 40].split(b"\0", 1)[0].decode("latin-1")
        packed = np.frombuffer(data, np.uint8, 4 * nxyz, ofs + FRAME_HEADER).reshape(-1, 4)
        frames.append(Frame(
            fname, np.array(vals[:3], np.float32), np.array(vals[3:], np.float32),
            packed[:, :3].copy(), packed[:, 3].copy(),
        ))
    glcmds = _parse_glcmds(data, h["ofs_glcmds"], h["num_glcmds"], nxyz, fail)
    return Md2(h["skinwidth"], h["skinheight"], skins, st, tri_xyz, tri_st, frames, glcmds, h)


def _parse_glcmds(data: bytes, ofs: int, count: int, nxyz: int, fail) -> list[GlCmd]:
    """The strip/fan stream; every count and index is checked against ``count`` words."""
    if count == 0:
        return []
    words = np.frombuffer(data, "<i4", count, ofs)
    floats = np.frombuffer(data, "<f4", count, ofs)
    cmds, pos = [], 0
    while True:
        if pos >= count:
            fail("glcmds", f"the stream of {count} words has no closing 0")
        n = int(words[pos])
        if n == 0:
            break
        fan, n = n < 0, abs(n)
        if n < 3:
            fail(f"glcmds[{pos}]", f"a strip or fan needs 3 or more vertices, got {n}")
        if pos + 1 + 3 * n > count:
            fail(f"glcmds[{pos}]", f"a command of {n} vertices does not fit in {count} words")
        body = slice(pos + 1, pos + 1 + 3 * n)
        index = words[body][2::3].astype(np.int32)
        bad = np.flatnonzero((index < 0) | (index >= nxyz))
        if len(bad):
            fail(f"glcmds[{pos}]", f"vertex index {index[bad[0]]} out of range 0 to {nxyz - 1}")
        cmds.append(GlCmd(fan, floats[body][0::3].copy(), floats[body][1::3].copy(), index))
        pos += 1 + 3 * n
    return cmds


# -- writing ----------------------------------------------------------------------------
def check_md2_file(path: Path) -> assetcheck.Checked:
    """What is wrong with an MD2 file (our reader's message without the path), and the
    bytes its model holds once built (``game.md2.model``: every frame's vertices, and
    its unrolled corners and their normals)."""
    try:
        md2 = read_md2(path)
    except UserError as exc:
        return assetcheck.Checked(str(exc).removeprefix(f"{path}: "))
    frames, corners = len(md2.frames), 3 * len(md2.tri_xyz)
    held = frames * (md2.num_xyz * 12 + corners * 24) + corners * 8
    return assetcheck.Checked(None, held)


assetcheck.DECODERS["model"] = check_md2_file  # validate decodes models with this reader


def write_md2(md2: Md2, path: str | os.PathLike) -> None:
    """Write atomically (temporary file, fsync, rename)."""
    from game.core.files import atomic_write_bytes

    atomic_write_bytes(path, md2_bytes(md2))


def md2_bytes(md2: Md2) -> bytes:
    """Serialise in the usual section order: header, skins, st, tris, frames, glcmds."""
    nxyz, nframes = md2.num_xyz, len(md2.frames)
    if not 1 <= nxyz <= MAX_VERTS or not 1 <= nframes <= MAX_FRAMES:
        raise ValueError(f"{nxyz} vertices, {nframes} frames: outside the MD2 limits")
    if not 1 <= len(md2.tri_xyz) <= MAX_TRIANGLES or len(md2.skins) > MAX_SKINS:
        raise ValueError("triangle or skin count outside the MD2 limits")
    framesize = FRAME_HEADER + 4 * nxyz
    skins = b"".join(_fixed(s, SKIN_NAME) for s in md2.skins)
    st = np.asarray(md2.st, "<i2").tobytes()
    tris = np.concatenate([md2.tri_xyz, md2.tri_st], axis=1).astype("<i2").tobytes()
    frames = bytearray()
    for f in md2.frames:
        if len(f.verts) != nxyz:
            raise ValueError(f"frame {f.name!r} has {len(f.verts)} vertices, expected {nxyz}")
        frames += struct.pack("<6f", *f.scale, *f.translate) + _fixed(f.name, FRAME_NAME)
        packed = np.concatenate([f.verts, f.normal_index[:, None]], axis=1).astype(np.uint8)
        frames += packed.tobytes()
    glcmds = bytearray()
    for c in md2.glcmds:
        glcmds += struct.pack("<i", -len(c.index) if c.fan else len(c.index))
        body = np.zeros(len(c.index), dtype=[("s", "<f4"), ("t", "<f4"), ("i", "<i4")])
        body["s"], body["t"], body["i"] = c.s, c.t, c.index
        glcmds += body.tobytes()
    if md2.glcmds:
        glcmds += struct.pack("<i", 0)
    ofs_skins = HEADER_SIZE
    ofs_st = ofs_skins + len(skins)
    ofs_tris = ofs_st + len(st)
    ofs_frames = ofs_tris + len(tris)
    ofs_glcmds = ofs_frames + len(frames)
    ofs_end = ofs_glcmds + len(glcmds)
    header = struct.pack(
        "<4s16i", IDENT, VERSION, md2.skin_width, md2.skin_height, framesize, len(md2.skins),
        nxyz, len(md2.st), len(md2.tri_xyz), len(glcmds) // 4, nframes, ofs_skins, ofs_st,
        ofs_tris, ofs_frames, ofs_glcmds, ofs_end,
    )
    return header + skins + st + tris + bytes(frames) + bytes(glcmds)


def _fixed(text: str, size: int) -> bytes:
    raw = text.encode("latin-1")[: size - 1]
    return raw + b"\0" * (size - len(raw))
