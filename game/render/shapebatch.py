"""Boxes, cylinders and untextured spheres of the opaque pass, drawn as one array per style.

A figure is a tree of small parts (the villager: four boxes, ten cylinders, three
spheres), each drawn under its own matrix in its own colour. Drawn one by one, a
part costs Mesa about 80,000 instructions whatever its size (its matrix and
material change the lighting's constants, then the draw validates its state), so
at 80x60 the villager cost more than the three MD2 trolls beside it. Here every
part of the opaque pass is queued with its model matrix and colour
(``renderer.box``, ``cylinder``, ``sphere`` without a texture); at the end of the
pass all of them are moved into world space together in numpy (as the MD2 batch
moves its models) and drawn with one ``glDrawElements`` per style (emission,
specular, shininess, lit or not), their colours as a colour array that
GL_COLOR_MATERIAL makes each vertex's ambient and diffuse material.

The parts of one kind and detail asked for (the villager's cylinders of 16 slices)
are drawn at one level of detail, the coarsest that keeps the one nearest its
error bound within it (:mod:`game.render.detail`). The arrangement of a frame's
unit solids (which solid, how many of each, which part each vertex belongs to)
is kept from one frame to the next, so a frame like the last costs a handful of
numpy calls: numpy's fixed price per call, not the arithmetic, is what a few
hundred vertices cost.

The picture is the one of drawing them one by one: the same unit solids as GLU's
(:mod:`game.render.solids`), the normals carried by the inverse transpose of each
matrix up to a factor that GL_NORMALIZE takes out, the same material values.
"""

from __future__ import annotations

import ctypes
import functools
import math

import numpy as np
from OpenGL import GL
from pyglm import glm

from game.render import rawgl
from game.render.detail import ROUND_LEVELS, SPHERE_LEVELS
from game.render.md2batch import normal_rows
from game.render.solids import unit_box, unit_cylinder, unit_sphere
from game.render.stack import IDENTITY

WHITE = (1.0, 1.0, 1.0, 1.0)
LAYOUTS = 16  # frame arrangements of unit solids kept


def solid(kind: str, detail: tuple):
    """The unit solid of a kind ("box", "cylinder", "sphere") at a detail (slices, ...)."""
    if kind == "box":
        return unit_box()
    if kind == "cylinder":
        return unit_cylinder(detail[0])
    return unit_sphere(*detail)


@functools.cache
def levels_of(kind: str, detail: tuple) -> tuple[tuple, ...]:
    """The details a part asked at ``detail`` may be drawn at, coarsest first, the one
    asked for last (never finer)."""
    if kind == "cylinder":
        return tuple((s,) for s in ROUND_LEVELS if s < detail[0]) + (detail,)
    if kind == "sphere":
        return tuple(lv for lv in SPHERE_LEVELS
                     if lv[0] <= detail[0] and lv[1] <= detail[1] and lv != detail) + (detail,)
    return (detail,)


@functools.cache
def largest_radii(kind: str, detail: tuple, error_px: float) -> tuple[float, ...]:
    """Per level of :func:`levels_of`, the largest circle (pixels of radius) whose outline
    it keeps within ``error_px``: r (1 - cos(pi / n)) <= error for n sides."""
    out = []
    for lv in levels_of(kind, detail)[:-1]:
        sides = lv[0] if kind == "cylinder" else min(lv[0], 2 * lv[1])
        out.append(error_px / (1.0 - math.cos(math.pi / sides)))
    return (*out, math.inf)


def worst_radius_px(models, kind: str, eye: glm.vec3, pixels_per_radian: float) -> float:
    """The largest circle, in pixels of radius, of parts under glm matrices ``models``
    seen from ``eye``: as a cylinder (radius its x and y columns', bound half its z
    one further) or as a sphere (radius its longest column), from the nearest point
    of its bound; inf where the eye is inside one. In PyGLM: for the dozen parts of
    a figure, numpy's price per call would be most of the cost."""
    worst = 0.0
    for m in models:
        a, b, c = (glm.length(glm.vec3(m[i])) for i in range(3))
        r = a if a > b else b
        if kind == "cylinder":
            bound = math.sqrt(r * r + 0.25 * c * c)
        else:
            r = bound = r if r > c else c
        near = glm.distance(glm.vec3(m[3]), eye) - bound
        if near <= 1e-6:
            return math.inf
        px = r * pixels_per_radian / near
        if px > worst:
            worst = px
    return worst


class Layout:
    """A frame's arrangement of unit solids, for given (kind, detail, count) runs: the
    triangles of them all, each part's vertex count, and work arrays to fill."""

    def __init__(self, runs: tuple[tuple[str, tuple, int], ...]):
        tris, sizes, base = [], [], 0
        for kind, detail, count in runs:
            n = len(solid(kind, detail)[0])
            f = solid(kind, detail)[3].ravel()
            tris.append((f[None, :] + (base + np.arange(count) * n)[:, None]).ravel())
            sizes += [n] * count
            base += count * n
        self.runs = runs
        self.triangles = np.ascontiguousarray(np.concatenate(tris), np.uint32)
        self.sizes = np.array(sizes)  # vertices of each part, in queue order
        self.part_of = np.repeat(np.arange(len(sizes)), sizes)  # each vertex's part
        self.vertices = np.empty((base, 3), np.float32)
        self.normals = np.empty((base, 3), np.float32)
        self.colors = np.empty((base, 4), np.float32)
        # the four arrays' addresses for raw GL calls, taken once: ``arr.ctypes.data``
        # costs about 11,000 instructions, and the layout holds the arrays
        self.pointers = tuple(ctypes.c_void_p(a.ctypes.data) for a in (
            self.vertices, self.normals, self.colors, self.triangles))


class ShapeBatch:
    """Queued parts by style, then by solid asked for; drawn by :meth:`flush`."""

    def __init__(self):
        self.groups: dict[tuple, dict[tuple, tuple[list, list]]] = {}
        self._layouts: dict[tuple, Layout] = {}

    def add(self, kind: str, detail: tuple, model, color: tuple, style: tuple) -> None:
        """Queue one part: the unit ``kind`` solid at ``detail`` under glm matrix ``model``,
        in ``color`` (r, g, b, a); ``style`` is (emission, specular, shininess, lit)."""
        group = self.groups.get(style)
        if group is None:
            group = self.groups[style] = {}
        entry = group.get((kind, detail))
        if entry is None:
            entry = group[(kind, detail)] = ([], [])
        entry[0].append(model)
        entry[1].append(color)

    def layout(self, runs: tuple) -> Layout:
        found = self._layouts.get(runs)
        if found is None:
            if len(self._layouts) >= LAYOUTS:
                self._layouts.pop(next(iter(self._layouts)))
            found = self._layouts[runs] = Layout(runs)
        return found

    def arrays(self, group: dict, eye: glm.vec3, ppr: float, error_px: float | None):
        """World-space vertices, normals, colours and triangles of one style's parts,
        and their addresses; the arrays are the layout's, filled until the next call."""
        models, colors = [], []
        for ms, cs in group.values():
            models += ms
            colors += cs
        mats = np.frombuffer(b"".join([m.to_bytes() for m in models]),
                             np.float32).reshape(-1, 4, 4)
        runs = []
        for (kind, detail), (ms, _) in group.items():
            choices = levels_of(kind, detail)
            level = len(choices) - 1
            if error_px is not None and level:
                worst = worst_radius_px(ms, kind, eye, ppr)
                limits = largest_radii(kind, detail, error_px)
                level = next(k for k, most in enumerate(limits) if worst <= most)
            runs.append((kind, choices[level], len(ms)))
        lay = self.layout(tuple(runs))
        lin = np.ascontiguousarray(mats[:, :3, :3])
        cof = normal_rows(lin)
        shift = mats[:, 3:4, :3]
        verts, normals = lay.vertices, lay.normals
        at = start = 0
        for kind, detail, count in lay.runs:  # each run's parts: a slice of the queue
            v, n, _, _ = solid(kind, detail)
            end, stop = at + count * len(v), start + count
            moved = verts[at:end].reshape(count, len(v), 3)
            np.matmul(v, lin[start:stop], out=moved)
            moved += shift[start:stop]
            np.matmul(n, cof[start:stop], out=normals[at:end].reshape(count, len(v), 3))
            at, start = end, stop
        np.take(np.array(colors, np.float32), lay.part_of, axis=0, out=lay.colors)
        return verts, normals, lay.colors, lay.triangles, lay.pointers

    def flush(self, renderer) -> None:
        """Draw every queued part, one array draw per style, and empty the queue."""
        if not self.groups:
            return
        groups, self.groups = self.groups, {}
        st = renderer.state
        lit_before = st.lighting
        eye = glm.vec3(renderer.eye)
        ppr = renderer.size[1] / 2.0 * float(renderer.proj[1][1])
        st.set_blend(None)  # the opaque pass's
        st.bind(0)
        renderer.load_model(IDENTITY)  # the parts are in world space: the view alone
        rawgl.glEnableClientState(GL.GL_VERTEX_ARRAY)
        rawgl.glEnableClientState(GL.GL_NORMAL_ARRAY)
        rawgl.glEnableClientState(GL.GL_COLOR_ARRAY)
        for (emission, specular, shininess, lit), group in groups.items():
            *_, tris, (vp, nrm_p, cp, tp) = self.arrays(group, eye, ppr,
                                                         renderer.sphere_error_px)
            st.set_lighting(lit)
            # the material's other terms first: while GL_COLOR_MATERIAL is on, the
            # colours own the ambient and diffuse ones
            st.set_surface(WHITE, emission, specular, shininess)
            rawgl.glEnable(GL.GL_COLOR_MATERIAL)
            # raw calls on the layout's addresses (a PyOpenGL pointer or draw call costs
            # about 20,000 instructions, a raw one 3,000): the layout, kept in
            # ``self._layouts``, holds the arrays through the draw, where GL reads them
            rawgl.glVertexPointer(3, GL.GL_FLOAT, 0, vp)
            rawgl.glNormalPointer(GL.GL_FLOAT, 0, nrm_p)
            rawgl.glColorPointer(4, GL.GL_FLOAT, 0, cp)
            rawgl.glDrawElements(GL.GL_TRIANGLES, len(tris), GL.GL_UNSIGNED_INT, tp)
            rawgl.glDisable(GL.GL_COLOR_MATERIAL)
            # the colour array set the current colour and the ambient and diffuse terms;
            # the emission, specular and shininess are as set (a material change costs
            # Mesa about 16,000 instructions: the next surface with these keeps them)
            st.surface, st.color = (None, emission, specular, shininess), None
        rawgl.glDisableClientState(GL.GL_COLOR_ARRAY)
        rawgl.glDisableClientState(GL.GL_NORMAL_ARRAY)
        rawgl.glDisableClientState(GL.GL_VERTEX_ARRAY)
        if lit_before is not None:
            st.set_lighting(lit_before)


__all__ = ["Layout", "ShapeBatch", "largest_radii", "levels_of", "solid", "worst_radius_px"]
