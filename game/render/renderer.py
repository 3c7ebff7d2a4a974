"""GLRenderer: the drawing interface of ``game.core.draw`` on fixed-function OpenGL.

One frame (:meth:`GLRenderer.draw_frame`): clear; projection (gluPerspective-like,
from the world's camera at this frame's alpha) and look-at view; the sky (skybox or
sky sphere, unlit, centred on the eye, no depth writes); lights placed in view
space; fog; ``world.draw(self)`` (opaque objects, then the transparent pass); the
batched billboards and particles (one client-array draw per texture, additive
blending, depth writes off); then the HUD in pixel coordinates.

The renderer mirrors the model-view stack in PyGLM (``push``/``translate``/...), so
billboards given in model space land at the right world position although they
are drawn later in one batch.
"""

from __future__ import annotations

import math
import time
from collections import deque
from pathlib import Path

import numpy as np
from OpenGL import GL, GLU
from pyglm import glm

from game.core.assets import Assets
from game.core.draw import Fog, RenderSettings, View, default_view
from game.core.errors import UserError
from game.render.billboards import BillboardBatch
from game.render.hud import Hud
from game.render.meshes import (
    ListCache,
    draw_arrays_indexed,
    load_obj,
    terrain_arrays,
    unit_sphere,
)
from game.render.shapes import ShapeMixin
from game.render.textures import TextureCache

SKY_FACES = ("px", "nx", "py", "ny", "pz", "nz")
MAX_LIGHTS = 8  # fixed-function GL guarantees eight
SPECULAR = (0.25, 0.25, 0.25, 1.0)  # material specular of lit surfaces
SHININESS = 24.0  # Phong exponent


def as4(c, a=1.0) -> tuple[float, float, float, float]:
    c = tuple(float(x) for x in c)
    return c if len(c) == 4 else (*c[:3], a)


class GLRenderer(ShapeMixin):
    """Draws a world with legacy OpenGL into the current context (window or offscreen)."""

    def __init__(self, size=(960, 540), assets: Assets | None = None):
        self.alpha = 1.0  # interpolation alpha of this frame, in [0, 1)
        self.eye = glm.vec3(0.0)  # the camera position this frame
        self.size = (int(size[0]), int(size[1]))
        self.assets = assets if assets is not None else Assets()  # where asset names resolve
        self.textures = TextureCache(self.assets)
        self.lists = ListCache()
        self.hud = Hud(self)
        self.quadric = GLU.gluNewQuadric()
        GLU.gluQuadricTexture(self.quadric, GL.GL_TRUE)
        GLU.gluQuadricNormals(self.quadric, GLU.GLU_SMOOTH)
        self.view = glm.mat4(1.0)
        self.proj = glm.mat4(1.0)
        self.far = 2000.0  # units, the far plane of this frame's camera
        self.model = glm.mat4(1.0)  # the model matrix, mirrored from GL's stack
        self._stack: list[glm.mat4] = []
        self.batch = BillboardBatch()
        self.smoke = BillboardBatch("alpha")  # particles(blend="alpha"): drawn first
        self._mesh_tex: dict[str, str | None] = {}
        self.show_fps = False
        self.hud_info: dict = {}  # from the play loop to the game's HUD (see RecordingRenderer)
        self.frame_times: deque[float] = deque(maxlen=60)  # seconds per frame, wall clock
        self.draw_ms = 0.0  # time spent in the last draw_frame, ms
        self._last_frame = None
        self.init_gl()

    # -- set-up --------------------------------------------------------------------
    def init_gl(self) -> None:
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthFunc(GL.GL_LEQUAL)
        GL.glEnable(GL.GL_CULL_FACE)
        GL.glCullFace(GL.GL_BACK)
        GL.glEnable(GL.GL_NORMALIZE)  # objects scale meshes; normals must stay unit
        GL.glShadeModel(GL.GL_SMOOTH)
        GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
        GL.glHint(GL.GL_PERSPECTIVE_CORRECTION_HINT, GL.GL_NICEST)

    def resize(self, size) -> None:
        """A new viewport size; the projection follows its aspect next frame."""
        self.size = (max(1, int(size[0])), max(1, int(size[1])))
        GL.glViewport(0, 0, *self.size)

    def set_level_folder(self, folder) -> None:
        """Resolve asset names in ``folder`` first (a world's own resolver overrides it)."""
        self.use_assets(Assets(folder))

    def use_assets(self, assets: Assets) -> None:
        """Resolve asset names through ``assets``; a different resolver frees the caches.

        A name may mean another file under another resolver (a level's own texture
        named like a shared one), so cached textures and meshes are dropped.
        """
        if assets != self.assets:
            self.release_level()
            self.assets = self.textures.assets = assets

    def release_level(self) -> None:
        """Free every texture and display list (the level is being unloaded)."""
        self.textures.release()
        self.lists.release()
        self.hud.release()
        self._mesh_tex = {}

    def close(self) -> None:
        self.release_level()
        if self.quadric is not None:
            GLU.gluDeleteQuadric(self.quadric)
            self.quadric = None

    # -- camera --------------------------------------------------------------------
    def set_view(self, cam: View) -> None:
        w, h = self.size
        self.proj = glm.perspective(math.radians(cam.fov_deg), w / h, cam.near, cam.far)
        self.view = glm.lookAt(glm.vec3(cam.eye), glm.vec3(cam.target), glm.vec3(cam.up))
        self.eye = glm.vec3(cam.eye)
        self.far = float(cam.far)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadMatrixf(np.asarray(self.proj, np.float32).T)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        self._load_view()

    def _load_view(self) -> None:
        GL.glLoadMatrixf(np.asarray(self.view, np.float32).T)
        self.model = glm.mat4(1.0)
        self._stack.clear()

    def view_of(self, world, alpha: float) -> View:
        """The viewer's view at ``alpha``, or one that frames every object."""
        if world.viewer is not None:
            return world.viewer.view(alpha)
        return default_view(world)

    # -- lights and materials ------------------------------------------------------
    def set_lights(self, lights, ambient=(0.2, 0.2, 0.2)) -> None:
        """Place up to eight lights; call with the view matrix loaded."""
        GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, as4(ambient))
        for i in range(MAX_LIGHTS):
            GL.glDisable(GL.GL_LIGHT0 + i)
        for i, light in enumerate(lights[:MAX_LIGHTS]):
            n = GL.GL_LIGHT0 + i
            p = glm.vec3(light.position)
            w = 0.0 if light.directional else 1.0
            GL.glLightfv(n, GL.GL_POSITION, (p.x, p.y, p.z, w))
            GL.glLightfv(n, GL.GL_DIFFUSE, as4(light.color))
            GL.glLightfv(n, GL.GL_SPECULAR, as4(light.color))
            GL.glLightfv(n, GL.GL_AMBIENT, as4(light.ambient))
            GL.glEnable(n)

    def material(self, color=(1, 1, 1, 1), emission=(0, 0, 0), specular=SPECULAR,
                 shininess=SHININESS) -> None:
        """glMaterial for front faces: ambient and diffuse from ``color``."""
        c = as4(color)
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT_AND_DIFFUSE, c)
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, as4(specular))
        GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, float(shininess))
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_EMISSION, as4(emission))
        GL.glColor4f(*c)

    def bind(self, texture: str | None, wrap="repeat") -> None:
        if texture:
            GL.glEnable(GL.GL_TEXTURE_2D)
            GL.glBindTexture(GL.GL_TEXTURE_2D, self.textures.get(texture, wrap))
        else:
            GL.glDisable(GL.GL_TEXTURE_2D)

    # -- the matrix stack ----------------------------------------------------------
    def push(self) -> None:
        """glPushMatrix."""
        self._stack.append(glm.mat4(self.model))
        GL.glPushMatrix()

    def pop(self) -> None:
        """glPopMatrix."""
        self.model = self._stack.pop() if self._stack else glm.mat4(1.0)
        GL.glPopMatrix()

    def translate(self, v) -> None:
        """Move the model space by vector ``v``."""
        v = glm.vec3(v)
        self.model = glm.translate(self.model, v)
        GL.glTranslatef(v.x, v.y, v.z)

    def rotate(self, angle: float, axis) -> None:
        """Rotate the model space by ``angle`` radians about ``axis``."""
        axis = glm.vec3(axis)
        self.model = glm.rotate(self.model, float(angle), axis)
        GL.glRotatef(math.degrees(angle), axis.x, axis.y, axis.z)

    def rotate_quat(self, q) -> None:
        """Rotate the model space by quaternion ``q`` (model -> world)."""
        m = glm.mat4_cast(glm.quat(q))
        self.model = self.model * m
        GL.glMultMatrixf(np.asarray(m, np.float32).T)

    def scale(self, s) -> None:
        """Scale the model space by a number or a vector."""
        v = glm.vec3(s) if not isinstance(s, int | float) else glm.vec3(float(s))
        self.model = glm.scale(self.model, v)
        GL.glScalef(v.x, v.y, v.z)

    # -- primitives ----------------------------------------------------------------
    def mesh(self, name: str, color=(1.0, 1.0, 1.0, 1.0)) -> None:
        """A static mesh from ``assets/meshes/<name>.obj`` (a display list, made once)."""
        key = ("mesh", name)
        if key not in self.lists.names:
            path = self.assets.path(name, "meshes")
            data = load_obj(path)
            self.lists.get(key, lambda: draw_arrays_indexed(*data))
        if name not in self._mesh_tex:  # a texture named like the mesh skins it
            skin = str(Path(name).with_suffix(".png")) if Path(name).suffix else name
            self._mesh_tex[name] = skin if self.textures.exists(skin) else None
        self.bind(self._mesh_tex[name])
        self.material(color)
        GL.glCallList(self.lists.names[key])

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
        """A textured, lit GLU sphere; ``inside`` faces it inward (a sky)."""
        key = ("sphere", int(slices), int(stacks), bool(inside))
        lst = self.lists.get(key, lambda: unit_sphere(self.quadric, slices, stacks, inside))
        self.bind(texture)
        self.material(color, emission)
        if inside:  # from inside, GLU's s runs right to left: flip it so panoramas read on
            GL.glMatrixMode(GL.GL_TEXTURE)
            GL.glPushMatrix()
            GL.glScalef(-1.0, 1.0, 1.0)
            GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glPushMatrix()
        GL.glScalef(radius, radius, radius)
        GL.glCallList(lst)
        GL.glPopMatrix()
        if inside:
            GL.glMatrixMode(GL.GL_TEXTURE)
            GL.glPopMatrix()
            GL.glMatrixMode(GL.GL_MODELVIEW)

    def skybox(self, texture: str, size: float) -> None:
        """A textured cube of half-size ``size`` centred on the eye, drawn first, unlit."""
        faces = [f"{texture}_{f}" for f in SKY_FACES]
        if not all(self.textures.exists(f) for f in faces):
            faces = [texture] * 6
        GL.glPushAttrib(GL.GL_ENABLE_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glDisable(GL.GL_LIGHTING)
        GL.glDisable(GL.GL_FOG)
        GL.glDisable(GL.GL_CULL_FACE)
        GL.glDepthMask(GL.GL_FALSE)
        GL.glEnable(GL.GL_TEXTURE_2D)
        GL.glColor4f(1, 1, 1, 1)
        GL.glPushMatrix()
        GL.glTranslatef(self.eye.x, self.eye.y, self.eye.z)
        # centred on the eye with depth writes off, its size only has to beat the far plane
        s = min(float(size), self.far / 1.8)
        # each face: outward axis, then its right and up directions seen from inside
        specs = [((1, 0, 0), (0, -1, 0), (0, 0, 1)), ((-1, 0, 0), (0, 1, 0), (0, 0, 1)),
                 ((0, 1, 0), (1, 0, 0), (0, 0, 1)), ((0, -1, 0), (-1, 0, 0), (0, 0, 1)),
                 ((0, 0, 1), (0, -1, 0), (-1, 0, 0)), ((0, 0, -1), (0, -1, 0), (1, 0, 0))]
        for (n, right, up), tex in zip(specs, faces, strict=True):
            n, right, up = glm.vec3(n), glm.vec3(right), glm.vec3(up)
            GL.glBindTexture(GL.GL_TEXTURE_2D, self.textures.get(tex, "clamp"))
            GL.glBegin(GL.GL_QUADS)
            for tu, tv in ((0, 0), (1, 0), (1, 1), (0, 1)):
                p = (n + right * (2 * tu - 1) + up * (2 * tv - 1)) * s
                GL.glTexCoord2f(tu, tv)
                GL.glVertex3f(p.x, p.y, p.z)
            GL.glEnd()
        GL.glPopMatrix()
        GL.glPopAttrib()

    def billboard(self, position, size: float, texture: str = "glow", color=(1, 1, 1, 1)) -> None:
        """A camera-facing quad, additively blended; batched into one draw per frame."""
        p = self.model * glm.vec4(glm.vec3(position), 1.0)
        self.batch.add(texture, (p.x, p.y, p.z), size, as4(color))

    def particles(self, positions, sizes, colors, texture: str = "glow",
                  blend: str = "add") -> None:
        """Many billboards from numpy arrays (N,3), (N,), (N,4): one array draw."""
        pos = np.asarray(positions, np.float32).reshape(-1, 3)
        if len(pos) == 0:
            return
        if self.model != glm.mat4(1.0):
            m = np.asarray(self.model, np.float32)  # column-major rows: m[col][row]
            pos = pos @ m[:3, :3] + m[3, :3]
        (self.batch if blend == "add" else self.smoke).add_many(texture, pos, sizes, colors)

    def terrain(self, field) -> None:
        """A height field, compiled once into a display list (keyed by the object)."""
        key = ("terrain", id(field))
        lst = self.lists.get(key, lambda: draw_arrays_indexed(*terrain_arrays(field)), keep=field)
        self.bind(getattr(field, "texture", None))
        self.material((1, 1, 1, 1), specular=(0, 0, 0, 1))
        GL.glCallList(lst)

    def md2(self, model, frame_a: int, frame_b: int, t: float, skin: str | None = None):
        """An MD2 keyframe model morphed between two frames by t in [0, 1]."""
        verts, normals = model.morph(frame_a, frame_b, t)
        verts = np.ascontiguousarray(verts, np.float32)
        normals = np.ascontiguousarray(normals, np.float32)
        tex = np.ascontiguousarray(model.texcoords, np.float32)
        self.bind(skin or getattr(model, "skin", None))
        self.material((1, 1, 1, 1))
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glVertexPointer(3, GL.GL_FLOAT, 0, verts)
        GL.glNormalPointer(GL.GL_FLOAT, 0, normals)
        GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, tex)
        GL.glDrawArrays(GL.GL_TRIANGLES, 0, len(verts))
        GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glDisableClientState(GL.GL_NORMAL_ARRAY)
        GL.glDisableClientState(GL.GL_VERTEX_ARRAY)

    def lines(self, points, color=(1.0, 1.0, 1.0, 1.0), loop: bool = False) -> None:
        """A polyline (paths, debug), unlit."""
        GL.glPushAttrib(GL.GL_ENABLE_BIT)
        GL.glDisable(GL.GL_LIGHTING)
        GL.glDisable(GL.GL_TEXTURE_2D)
        GL.glColor4f(*as4(color))
        GL.glBegin(GL.GL_LINE_LOOP if loop else GL.GL_LINE_STRIP)
        for p in points:
            GL.glVertex3f(float(p[0]), float(p[1]), float(p[2]))
        GL.glEnd()
        GL.glPopAttrib()

    # -- passes --------------------------------------------------------------------
    def begin_transparent(self) -> None:
        """Start the blended pass: depth writes off, additive blending."""
        GL.glDepthMask(GL.GL_FALSE)
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE)

    def end_transparent(self) -> None:
        """End the blended pass."""
        self.smoke.flush(self)
        self.batch.flush(self)
        GL.glDisable(GL.GL_BLEND)
        GL.glDepthMask(GL.GL_TRUE)

    # -- the HUD (screen space: pixels from the top-left corner) -------------------
    def hud_text(self, x: int, y: int, text: str, color=(1.0, 1.0, 1.0, 1.0), size: int = 18):
        """Text in the 2D overlay."""
        self.hud.queue(("text", int(x), int(y), str(text), as4(color), int(size)))

    def hud_marker(self, world_position, color=(1.0, 0.3, 0.2, 1.0), style="bracket") -> None:
        """Mark a world position: a bracket on screen, an arrow at the edge if off-screen.

        ``style`` "reticle", "lead", "hit" or "dot" draws that shape instead, and
        nothing when the point is off screen.
        """
        self.hud.queue(("marker", self.project(world_position), as4(color), style))

    def hud_rect(self, x, y, w, h, color=(0.0, 0.0, 0.0, 0.6), filled=True, width=2.0):
        """A rectangle in pixels (menus' panels and highlights)."""
        self.hud.queue(("rect", float(x), float(y), float(w), float(h), as4(color),
                        bool(filled), float(width)))

    def hud_lines(self, points, color=(1.0, 1.0, 1.0, 1.0), width=2.0, loop=False):
        """A polyline in pixels."""
        self.hud.queue(("lines", [(float(x), float(y)) for x, y in points], as4(color),
                        float(width), bool(loop)))

    def hud_hurt(self, source_position, strength: float) -> None:
        """The hurt flash: red edges at ``strength`` (0-1), a wedge toward the source."""
        projected = self.project(source_position) if source_position is not None else None
        self.hud.queue(("hurt", projected, float(strength)))

    def hud_text_size(self, text: str, size: int = 18) -> tuple[int, int]:
        """(width, height) in pixels of a HUD line."""
        return self.hud.text_size(text, size)

    def project(self, world_position):
        """(x, y, on_screen): pixel position from the top-left, or the edge direction.

        Off screen or behind the eye, (x, y) is a unit direction in screen space (y
        down) toward the point, for an edge arrow.
        """
        clip = self.proj * self.view * glm.vec4(glm.vec3(world_position), 1.0)
        w, h = self.size
        if clip.w > 1e-6:
            nx, ny = clip.x / clip.w, clip.y / clip.w
            if -1 <= nx <= 1 and -1 <= ny <= 1:
                return ((nx + 1) / 2 * w, (1 - ny) / 2 * h, True)
        else:  # behind the eye: dividing by w < 0 would mirror it; the raw x, y keep the side
            nx, ny = clip.x, clip.y
            if abs(nx) + abs(ny) < 1e-9:
                nx, ny = 0.0, -1.0
        d = glm.vec2(nx * w, -ny * h)
        d = glm.normalize(d) if glm.length(d) > 0 else glm.vec2(0, 1)
        return (d.x, d.y, False)

    # -- the frame -----------------------------------------------------------------
    def draw_frame(self, world, alpha: float, hud: bool = True, overlay=None) -> None:
        """Clear, camera, sky, lights, fog, the world, billboards, then the HUD.

        ``overlay(renderer)`` may add HUD items (messages of the play loop).
        """
        start = time.perf_counter()
        if self._last_frame is not None:
            self.frame_times.append(start - self._last_frame)
        self._last_frame = start
        self.alpha = float(alpha)
        self.use_assets(world.assets)
        settings = world.settings
        GL.glViewport(0, 0, *self.size)
        GL.glClearColor(*as4(settings.clear_color))
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glDepthMask(GL.GL_TRUE)
        GL.glDisable(GL.GL_BLEND)
        self.set_view(self.view_of(world, self.alpha))
        self.draw_sky(settings)
        GL.glEnable(GL.GL_LIGHTING)
        self.set_lights(world.lights(), settings.ambient)
        self.set_fog(settings.fog)
        world.draw(self)
        self.smoke.flush(self)
        self.batch.flush(self)
        GL.glDisable(GL.GL_FOG)
        if hud:
            spec = world.spec  # the game's HUD comes with the world it built
            if spec is not None and spec.hud is not None:
                spec.hud(world, self)
            if overlay is not None:
                overlay(self)
            if self.show_fps:
                self.hud_text(8, self.size[1] - 24, self.fps_text(), (1, 1, 0.4, 1), 16)
        self.hud.draw()
        self.draw_ms = (time.perf_counter() - start) * 1000.0

    def fps_text(self) -> str:
        if not self.frame_times:
            return f"FPS --  draw {self.draw_ms:.1f} ms"
        avg = sum(self.frame_times) / len(self.frame_times)
        fps = 1.0 / max(avg, 1e-9)
        return f"FPS {fps:.0f}  frame {avg * 1000:.1f} ms  draw {self.draw_ms:.1f} ms"

    def draw_sky(self, settings: RenderSettings) -> None:
        GL.glDisable(GL.GL_LIGHTING)
        if settings.skybox:
            self.skybox(settings.skybox, float(settings.skybox_size))
        sky = settings.sky_sphere
        if sky is not None:
            GL.glPushAttrib(GL.GL_ENABLE_BIT | GL.GL_DEPTH_BUFFER_BIT)
            GL.glDisable(GL.GL_FOG)
            GL.glDepthMask(GL.GL_FALSE)
            GL.glPushMatrix()
            GL.glTranslatef(self.eye.x, self.eye.y, self.eye.z)
            radius = min(float(sky.radius), self.far * 0.9)  # inside the far plane
            self.sphere(radius, sky.texture, inside=True)
            GL.glPopMatrix()
            GL.glPopAttrib()
            if settings.fog is not None:  # a fogged level: the sky thins into the fog, too
                from game.render.haze import draw_haze

                draw_haze(self.eye, radius, settings.fog)

    def set_fog(self, fog: Fog | None) -> None:
        if fog is None:
            GL.glDisable(GL.GL_FOG)
            return
        GL.glEnable(GL.GL_FOG)
        GL.glFogi(GL.GL_FOG_MODE, GL.GL_LINEAR)
        GL.glFogfv(GL.GL_FOG_COLOR, as4(fog.color))
        GL.glFogf(GL.GL_FOG_START, float(fog.start))
        GL.glFogf(GL.GL_FOG_END, float(fog.end))

    def finish(self) -> None:
        """Wait until GL has drawn everything (glFinish), for timing."""
        GL.glFinish()

    # -- pixels --------------------------------------------------------------------
    def read_pixels(self) -> np.ndarray:
        """The frame as an (h, w, 3) uint8 array, row 0 at the TOP (as images are)."""
        w, h = self.size
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        data = GL.glReadPixels(0, 0, w, h, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
        img = np.frombuffer(data, np.uint8).reshape(h, w, 3)
        return np.ascontiguousarray(img[::-1])  # GL's row 0 is the bottom

    def screenshot(self, path) -> Path:
        """Save the current frame as a PNG, atomically."""
        from game.assetgen.textures import write_png

        path = Path(path)
        try:
            return write_png(path, self.read_pixels())
        except OSError as exc:
            raise UserError(f"{path}: cannot write the image ({exc.strerror})") from None
