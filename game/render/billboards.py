"""Batched billboards and particles: queued during the frame, one array draw per texture.

Each quad faces the eye as the seed builds it: w = eye - p, r = w x up, u = r x w,
both scaled to the size (the half-width); corners p -r -u, p +r -u, p +r +u, p -r +u.
Drawn unlit with depth writes off: additively (GL_SRC_ALPHA, GL_ONE) by default, or
alpha-blended (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) when queued under
``blend("alpha")``; alpha groups are drawn first, each sorted back to front, then the
additive ones, whose order does not change the sum.

Near the eye a particle's quad grows without bound, and a software rasteriser pays for
every pixel of every layer: the camera inside an explosion drew 160 quads the size of
the screen (83 M blended pixels, 245 ms a frame). So what near particles cost is
capped by their size on screen (:func:`limit_near`): a particle is drawn at most
``NEAR_CAP`` of the viewport's height in half-width, its alpha raised by the area it
lost, so a cloud keeps its light; one that would cover the whole screen
(``NEAR_FULL``) becomes part of one full-screen tint of its colour instead, and those
between the two fade from the one to the other (what alpha 1 cannot carry joins the
tint too). When a group's quads, capped,
still cover more than ``FILL_BUDGET`` screens (the eye inside a cloud sees dozens of
middling ones), the group's cap is lowered to the one level at which they do not
(:func:`fill_cap`). Particles far from the eye are drawn exactly as before.
"""

from __future__ import annotations

import itertools

import numpy as np
from OpenGL import GL

from game.render.glstate import BLEND_FUNCS, load_matrix

UP = np.array([0.0, 0.0, 1.0], np.float32)  # world up for billboards (+Z)
ALT_UP = np.array([0.0, 1.0, 0.0], np.float32)  # used when looking straight up or down
CORNERS_UV = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], np.float32)
NEAR_CAP = 0.25  # of the viewport's height: the largest half-width a particle is drawn at
NEAR_FULL = 0.5  # of the viewport's height: a half-width this big covers the screen
FILL_BUDGET = 0.75  # screens of pixels the capped particles of one group cover at most
SPRITE_SIGMA = 0.35  # half-widths: a sprite's alpha falls off as exp(-r^2 / 2 sigma^2)
# from its middle (glow.png: 0.98 at the middle, 0.6 at 0.35, 0.09 at 0.75)
TINT_LEAST = 0.5 / 255  # a tint weaker than half a step of 8-bit colour is left out
NEAR_DEPTH = 1e-3  # units; a particle this close in front of the eye (or behind) is skipped


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product of (N, 3) arrays (np.cross is several times slower)."""
    out = np.empty_like(a)
    out[:, 0] = a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1]
    out[:, 1] = a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2]
    out[:, 2] = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return out


def _unit_times(v: np.ndarray, sizes: np.ndarray) -> np.ndarray:
    length = np.sqrt(np.einsum("ij,ij->i", v, v))
    v *= (sizes / np.maximum(length, 1e-12))[:, None]
    return v


def billboard_quads(eye, pos, sizes, colors, uv_cache: dict | None = None):
    """Vertices (4N, 3), texcoords (4N, 2) and colours (4N, 4) of camera-facing quads."""
    eye = np.asarray(eye, np.float32)
    pos = np.asarray(pos, np.float32)
    sizes = np.asarray(sizes, np.float32)
    n = len(pos)
    w = eye - pos
    r = np.empty_like(w)  # w x (0, 0, 1)
    r[:, 0], r[:, 1], r[:, 2] = w[:, 1], -w[:, 0], 0.0
    rl = np.sqrt(r[:, 0] ** 2 + r[:, 1] ** 2)
    bad = rl < 1e-6 * (np.sqrt(np.einsum("ij,ij->i", w, w)) + 1e-12)
    if bad.any():  # looking along the up axis: any perpendicular will do
        r[bad] = np.cross(w[bad], ALT_UP)
    r = _unit_times(r, sizes)
    u = _unit_times(_cross(r, w), sizes)
    verts = np.empty((n, 4, 3), np.float32)
    np.subtract(pos, r, out=verts[:, 0])
    verts[:, 0] -= u
    np.add(pos, r, out=verts[:, 1])
    verts[:, 1] -= u
    np.add(pos, r, out=verts[:, 2])
    verts[:, 2] += u
    np.subtract(pos, r, out=verts[:, 3])
    verts[:, 3] += u
    tex = uv_cache.get(n) if uv_cache is not None else None
    if tex is None:
        tex = np.tile(CORNERS_UV, (n, 1))
        if uv_cache is not None:
            uv_cache.clear()  # keep one: the count rarely changes between frames
            uv_cache[n] = tex
    cols = np.repeat(np.asarray(colors, np.float32), 4, axis=0)
    return verts.reshape(-1, 3), tex, cols


def _coverage(centre, half, extent: int):
    """Per sprite, the integral over [0, extent] pixels of its Gaussian alpha along one
    axis, cut at its quad's edges (centre -+ half)."""
    from math import erf

    erf_all = np.frompyfunc(erf, 1, 1)
    scale = np.maximum(half, 1e-9) * SPRITE_SIGMA * np.sqrt(2.0)  # pixels
    lo = np.maximum(0.0, centre - half)
    hi = np.minimum(float(extent), centre + half)
    area = (erf_all((hi - centre) / scale) - erf_all((lo - centre) / scale)).astype(float)
    return np.where(hi > lo, area * scale * np.sqrt(np.pi) / 2.0, 0.0)


def fill_cap(px: np.ndarray, cap: float, budget: float) -> float:
    """The largest half-width (pixels, at most ``cap``) at which quads of half-widths
    ``min(px, c)`` cover at most ``budget`` pixels: one level for the whole group, as
    water fills a basin, so many middling sprites are lowered with the few big ones
    (the eye inside a cloud sees dozens, none of them above the cap alone)."""
    if px.size == 0 or 4.0 * float(np.sum(np.minimum(px, cap) ** 2)) <= budget:
        return cap
    vals = np.sort(px.astype(np.float64))
    n = vals.size
    k = np.arange(1, n + 1)  # the k largest are held at the level c
    below = np.concatenate(([0.0], np.cumsum(vals * vals)))[n - k]  # the rest, whole
    level = np.sqrt(np.maximum(budget / 4.0 - below, 0.0) / k)
    lower = np.where(k < n, vals[np.maximum(n - k - 1, 0)], 0.0)
    fits = (level <= vals[n - k]) & (level >= lower)
    c = float(level[np.argmax(fits)]) if fits.any() else 1.0
    return max(1.0, min(cap, c))


def limit_near(pos, sizes, colors, eye, forward, right, up, focal: float, w: int, h: int,
               clip: float = 0.0):
    """Near particles capped by their size on screen (see the module's docstring).

    ``focal`` is pixels per unit at a depth of 1 (``proj[1][1] * h / 2``); ``forward``,
    ``right`` and ``up`` the view's unit axes; ``clip`` the near plane's distance (a
    sprite nearer than it is clipped away whole, as it faces the eye). Returns
    (positions, sizes, colours, tint): the tint is (r, g, b, a), the light the capped
    particles could not keep at their new size (their share, and what alpha 1 could not
    carry), each weighted by how much of its sprite (a glow falling off from its middle)
    the screen showed, spread over the whole screen; None when no particle comes near.
    """
    rel = pos - eye
    depth = rel @ forward
    near = depth > max(NEAR_DEPTH, clip)
    px = np.where(near, sizes * focal / np.maximum(depth, NEAR_DEPTH), 0.0)
    full = NEAR_FULL * h
    cap = fill_cap(px[near & (px < full)], NEAR_CAP * h, FILL_BUDGET * w * h)
    big = near & (px > cap)
    if near.all() and not big.any():
        return pos, sizes, colors, None
    colors = np.array(colors, np.float32)
    sizes = np.array(sizes, np.float32)
    share = np.clip((px - cap) / max(full - cap, 1e-6), 0.0, 1.0)  # of it that is tint
    share[~near] = 0.0
    alpha = colors[:, 3]
    # what a sprite adds to the screen: its alpha (a Gaussian from its middle, cut at its
    # quad's edges) integrated over the part of the screen it covers, in pixels
    scale = focal / np.maximum(depth, NEAR_DEPTH)
    x = np.where(big, rel @ right * scale + w / 2.0, 0.0)  # pixels from the left
    y = np.where(big, h / 2.0 - rel @ up * scale, 0.0)  # pixels from the top
    cover = np.where(big, _coverage(x, px, w) * _coverage(y, px, h), 0.0)
    # a capped sprite keeps its light on screen (alpha times the pixels it covers): as
    # much as alpha 1 can carry at its new size, the rest (its share and what alpha 1
    # could not carry) spread over the whole screen as the tint
    kept = np.where(big, _coverage(x, cap, w) * _coverage(y, cap, h), 1.0)
    light = alpha * np.where(big, cover, kept)
    drawn = np.minimum(1.0, (1.0 - share) * light / np.maximum(kept, 1e-9))
    lost = np.where(big, np.maximum(light - drawn * kept, 0.0), 0.0)
    tint = None
    if lost.any():
        weight = lost / float(w * h)
        tint = np.concatenate([(colors[:, :3] * weight[:, None]).sum(axis=0),
                               [float(weight.sum())]]).astype(np.float32)
        if float(tint[3]) < TINT_LEAST:  # less than a step of 8-bit colour: not drawn
            tint = None
    colors[:, 3] = np.where(big, drawn, alpha)
    sizes = np.where(big, sizes * cap / np.maximum(px, 1e-9), sizes).astype(np.float32)
    keep = near & (colors[:, 3] > 0.0)
    return pos[keep], sizes[keep], colors[keep], tint


def draw_tint(tint, blend: str) -> None:
    """One quad over the whole viewport in ``tint``'s colour (the matrices are set and
    put back; the blend mode is ``blend``'s)."""
    r, g, b, a = (float(v) for v in tint)
    if blend == "add":
        r, g, b, a = min(r, 1.0), min(g, 1.0), min(b, 1.0), 1.0  # the summed glow
    else:
        total = max(a, 1e-9)
        r, g, b, a = r / total, g / total, b / total, min(a, 0.85)  # a veil of smoke
    GL.glBlendFunc(*BLEND_FUNCS[blend])
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glDisable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glPushMatrix()
    GL.glLoadIdentity()
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glPushMatrix()
    GL.glLoadIdentity()
    GL.glColor4f(r, g, b, a)
    GL.glBegin(GL.GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        GL.glVertex2f(x, y)
    GL.glEnd()
    GL.glPopMatrix()
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glPopMatrix()
    GL.glMatrixMode(GL.GL_MODELVIEW)


class BillboardBatch:
    """The billboards and particles queued this frame, grouped by texture and blend mode."""

    def __init__(self):
        self.near_cap = True  # cap what near particles cost (False: draw them as they are)
        self._single: dict[tuple, tuple] = {}  # (texture, blend) -> (positions, sizes, colours)
        self._arrays: dict[tuple, list] = {}  # (texture, blend) -> [(pos, sizes, colors)]
        self._uv: dict[int, np.ndarray] = {}

    def add(self, texture: str, position, size: float, color, blend: str = "add") -> None:
        """Queue one billboard at a world position; ``color`` is an (r, g, b, a) tuple."""
        group = self._single.get((texture, blend))
        if group is None:
            group = self._single[(texture, blend)] = ([], [], [])
        group[0].append(position)
        group[1].append(size)
        group[2].append(color)

    def add_many(self, texture: str, positions, sizes, colors, blend: str = "add") -> None:
        """Queue N billboards from world-space arrays (N,3), (N,) or scalar, (N,4) or (4,)."""
        n = len(positions)
        sizes = np.asarray(sizes, np.float32)
        if sizes.shape != (n,):
            sizes = np.broadcast_to(sizes, (n,))
        colors = np.asarray(colors, np.float32)
        if colors.shape != (n, 4):
            colors = np.broadcast_to(colors, (n, 4))
        self._arrays.setdefault((texture, blend), []).append((positions, sizes, colors))

    def take(self) -> dict[tuple, tuple]:
        """Empty the queue; return (texture, blend) -> (positions, sizes, colors) arrays."""
        groups: dict[tuple, list] = {}
        chain = itertools.chain.from_iterable
        for key, (ps, ss, cs) in self._single.items():
            n = len(ps)
            groups.setdefault(key, []).append((
                np.fromiter(chain(ps), np.float32, 3 * n).reshape(n, 3),
                np.array(ss, np.float32),
                np.fromiter(chain(cs), np.float32, 4 * n).reshape(n, 4)))
        for key, items in self._arrays.items():
            groups.setdefault(key, []).extend(items)
        self._single, self._arrays = {}, {}
        out = {}
        for key, parts in groups.items():
            if len(parts) == 1:
                out[key] = parts[0]
            else:
                out[key] = tuple(np.concatenate([p[i] for p in parts]) for i in range(3))
        return out

    def flush(self, renderer) -> None:
        """Draw everything queued in world space: alpha groups sorted, then additive ones."""
        groups = self.take()
        if not groups:
            return
        eye = np.array(tuple(renderer.eye), np.float32)
        GL.glPushAttrib(GL.GL_ENABLE_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_COLOR_BUFFER_BIT)
        GL.glDisable(GL.GL_LIGHTING)
        GL.glDisable(GL.GL_CULL_FACE)
        GL.glDepthMask(GL.GL_FALSE)
        GL.glEnable(GL.GL_BLEND)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glPushMatrix()
        load_matrix(renderer.view)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glEnableClientState(GL.GL_COLOR_ARRAY)
        renderer.state.forget()
        renderer.state.lighting = False
        order = sorted(groups, key=lambda k: k[1] != "alpha")  # alpha first, then additive
        tints: dict[str, np.ndarray] = {}
        limits = self.view_limits(renderer) if self.near_cap else None
        for tex, blend in order:
            pos, sizes, colors = groups[(tex, blend)]
            if limits is not None:
                pos, sizes, colors, tint = limit_near(pos, sizes, colors, eye, *limits)
                if tint is not None:
                    tints[blend] = tints.get(blend, 0.0) + tint
                if not len(pos):
                    continue
            if blend == "alpha":  # back to front
                d = pos - eye
                far_first = np.argsort(-np.einsum("ij,ij->i", d, d), kind="stable")
                pos, sizes, colors = pos[far_first], sizes[far_first], colors[far_first]
            verts, tc, cols = billboard_quads(eye, pos, sizes, colors, self._uv)
            GL.glBlendFunc(*BLEND_FUNCS[blend])
            renderer.bind(tex, "clamp")
            GL.glVertexPointer(3, GL.GL_FLOAT, 0, verts)
            GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, tc)
            GL.glColorPointer(4, GL.GL_FLOAT, 0, cols)
            GL.glDrawArrays(GL.GL_QUADS, 0, len(verts))
        GL.glDisableClientState(GL.GL_COLOR_ARRAY)
        GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
        for blend in sorted(tints, key=lambda b: b != "alpha"):  # the eye inside a cloud
            draw_tint(tints[blend], blend)
        GL.glPopMatrix()
        GL.glPopAttrib()
        renderer.state.forget()

    @staticmethod
    def view_limits(renderer):
        """(forward, right, up, focal, w, h, near) of this frame's view, for
        :func:`limit_near`."""
        view, proj = getattr(renderer, "view", None), getattr(renderer, "proj", None)
        if view is None or proj is None:
            return None
        axes = [np.array([view[0][k], view[1][k], view[2][k]], np.float32) for k in range(3)]
        w, h = renderer.size
        clip = float(proj[3][2]) / (float(proj[2][2]) - 1.0)  # the near plane, units
        return (-axes[2], axes[0], axes[1], float(proj[1][1]) * h / 2.0, int(w), int(h),
                clip)
