"""Manual check: does a real MD2 reader (assimp) see the normals our writer stores?

Not part of the test suite (assimp is no dependency of the project). With Debian's
``assimp-utils`` installed by hand::

    python tools/md2_assimp_check.py [MODEL.md2]

1. It writes a probe model whose 162 vertices each carry one normal index 0..161 and
   asks ``assimp export`` for an OBJ of it: the ``vn`` assimp reports for each vertex
   must be our table's entry for its index (assimp turns the model Y-up; the positions
   tell how, and the normals are compared turned the same way).
2. For a model (default: the generated troll), frame 0: assimp's normals must be the
   table entries we stored, and within the table's spacing of the geometric normals.

It prints what it found and exits 1 on a mismatch.
"""

from __future__ import annotations

import itertools
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from game.md2 import Md2Model, make_glcmds, read_md2, write_md2  # noqa: E402
from game.md2.format import Frame, Md2  # noqa: E402
from game.md2.model import CCW, vertex_normals  # noqa: E402
from game.md2.normals import NORMALS  # noqa: E402

SIX_DECIMALS = 2e-6  # the table's and the OBJ's rounding


def export_obj(md2_path: Path, out: Path):
    """assimp's reading of frame 0: (vertices, normals, [(v, vn) index pairs])."""
    subprocess.run(["assimp", "export", str(md2_path), str(out)], check=True,
                   capture_output=True)
    v, vn, corners = [], [], []
    for line in out.read_text().splitlines():
        parts = line.split()
        if parts and parts[0] == "v":
            v.append([float(x) for x in parts[1:4]])
        elif parts and parts[0] == "vn":
            vn.append([float(x) for x in parts[1:4]])
        elif parts and parts[0] == "f":
            for c in parts[1:]:
                bits = c.split("/")
                corners.append((int(bits[0]) - 1, int(bits[2]) - 1))
    return np.array(v), np.array(vn), corners


def axis_change(ours: np.ndarray, theirs: np.ndarray) -> np.ndarray:
    """The signed permutation M (of the 48) that best maps our positions onto theirs."""
    best = None
    for perm in itertools.permutations(range(3)):
        for signs in itertools.product((1.0, -1.0), repeat=3):
            mat = np.zeros((3, 3))
            for r, c in enumerate(perm):
                mat[r, c] = signs[r]
            d = np.linalg.norm(theirs[:, None] - (ours @ mat)[None], axis=2).min(axis=1).max()
            if best is None or d < best[0]:
                best = (d, mat)
    return best[1]


def probe(tmp: Path) -> float:
    """Largest difference between assimp's normal and our table's entry, over all 162."""
    n = len(NORMALS)
    grid = np.array([(i % 6, i // 6, (i * 7) % 5) for i in range(n)], float)  # all apart
    frame = Frame("probe", np.ones(3, np.float32), np.zeros(3, np.float32),
                  grid.astype(np.uint8), np.arange(n, dtype=np.uint8))
    tris = np.array([(i, i + 1, i + 2) for i in range(n - 2)], np.int16)
    md2 = Md2(8, 8, [], np.zeros((1, 2), np.int16), tris, np.zeros_like(tris), [frame])
    md2.glcmds = make_glcmds(md2)
    write_md2(md2, tmp / "probe.md2")
    v, vn, corners = export_obj(tmp / "probe.md2", tmp / "probe.obj")
    mat = axis_change(grid, v[[vi for vi, _ in corners]])
    worst, seen = 0.0, set()
    for vi, ni in corners:
        k = int(np.argmin(np.linalg.norm(grid @ mat - v[vi], axis=1)))
        seen.add(k)
        worst = max(worst, float(np.abs(NORMALS[k] @ mat - vn[ni]).max()))
    print(f"probe: assimp's axes from ours:\n{mat}")
    print(f"probe: {len(seen)} of {n} indices read back; largest difference from our "
          f"table: {worst:.2g}")
    return worst if len(seen) == n else 1.0


def model_check(path: Path, tmp: Path) -> tuple[float, float]:
    """(largest difference from the stored entries, worst angle to our geometry, deg)."""
    md2 = read_md2(path)
    v, vn, corners = export_obj(path, tmp / "model.obj")
    pos = md2.frames[0].positions().astype(float)
    geo = vertex_normals(pos[None], md2.tri_xyz[:, CCW].astype(np.intp))[0]
    stored = NORMALS[md2.frames[0].normal_index]
    mat = axis_change(pos, v[[vi for vi, _ in corners]])
    same, angle = 0.0, 0.0
    for vi, ni in corners:
        k = int(np.argmin(np.linalg.norm(pos @ mat - v[vi], axis=1)))
        same = max(same, float(np.abs(stored[k] @ mat - vn[ni]).max()))
        c = float(np.clip(np.dot(geo[k] @ mat, vn[ni]) / np.linalg.norm(vn[ni]), -1, 1))
        angle = max(angle, float(np.degrees(np.arccos(c))))
    Md2Model(md2)  # and our own reader still takes it
    print(f"{path.name}: assimp's normals vs the entries stored: largest difference "
          f"{same:.2g}; vs our geometric normals: worst {angle:.2f} deg")
    return same, angle


def main() -> int:
    model = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "assets/models/troll.md2"
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        bad = probe(tmp) > SIX_DECIMALS
        same, angle = model_check(model, tmp)
        bad |= same > SIX_DECIMALS or angle > 12.0  # neighbours are 13 to 16 deg apart
    print("MISMATCH" if bad else "ok: assimp reads the normals we store")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
