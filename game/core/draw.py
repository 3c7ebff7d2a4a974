"""The drawing interface between simulation objects and the renderer.

Objects describe how they look by calling these methods in ``draw(renderer)``; the
OpenGL renderer (``game.render``) implements them with fixed-function GL, and
:class:`RecordingRenderer` records them for tests without a GL context. The
:class:`Renderer` protocol is the reference: both renderers have each of its
methods with the same signature, and the recording renderer has no drawing method
the protocol lacks (tests check both). A new drawing method goes into all three.

Transforms compose like OpenGL's model-view stack: ``push``/``pop`` bracket changes;
``translate``/``rotate``/``scale`` multiply onto the current matrix, and primitives
are drawn in the current model space. Angles are radians.

What the renderer reads from the world each frame (games set these in their setup):

* ``world.viewer``: what the frame is seen through, anything with
  ``view(alpha) -> View`` (the avatar, a level camera, or a fixed :class:`View`);
  when None, :func:`default_view` frames every object.
* ``world.lights()``: ``world.settings.lights`` plus objects' ``light()`` (suns).
* ``world.settings``: a :class:`RenderSettings` (background, ambient light, sky, fog).
* ``GameSpec.hud(world, renderer)`` draws the game's overlay with ``hud_text``,
  ``hud_marker``, ``hud_rect``, ``hud_lines`` and ``hud_hurt``; ``GameSpec.sounds``
  maps event kinds to sounds.

Texture names resolve to ``assets/textures/<name>.png``, meshes to
``assets/meshes/<name>.obj``, sounds to ``assets/sounds/<name>.wav``.
Gamepad input reaches objects as axes ``move_x``, ``move_y``, ``look_x``, ``look_y``
in [-1, 1] (y up positive) and buttons as keys ``pad 0``, ``pad 1``, ...
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Protocol

from pyglm import glm


@dataclass
class View:
    """Where the eye is and where it looks; the renderer makes the matrices.

    A View is its own viewer (``view(alpha)`` returns it), so ``world.viewer`` may be a
    fixed View as well as an object that moves.
    """

    eye: glm.vec3
    target: glm.vec3
    up: glm.vec3 = field(default_factory=lambda: glm.vec3(0, 0, 1))
    fov_deg: float = 60.0  # degrees, vertical field of view
    near: float = 0.1  # units
    far: float = 2000.0  # units; far/near of 2e4 keeps a 24-bit depth buffer clean

    def view(self, alpha: float) -> View:
        """The same view at every alpha: a still camera."""
        return self


@dataclass
class Light:
    """A fixed-function light: directional when ``directional`` (position is a direction)."""

    position: glm.vec3
    color: tuple[float, float, float] = (1.0, 1.0, 1.0)
    ambient: tuple[float, float, float] = (0.0, 0.0, 0.0)
    directional: bool = False


@dataclass
class SkySphere:
    """A textured sphere seen from inside, centred on the eye (behind everything, unlit)."""

    texture: str | None = None  # texture name; None: untextured
    radius: float = 500.0  # units; kept inside the far plane


@dataclass
class Fog:
    """Linear fog (GL_LINEAR) by distance from the eye."""

    color: tuple[float, float, float] = (0.5, 0.5, 0.5)  # r, g, b in [0, 1]
    start: float = 10.0  # units from the eye where fog begins
    end: float = 100.0  # units from the eye where fog is full


@dataclass
class RenderSettings:
    """How a world looks apart from its objects; the renderer reads it every frame.

    ``skybox`` is a texture base name for a cube of half-size ``skybox_size`` units
    around the eye: faces ``<name>_px``, ``_nx``, ``_py``, ``_ny``, ``_pz``, ``_nz``, or
    the one texture ``<name>`` on all six. ``sky_sphere`` and ``skybox`` may both be set
    (the box is drawn first). Colours are (r, g, b) in [0, 1].
    """

    clear_color: tuple[float, float, float] = (0.0, 0.0, 0.0)  # background
    ambient: tuple[float, float, float] = (0.2, 0.2, 0.2)  # global ambient light
    lights: list[Light] = field(default_factory=list)  # level lights; suns add theirs
    skybox: str | None = None  # texture base name; None: no box
    skybox_size: float = 500.0  # units, half the cube's side
    sky_sphere: SkySphere | None = None  # None: no sky sphere
    fog: Fog | None = None  # None: no fog


def default_view(world) -> View:
    """A view that frames every object, from the -Y side and above."""
    objs = [o for o in world.objects if o.alive]
    if not objs:
        return View(glm.vec3(0, -20, 10), glm.vec3(0))
    centre = sum((o.position for o in objs), glm.vec3(0)) / len(objs)
    extent = max(glm.distance(o.position, centre) + o.radius for o in objs)
    eye = centre + glm.normalize(glm.vec3(0.0, -1.0, 0.55)) * extent * 2.0
    return View(eye, centre, far=max(2000.0, extent * 10))


class Renderer(Protocol):
    """The drawing interface: what ``draw(renderer)`` may call. The reference.

    :class:`RecordingRenderer` (tests) and ``game.render.renderer.GLRenderer`` implement
    every method with these signatures (a test checks it). ``alpha`` is this frame's
    interpolation between the last two steps, in [0, 1); ``eye`` is the camera position.
    """

    alpha: float  # in [0, 1): how far this frame is between the last two steps
    eye: glm.vec3  # units; where the camera is this frame
    size: tuple[int, int]  # pixels, the window the HUD draws into
    hud_info: Mapping  # from the play loop to the game's HUD (see RecordingRenderer)

    # -- the matrix stack ----------------------------------------------------------
    def push(self) -> None:
        """glPushMatrix."""

    def pop(self) -> None:
        """glPopMatrix."""

    def translate(self, v) -> None:
        """Move the model space by vector ``v``."""

    def rotate(self, angle: float, axis) -> None:
        """Rotate the model space by ``angle`` radians about ``axis``."""

    def rotate_quat(self, q) -> None:
        """Rotate the model space by quaternion ``q`` (model -> world)."""

    def scale(self, s) -> None:
        """Scale the model space by a number or a vector."""

    # -- primitives ----------------------------------------------------------------
    def mesh(self, name: str, color=(1.0, 1.0, 1.0, 1.0)) -> None:
        """A static mesh from ``assets/meshes/<name>.obj`` (a display list, made once)."""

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

    def box(self, size, color=(1.0, 1.0, 1.0, 1.0)) -> None:
        """A lit box centred on the origin; ``size`` its extents (a number or x, y, z), units."""

    def cylinder(self, radius: float, length: float, color=(1.0, 1.0, 1.0, 1.0),
                 slices: int = 16) -> None:
        """A lit, capped cylinder along z, centred on the origin, units."""

    def skybox(self, texture: str, size: float) -> None:
        """A textured cube of half-size ``size`` centred on the eye, behind everything, unlit."""

    def billboard(self, position, size: float, texture: str = "glow", color=(1, 1, 1, 1)) -> None:
        """A camera-facing quad, additively blended; batched into one draw per frame.

        ``size`` is the half-width, units: the seed scales r and u to it and draws the
        quad at position +- r +- u. ``particles`` sizes mean the same.
        """

    def particles(self, positions, sizes, colors, texture: str = "glow",
                  blend: str = "add") -> None:
        """Many billboards from numpy arrays (N,3), (N,), (N,4): one array draw per texture.

        ``blend`` "add" glows (light adds up, order free); "alpha" covers what is behind
        by the particle's alpha (smoke, dust), drawn sorted back to front before the glows.
        """

    def terrain(self, field) -> None:
        """A height field, compiled once into a display list (keyed by the object).

        ``field`` has: ``heights`` (ny, nx) float32 array of z values, units;
        ``origin`` (x0, y0) of sample [0, 0]; ``cell`` the sample spacing, units
        (sample [j, i] lies at x0 + i*cell, y0 + j*cell); ``normals()`` -> (ny, nx, 3)
        float32 unit normals; ``texture`` a texture name; ``texture_repeat`` how many
        cells one texture tile spans.
        """

    def md2(self, model, frame_a: int, frame_b: int, t: float, skin: str | None = None):
        """An MD2 keyframe model morphed between two frames by t in [0, 1].

        ``model`` is the loaded model the object already holds (``game.md2``); the
        renderer uses ``model.texcoords`` (K, 2) float32, ``model.morph(a, b, t)`` ->
        (vertices (K, 3), normals (K, 3)) float32 triangle corners in engine space
        (Z up, counter-clockwise), and ``model.skin`` (a texture name) unless ``skin``
        is given. Drawn through client arrays, never glBegin per vertex.
        """

    def lines(self, points, color=(1.0, 1.0, 1.0, 1.0), loop: bool = False) -> None:
        """A polyline (paths, debug), unlit."""

    # -- open geometry: triangles and quads from numpy arrays ------------------------
    def triangles(self, vertices, normals=None, texcoords=None, colors=None, texture=None,
                  color=(1.0, 1.0, 1.0, 1.0), indices=None, static: bool = False) -> None:
        """Triangles from numpy arrays, in the current model space.

        ``vertices`` (N, 3) floats, units: each three in a row are one triangle, front
        side counter-clockwise (back faces are culled); or ``indices`` (M, 3) ints pick
        the corners. ``normals`` (N, 3) unit vectors light the triangles; without them
        they are drawn unlit. ``texcoords`` (N, 2): where each corner samples
        ``texture``, 0 to 1 across the image once (t = 0 is its bottom row).
        ``colors`` (N, 3) or (N, 4) in [0, 1]: a colour per corner (times the texture;
        when lit, the ambient and diffuse colour); without them ``color`` is used for
        all. Alpha only matters in the transparent pass (see ``blend``).
        ``static``: the arrays never change; the first call compiles them into a
        display list, kept by the identity of the arrays passed (hold on to them and
        pass the same ones every frame), and later calls only replay it.
        """

    def quads(self, vertices, normals=None, texcoords=None, colors=None, texture=None,
              color=(1.0, 1.0, 1.0, 1.0), indices=None, static: bool = False) -> None:
        """Quads from numpy arrays: as ``triangles``, four corners each (indices (M, 4)).

        The four corners of a quad should lie in one plane and make a convex shape.
        """

    # -- style: what push saves and pop restores; each frame starts from the defaults --
    def material(self, specular=(0.25, 0.25, 0.25), shininess: float = 24.0,
                 emission=(0.0, 0.0, 0.0)) -> None:
        """The surface of the lit things drawn after it (mesh, sphere, box, md2, triangles).

        ``specular`` (r, g, b) in [0, 1]: colour of the highlight (0: dull);
        ``shininess``: the Phong exponent, 0 to 128 (larger: a smaller, sharper
        highlight); ``emission`` (r, g, b) in [0, 1]: light the surface gives off by
        itself, lit or not (a sphere's own ``emission`` adds to it). The ambient and
        diffuse colour stay each primitive's ``color``. Terrain keeps a dull surface.
        """

    def blend(self, mode: str = "add") -> None:
        """How the transparent pass mixes what follows into the picture.

        ``"add"`` (the default): colour times alpha is added, a glow; the order of
        drawing does not matter. ``"alpha"``: colour times alpha over what is behind
        times (1 - alpha), smoke or glass; the world draws transparent objects back to
        front, and alpha billboards and particles are sorted back to front too (each
        texture's, drawn before the additive ones). Billboards and particles take the
        mode in the opaque pass as well; other primitives blend only in the
        transparent pass.
        """

    def texture_filter(self, texture: str, mode: str = "nearest") -> None:
        """How ``texture`` is sampled from now on, until the level is unloaded.

        ``"nearest"``: the nearest texel, no mip-maps: sharp square texels, the pixel
        look; ``"linear"``: blends the four nearest texels; ``"mipmap"`` (every
        texture's default): linear between mip-map levels, smooth at any distance.
        """

    def line_width(self, pixels: float) -> None:
        """Width of the ``lines`` drawn after it, in pixels (1 by default)."""

    # -- passes --------------------------------------------------------------------
    def begin_transparent(self) -> None:
        """Start the blended pass: depth writes off, additive blending."""

    def end_transparent(self) -> None:
        """End the blended pass."""

    # -- the HUD (screen space: pixels from the top-left corner) -------------------
    def hud_text(self, x: int, y: int, text: str, color=(1.0, 1.0, 1.0, 1.0), size: int = 18):
        """Text in the 2D overlay."""

    def hud_marker(self, world_position, color=(1.0, 0.3, 0.2, 1.0), style="bracket") -> None:
        """Mark a world position: a bracket on screen, an arrow at the edge if off-screen.

        ``style`` "reticle" (a ring with ticks), "lead" (a diamond), "hit" (a diagonal
        cross) or "dot" draws that shape instead, and nothing when the point is off screen.
        """

    def hud_rect(self, x, y, w, h, color=(0.0, 0.0, 0.0, 0.6), filled=True, width=2.0):
        """A rectangle in pixels, filled or outlined (``width`` pixels)."""

    def hud_lines(self, points, color=(1.0, 1.0, 1.0, 1.0), width=2.0, loop=False):
        """A polyline through pixel points."""

    def hud_hurt(self, source_position, strength: float) -> None:
        """The hurt flash: red edges at ``strength`` (0-1) and a wedge at the edge toward
        ``source_position`` (a world position; None: no wedge)."""

    def hud_text_size(self, text: str, size: int = 18) -> tuple[int, int]:
        """(width, height) in pixels a HUD line takes."""


class RecordingRenderer:
    """A renderer that records calls as ``(name, args)`` tuples; no GL needed.

    ``size`` is the window in pixels the HUD draws into; ``hud_info`` is what the
    play loop tells a game's HUD (``score_before``: the score of the earlier levels
    of a chain; ``overlay``: the play loop shows the result itself). Both read-only.
    """

    size = (960, 540)
    hud_info: Mapping = MappingProxyType({})

    def __init__(self, alpha: float = 1.0, eye=(0.0, 0.0, 0.0)):
        self.alpha = alpha  # interpolation alpha of this frame, in [0, 1)
        self.eye = glm.vec3(eye)  # the camera position this frame
        self.calls: list[tuple] = []

    def _rec(self, name, *args):
        self.calls.append((name, args))

    # -- the matrix stack ----------------------------------------------------------
    def push(self) -> None:
        """glPushMatrix."""
        self._rec("push")

    def pop(self) -> None:
        """glPopMatrix."""
        self._rec("pop")

    def translate(self, v) -> None:
        """Move the model space by vector ``v``."""
        self._rec("translate", glm.vec3(v))

    def rotate(self, angle: float, axis) -> None:
        """Rotate the model space by ``angle`` radians about ``axis``."""
        self._rec("rotate", angle, glm.vec3(axis))

    def rotate_quat(self, q) -> None:
        """Rotate the model space by quaternion ``q`` (model -> world)."""
        self._rec("rotate_quat", glm.quat(q))

    def scale(self, s) -> None:
        """Scale the model space by a number or a vector."""
        self._rec("scale", s)

    # -- primitives ----------------------------------------------------------------
    def mesh(self, name: str, color=(1.0, 1.0, 1.0, 1.0)) -> None:
        """A static mesh from ``assets/meshes/<name>.obj`` (a display list, made once)."""
        self._rec("mesh", name, tuple(color))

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
        self._rec("sphere", radius, texture, tuple(color), tuple(emission), inside)

    def box(self, size, color=(1.0, 1.0, 1.0, 1.0)) -> None:
        """A lit box centred on the origin; ``size`` its extents (a number or x, y, z), units."""
        self._rec("box", glm.vec3(size), tuple(color))

    def cylinder(self, radius: float, length: float, color=(1.0, 1.0, 1.0, 1.0),
                 slices: int = 16) -> None:
        """A lit, capped cylinder along z, centred on the origin, units."""
        self._rec("cylinder", float(radius), float(length), tuple(color))

    def skybox(self, texture: str, size: float) -> None:
        """A textured cube of half-size ``size`` centred on the eye, behind everything, unlit."""
        self._rec("skybox", texture, size)

    def billboard(self, position, size: float, texture: str = "glow", color=(1, 1, 1, 1)) -> None:
        """A camera-facing quad, additively blended; batched into one draw per frame.

        ``size`` is the half-width, units: the seed scales r and u to it and draws the
        quad at position +- r +- u. ``particles`` sizes mean the same.
        """
        self._rec("billboard", glm.vec3(position), size, texture, tuple(color))

    def particles(self, positions, sizes, colors, texture: str = "glow",
                  blend: str = "add") -> None:
        """Many billboards from numpy arrays (N,3), (N,), (N,4): one array draw per texture.

        ``blend`` "add" glows (light adds up, order free); "alpha" covers what is behind
        by the particle's alpha (smoke, dust), drawn sorted back to front before the glows.
        """
        self._rec("particles", len(positions), texture, blend)

    def terrain(self, field) -> None:
        """A height field, compiled once into a display list (keyed by the object).

        ``field`` has: ``heights`` (ny, nx) float32 array of z values, units;
        ``origin`` (x0, y0) of sample [0, 0]; ``cell`` the sample spacing, units
        (sample [j, i] lies at x0 + i*cell, y0 + j*cell); ``normals()`` -> (ny, nx, 3)
        float32 unit normals; ``texture`` a texture name; ``texture_repeat`` how many
        cells one texture tile spans.
        """
        self._rec("terrain", id(field))

    def md2(self, model, frame_a: int, frame_b: int, t: float, skin: str | None = None):
        """An MD2 keyframe model morphed between two frames by t in [0, 1].

        ``model`` is the loaded model the object already holds (``game.md2``); the
        renderer uses ``model.texcoords`` (K, 2) float32, ``model.morph(a, b, t)`` ->
        (vertices (K, 3), normals (K, 3)) float32 triangle corners in engine space
        (Z up, counter-clockwise), and ``model.skin`` (a texture name) unless ``skin``
        is given. Drawn through client arrays, never glBegin per vertex.
        """
        self._rec("md2", id(model), frame_a, frame_b, t, skin)

    def lines(self, points, color=(1.0, 1.0, 1.0, 1.0), loop: bool = False) -> None:
        """A polyline (paths, debug), unlit."""
        self._rec("lines", len(points), tuple(color), loop)

    # -- open geometry (see the Renderer protocol for the arrays and their units) ----
    def triangles(self, vertices, normals=None, texcoords=None, colors=None, texture=None,
                  color=(1.0, 1.0, 1.0, 1.0), indices=None, static: bool = False) -> None:
        """Triangles from numpy arrays, in the current model space."""
        self._rec("triangles", len(vertices), texture, static)

    def quads(self, vertices, normals=None, texcoords=None, colors=None, texture=None,
              color=(1.0, 1.0, 1.0, 1.0), indices=None, static: bool = False) -> None:
        """Quads from numpy arrays, in the current model space."""
        self._rec("quads", len(vertices), texture, static)

    # -- style ---------------------------------------------------------------------
    def material(self, specular=(0.25, 0.25, 0.25), shininess: float = 24.0,
                 emission=(0.0, 0.0, 0.0)) -> None:
        """The surface of the lit things drawn after it: highlight and glow."""
        self._rec("material", tuple(specular), float(shininess), tuple(emission))

    def blend(self, mode: str = "add") -> None:
        """How the transparent pass mixes what follows: "add" or "alpha"."""
        self._rec("blend", mode)

    def texture_filter(self, texture: str, mode: str = "nearest") -> None:
        """How ``texture`` is sampled from now on: "nearest", "linear" or "mipmap"."""
        self._rec("texture_filter", texture, mode)

    def line_width(self, pixels: float) -> None:
        """Width of the lines drawn after it, in pixels."""
        self._rec("line_width", float(pixels))

    # -- passes --------------------------------------------------------------------
    def begin_transparent(self) -> None:
        """Start the blended pass: depth writes off, additive blending."""
        self._rec("begin_transparent")

    def end_transparent(self) -> None:
        """End the blended pass."""
        self._rec("end_transparent")

    # -- the HUD (screen space: pixels from the top-left corner) -------------------
    def hud_text(self, x: int, y: int, text: str, color=(1.0, 1.0, 1.0, 1.0), size: int = 18):
        """Text in the 2D overlay."""
        self._rec("hud_text", x, y, text, tuple(color), size)

    def hud_marker(self, world_position, color=(1.0, 0.3, 0.2, 1.0), style="bracket") -> None:
        """Mark a world position: a bracket on screen, an arrow at the edge if off-screen.

        ``style`` "reticle", "lead", "hit" or "dot" draws that shape instead.
        """
        self._rec("hud_marker", glm.vec3(world_position), tuple(color), style)

    def hud_rect(self, x, y, w, h, color=(0.0, 0.0, 0.0, 0.6), filled=True, width=2.0):
        """A rectangle in pixels."""
        self._rec("hud_rect", x, y, w, h, tuple(color), filled)

    def hud_lines(self, points, color=(1.0, 1.0, 1.0, 1.0), width=2.0, loop=False):
        """A polyline in pixels."""
        self._rec("hud_lines", [tuple(p) for p in points], tuple(color))

    def hud_hurt(self, source_position, strength: float) -> None:
        """The hurt flash at ``strength`` (0-1), with a wedge toward ``source_position``."""
        pos = glm.vec3(source_position) if source_position is not None else None
        self._rec("hud_hurt", pos, strength)

    def hud_text_size(self, text: str, size: int = 18) -> tuple[int, int]:
        """(width, height) of a HUD line: an estimate, as there is no font here."""
        return int(len(text) * size * 0.5) + 1, int(size * 0.75)

    def names(self) -> list[str]:
        """The recorded call names, in order."""
        return [c[0] for c in self.calls]
