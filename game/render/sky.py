"""The sky behind everything: a cube of six textured faces or a sphere seen from inside.

Both are centred on the eye and drawn unlit and unfogged with depth writes off, so
they never hide anything; the renderer draws them after the opaque objects at the
far end of the depth range, where they fill only what nothing covers.
"""

from __future__ import annotations

import math

import numpy as np
from OpenGL import GL
from pyglm import glm

from game.render import rawgl
from game.render.detail import sky_detail
from game.render.geometry import checked_arrays, draw_arrays
from game.render.glstate import as4, load_matrix
from game.render.haze import ELEVATIONS, haze_alpha

SKY_FACES = ("px", "nx", "py", "ny", "pz", "nz")
# each face: outward axis, then its right and up directions seen from inside
FACE_AXES = [((1, 0, 0), (0, -1, 0), (0, 0, 1)), ((-1, 0, 0), (0, 1, 0), (0, 0, 1)),
             ((0, 1, 0), (1, 0, 0), (0, 0, 1)), ((0, -1, 0), (-1, 0, 0), (0, 0, 1)),
             ((0, 0, 1), (0, -1, 0), (-1, 0, 0)), ((0, 0, -1), (0, -1, 0), (1, 0, 0))]
SKY_IN_FAR = 0.9  # the sky sphere's radius is at most this fraction of the far plane


def draw_skybox(renderer, texture: str, size: float) -> None:
    """Six faces ``<texture>_px`` ... ``_nz`` (or one texture on all six) around the eye.

    The faces are one display list per set of texture names and size (the eye's
    translation stays outside it), so a frame pays one glCallList, not 24 vertices
    sent from Python.
    """
    textures = renderer.textures
    faces = [f"{texture}_{f}" for f in SKY_FACES]
    if not all(textures.exists(f) for f in faces):
        faces = [texture] * 6
    names = tuple(renderer.texture_name(f, "clamp") for f in faces)
    # centred on the eye with depth writes off, its size only has to beat the far plane
    s = min(float(size), renderer.far / 1.8)
    lst = renderer.lists.get(("skybox", names, s), lambda: _compile_skybox(names, s))
    rawgl.glPushAttrib(GL.GL_ENABLE_BIT | GL.GL_DEPTH_BUFFER_BIT)
    rawgl.glDisable(GL.GL_LIGHTING)
    rawgl.glDisable(GL.GL_FOG)
    rawgl.glDisable(GL.GL_CULL_FACE)
    rawgl.glDepthMask(GL.GL_FALSE)
    rawgl.glEnable(GL.GL_TEXTURE_2D)
    rawgl.glColor4f(1, 1, 1, 1)
    rawgl.glPushMatrix()
    load_matrix(glm.translate(renderer.view, renderer.eye))
    rawgl.glCallList(lst)
    rawgl.glPopMatrix()
    rawgl.glPopAttrib()
    renderer.state.forget()


def _compile_skybox(names, s: float) -> None:
    """The six faces of half-size ``s`` round the origin, each with its texture bound."""
    for (n, right, up), tex in zip(FACE_AXES, names, strict=True):
        n, right, up = glm.vec3(n), glm.vec3(right), glm.vec3(up)
        rawgl.glBindTexture(GL.GL_TEXTURE_2D, tex)
        GL.glBegin(GL.GL_QUADS)
        for tu, tv in ((0, 0), (1, 0), (1, 1), (0, 1)):
            p = (n + right * (2 * tu - 1) + up * (2 * tv - 1)) * s
            GL.glTexCoord2f(tu, tv)
            GL.glVertex3f(p.x, p.y, p.z)
        GL.glEnd()


SLICES = 32  # segments around the sky sphere, at most (fewer where they look the same)
STACK_DEG = 9  # degrees between its rings (GLU's 20 stacks), plus the haze's own rings


def sky_rings(fogged: bool) -> list[float]:
    """The elevations, in degrees from -90 to 90, of the sky sphere's rings."""
    rings = set(range(-90, 91, STACK_DEG))
    if fogged:
        rings |= set(ELEVATIONS)
    return sorted(float(e) for e in rings)


def sky_arrays(fog, textured: bool = True,
               slices: int = SLICES) -> tuple[np.ndarray, ...] | None:
    """Vertices (unit sphere), texture coordinates, colours and quads of the sky.

    The texture is laid on as on a GLU sphere seen from inside: s runs once around
    from +y toward +x, t from the nadir (0) to the zenith (1). A colour's alpha is how
    much fog covers the sky at its ring (:func:`game.render.haze.haze_alpha`; 0 with
    no fog); an untextured sky is white hazed into the fog colour, opaque. In fog the
    rings under the lowest one that is all fog are left out; None when all are.
    """
    rings = np.radians(np.array(sky_rings(fog is not None)))
    alpha = np.zeros(len(rings))
    if fog is not None:
        start, end = float(fog.start), float(fog.end)
        alpha = np.array([haze_alpha(math.degrees(x), start, end) for x in rings])
        # Below the last ring that is all fog the sky is the fog colour, which the
        # frame is cleared to (GLRenderer.draw_frame): drawing it would change no pixel.
        clear = np.flatnonzero(alpha < 1.0)
        first = max(0, int(clear[0]) - 1) if len(clear) else len(rings)
        rings, alpha = rings[first:], alpha[first:]
        if len(rings) < 2:
            return None
    theta = np.linspace(0.0, 2.0 * math.pi, slices + 1)
    e, a = np.meshgrid(rings, theta, indexing="ij")  # (rings, slices + 1)
    verts = np.stack([np.cos(e) * np.sin(a), np.cos(e) * np.cos(a), np.sin(e)], -1)
    tex = np.stack([a / (2.0 * math.pi), e / math.pi + 0.5], -1)
    colors = np.ones((len(rings), slices + 1, 4))
    if textured:
        colors[..., 3] = alpha[:, None]
    elif fog is not None:
        fog_rgb = np.array(tuple(fog.color)[:3], float)
        colors[..., :3] = 1.0 + (fog_rgb - 1.0) * alpha[:, None, None]
    w = slices + 1
    lo = (np.arange(len(rings) - 1)[:, None] * w + np.arange(slices)[None, :]).ravel()
    quads = np.stack([lo, lo + 1, lo + w + 1, lo + w], 1)
    return (verts.reshape(-1, 3), tex.reshape(-1, 2), colors.reshape(-1, 4),
            quads.astype(np.uint32))


def sky_filter(renderer, texture: str) -> str:
    """"linear" when the sky's texture is magnified on screen (the usual case: a
    panorama stretched over the view), else "mipmap": sampling without mipmaps is
    the same picture for less work per pixel, and the sky fills much of the screen."""
    size = renderer.textures.size(texture)
    if size is None:  # not loaded yet: load it as it will usually be wanted
        renderer.texture_name(texture, "repeat", "linear")
        size = renderer.textures.size(texture)
    texels = size[0] / (2.0 * math.pi)  # per radian around
    pixels = renderer.size[1] / 2.0 * float(renderer.proj[1][1])  # per radian at the centre
    return "linear" if texels <= pixels else "mipmap"


def draw_sky_sphere(renderer, texture: str | None, radius: float, fog=None) -> float:
    """A textured sphere seen from inside, centred on the eye, inside the far plane,
    hazed toward the fog colour when ``fog`` is given; returns the radius drawn at.

    The haze (:mod:`game.render.haze`) is mixed in by the texture environment as the
    sky is drawn (GL_COMBINE: fog colour * a + sky * (1 - a), with a the vertex
    alpha), the same picture as a fog-coloured dome blended over it in a second pass.
    """
    textured = bool(texture)
    # as few slices as keep the texture within the renderer's error bound
    slices = sky_detail(SLICES, renderer.size[1] / 2.0 * float(renderer.proj[1][1]),
                        renderer.sphere_error_px)
    key = ("sky", textured, slices, None if fog is None else
           (float(fog.start), float(fog.end), tuple(float(c) for c in tuple(fog.color)[:3])))
    lst = renderer.lists.get(key, lambda: _compile_sky(fog, textured, slices))
    rawgl.glPushAttrib(GL.GL_ENABLE_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_TEXTURE_BIT)
    rawgl.glDisable(GL.GL_FOG)
    rawgl.glDisable(GL.GL_CULL_FACE)
    rawgl.glDepthMask(GL.GL_FALSE)
    st = renderer.state
    st.forget()
    st.set_lighting(False)
    st.set_blend(None)
    if texture:
        st.bind(renderer.texture_name(texture, "repeat", sky_filter(renderer, texture)))
    else:
        st.bind(0)
    rawgl.glColor4f(1.0, 1.0, 1.0, 1.0)  # a sky without haze takes the current colour
    rawgl.glPushMatrix()
    radius = min(float(radius), renderer.far * SKY_IN_FAR)
    load_matrix(glm.scale(glm.translate(renderer.view, renderer.eye), glm.vec3(radius)))
    rawgl.glCallList(lst)
    rawgl.glPopMatrix()
    rawgl.glPopAttrib()
    st.forget()
    return radius


def haze_combine(fog) -> None:
    """The texture environment that mixes the fog colour into the sky by the vertex
    alpha (compiled into the sky's list; the attribute pop round it undoes it)."""
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_COMBINE)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_COMBINE_RGB, GL.GL_INTERPOLATE)
    for k, (src, op) in enumerate(((GL.GL_CONSTANT, GL.GL_SRC_COLOR),
                                   (GL.GL_TEXTURE, GL.GL_SRC_COLOR),
                                   (GL.GL_PRIMARY_COLOR, GL.GL_SRC_ALPHA))):
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_SOURCE0_RGB + k, src)
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_OPERAND0_RGB + k, op)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_COMBINE_ALPHA, GL.GL_REPLACE)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_SOURCE0_ALPHA, GL.GL_TEXTURE)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_OPERAND0_ALPHA, GL.GL_SRC_ALPHA)
    GL.glTexEnvfv(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_COLOR, as4(fog.color))


def _compile_sky(fog, textured: bool, slices: int) -> None:
    """The sky's draw, inside its display list (an empty list for a sky all fog)."""
    arrays = sky_arrays(fog, textured, slices)
    if arrays is None:
        return
    if fog is not None and textured:
        haze_combine(fog)
    verts, tex, colors, quads = arrays
    colors = None if fog is None else colors  # without haze: white, the current colour
    draw_arrays(4, *checked_arrays(4, verts, None, tex if textured else None, colors, quads))
