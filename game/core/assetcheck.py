"""Is an asset file what the game will load? Header checks, whole-file decodes, and what
each file costs in memory once loaded.

Separate from the lookup rules (``game.core.assetref``: which file a reference
names): these functions take a file and say what is wrong with it, so any resolver
can call them. Every command that loads a level runs the same checks (``validate``,
``simulate``, ``render``, ``play``, ``edit``), so they refuse the same files with the
same line:

* :func:`check_header` reads a few bytes: the file's size, an image's pixel count
  (PNG's IHDR, JPEG's SOF) before anything decodes it;
* :func:`inspect_file` then decodes the whole file the way the game will: PNG and
  JPEG through ``pygame.image.load`` (the renderer's loader; it needs no display),
  OBJ through :mod:`game.core.objmesh` (the renderer's reader), WAV and Ogg Vorbis
  by their headers and chunks, MD2 and height maps through the readers their
  packages register in :data:`DECODERS` (the core imports no other package), and
  says how many bytes the loaded file holds (:class:`Checked`), for the level's
  memory budget.

Decoders written in C (libpng, libjpeg) print their own warnings on stderr;
:func:`quiet_stderr` keeps them off the terminal so an error stays one line.
"""

from __future__ import annotations

import contextlib
import os
import struct
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

MAX_ASSET_BYTES = 64 * 1024 * 1024  # bytes; one referenced asset file
MAX_MESH_BYTES = 16 * 1024 * 1024  # bytes; an OBJ (about 300,000 vertices)
MAX_IMAGE_SIDE = 8192  # pixels; a referenced image's width or height
MAX_IMAGE_PIXELS = 4096 * 4096  # pixels; a referenced image's width * height
MAX_SOUND_BYTES = 64 * 1024 * 1024  # bytes; a sound decoded at the mixer's format
MIXER_RATE = 44_100  # Hz; pygame.mixer's default, at which effects are held decoded
MIXER_FRAME_BYTES = 4  # bytes per sample frame there: 16-bit stereo
IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg")
KINDS = {".png": "image", ".jpg": "image", ".jpeg": "image", ".obj": "mesh", ".md2": "model",
         ".wav": "sound", ".ogg": "sound"}
KIND_OF_CATEGORY = {"textures": "image", "heightmaps": "heightmap", "meshes": "mesh",
                    "models": "model", "sounds": "sound"}  # game.core.assets' categories
IMAGE_KINDS = ("image", "heightmap")


@dataclass(frozen=True)
class Checked:
    """What checking one file found: its problem (None: fine) and the bytes it holds
    once loaded (a texture with its mipmaps, a mesh's arrays, a decoded sound)."""

    problem: str | None
    bytes: int = 0
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
_SOF = {0xC0, 0xC1, 0xC2, 0xC3, 0xC5, 0xC6, 0xC7, 0xC9, 0xCA, 0xCB, 0xCD, 0xCE, 0xCF}

_checked: dict[tuple, Checked] = {}  # (real path, kind, size, mtime) -> Checked, per process


def kind_of(path: Path) -> str | None:
    """"image", "mesh" or "model" by the file's extension; None for anything else."""
    return KINDS.get(Path(path).suffix.lower())


def check_header(path: Path, kind: str | None = None) -> str | None:
    """Why the file is too big or not the image it claims, from its first bytes; or None.

    ``kind`` defaults to the one the extension names. An image must be a PNG or a
    JPEG (by its content, whatever its name): other formats' sizes are not checked
    before a decoder allocates them.
    """
    path = Path(path)
    size = path.stat().st_size
    if size > MAX_ASSET_BYTES:
        return f"{size} bytes, at most {MAX_ASSET_BYTES}"
    kind = kind or kind_of(path)
    if kind == "mesh" and size > MAX_MESH_BYTES:
        return f"{size} bytes, a mesh may have at most {MAX_MESH_BYTES}"
    if kind not in IMAGE_KINDS:
        return None
    with open(path, "rb") as f:
        head = f.read(24)
        if head[:2] == b"\xff\xd8":
            f.seek(0)
            found = _jpeg_size(f)
            if found is None:
                return "not a JPEG file (no frame header)"
            w, h = found
        elif head[:8] == PNG_SIGNATURE and head[12:16] == b"IHDR":
            w, h = int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")
        else:
            jpg = path.suffix.lower() in (".jpg", ".jpeg")
            return "not a JPEG file" if jpg else "not a PNG file"
    if not (1 <= w <= MAX_IMAGE_SIDE and 1 <= h <= MAX_IMAGE_SIDE) or w * h > MAX_IMAGE_PIXELS:
        return f"{w}x{h} pixels, at most {MAX_IMAGE_SIDE} a side and {MAX_IMAGE_PIXELS} in all"
    return None


def _jpeg_size(f) -> tuple[int, int] | None:
    """(width, height) from a JPEG's start-of-frame segment, seeking from marker to
    marker (EXIF and other segments before it are skipped, not read)."""
    if f.read(2) != b"\xff\xd8":
        return None
    while True:
        head = f.read(2)
        if len(head) < 2 or head[0] != 0xFF:
            return None
        marker = head[1]
        if marker == 0xFF:  # fill byte
            f.seek(-1, os.SEEK_CUR)
            continue
        if marker == 0x01 or 0xD0 <= marker <= 0xD8:  # segments without a length
            continue
        if marker == 0xD9:  # end of image before any frame
            return None
        seg = f.read(7)
        if len(seg) < 2 or int.from_bytes(seg[:2], "big") < 2:
            return None
        if marker in _SOF:
            if len(seg) < 7:
                return None
            return int.from_bytes(seg[5:7], "big"), int.from_bytes(seg[3:5], "big")
        f.seek(int.from_bytes(seg[:2], "big") - 2 - (len(seg) - 2), os.SEEK_CUR)


def check_file(path: Path, kind: str | None = None) -> str | None:
    """Why the game could not load the file (header, then a whole decode), or None."""
    return inspect_file(path, kind).problem


def inspect_file(path: Path, kind: str | None = None) -> Checked:
    """The file's header checked, then the whole file decoded: its problem and bytes.

    ``kind`` ("image", "heightmap", "mesh", "model", "sound") defaults to the one its
    extension names; a file of no kind is only size-checked. Answers are remembered
    per file version (path, size and modification time).
    """
    path = Path(path)
    kind = kind or kind_of(path)
    st = path.stat()
    key = (os.path.realpath(path), kind, st.st_size, st.st_mtime_ns)
    if key not in _checked:
        problem = check_header(path, kind)
        found = Checked(problem)
        if problem is None and kind in DECODERS:
            found = DECODERS[kind](path)
            if not isinstance(found, Checked):  # a decoder that only says what is wrong
                found = Checked(found)
        _checked[key] = found
    return _checked[key]


@contextlib.contextmanager
def quiet_stderr():
    """Send file descriptor 2 to /dev/null meanwhile: libpng's own warning lines."""
    try:
        saved = os.dup(2)
    except OSError:  # no stderr at all: nothing to keep quiet
        yield
        return
    try:
        sys.stderr.flush()
        with open(os.devnull, "wb") as null:
            os.dup2(null.fileno(), 2)
        yield
    finally:
        sys.stderr.flush()
        os.dup2(saved, 2)
        os.close(saved)


def _decode_image(path: Path) -> Checked:
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")  # no banner on stdout
    import pygame

    try:
        with quiet_stderr():
            img = pygame.image.load(str(path))
    except (pygame.error, OSError, ValueError, MemoryError) as exc:
        return Checked(f"not a readable image ({str(exc).strip() or type(exc).__name__})")
    w, h = img.get_size()
    if not (1 <= w <= MAX_IMAGE_SIDE and 1 <= h <= MAX_IMAGE_SIDE):
        return Checked(f"{w}x{h} pixels, at most {MAX_IMAGE_SIDE} a side")
    return Checked(None, texture_bytes(w, h))


def texture_bytes(w: int, h: int) -> int:
    """Bytes of a w x h texture as GL holds it: RGBA, with a third more for mipmaps."""
    return w * h * 4 * 4 // 3


def _decode_mesh(path: Path) -> Checked:
    from game.core.objmesh import decoded_bytes, read_obj

    try:
        arrays = read_obj(path)
    except ValueError as exc:
        return Checked(str(exc))
    return Checked(None, 2 * decoded_bytes(arrays))  # the arrays, then the display list


def _decode_sound(path: Path) -> Checked:
    """A WAV's or an Ogg Vorbis file's format and length, from its chunks or pages; the
    bytes it takes decoded at the mixer's rate (pygame.mixer.Sound holds it so)."""
    with open(path, "rb") as f:
        head = f.read(12)
        if head[:4] == b"RIFF" and head[8:12] == b"WAVE":
            found = _wav_frames(f, path.stat().st_size)
        elif head[:4] == b"OggS":
            f.seek(0)
            found = _ogg_frames(f, path.stat().st_size)
        else:
            return Checked("not a WAV or Ogg Vorbis file")
    if isinstance(found, str):
        return Checked(found)
    frames, rate = found
    decoded = frames * MIXER_RATE // rate * MIXER_FRAME_BYTES
    if decoded > MAX_SOUND_BYTES:
        return Checked(f"{frames / rate:.0f} s of sound, {decoded} bytes decoded; a sound "
                       f"may take at most {MAX_SOUND_BYTES}")
    return Checked(None, decoded)


def _wav_frames(f, size: int) -> tuple[int, int] | str:
    """(sample frames, rate) of a RIFF WAVE file, or what is wrong with it."""
    fmt = None
    pos = 12
    while pos + 8 <= size:
        f.seek(pos)
        tag, length = struct.unpack("<4sI", f.read(8))
        if tag == b"fmt ":
            body = f.read(min(length, 40))
            if len(body) < 16:
                return "WAV fmt chunk: too short"
            fmt = struct.unpack_from("<HHIIHH", body)
        elif tag == b"data":
            if fmt is None:
                return "WAV data chunk before its fmt chunk"
            tagcode, channels, rate, _, align, bits = fmt
            if tagcode not in (1, 3, 0xFFFE) or not 1 <= channels <= 8 or align < 1:
                return (f"WAV format {tagcode} with {channels} channels: expected PCM or "
                        "float samples, 1 to 8 channels")
            if not 1000 <= rate <= 384_000 or bits not in (8, 16, 24, 32):
                return f"WAV of {rate} Hz, {bits} bits: expected 1000 to 384000 Hz, 8 to 32 bits"
            if pos + 8 + length > size:
                return f"WAV data chunk of {length} bytes is cut short (the file is truncated)"
            return length // align, rate
        pos += 8 + length + (length & 1)
    return "WAV file without a data chunk"


def _ogg_frames(f, size: int) -> tuple[int, int] | str:
    """(sample frames, rate) of an Ogg Vorbis file: the identification header of its
    first page, and the granule position (samples so far) of its last page."""
    first = f.read(27 + 255 + 30)
    if len(first) < 58:
        return "not an Ogg Vorbis file (no Vorbis identification header)"
    segments = first[26]
    ident = first[27 + segments:]
    if len(ident) < 16 or ident[:7] != b"\x01vorbis":
        return "not an Ogg Vorbis file (no Vorbis identification header)"
    channels, rate = ident[11], struct.unpack_from("<I", ident, 12)[0]
    if not 1 <= channels <= 8 or not 1000 <= rate <= 384_000:
        return f"Ogg Vorbis of {channels} channels at {rate} Hz: expected 1 to 8 and 1000 to 384000"
    f.seek(max(0, size - 65_536))
    tail = f.read()
    at = tail.rfind(b"OggS")
    if at < 0 or len(tail) < at + 14:
        return "Ogg file without a last page (the file is truncated)"
    granule = struct.unpack_from("<q", tail, at + 6)[0]
    if granule < 0:
        return "Ogg file whose last page has no sample position"
    return granule, rate


def _decode_heightmap(path: Path) -> Checked:
    from game.core.heightmap import check_heightmap_file

    return check_heightmap_file(path)


DECODERS: dict[str, Callable[[Path], Checked | str | None]] = {
    "image": _decode_image,
    "heightmap": _decode_heightmap,
    "mesh": _decode_mesh,
    "sound": _decode_sound,
}  # kind -> whole-file check; game.md2.format adds "model"
