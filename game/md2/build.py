"""Making MD2 data from float geometry: quantised frames and strip/fan glcmds.

The inputs are in the file's conventions (Quake units, triangles clockwise seen from
outside); ``game.md2.model`` documents how the engine reads them back. Each frame
vertex stores the index of the nearest of Quake's 162 normals
(:mod:`game.md2.normals`) to its area-weighted vertex normal in that frame, so
other MD2 tools, which shade by the table, light the model as the engine does.
"""

from __future__ import annotations

from collections import defaultdict

import numpy as np

from game.md2.format import FRAME_NAME, Frame, GlCmd, Md2
from game.md2.model import CCW, vertex_normals
from game.md2.normals import nearest_index


def quantise_frame(name: str, positions: np.ndarray, normals: np.ndarray | None = None
                   ) -> Frame:
    """One frame from (N, 3) float positions: per-frame scale and translate over 0..255.

    ``normals`` (N, 3) are stored as indices into Quake's table (none: all straight up).
    """
    pos = np.asarray(positions, np.float64)
    lo, hi = pos.min(axis=0), pos.max(axis=0)
    scale = np.where(hi > lo, (hi - lo) / 255.0, 1.0)
    verts = np.clip(np.rint((pos - lo) / scale), 0, 255).astype(np.uint8)
    if len(name.encode("latin-1")) >= FRAME_NAME:
        raise ValueError(f"frame name {name!r} is longer than {FRAME_NAME - 1} bytes")
    if normals is None:
        normals = np.tile((0.0, 0.0, 1.0), (len(pos), 1))
    return Frame(name, scale.astype(np.float32), lo.astype(np.float32), verts,
                 nearest_index(normals))


def build_md2(
    frames: list[tuple[str, np.ndarray]],
    tri_xyz: np.ndarray,
    st: np.ndarray,
    tri_st: np.ndarray,
    skin_size: tuple[int, int],
    skins: list[str] = (),
) -> Md2:
    """A complete model: quantised frames plus glcmds made from the triangles."""
    tri_xyz = np.asarray(tri_xyz, np.int16)
    tri_st = np.asarray(tri_st, np.int16)
    st = np.asarray(st, np.int16)
    positions = np.stack([np.asarray(p, np.float64) for _, p in frames])
    # the file's triangles are clockwise from outside; vertex_normals wants them CCW
    normals = vertex_normals(positions, tri_xyz[:, CCW].astype(np.intp))
    md2 = Md2(
        int(skin_size[0]), int(skin_size[1]), list(skins), st, tri_xyz, tri_st,
        [quantise_frame(n, p, nn) for (n, p), nn in zip(frames, normals, strict=True)],
    )
    md2.glcmds = make_glcmds(md2)
    return md2


def make_glcmds(md2: Md2) -> list[GlCmd]:
    """Greedy triangle strips over shared (vertex, st) corners; lone triangles as fans.

    GL draws strip triangle k with corners (k, k+1, k+2) for even k and (k+1, k, k+2)
    for odd k, and a fan's triangle k as (0, k+1, k+2); the corner order keeps the
    file's clockwise winding in both, as Quake 2's own glcmds do.
    """
    corners = [
        tuple((int(x), int(s)) for x, s in zip(tx, ts, strict=True))
        for tx, ts in zip(md2.tri_xyz, md2.tri_st, strict=True)
    ]
    by_edge: dict[tuple, list[int]] = defaultdict(list)
    for i, c in enumerate(corners):
        for k in range(3):
            by_edge[(c[k], c[(k + 1) % 3])].append(i)
    used = [False] * len(corners)
    cmds = []
    for start in range(len(corners)):
        if used[start]:
            continue
        used[start] = True
        tri = corners[start]
        strip = list(tri)
        for r in range(3):  # start from the rotation whose last edge has a free neighbour
            rot = tri[r:] + tri[:r]
            if any(not used[j] for j in by_edge.get((rot[2], rot[1]), ())):
                strip = list(rot)
                break
        while True:  # the next triangle shares the last edge, in the order GL expects
            a, b = strip[-2], strip[-1]
            # An even-position triangle (a, b, c) is followed by one wound (c', b, a)...
            edge = (b, a) if (len(strip) - 3) % 2 == 0 else (a, b)
            nxt = None
            for j in by_edge.get(edge, ()):
                if not used[j]:
                    nxt = j
                    break
            if nxt is None:
                break
            c = corners[nxt]
            k = c.index(edge[0])
            third = c[(k + 2) % 3]
            used[nxt] = True
            strip.append(third)
        cmds.append(_cmd(md2, strip, fan=len(strip) == 3))
    return cmds


def _cmd(md2: Md2, corners: list[tuple[int, int]], fan: bool) -> GlCmd:
    st = md2.st[[s for _, s in corners]].astype(np.float32)
    return GlCmd(
        fan,
        (st[:, 0] / md2.skin_width).astype(np.float32),
        (st[:, 1] / md2.skin_height).astype(np.float32),
        np.array([x for x, _ in corners], np.int32),
    )


def glcmd_triangles(cmd: GlCmd) -> list[tuple[int, int, int]]:
    """The triangles (as corner positions in ``cmd``) that GL draws for one command."""
    n = len(cmd.index)
    if cmd.fan:
        return [(0, k + 1, k + 2) for k in range(n - 2)]
    return [(k, k + 1, k + 2) if k % 2 == 0 else (k + 1, k, k + 2) for k in range(n - 2)]
