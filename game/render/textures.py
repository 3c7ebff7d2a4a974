"""Textures: loaded once from PNG files or numpy arrays, mip-mapped, cached by name.

A texture name resolves through the one asset resolver (:mod:`game.core.assets`):
the level's folder, the game's assets, then ``assets/`` (``textures/<name>.png``).
Images are uploaded bottom row first (``tobytes(img, "RGBA", True)``), so texture
coordinate t = 0 is the image's bottom and t = 1 its top, as GL expects.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from OpenGL import GL

from game.core.assets import Assets
from game.core.errors import UserError
from game.render import load_pygame

pygame = load_pygame()

MAX_TEXTURE_SIDE = 8192  # texels
MIP_BAND = 256  # rows of a mipmap level made at a time (bounds the sums' memory)
FILTERS = ("mipmap", "linear", "nearest")  # how a texture is sampled (see upload)


def upload(pixels: np.ndarray, wrap="repeat", filter="mipmap") -> int:
    """Upload an (h, w, 3|4) uint8 array, row 0 at the BOTTOM; returns the GL name.

    ``wrap`` is "repeat" or "clamp"; ``filter`` is "mipmap" (trilinear), "linear" or
    "nearest" (the blocky retro look).
    """
    pixels = np.ascontiguousarray(pixels, dtype=np.uint8)
    if pixels.ndim != 3 or pixels.shape[2] not in (3, 4):
        raise ValueError(f"texture array must be (h, w, 3|4) uint8, got {pixels.shape}")
    h, w, c = pixels.shape
    fmt = GL.GL_RGBA if c == 4 else GL.GL_RGB
    tex = int(GL.glGenTextures(1))
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)  # RGB rows of odd width are not 4-aligned
    mode = GL.GL_REPEAT if wrap == "repeat" else GL.GL_CLAMP_TO_EDGE
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, mode)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, mode)
    mag = GL.GL_NEAREST if filter == "nearest" else GL.GL_LINEAR
    minf = {"mipmap": GL.GL_LINEAR_MIPMAP_LINEAR, "linear": GL.GL_LINEAR}.get(filter, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, mag)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, minf)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, fmt, w, h, 0, fmt, GL.GL_UNSIGNED_BYTE, pixels)
    if filter == "mipmap":
        # made here, as gluBuild2DMipmaps did, not by glGenerateMipmap: Mesa's llvmpipe
        # renders those levels itself and then waits for every frame drawn so far the
        # first time each frame samples the texture (measured: 6 ms of a crowd scene)
        for level, image in enumerate(mipmaps(pixels)[1:], start=1):
            GL.glTexImage2D(GL.GL_TEXTURE_2D, level, fmt, image.shape[1], image.shape[0], 0,
                            fmt, GL.GL_UNSIGNED_BYTE, image)
    GL.glBindTexture(GL.GL_TEXTURE_2D, 0)
    return tex


def mipmaps(pixels: np.ndarray) -> list[np.ndarray]:
    """The mipmap chain of an (h, w, c) uint8 image down to 1x1, level 0 first.

    Each level halves each side (rounding down, never below 1) by averaging 2x2
    texels (a box filter, rounded to nearest); an odd last row or column is left
    out, as GL's own sizes rule (floor(size / 2)) leaves no room for it. Sums are
    made in uint16 a band of rows at a time, so an 8192-texel texture needs tens of
    megabytes beside its levels, not gigabytes.
    """
    levels = [pixels]
    prev = pixels
    while prev.shape[0] > 1 or prev.shape[1] > 1:
        h, w = prev.shape[:2]
        h2, w2 = max(1, h // 2), max(1, w // 2)
        out = np.empty((h2, w2, prev.shape[2]), np.uint8)
        for r0 in range(0, h2, MIP_BAND):
            r1 = min(h2, r0 + MIP_BAND)
            if h > 1:
                band = prev[2 * r0:2 * r1:2].astype(np.uint16)
                band += prev[2 * r0 + 1:2 * r1:2]
            else:
                band = prev[r0:r1].astype(np.uint16) * 2
            if w > 1:
                band = band[:, 0:2 * w2:2] + band[:, 1:2 * w2:2]
            else:
                band *= 2
            band += 2
            band >>= 2
            out[r0:r1] = band
        levels.append(out)
        prev = out
    return levels


def load_pixels(path: Path) -> np.ndarray:
    """Read a PNG into an (h, w, 4) uint8 array, bottom row first; UserError if bad."""
    from game.quiet import c_stderr_captured

    try:
        with c_stderr_captured():  # libpng and libjpeg print warnings of their own
            img = pygame.image.load(str(path))
    except FileNotFoundError:
        raise UserError(f"{path}: texture file not found") from None
    except (pygame.error, OSError, ValueError) as exc:
        raise UserError(f"{path}: not a readable image ({exc})") from None
    w, h = img.get_size()
    if not (1 <= w <= MAX_TEXTURE_SIDE and 1 <= h <= MAX_TEXTURE_SIDE):
        raise UserError(f"{path}: image is {w}x{h}, a texture side may be 1 to {MAX_TEXTURE_SIDE}")
    data = pygame.image.tobytes(img, "RGBA", True)
    return np.frombuffer(data, dtype=np.uint8).reshape(h, w, 4)


class TextureCache:
    """GL texture names by key; ``release()`` frees every one (a level unload)."""

    def __init__(self, assets: Assets | None = None):
        self.assets = assets if assets is not None else Assets()  # where names resolve
        self.names: dict = {}
        self.arrays: dict[str, np.ndarray] = {}  # procedural textures by name
        self.sizes: dict[str, tuple[int, int]] = {}  # (width, height) of loaded ones
        self._files: dict[str, bool] = {}  # name -> whether the folders hold its file

    def get(self, name: str, wrap="repeat", filter="mipmap") -> int:
        """The GL name of a texture file, loading it on first use."""
        key = (name, wrap, filter)
        tex = self.names.get(key)
        if tex is None:
            pixels = self.arrays.get(name)
            if pixels is None:
                pixels = load_pixels(self.assets.path(name, "textures"))
            tex = self.names[key] = upload(pixels, wrap, filter)
            self.sizes[name] = (pixels.shape[1], pixels.shape[0])
        return tex

    def size(self, name: str) -> tuple[int, int] | None:
        """(width, height) in texels of a texture loaded under any key, else None."""
        return self.sizes.get(name)

    def exists(self, name: str) -> bool:
        """True when the texture is loaded, procedural, or its file is there."""
        if name in self.arrays or self._files.get(name):
            return True
        if any(k[0] == name for k in self.names):
            return True
        found = self._files.get(name)
        if found is None:  # asked every frame (a skybox's faces): look on disk once
            found = self._files[name] = self.assets.find(name, "textures") is not None
        return found

    def add_array(self, name: str, pixels: np.ndarray) -> None:
        """Name a procedural texture: an (h, w, 3|4) uint8 array, row 0 at the BOTTOM."""
        self.forget(name)
        self.arrays[name] = np.ascontiguousarray(pixels, dtype=np.uint8)

    def forget(self, name: str) -> None:
        """Free the GL copies of one texture (it reloads on next use)."""
        for key in [k for k in self.names if k[0] == name]:
            GL.glDeleteTextures([self.names.pop(key)])
        self.sizes.pop(name, None)

    def release(self) -> None:
        if self.names:
            GL.glDeleteTextures(list(self.names.values()))
        self.names, self.arrays, self.sizes, self._files = {}, {}, {}, {}
