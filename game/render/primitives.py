"""The drawing interface's primitives on fixed-function GL: a part of GLRenderer.

:class:`Primitives` holds what objects draw with (meshes, spheres, billboards,
particles, terrain, MD2 models, lines, triangles and quads from arrays) and the
style they draw in (material, blend mode, texture filter, line width);
:class:`~game.render.renderer.GLRenderer` adds the frame, camera, lights, matrix
stack and state around it. The units of every argument are documented on
:class:`game.core.draw.RecordingRenderer`, the reference.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from OpenGL import GL
from pyglm import glm

from game.render import rawgl
from game.render.cull import planes_in, sphere_outside
from game.render.detail import sky_detail, sphere_detail
from game.render.geometry import (
    KeyframeMesh,
    checked_arrays,
    draw_arrays,
    gl_rows,
    transform_rows,
)
from game.render.glstate import BLEND_FUNCS, as4
from game.render.meshes import draw_arrays_indexed, load_obj, unit_sphere
from game.render.sky import draw_skybox
from game.render.terrain import TerrainMesh, pixels_per_radian
from game.render.textures import FILTERS

WHITE = (1.0, 1.0, 1.0, 1.0)
ORIGIN = (0.0, 0.0, 0.0)


def bounding_sphere(points: np.ndarray) -> tuple[tuple[float, float, float], float]:
    """(centre, radius) of a sphere around (N, 3) points: the box centre, the farthest."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    c = (lo + hi) / 2.0
    return tuple(float(x) for x in c), float(np.sqrt(((points - c) ** 2).sum(1)).max())


def tup(c) -> tuple:
    """A colour or vector as a tuple (a tuple stays the same object: it is compared)."""
    return c if type(c) is tuple else tuple(float(x) for x in c)


class Primitives:
    """The primitives and style of the drawing interface (mixed into GLRenderer)."""

    # -- primitives ----------------------------------------------------------------
    def mesh(self, name: str, color=(1.0, 1.0, 1.0, 1.0)) -> None:
        """A static mesh from ``assets/meshes/<name>.obj`` (a display list, made once)."""
        lst = self.lists.names.get(("mesh", name))
        if lst is None:
            path = self.assets.path(name, "meshes")
            data = load_obj(path)
            lst = self.lists.get(("mesh", name), lambda: draw_arrays_indexed(*data))
            self._bounds[("mesh", name)] = bounding_sphere(data[0])
        center, radius = self._bounds[("mesh", name)]
        if sphere_outside(self.planes(), self.model, center, radius):
            return
        skin = self._mesh_tex.get(name, False)
        if skin is False:  # a texture named like the mesh skins it
            skin = str(Path(name).with_suffix(".png")) if Path(name).suffix else name
            skin = self._mesh_tex[name] = skin if self.textures.exists(skin) else None
        self.bind(skin)
        self._surface(color)
        self.load_model()
        rawgl.glCallList(lst)

    def sphere(
        self,
        radius: float,
        texture: str | None = None,
        color=(1.0, 1.0, 1.0, 1.0),
        emission=(0.0, 0.0, 0.0),
        inside: bool = False,
        slices: int = 32,
        stacks: int = 20,
    ) -> None:
        """A textured, lit GLU sphere; ``inside`` faces it inward (a sky).

        Its slices and stacks are the fewest that keep its picture within the
        renderer's ``sphere_error_px`` of the one asked for (:mod:`game.render.detail`):
        a sphere a few pixels across is a fraction of the triangles. An untextured
        sphere seen from outside (a figure's head) goes to the shape batch in the
        opaque pass (:mod:`game.render.shapebatch`).
        """
        m = self.model if radius == 1.0 else glm.scale(self.model, glm.vec3(radius))
        if inside:  # seen from its centre: its facets' texture slide is the error
            ppr = pixels_per_radian(self.proj, self.size[1])
            slices = sky_detail(slices, ppr, self.sphere_error_px)
            stacks = max(2, sky_detail(2 * stacks, ppr, self.sphere_error_px) // 2)
        else:
            if sphere_outside(self.planes(), self.model, ORIGIN, radius):
                return
            if texture is None and self.queue_shape("sphere", (int(slices), int(stacks)), m,
                                                    color, tup(emission)):
                return
            slices, stacks = sphere_detail(slices, stacks, self._radius_px(1.0, m),
                                           self.sphere_error_px)
        key = ("sphere", slices, stacks, inside)
        lst = self.lists.names.get(key)
        if lst is None:
            lst = self.lists.get(key, lambda: unit_sphere(self.quadric, int(slices),
                                                         int(stacks), bool(inside)))
        self.bind(texture)
        self._surface(color, emission)
        if inside:  # from inside, GLU's s runs right to left: flip it so panoramas read on
            rawgl.glMatrixMode(GL.GL_TEXTURE)
            rawgl.glPushMatrix()
            GL.glScalef(-1.0, 1.0, 1.0)
            rawgl.glMatrixMode(GL.GL_MODELVIEW)
        self.load_model(m)
        rawgl.glCallList(lst)
        if inside:
            rawgl.glMatrixMode(GL.GL_TEXTURE)
            rawgl.glPopMatrix()
            rawgl.glMatrixMode(GL.GL_MODELVIEW)

    def _radius_px(self, radius: float, m: glm.mat4 | None = None) -> float:
        """How many pixels a sphere of ``radius`` (model units) at the origin of matrix
        ``m`` (the model matrix) spans from its centre on screen, at most (measured
        from its nearest point)."""
        if m is None:
            m = self.model
        c = glm.vec3(m[3])
        r = radius * self.model_scale(m)
        near = glm.distance(c, self.eye) - r
        if near <= 1e-6:
            return math.inf
        return r * pixels_per_radian(self.proj, self.size[1]) / near

    def skybox(self, texture: str, size: float) -> None:
        """A textured cube of half-size ``size`` centred on the eye, behind everything, unlit."""
        draw_skybox(self, texture, size)

    def billboard(self, position, size: float, texture: str = "glow", color=(1, 1, 1, 1)) -> None:
        """A camera-facing quad, additively blended; batched into one draw per frame."""
        if not self._identity:
            p = self.model * glm.vec4(glm.vec3(position), 1.0)
            position = (p.x, p.y, p.z)
        self.batch.add(texture, position, size, as4(color), self._style[3])

    def particles(self, positions, sizes, colors, texture: str = "glow",
                  blend: str = "add") -> None:
        """Many billboards from numpy arrays (N,3), (N,), (N,4): one array draw per texture.

        ``blend`` "alpha" draws them over what is behind, sorted back to front; "add"
        (the default) follows the style (``blend()``, itself "add" unless changed).
        """
        pos = np.asarray(positions, np.float32).reshape(-1, 3)
        if len(pos) == 0:
            return
        if not self._identity:
            m = gl_rows(self.model)
            pos = transform_rows(pos, m, m[3, :3])
        if blend not in BLEND_FUNCS:
            raise ValueError(f"particles: blend must be 'add' or 'alpha', got {blend!r}")
        self.batch.add_many(texture, pos, sizes, colors,
                            "alpha" if blend == "alpha" else self._style[3])

    def _particle_columns(self, columns, look, arg, texture: str = "glow",
                          blend: str = "add") -> None:
        """Particles as columns that ``look(columns, arg)`` turns into the arrays of
        :meth:`particles`: queued as they are, so that the batch works out the look of
        those queued one after another with the same ``look`` and ``arg`` in one go
        (an emitter's look is a dozen numpy calls whatever its size)."""
        if not self._identity or blend not in BLEND_FUNCS:
            self.particles(*look(columns, arg), texture, blend)
            return
        if columns.shape[1]:
            self.batch.add_columns(texture, columns, look, arg,
                                   "alpha" if blend == "alpha" else self._style[3])

    def terrain(self, field) -> None:
        """A height field in chunks made once (keyed by the object), each at the level
        of detail of its distance, drawn in two array draws (game.render.terrain).

        In the opaque pass it is drawn at the pass's end, after the MD2 models:
        ground hidden behind them then fails the depth test before it is textured.
        """
        if self.batch_md2 and not self._transparent:
            self._terrains.append((field, self.model, self._identity, self._style))
            return
        self._draw_terrain(field)

    def flush_terrains(self) -> None:
        """Draw the height fields the opaque pass queued, each under its model matrix."""
        queued, self._terrains = self._terrains, []
        if not queued:
            return
        saved = self.model, self._identity, self._style
        for field, model, identity, style in queued:  # as they were when it was called
            self.model, self._identity, self._style = model, identity, style
            self._draw_terrain(field)
        self.model, self._identity, self._style = saved

    def _draw_terrain(self, field) -> None:
        key = ("terrain", id(field))
        mesh = self._bounds.get(key)
        if mesh is None:
            mesh = self._bounds[key] = TerrainMesh(field)
            self.lists.keep[key] = field  # the id stays this field's until release
        eye = glm.inverse(self.model) * glm.vec4(self.eye, 1.0)
        drawn = mesh.frame(planes_in(self.planes(), self.model, self._identity),
                           (eye.x, eye.y, eye.z),
                           pixels_per_radian(self.proj, self.size[1]))
        if drawn is None:
            return
        verts, normals, uvs, surfaces, skirts, (vp, nrm_p, tp, sp, kp) = drawn
        self.load_model()
        self.bind(getattr(field, "texture", None))
        self._surface(WHITE, specular=(0.0, 0.0, 0.0))  # a dull ground whatever the material
        # With no specular there is nothing to add after texturing: one colour per
        # fragment is the same picture and a little less work for every ground pixel.
        rawgl.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SINGLE_COLOR)
        rawgl.glEnableClientState(GL.GL_VERTEX_ARRAY)
        rawgl.glEnableClientState(GL.GL_NORMAL_ARRAY)
        rawgl.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        # raw calls on the addresses the mesh took when it made the arrays (``drawn``
        # holds the arrays through the draws, where GL reads them)
        rawgl.glVertexPointer(3, GL.GL_FLOAT, 0, vp)
        rawgl.glNormalPointer(GL.GL_FLOAT, 0, nrm_p)
        rawgl.glTexCoordPointer(2, GL.GL_FLOAT, 0, tp)
        rawgl.glDrawElements(GL.GL_TRIANGLES, len(surfaces), GL.GL_UNSIGNED_INT, sp)
        if len(skirts):  # seen from either side: a gap may open toward the eye or away
            rawgl.glDisable(GL.GL_CULL_FACE)
            rawgl.glDrawElements(GL.GL_TRIANGLES, len(skirts), GL.GL_UNSIGNED_INT, kp)
            rawgl.glEnable(GL.GL_CULL_FACE)
        rawgl.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        rawgl.glDisableClientState(GL.GL_NORMAL_ARRAY)
        rawgl.glDisableClientState(GL.GL_VERTEX_ARRAY)
        rawgl.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)

    def md2(self, model, frame_a: int, frame_b: int, t: float, skin: str | None = None):
        """An MD2 keyframe model morphed between two frames by t in [0, 1]."""
        key = ("md2", id(model))
        entry = self._bounds.get(key)
        if entry is None:
            frames = getattr(model, "vertices", None)
            if frames is None or getattr(model, "normals", None) is None:
                entry = (None, ORIGIN, math.inf)  # only morph(): unrolled, never culled
            else:  # every frame's corners bound it, so no pose pokes out
                entry = (KeyframeMesh(model), *bounding_sphere(
                    np.asarray(frames, np.float32).reshape(-1, 3)))
            self._bounds[key] = entry
            self.lists.keep[key] = model  # the id stays this model's until release
        mesh, center, radius = entry
        if sphere_outside(self.planes(), self.model, center, radius):
            return
        texture = skin or getattr(model, "skin", None)
        if (mesh is not None and self.batch_md2 and not self._transparent
                and self._style == self.default_style):
            name = self.texture_name(texture) if texture else 0
            self.md2_batch.add(mesh, name, self.state.lighting is not False, frame_a, frame_b,
                               float(t), self.model)
            return
        self.bind(texture)
        self._surface(WHITE)
        self.load_model()
        if mesh is not None:
            mesh.draw(frame_a, frame_b, t)
            return
        verts, normals = model.morph(frame_a, frame_b, t)
        verts = np.ascontiguousarray(verts, np.float32)
        normals = np.ascontiguousarray(normals, np.float32)
        tex = np.ascontiguousarray(model.texcoords, np.float32)
        draw_arrays(3, verts, normals, tex, None, None)

    def lines(self, points, color=(1.0, 1.0, 1.0, 1.0), loop: bool = False) -> None:
        """A polyline (paths, debug), unlit."""
        pts = np.ascontiguousarray(points, np.float32).reshape(-1, 3)
        if not len(pts):
            return
        st = self.state
        lit = st.lighting
        st.set_lighting(False)
        st.bind(0)
        st.set_color(as4(color))
        st.set_line_width(self._style[4])
        if self._transparent:
            st.set_blend(self._style[3])
        self.load_model()
        rawgl.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glVertexPointer(3, GL.GL_FLOAT, 0, pts)
        GL.glDrawArrays(GL.GL_LINE_LOOP if loop else GL.GL_LINE_STRIP, 0, len(pts))
        rawgl.glDisableClientState(GL.GL_VERTEX_ARRAY)
        if lit is not None:
            st.set_lighting(lit)

    def triangles(self, vertices, normals=None, texcoords=None, colors=None, texture=None,
                  color=(1.0, 1.0, 1.0, 1.0), indices=None, static: bool = False) -> None:
        """Triangles from numpy arrays in model space (see game.core.draw for the units)."""
        self._geometry(3, vertices, normals, texcoords, colors, texture, color, indices, static)

    def quads(self, vertices, normals=None, texcoords=None, colors=None, texture=None,
              color=(1.0, 1.0, 1.0, 1.0), indices=None, static: bool = False) -> None:
        """Quads from numpy arrays in model space (see game.core.draw for the units)."""
        self._geometry(4, vertices, normals, texcoords, colors, texture, color, indices, static)

    def _geometry(self, corners, vertices, normals, texcoords, colors, texture, color, indices,
                  static) -> None:
        if static:
            key = ("geometry", corners, id(vertices), id(normals), id(texcoords), id(colors),
                   id(indices))
            lst = self.lists.names.get(key)
            if lst is None:
                arrays = checked_arrays(corners, vertices, normals, texcoords, colors, indices)
                lst = self.lists.get(key, lambda: draw_arrays(corners, *arrays),
                                     keep=(vertices, normals, texcoords, colors, indices))
        else:
            arrays = checked_arrays(corners, vertices, normals, texcoords, colors, indices)
        st = self.state
        lit, was_lit = normals is not None, st.lighting
        self.bind(texture)
        st.set_lighting(lit)
        self._surface(color)
        tracking = lit and colors is not None
        self.load_model()
        if tracking:
            rawgl.glEnable(GL.GL_COLOR_MATERIAL)
        if static:
            rawgl.glCallList(lst)
        else:
            draw_arrays(corners, *arrays)
        if tracking:
            rawgl.glDisable(GL.GL_COLOR_MATERIAL)
            st.surface = None  # the colours overwrote the material's ambient and diffuse
        if colors is not None:
            st.color = None  # GL leaves the current colour undefined after a colour array
        if was_lit is not None:
            st.set_lighting(was_lit)

    # -- style -------------------------------------------------------------------------
    def material(self, specular=(0.25, 0.25, 0.25), shininess: float = 24.0,
                 emission=(0.0, 0.0, 0.0)) -> None:
        """The surface of lit things drawn after it (see game.core.draw for the units)."""
        shininess = min(128.0, max(0.0, float(shininess)))
        self._style = (tup(specular)[:3], shininess, tup(emission)[:3], *self._style[3:])

    def blend(self, mode: str = "add") -> None:
        """How the transparent pass mixes what follows: "add" or "alpha"."""
        if mode not in BLEND_FUNCS:
            raise ValueError(f"blend: mode must be 'add' or 'alpha', got {mode!r}")
        self._style = (*self._style[:3], mode, self._style[4])

    def texture_filter(self, texture: str, mode: str = "nearest") -> None:
        """How ``texture`` is sampled from now on: "nearest", "linear" or "mipmap"."""
        if mode not in FILTERS:
            raise ValueError(f"texture_filter: mode must be one of {', '.join(FILTERS)}, "
                             f"got {mode!r}")
        if mode == "mipmap":
            self._filters.pop(texture, None)
        else:
            self._filters[texture] = mode

    def line_width(self, pixels: float) -> None:
        """Width of the lines drawn after it, in pixels."""
        if not pixels > 0:
            raise ValueError(f"line_width: expected pixels > 0, got {pixels!r}")
        self._style = (*self._style[:4], float(pixels))
