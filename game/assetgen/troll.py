"""The troll: a low-poly hierarchical figure animated in code, written as an MD2 model.

The figure is boxes on a skeleton (pelvis -> torso -> head, arms with a club in the
right hand, legs), walked with a numpy matrix stack exactly like glPushMatrix /
glPopMatrix. Each clip is a function of its phase that sets the joint angles; every
frame places the same boxes, so all frames share one topology, as MD2 requires.

Output: ``assets/models/troll.md2`` (clips stand, run, attack, pain, death at
Quake's 32 file units per metre, the origin at the hips, facing +X, triangles
clockwise from outside as Quake writes them) and ``assets/textures/troll_skin.png``.
Deterministic: the skin's noise comes from a fixed seed.
"""

from __future__ import annotations

import math
import struct
import zlib
from pathlib import Path

import numpy as np

from game.md2 import build_md2, write_md2

UNITS_PER_METRE = 32.0  # file units per metre, about Quake's player scale
LEG_LENGTH = 0.9  # m, hip joint to the sole: the troll stands at ground + this
SKIN = 256  # pixels per side of the skin image
SKIN_NAME = "troll_skin"
SEED = 1905  # skin noise seed

# name: (box min, box max in the part's joint space (m), top taper, skin colour rgb)
PARTS = {
    "pelvis": ((-0.25, -0.35, -0.18), (0.25, 0.35, 0.15), 1.0, (96, 70, 40)),
    "torso": ((-0.28, -0.42, 0.0), (0.3, 0.42, 0.85), 1.25, (92, 120, 80)),
    "head": ((-0.2, -0.2, 0.0), (0.24, 0.2, 0.42), 0.9, (100, 128, 86)),
    "nose": ((0.22, -0.07, 0.1), (0.38, 0.07, 0.24), 0.6, (110, 135, 90)),
    "arm_l": ((-0.11, -0.11, -0.5), (0.11, 0.11, 0.0), 1.2, (90, 118, 78)),
    "arm_r": ((-0.11, -0.11, -0.5), (0.11, 0.11, 0.0), 1.2, (90, 118, 78)),
    "fore_l": ((-0.13, -0.13, -0.5), (0.13, 0.13, 0.0), 1.0, (86, 112, 74)),
    "fore_r": ((-0.13, -0.13, -0.5), (0.13, 0.13, 0.0), 1.0, (86, 112, 74)),
    "hand_l": ((-0.15, -0.13, -0.72), (0.15, 0.13, -0.5), 1.0, (70, 92, 60)),
    "hand_r": ((-0.15, -0.13, -0.72), (0.15, 0.13, -0.5), 1.0, (70, 92, 60)),
    "club": ((0.0, -0.07, -0.07), (1.0, 0.07, 0.07), 1.0, (120, 84, 48)),
    "thigh_l": ((-0.14, -0.14, -0.45), (0.14, 0.14, 0.0), 1.15, (96, 70, 40)),
    "thigh_r": ((-0.14, -0.14, -0.45), (0.14, 0.14, 0.0), 1.15, (96, 70, 40)),
    "shin_l": ((-0.12, -0.12, -0.37), (0.12, 0.12, 0.0), 1.0, (86, 112, 74)),
    "shin_r": ((-0.12, -0.12, -0.37), (0.12, 0.12, 0.0), 1.0, (86, 112, 74)),
    "foot_l": ((-0.1, -0.13, -0.45), (0.3, 0.13, -0.37), 1.0, (70, 92, 60)),
    "foot_r": ((-0.1, -0.13, -0.45), (0.3, 0.13, -0.37), 1.0, (70, 92, 60)),
}
# (clip name, frames): played at 10 frames per second
CLIPS = (("stand", 8), ("run", 6), ("attack", 8), ("pain", 4), ("death", 8))
ATTACK_HIT_FRAME = 5  # offset in the attack clip where the club lands
# The club is widened toward its end: a taper along x, not z; applied in _box.
CLUB_HEAD = 1.9


# -- the matrix stack -------------------------------------------------------------------
class MatrixStack:
    """glPushMatrix / glPopMatrix in numpy: 4x4 matrices, post-multiplied like GL."""

    def __init__(self):
        self.stack = [np.eye(4)]

    def push(self):
        self.stack.append(self.stack[-1].copy())

    def pop(self):
        self.stack.pop()

    @property
    def top(self) -> np.ndarray:
        return self.stack[-1]

    def translate(self, x, y, z):
        m = np.eye(4)
        m[:3, 3] = (x, y, z)
        self.stack[-1] = self.stack[-1] @ m

    def rotate(self, angle, axis):
        """Right-handed rotation by ``angle`` radians about x, y or z."""
        c, s = math.cos(angle), math.sin(angle)
        i, j = {"x": (1, 2), "y": (2, 0), "z": (0, 1)}[axis]
        m = np.eye(4)
        m[i, i], m[i, j], m[j, i], m[j, j] = c, -s, s, c
        self.stack[-1] = self.stack[-1] @ m


# -- poses ------------------------------------------------------------------------------
def pose(clip: str, k: int, n: int) -> dict[str, float]:
    """Joint angles (radians; pitch is about +Y, so + leans an upright part forward and
    swings a hanging limb back) and root offsets for frame k of n of a clip."""
    u = k / n  # phase in [0, 1)
    w = 2.0 * math.pi * u
    p = dict.fromkeys(
        ("lift", "root_pitch", "torso", "head", "sh_l", "sh_r", "el_l", "el_r",
         "hip_l", "hip_r", "knee_l", "knee_r", "club", "spread"), 0.0)
    p.update(torso=0.35, head=-0.3, el_l=-0.3, el_r=-0.9, club=0.9, spread=0.12)
    if clip == "stand":
        p["lift"] = -0.02 + 0.02 * math.cos(w)
        p["torso"] += 0.04 * math.sin(w)
        p["sh_l"] = 0.08 * math.sin(w)
        p["sh_r"] = -0.08 * math.sin(w)
        p["knee_l"] = p["knee_r"] = 0.1
    elif clip == "run":
        swing = 0.7 * math.sin(w)
        p.update(torso=0.55, lift=0.04 * abs(math.cos(w)))
        p["hip_l"], p["hip_r"] = -swing, swing
        p["knee_l"] = 0.2 + 0.8 * max(0.0, math.sin(w + 0.9))
        p["knee_r"] = 0.2 + 0.8 * max(0.0, -math.sin(w + 0.9))
        p["sh_l"], p["sh_r"] = swing * 0.8, -swing * 0.6
    elif clip == "attack":
        # wind up over the head (frames 0-3), slam down forward (4-5), recover (6-7)
        keys = [0.0, -1.6, -2.8, -3.3, -2.0, -0.9, -0.6, -0.3]
        p["sh_r"] = keys[k]
        p["el_r"] = -0.2
        p["torso"] = 0.2 + (0.5 if k in (4, 5, 6) else 0.0)
        p["club"] = 0.3 if k < 4 else (1.4 if k < 6 else 0.9)  # level with the ground at the hit
        p["sh_l"] = 0.3
        p["knee_l"] = p["knee_r"] = 0.2 if k < 4 else 0.45
        p["lift"] = -0.06 if k >= 4 else 0.0
        p["hip_l"] = -0.35 if k >= 4 else 0.0
    elif clip == "pain":
        a = math.sin(math.pi * (k + 1) / (n + 1))
        p["torso"] -= 0.6 * a
        p["head"] -= 0.5 * a
        p["sh_l"] = p["sh_r"] = -0.6 * a
        p["knee_l"] = p["knee_r"] = 0.3 * a
    elif clip == "death":
        f = min(1.0, (k + 1) / (n - 2))  # falls over 6 frames, lies still for 2
        ease = f * f * (3 - 2 * f)
        p["root_pitch"] = -1.45 * ease  # backward, onto its back
        p["lift"] = -(LEG_LENGTH - 0.22) * ease
        p["sh_l"] = p["sh_r"] = -1.8 * ease
        p["hip_l"], p["hip_r"] = -0.6 * ease, -0.3 * ease
        p["knee_l"] = p["knee_r"] = 0.3 + 0.4 * ease
        p["head"] = -0.3 + 0.2 * ease
    else:
        raise ValueError(clip)
    return p


def part_matrices(p: dict[str, float]) -> dict[str, np.ndarray]:
    """Walk the skeleton with push/pop; the matrix of every part's joint space."""
    s = MatrixStack()
    out = {}
    s.translate(0.0, 0.0, p["lift"])
    s.rotate(p["root_pitch"], "y")
    out["pelvis"] = s.top.copy()
    s.push()  # upper body
    s.translate(0.0, 0.0, 0.1)
    s.rotate(p["torso"], "y")
    out["torso"] = s.top.copy()
    s.push()
    s.translate(0.08, 0.0, 0.85)
    s.rotate(p["head"], "y")
    out["head"] = out["nose"] = s.top.copy()
    s.pop()
    for side, y in (("l", 0.55), ("r", -0.55)):
        s.push()
        s.translate(0.0, y, 0.78)
        s.rotate(p["spread"] * (1 if side == "l" else -1), "x")
        s.rotate(p[f"sh_{side}"] - p["torso"], "y")  # arms hang from the hunched torso
        out[f"arm_{side}"] = s.top.copy()
        s.translate(0.0, 0.0, -0.5)
        s.rotate(p[f"el_{side}"], "y")
        out[f"fore_{side}"] = out[f"hand_{side}"] = s.top.copy()
        if side == "r":
            s.translate(0.0, 0.0, -0.62)
            s.rotate(p["club"], "y")
            out["club"] = s.top.copy()
        s.pop()
    s.pop()
    for side, y in (("l", 0.22), ("r", -0.22)):
        s.push()
        s.translate(0.0, y, 0.0)
        s.rotate(p[f"hip_{side}"], "y")
        out[f"thigh_{side}"] = s.top.copy()
        s.translate(0.0, 0.0, -0.45)
        s.rotate(p[f"knee_{side}"], "y")
        out[f"shin_{side}"] = out[f"foot_{side}"] = s.top.copy()
        s.pop()
    return out


# -- geometry ---------------------------------------------------------------------------
# Box corners: index = 4*zbit + 2*ybit + xbit. Faces listed counter-clockwise from outside.
FACES = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]


def _box(name: str) -> np.ndarray:
    (x0, y0, z0), (x1, y1, z1), taper, _ = PARTS[name]
    pts = []
    for zb in (0, 1):
        for yb in (0, 1):
            for xb in (0, 1):
                x, y, z = (x1 if xb else x0), (y1 if yb else y0), (z1 if zb else z0)
                if name == "club":  # wider toward the far end
                    f = 1.0 + (CLUB_HEAD - 1.0) * xb
                    y, z = y * f, z * f
                else:  # the top face (z1) is scaled by ``taper`` about the axis
                    f = taper if zb else 1.0
                    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
                    x, y = cx + (x - cx) * f, cy + (y - cy) * f
                pts.append((x, y, z))
    return np.array(pts, np.float64)


BOXES = {name: _box(name) for name in PARTS}


def frame_positions(p: dict[str, float]) -> np.ndarray:
    """(N, 3) vertex positions in metres for one pose, parts in PARTS order."""
    mats = part_matrices(p)
    out = []
    for name in PARTS:
        m = mats[name]
        out.append(BOXES[name] @ m[:3, :3].T + m[:3, 3])
    return np.concatenate(out)


def topology():
    """(tri_xyz, st, tri_st) with clockwise triangles, and the skin regions per part.

    Each part owns a 48x32-pixel region of the skin, split into six 16x16 tiles, one per
    box face.
    """
    tri_xyz, tri_st, st, regions = [], [], [], {}
    for n, name in enumerate(PARTS):
        rx, ry = (n % 5) * 50 + 2, (n // 5) * 36 + 2
        regions[name] = (rx, ry)
        base = 8 * n
        for f, quad in enumerate(FACES):
            tx, ty = rx + (f % 3) * 16, ry + (f // 3) * 16
            s0 = len(st)
            st += [(tx, ty + 15), (tx + 15, ty + 15), (tx + 15, ty), (tx, ty)]
            for a, b, c in ((0, 1, 2), (0, 2, 3)):
                # reversed to clockwise, as Quake files wind them
                tri_xyz.append((base + quad[a], base + quad[c], base + quad[b]))
                tri_st.append((s0 + a, s0 + c, s0 + b))
    return np.array(tri_xyz), np.array(st), np.array(tri_st), regions


def skin_image(regions) -> np.ndarray:
    """(SKIN, SKIN, 3) uint8: mottled troll skin, leather, wood; a face on the head."""
    rng = np.random.default_rng(SEED)
    img = np.full((SKIN, SKIN, 3), 40, np.uint8)
    for name, (rx, ry) in regions.items():
        colour = np.array(PARTS[name][3], np.float64)
        noise = rng.normal(0.0, 1.0, (32, 48, 1)) * 10.0
        img[ry: ry + 32, rx: rx + 48] = np.clip(colour + noise, 0, 255).astype(np.uint8)
    hx, hy = regions["head"]
    fx, fy = hx + (5 % 3) * 16, hy + (5 // 3) * 16  # tile of face 5 (+X), the front
    img[fy + 4: fy + 7, fx + 3: fx + 6] = (230, 200, 40)  # eyes
    img[fy + 4: fy + 7, fx + 10: fx + 13] = (230, 200, 40)
    img[fy + 11: fy + 13, fx + 3: fx + 13] = (40, 20, 20)  # mouth
    img[fy + 9: fy + 11, fx + 4] = img[fy + 9: fy + 11, fx + 11] = (235, 230, 210)  # tusks
    return img


def png_bytes(rgb: np.ndarray) -> bytes:
    """A minimal 8-bit RGB PNG (filter 0 on every row)."""
    h, w, _ = rgb.shape

    def chunk(tag: bytes, body: bytes) -> bytes:
        return struct.pack(">I", len(body)) + tag + body + struct.pack(
            ">I", zlib.crc32(tag + body) & 0xFFFFFFFF)

    raw = b"".join(b"\0" + rgb[y].tobytes() for y in range(h))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def build():
    """The troll as an ``Md2`` plus its skin image."""
    tri_xyz, st, tri_st, regions = topology()
    frames = []
    for clip, n in CLIPS:
        for k in range(n):
            frames.append((f"{clip}{k + 1:02d}", frame_positions(pose(clip, k, n))
                           * UNITS_PER_METRE))
    md2 = build_md2(frames, tri_xyz, st, tri_st, (SKIN, SKIN),
                    [f"textures/{SKIN_NAME}.png"])
    return md2, skin_image(regions)


def generate(assets_dir: Path) -> list[Path]:
    """Write troll.md2 and its skin under ``assets_dir``; return the paths."""
    from game.core.files import atomic_write_bytes

    assets_dir = Path(assets_dir)
    md2, skin = build()
    model = assets_dir / "models" / "troll.md2"
    texture = assets_dir / "textures" / f"{SKIN_NAME}.png"
    model.parent.mkdir(parents=True, exist_ok=True)
    texture.parent.mkdir(parents=True, exist_ok=True)
    write_md2(md2, model)
    atomic_write_bytes(texture, png_bytes(skin))
    return [model, texture]
