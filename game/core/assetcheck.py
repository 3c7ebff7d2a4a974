"""Is an asset file what the game will load? Header checks, and whole-file decodes.

Separate from the lookup rules (``game.core.assetref``: which file a reference
names): these functions take a file and say what is wrong with it, so any resolver
can call them.

* :func:`check_header` reads a few bytes: the file's size, an image's pixel count
  (PNG's IHDR, JPEG's SOF) before anything decodes it. Every level load runs it.
* :func:`check_file` decodes the whole file the way the game will: PNG and JPEG
  through ``pygame.image.load`` (the renderer's loader), OBJ through trimesh with the
  renderer's options plus finite coordinates and face indices in range, MD2 through
  our own validating reader (``game.md2`` registers it in :data:`DECODERS`: the core
  imports no other package). ``validate`` runs it; ``simulate`` never imports pygame.

Decoders written in C (libpng, libjpeg) print their own warnings on stderr;
:func:`quiet_stderr` keeps them off the terminal so an error stays one line.
"""

from __future__ import annotations

import contextlib
import logging
import os
import sys
from collections.abc import Callable
from pathlib import Path

MAX_ASSET_BYTES = 64 * 1024 * 1024  # bytes; one referenced asset file
MAX_MESH_BYTES = 16 * 1024 * 1024  # bytes; an OBJ (about 300,000 vertices)
MAX_IMAGE_SIDE = 8192  # pixels; a referenced image's width or height
MAX_IMAGE_PIXELS = 4096 * 4096  # pixels; a referenced image's width * height
IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg")
KINDS = {".png": "image", ".jpg": "image", ".jpeg": "image", ".obj": "mesh", ".md2": "model"}
KIND_OF_CATEGORY = {"textures": "image", "heightmaps": "image", "meshes": "mesh",
                    "models": "model"}  # game.core.assets' categories
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
_SOF = {0xC0, 0xC1, 0xC2, 0xC3, 0xC5, 0xC6, 0xC7, 0xC9, 0xCA, 0xCB, 0xCD, 0xCE, 0xCF}

_checked: dict[tuple, str | None] = {}  # (real path, size, mtime) -> problem, per process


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
    if kind != "image":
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
    """Why the game could not load the file (header, then a whole decode), or None.

    ``kind`` ("image", "mesh", "model") defaults to the one its extension names; a
    file of another kind is not decoded. Answers are remembered per file version.
    """
    path = Path(path)
    kind = kind or kind_of(path)
    st = path.stat()
    key = (os.path.realpath(path), kind, st.st_size, st.st_mtime_ns)
    if key not in _checked:
        problem = check_header(path, kind)
        if problem is None and kind in DECODERS:
            problem = DECODERS[kind](path)
        _checked[key] = problem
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


def _decode_image(path: Path) -> str | None:
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")  # no banner on stdout
    import pygame

    try:
        with quiet_stderr():
            img = pygame.image.load(str(path))
    except (pygame.error, OSError, ValueError, MemoryError) as exc:
        return f"not a readable image ({str(exc).strip() or type(exc).__name__})"
    w, h = img.get_size()
    if not (1 <= w <= MAX_IMAGE_SIDE and 1 <= h <= MAX_IMAGE_SIDE):
        return f"{w}x{h} pixels, at most {MAX_IMAGE_SIDE} a side"
    return None


def _decode_mesh(path: Path) -> str | None:
    import numpy as np
    import trimesh

    log = logging.getLogger("trimesh")
    disabled, log.disabled = log.disabled, True  # its warnings carry tracebacks
    try:
        with quiet_stderr(), open(path, "rb") as f:
            mesh = trimesh.load(f, file_type="obj", process=False, maintain_order=True,
                                skip_materials=True)
    except Exception as exc:  # trimesh raises many kinds on a broken file
        return f"not a readable OBJ mesh ({type(exc).__name__})"
    finally:
        log.disabled = disabled
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        return "OBJ file holds no triangle mesh"
    vertices, faces = np.asarray(mesh.vertices), np.asarray(mesh.faces)
    if not np.isfinite(vertices).all():
        return "OBJ vertex coordinates must be finite numbers (found nan or inf)"
    if faces.min() < 0 or faces.max() >= len(vertices):
        return "OBJ face refers to a vertex that does not exist"
    return None


DECODERS: dict[str, Callable[[Path], str | None]] = {
    "image": _decode_image,
    "mesh": _decode_mesh,
}  # kind -> whole-file check; "model" is game.md2.format.check_md2_file
