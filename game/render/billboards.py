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

import ctypes
import functools
import itertools
import math

import numpy as np
from OpenGL import GL

from game.render import rawgl
from game.render.glstate import BLEND_FUNCS, load_matrix

_color_pointer, _texcoord_pointer = rawgl.glColorPointer, rawgl.glTexCoordPointer
_vertex_pointer, _draw_elements = rawgl.glVertexPointer, rawgl.glDrawElements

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
CACHED_COUNTS = 8  # quad counts whose arrays are kept (a frame's groups, a few frames')
CACHED_QUADS = 4096  # quads: larger groups' arrays are made afresh (memory, not numpy calls)
JOINED_PARTICLES = 4096  # columns joined for one look at most (a look's temporaries)


def billboard_quads(eye, pos, sizes, colors, cache: dict | None = None):
    """Camera-facing quads: vertices (4, N, 3), colours (4, N, 4), texcoords (4, N, 2)
    and the indices (4N,) uint32 that draw them as GL_QUADS, all float32 but the
    indices, then ctypes pointers to the four (the order GL is given them in).

    The vertices are stored corner by corner (every particle's first corner, then every
    second one...), quad q being vertices (q, N + q, 2N + q, 3N + q): each corner is then
    one contiguous array operation, where numpy pays a microsecond or more a call on a
    frame's hundred particles and more again on strided or broadcast ones. The arrays
    are kept per count (``cache``), texcoords and indices written once: a frame writes
    the positions and colours into them.
    """
    eye = np.asarray(eye, np.float32)
    pos = np.asarray(pos, np.float32)
    sizes = np.asarray(sizes, np.float32)
    n = len(pos)
    w = eye - pos
    wx, wy, wz = w.T
    # r = w x (0, 0, 1) = (wy, -wx, 0), scaled to the size
    rl = np.sqrt(wy * wy + wx * wx)
    bad = rl < 1e-6 * (np.sqrt(rl * rl + wz * wz) + 1e-12)
    if bad.any():  # looking along the up axis: any perpendicular will do
        r = np.empty_like(w)
        r[:, 0], r[:, 1], r[:, 2] = wy, -wx, 0.0
        r[bad] = np.cross(w[bad], ALT_UP)
        r = _unit_times(r, sizes)
        u = _unit_times(_cross(r, w), sizes)
    else:
        k = sizes / np.maximum(rl, 1e-12)
        r = np.zeros_like(w)
        r[:, 0] = wy * k
        r[:, 1] = -wx * k
        rx, ry = r[:, 0], r[:, 1]
        u = np.empty_like(w)  # r x w = (ry wz, -rx wz, rx wy - ry wx)
        u[:, 0] = ry * wz
        u[:, 1] = -(rx * wz)
        u[:, 2] = rx * wy - ry * wx
        u = _unit_times(u, sizes)
    got = _corners(n, cache)
    verts, cols = got[0], got[1]
    # corners p - r - u, p + r - u, p + r + u, p - r + u
    minus, plus = pos - r, pos + r
    np.subtract(minus, u, out=verts[0])
    np.subtract(plus, u, out=verts[1])
    np.add(plus, u, out=verts[2])
    np.add(minus, u, out=verts[3])
    cols[...] = colors  # the same colour at the four corners
    return got


def _corners(n: int, cache: dict | None) -> tuple:
    """The arrays of n corner-major quads (:func:`billboard_quads`), texcoords and
    indices filled in, and their pointers (kept: the count rarely changes between
    frames)."""
    got = cache.get(n) if cache is not None else None
    if got is None:
        verts = np.empty((4, n, 3), np.float32)
        cols = np.empty((4, n, 4), np.float32)
        tex = np.repeat(CORNERS_UV, n, axis=0).reshape(4, n, 2)
        indices = (np.arange(4, dtype=np.uint32)[None, :] * n
                   + np.arange(n, dtype=np.uint32)[:, None]).reshape(-1)
        arrays = (verts, cols, tex, indices)
        got = (*arrays, tuple(ctypes.c_void_p(a.ctypes.data) for a in arrays))
        if cache is not None and n <= CACHED_QUADS:  # a huge cloud's are not held
            if len(cache) >= CACHED_COUNTS:
                cache.clear()
            cache[n] = got
    return got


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


ERF_TABLE = 8192  # intervals of the erf table over [-ERF_SPAN, ERF_SPAN]
ERF_SPAN = 6.0  # erf(6) is 1 within 2e-17: beyond it the table's end values hold


@functools.cache
def _erf_table() -> tuple[np.ndarray, np.ndarray]:
    xs = np.linspace(-ERF_SPAN, ERF_SPAN, ERF_TABLE + 1)
    return xs, np.array([math.erf(x) for x in xs])


def erf(x: np.ndarray) -> np.ndarray:
    """The error function of an array, within 3e-7: linear in a table of 8,193 values
    (one numpy call, where math.erf is a call a value and a series a dozen)."""
    return np.interp(x, *_erf_table())


def _coverage(centre, half, extent):
    """Per sprite, the integral over [0, extent] pixels of its Gaussian alpha along one
    axis, cut at its quad's edges (centre -+ half); ``extent`` a number or one a sprite."""
    scale = np.maximum(half, 1e-9) * (SPRITE_SIGMA * np.sqrt(2.0))  # pixels
    lo = np.maximum(0.0, centre - half)
    hi = np.minimum(extent, centre + half)
    ends = erf(np.concatenate(((hi - centre) / scale, (lo - centre) / scale)))
    area = ends[:len(scale)] - ends[len(scale):]
    return np.where(hi > lo, area * scale * (np.sqrt(np.pi) / 2.0), 0.0)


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
    if not len(pos):
        return pos, sizes, colors, None
    rel = pos - eye
    depth = rel @ forward
    near = depth > max(NEAR_DEPTH, clip)
    full = NEAR_FULL * h
    if near.all():  # the usual frame: every particle in front, none capped, in few calls
        px = sizes * focal / depth  # the values of the general case's (depth > NEAR_DEPTH)
        most = float(px.max())
        if most < full and most <= fill_cap(px, NEAR_CAP * h, FILL_BUDGET * w * h):
            return pos, sizes, colors, None
    px = np.where(near, sizes * focal / np.maximum(depth, NEAR_DEPTH), 0.0)
    cap = fill_cap(px[near & (px < full)], NEAR_CAP * h, FILL_BUDGET * w * h)
    big = np.flatnonzero(near & (px > cap))  # the few capped ones: the work is theirs
    if not big.size:
        if near.all():
            return pos, sizes, colors, None
        return pos[near], sizes[near], colors[near], None
    colors = np.array(colors, np.float32)
    sizes = np.array(sizes, np.float32)
    pb, rb = px[big], rel[big]
    share = np.minimum(np.maximum((pb - cap) / max(full - cap, 1e-6), 0.0), 1.0)  # tint's
    # what a sprite adds to the screen: its alpha (a Gaussian from its middle, cut at its
    # quad's edges) integrated over the part of the screen it covers, in pixels
    scale = focal / depth[big]
    x = rb @ right * scale + w / 2.0  # pixels from the left
    y = h / 2.0 - rb @ up * scale  # pixels from the top
    m = big.size  # the four coverings (x and y, at the old size and at the cap) in one call
    cov = _coverage(np.concatenate((x, y, x, y)),
                    np.concatenate((pb, pb, np.full(2 * m, cap, np.float32))),
                    np.repeat(np.array([w, h, w, h], np.float64), m)).reshape(4, m)
    light = colors[big, 3] * (cov[0] * cov[1])
    # a capped sprite keeps its light on screen (alpha times the pixels it covers): as
    # much as alpha 1 can carry at its new size, the rest (its share and what alpha 1
    # could not carry) spread over the whole screen as the tint
    kept = cov[2] * cov[3]
    drawn = np.minimum(1.0, (1.0 - share) * light / np.maximum(kept, 1e-9))
    lost = np.maximum(light - drawn * kept, 0.0)
    tint = None
    if lost.any():
        weight = lost / float(w * h)
        tint = np.concatenate([(colors[big, :3] * weight[:, None]).sum(axis=0),
                               [float(weight.sum())]]).astype(np.float32)
        if float(tint[3]) < TINT_LEAST:  # less than a step of 8-bit colour: not drawn
            tint = None
    colors[big, 3] = drawn
    sizes[big] = sizes[big] * cap / np.maximum(pb, 1e-9)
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
    rawgl.glBlendFunc(*BLEND_FUNCS[blend])
    rawgl.glDisable(GL.GL_TEXTURE_2D)
    rawgl.glDisable(GL.GL_DEPTH_TEST)
    rawgl.glMatrixMode(GL.GL_PROJECTION)
    rawgl.glPushMatrix()
    rawgl.glLoadIdentity()
    rawgl.glMatrixMode(GL.GL_MODELVIEW)
    rawgl.glPushMatrix()
    rawgl.glLoadIdentity()
    rawgl.glColor4f(r, g, b, a)
    GL.glBegin(GL.GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        GL.glVertex2f(x, y)
    GL.glEnd()
    rawgl.glPopMatrix()
    rawgl.glMatrixMode(GL.GL_PROJECTION)
    rawgl.glPopMatrix()
    rawgl.glMatrixMode(GL.GL_MODELVIEW)


def _looked(items: list) -> list:
    """The queued parts as (positions, sizes, colours): columns queued one after another
    with the same look joined, then looked at in one go (the same values, in order)."""
    out, i = [], 0
    while i < len(items):
        item = items[i]
        if len(item) == 3:
            out.append(item)
            i += 1
            continue
        j, n = i + 1, item[0].shape[1]
        while (j < len(items) and len(items[j]) == 4 and items[j][1] is item[1]
               and items[j][2] == item[2] and n + items[j][0].shape[1] <= JOINED_PARTICLES):
            n += items[j][0].shape[1]
            j += 1
        columns = item[0] if j == i + 1 else np.concatenate([c[0] for c in items[i:j]], axis=1)
        out.append(item[1](columns, item[2]))
        i = j
    return out


class BillboardBatch:
    """The billboards and particles queued this frame, grouped by texture and blend mode."""

    def __init__(self):
        self.near_cap = True  # cap what near particles cost (False: draw them as they are)
        self._single: dict[tuple, tuple] = {}  # (texture, blend) -> (positions, sizes, colours)
        self._arrays: dict[tuple, list] = {}  # (texture, blend) -> [(pos, sizes, colors)]
        self._uv: dict[int, tuple] = {}  # quad count -> its arrays and pointers
        self._waiting: dict[tuple, int] = {}  # (texture, blend) -> columns not looked at yet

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

    def add_columns(self, texture: str, columns, look, arg, blend: str = "add") -> None:
        """Queue particles as columns that ``look(columns, arg)`` turns into (positions,
        sizes, colours) when the batch is taken, with the next ones of the same look.

        Columns are float64 and several times the size of what they look like, so a
        group holds JOINED_PARTICLES of them at most: past that, those waiting are
        looked at now (the same values; a frame of full emitters would otherwise hold
        every particle's columns at once).
        """
        key = (texture, blend)
        items = self._arrays.setdefault(key, [])
        items.append((columns, look, arg, None))
        waiting = self._waiting.get(key, 0) + columns.shape[1]
        if waiting > JOINED_PARTICLES:
            items[:] = _looked(items)
            waiting = 0
        self._waiting[key] = waiting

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
            groups.setdefault(key, []).extend(_looked(items))
        self._single, self._arrays, self._waiting = {}, {}, {}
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
        rawgl.glPushAttrib(GL.GL_ENABLE_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_COLOR_BUFFER_BIT)
        rawgl.glDisable(GL.GL_LIGHTING)
        rawgl.glDisable(GL.GL_CULL_FACE)
        rawgl.glDepthMask(GL.GL_FALSE)
        rawgl.glEnable(GL.GL_BLEND)
        rawgl.glMatrixMode(GL.GL_MODELVIEW)
        rawgl.glPushMatrix()
        load_matrix(renderer.view)
        rawgl.glEnableClientState(GL.GL_VERTEX_ARRAY)
        rawgl.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        rawgl.glEnableClientState(GL.GL_COLOR_ARRAY)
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
            *_, indices, (at, color_at, uv_at, index_at) = billboard_quads(
                eye, pos, sizes, colors, self._uv)
            rawgl.glBlendFunc(*BLEND_FUNCS[blend])
            renderer.bind(tex, "clamp")
            # raw entry points with the kept pointers: PyOpenGL's array handling costs
            # several times the call (the arrays are kept: GL reads them at the draw)
            _vertex_pointer(3, GL.GL_FLOAT, 0, at)
            _texcoord_pointer(2, GL.GL_FLOAT, 0, uv_at)
            _color_pointer(4, GL.GL_FLOAT, 0, color_at)
            _draw_elements(GL.GL_QUADS, len(indices), GL.GL_UNSIGNED_INT, index_at)
        rawgl.glDisableClientState(GL.GL_COLOR_ARRAY)
        rawgl.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        rawgl.glDisableClientState(GL.GL_VERTEX_ARRAY)
        for blend in sorted(tints, key=lambda b: b != "alpha"):  # the eye inside a cloud
            draw_tint(tints[blend], blend)
        rawgl.glPopMatrix()
        rawgl.glPopAttrib()
        renderer.state.forget()

    @staticmethod
    def view_limits(renderer):
        """(forward, right, up, focal, w, h, near) of this frame's view, for
        :func:`limit_near`."""
        view, proj = getattr(renderer, "view", None), getattr(renderer, "proj", None)
        if view is None or proj is None:
            return None
        # view[c][r] is np.array(view)[r, c]: axis k is row k's first three (one
        # conversion, not nine PyGLM indexings and three arrays)
        axes = np.array(view, np.float32, order="C")[:3, :3]  # contiguous rows
        w, h = renderer.size
        clip = float(proj[3][2]) / (float(proj[2][2]) - 1.0)  # the near plane, units
        return (-axes[2], axes[0], axes[1], float(proj[1][1]) * h / 2.0, int(w), int(h),
                clip)
