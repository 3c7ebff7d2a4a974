"""GLRenderer: the drawing interface of ``game.core.draw`` on fixed-function OpenGL.

One frame (:meth:`GLRenderer.draw_frame`): clear; projection (gluPerspective-like,
from the world's viewer at this frame's alpha) and look-at view; lights placed in
view space; fog; ``world.draw(self)``: the opaque objects, their queued MD2 models
(one array draw per model, ``game.render.md2batch``) and then their terrain
(``game.render.terrain``), then the sky (skybox or hazed sky sphere, unlit, centred
on the eye, at the far end of the depth range so it fills only what nothing
covers), then the transparent pass; the batched billboards and particles (one
client-array draw per texture and blend mode, depth writes off); then the HUD in
pixel coordinates.

The renderer mirrors the model-view stack in PyGLM (``push``/``translate``/...), so
billboards given in model space land at the right world position although they
are drawn later in one batch. ``push`` also saves the style (material, blend mode,
line width) and ``pop`` restores it.

Per-object cost is kept low (profiled with ``python -m game bench scene``): GL state
goes through :class:`~game.render.glstate.GLState`, which drops repeated bindings,
switches and materials; the matrix mirror skips work while the model matrix is the
identity; colours that are already 4-tuples are used as they are.
"""

from __future__ import annotations

import ctypes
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
from game.render import rawgl
from game.render.billboards import BillboardBatch
from game.render.cull import frustum_planes
from game.render.glstate import GLState, as4, load_matrix
from game.render.hud import Hud
from game.render.md2batch import Md2Batch
from game.render.meshes import ListCache
from game.render.primitives import WHITE, Primitives, tup
from game.render.shapebatch import ShapeBatch
from game.render.shapes import ShapeMixin
from game.render.sky import draw_sky_sphere
from game.render.stack import MatrixStack
from game.render.textures import TextureCache

MAX_LIGHTS = 8  # fixed-function GL guarantees eight
SPECULAR = (0.25, 0.25, 0.25)  # default material specular colour of lit surfaces
SHININESS = 24.0  # default Phong exponent (GL allows 0 to 128)
NO_EMISSION = (0.0, 0.0, 0.0)
# the style push saves: specular, shininess, emission, blend mode, line width (pixels)
DEFAULT_STYLE = (SPECULAR, SHININESS, NO_EMISSION, "add", 1.0)


class GLRenderer(MatrixStack, Primitives, ShapeMixin):
    """Draws a world with legacy OpenGL into the current context (window or offscreen)."""

    default_style = DEFAULT_STYLE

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
        self._style = DEFAULT_STYLE
        self.reset_model()  # the model matrix and its stack (game.render.stack)
        self._transparent = False  # inside begin_transparent .. end_transparent
        self._sky = None  # this frame's settings while its sky is still to be drawn
        self.batch = BillboardBatch()  # billboards and particles, by texture and blend
        self.md2_batch = Md2Batch()  # the opaque pass's MD2 models, drawn at its end
        self.shapes = ShapeBatch()  # the opaque pass's boxes, cylinders, plain spheres
        # False: MD2 models, shapes and terrain drawn at their call (tests)
        self.batch_md2 = True
        # pixels a round shape's picture may stray from the one asked for (spheres,
        # cylinders, the sky: game.render.detail); None: every shape as authored
        self.sphere_error_px: float | None = None
        self._terrains: list[tuple] = []  # (field, model, identity, style) queued by terrain()
        self.state = GLState()
        self._filters: dict[str, str] = {}  # texture name -> filter, when not "mipmap"
        self._bounds: dict = {}  # culling bounds of meshes, models and terrain chunks
        self._planes = None  # this frame's frustum planes, made on first use
        self._mesh_tex: dict[str, str | None] = {}
        self.show_fps = False
        self.hud_info: dict = {}  # from the play loop to the game's HUD (see RecordingRenderer)
        self.frame_times: deque[float] = deque(maxlen=60)  # seconds per frame, wall clock
        self.draw_ms = 0.0  # time spent in the last draw_frame, ms
        self._last_frame = None
        self._pixels = None  # glReadPixels' buffer and its pointer, kept between frames
        self._lights_on = MAX_LIGHTS  # lights maybe on: the first frame switches all off
        self.init_gl()

    # -- set-up --------------------------------------------------------------------
    def init_gl(self) -> None:
        rawgl.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthFunc(GL.GL_LEQUAL)
        rawgl.glEnable(GL.GL_CULL_FACE)
        GL.glCullFace(GL.GL_BACK)
        rawgl.glEnable(GL.GL_NORMALIZE)  # objects scale meshes; normals must stay unit
        GL.glShadeModel(GL.GL_SMOOTH)
        rawgl.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
        GL.glHint(GL.GL_PERSPECTIVE_CORRECTION_HINT, GL.GL_NICEST)
        # per-vertex colours of lit triangles/quads drive ambient and diffuse
        GL.glColorMaterial(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT_AND_DIFFUSE)

    def resize(self, size) -> None:
        """A new viewport size; the projection follows its aspect next frame."""
        self.size = (max(1, int(size[0])), max(1, int(size[1])))
        rawgl.glViewport(0, 0, *self.size)

    def set_level_folder(self, folder) -> None:
        """Resolve asset names in ``folder`` first (a world's own resolver overrides it)."""
        self.use_assets(Assets(folder))

    def use_assets(self, assets: Assets) -> None:
        """Resolve asset names through ``assets``; a different resolver frees the caches.

        A name may mean another file under another resolver (a level's own texture
        named like a shared one), so cached textures and meshes are dropped.
        """
        if assets is not self.assets and assets != self.assets:
            self.release_level()
            self.assets = self.textures.assets = assets

    def release_level(self) -> None:
        """Free every texture and display list (the level is being unloaded)."""
        self.md2_batch = Md2Batch()  # queued instances may name textures being freed
        self.shapes = ShapeBatch()
        self._terrains = []
        self.textures.release()
        self.lists.release()
        self.hud.release()
        self._mesh_tex = {}
        self._filters = {}
        self._bounds = {}
        self.state.forget()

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
        self._planes = None
        rawgl.glMatrixMode(GL.GL_PROJECTION)
        load_matrix(self.proj)
        rawgl.glMatrixMode(GL.GL_MODELVIEW)
        self._load_view()

    def planes(self) -> list[tuple]:
        """This frame's world-space frustum planes (game.render.cull)."""
        if self._planes is None:
            self._planes = frustum_planes(self.proj, self.view)
        return self._planes

    def _load_view(self) -> None:
        load_matrix(self.view)
        self.reset_model()

    def view_of(self, world, alpha: float) -> View:
        """The viewer's view at ``alpha``, or one that frames every object."""
        if world.viewer is not None:
            return world.viewer.view(alpha)
        return default_view(world)

    # -- lights and materials ------------------------------------------------------
    def set_lights(self, lights, ambient=(0.2, 0.2, 0.2)) -> None:
        """Place up to eight lights; call with the view matrix loaded.

        The values go to GL as the bytes of PyGLM vectors (raw glLightfv: PyOpenGL's
        array handling costs more than the call), and only the lights lit last frame
        beyond this frame's count are switched off, not all eight each frame.
        """
        light = rawgl.glLightfv
        rawgl.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, glm.vec4(*as4(ambient)).to_bytes())
        count = min(len(lights), MAX_LIGHTS)
        for i in range(count, max(self._lights_on, 1)):  # light 0 may be another's
            rawgl.glDisable(GL.GL_LIGHT0 + i)
        for i, source in enumerate(lights[:MAX_LIGHTS]):
            n = GL.GL_LIGHT0 + i
            p = source.position
            at = glm.vec4(p[0], p[1], p[2], 0.0 if source.directional else 1.0).to_bytes()
            light(n, GL.GL_POSITION, at)
            color = glm.vec4(*as4(source.color)).to_bytes()
            light(n, GL.GL_DIFFUSE, color)
            light(n, GL.GL_SPECULAR, color)
            light(n, GL.GL_AMBIENT, glm.vec4(*as4(source.ambient)).to_bytes())
            rawgl.glEnable(n)
        self._lights_on = count

    def _surface(self, color, emission=NO_EMISSION, specular=None) -> None:
        """The material of a lit primitive: its colour, the style's highlight and glow."""
        spec, shininess, glow = self._style[:3]
        if emission != NO_EMISSION:
            emission = tup(emission)
            glow = emission if glow == NO_EMISSION else tuple(
                a + b for a, b in zip(glow, emission, strict=False))
        self.state.set_surface(tup(color), glow, spec if specular is None else specular,
                               shininess)
        if self._transparent:
            self.state.set_blend(self._style[3])

    def texture_name(self, texture: str, wrap: str = "repeat", filter: str | None = None) -> int:
        """The GL name of a texture with its filter (``filter``, else the one
        ``texture_filter`` chose, else "mipmap"), loaded once."""
        key = (texture, wrap, filter or self._filters.get(texture, "mipmap"))
        name = self.textures.names.get(key)
        if name is None:
            name = self.textures.get(*key)
            self.state.texture = None  # the upload left another texture bound
        return name

    def bind(self, texture: str | None, wrap="repeat") -> None:
        """Texture a name for what follows (None: untextured)."""
        self.state.bind(self.texture_name(texture, wrap) if texture else 0)

    # -- passes --------------------------------------------------------------------
    def begin_transparent(self) -> None:
        """Start the blended pass: depth writes off, additive blending."""
        self.flush_opaque()
        self._draw_sky_behind()
        rawgl.glDepthMask(GL.GL_FALSE)
        self._transparent = True
        self.state.set_blend(self._style[3])

    def end_transparent(self) -> None:
        """End the blended pass."""
        self.batch.flush(self)
        self._transparent = False
        self.state.set_blend(None)
        rawgl.glDepthMask(GL.GL_TRUE)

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

        ``overlay(renderer)`` may add HUD items (messages of the play loop). A game's
        ``draw``, ``view``, ``light`` or HUD that raises is one PluginError line
        (:mod:`game.core.faults`); the matrix stack is left as a frame starts it.
        """
        try:
            self.frame_of(world, alpha, hud, overlay)
        except Exception as exc:
            while self._stack:
                self.pop()
            if isinstance(exc, UserError):
                raise
            from game.core.faults import game_failure

            failure = game_failure(world, exc, type(self).frame_of.__code__,
                                   type(self).view_of.__code__, type(world).lights.__code__)
            if failure is None:
                raise
            raise failure from exc

    def frame_of(self, world, alpha: float, hud: bool = True, overlay=None) -> None:
        """One frame of ``world`` (what :meth:`draw_frame` runs)."""
        start = time.perf_counter()
        if self._last_frame is not None:
            self.frame_times.append(start - self._last_frame)
        self._last_frame = start
        self.alpha = float(alpha)
        self.use_assets(world.assets)
        self._style, self._transparent = DEFAULT_STYLE, False
        st = self.state
        st.forget()  # whatever ran between frames may have changed anything
        settings = world.settings
        rawgl.glViewport(0, 0, *self.size)
        clear = settings.clear_color
        if settings.sky_sphere is not None and settings.fog is not None:
            clear = settings.fog.color  # the sky covers the background; see draw_sky_sphere
        rawgl.glClearColor(*as4(clear))
        rawgl.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        rawgl.glDepthMask(GL.GL_TRUE)
        rawgl.glEnable(GL.GL_DEPTH_TEST)  # init_gl's, again: other GL code may have run
        rawgl.glEnable(GL.GL_CULL_FACE)  # (a frame without culling costs twice the fill)
        st.set_blend(None)
        self.set_view(self.view_of(world, self.alpha))
        st.set_lighting(True)
        self.set_lights(world.lights(), settings.ambient)
        self.set_fog(settings.fog)
        self._sky = settings  # drawn once the opaque objects are (begin_transparent)
        world.draw(self)
        self.flush_opaque()
        self._draw_sky_behind()
        self.batch.flush(self)
        rawgl.glDisable(GL.GL_FOG)
        if hud:
            spec = world.spec  # the game's HUD comes with the world it built
            if spec is not None and spec.hud is not None:
                spec.hud(world, self)
            if overlay is not None:
                overlay(self)
        if self.show_fps:  # on the title (no game HUD) too
            self.hud_text(8, self.size[1] - 24, self.fps_text(), (1, 1, 0.4, 1), 16)
        self.hud.draw()
        st.forget()
        self.draw_ms = (time.perf_counter() - start) * 1000.0

    def fps_text(self) -> str:
        if not self.frame_times:
            return f"FPS --  draw {self.draw_ms:.1f} ms"
        avg = sum(self.frame_times) / len(self.frame_times)
        fps = 1.0 / max(avg, 1e-9)
        return f"FPS {fps:.0f}  frame {avg * 1000:.1f} ms  draw {self.draw_ms:.1f} ms"

    def _draw_sky_behind(self) -> None:
        """The frame's sky, after the opaque objects, at the far end of the depth range.

        With depth range [1, 1] the sky's fragments only pass where nothing opaque was
        drawn, so the ground and the objects that cover the sky cost it nothing (a
        full-screen textured sky is a good part of a frame on a software rasteriser).
        The picture is the one of a sky drawn first without depth writes.
        """
        settings, self._sky = self._sky, None
        if settings is not None and (settings.skybox or settings.sky_sphere is not None):
            lit = self.state.lighting
            rawgl.glDepthRange(1.0, 1.0)
            self.draw_sky(settings)
            rawgl.glDepthRange(0.0, 1.0)
            if lit is not None:
                self.state.set_lighting(lit)

    def draw_sky(self, settings: RenderSettings) -> None:
        """The skybox, then the sky sphere (and over it, in fog, the haze) of the world."""
        if settings.skybox:
            self.skybox(settings.skybox, float(settings.skybox_size))
        sky = settings.sky_sphere
        if sky is not None:
            # a fogged level: the sky thins into the fog at the horizon, too
            draw_sky_sphere(self, sky.texture, float(sky.radius), settings.fog)

    def set_fog(self, fog: Fog | None) -> None:
        if fog is None:
            rawgl.glDisable(GL.GL_FOG)
            return
        rawgl.glEnable(GL.GL_FOG)
        rawgl.glFogi(GL.GL_FOG_MODE, GL.GL_LINEAR)
        # the colour as a PyGLM vec4's bytes (float32, as floats4's array) to the raw
        # entry point: PyOpenGL's checked call costs several times the raw one
        rawgl.glFogfv(GL.GL_FOG_COLOR, glm.vec4(*as4(fog.color)).to_bytes())
        rawgl.glFogf(GL.GL_FOG_START, float(fog.start))
        rawgl.glFogf(GL.GL_FOG_END, float(fog.end))

    def flush_opaque(self) -> None:
        """Draw what the opaque pass queued now: its shapes and MD2 models, then its
        terrain."""
        self.shapes.flush(self)
        self.md2_batch.flush(self, (WHITE, NO_EMISSION, SPECULAR, SHININESS))
        self.flush_terrains()

    def finish(self) -> None:
        """Wait until GL has drawn everything (glFinish), for timing."""
        self.flush_opaque()
        GL.glFinish()

    # -- pixels --------------------------------------------------------------------
    def read_pixels(self) -> np.ndarray:
        """The frame as an (h, w, 3) uint8 array, row 0 at the TOP (as images are).

        The read goes through the raw entry point into a buffer kept with its pointer
        (PyOpenGL's image handling costs more than the flipped copy out of it; GL's
        own flip, GL_MESA_pack_invert, costs Mesa more than numpy's).
        """
        self.flush_opaque()
        w, h = self.size
        kept = self._pixels
        if kept is None or kept[0].shape != (h, w, 3):
            buf = np.empty((h, w, 3), np.uint8)
            kept = self._pixels = (buf, ctypes.c_void_p(buf.ctypes.data))
        buf, at = kept
        rawgl.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        rawgl.glReadPixels(0, 0, w, h, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, at)
        return buf[::-1].copy()  # GL's row 0 is the bottom

    def screenshot(self, path) -> Path:
        """Save the current frame as a PNG, atomically."""
        from game.assetgen.textures import write_png

        path = Path(path)
        try:
            return write_png(path, self.read_pixels())
        except OSError as exc:
            raise UserError(f"{path}: cannot write the image ({exc.strerror})") from None
