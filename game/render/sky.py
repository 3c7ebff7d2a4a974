"""The sky behind everything: a cube of six textured faces or a sphere seen from inside.

Both are centred on the eye and drawn unlit and unfogged with depth writes off, so
they never hide anything; the renderer draws them first in the frame.
"""

from __future__ import annotations

from OpenGL import GL
from pyglm import glm

SKY_FACES = ("px", "nx", "py", "ny", "pz", "nz")
# each face: outward axis, then its right and up directions seen from inside
FACE_AXES = [((1, 0, 0), (0, -1, 0), (0, 0, 1)), ((-1, 0, 0), (0, 1, 0), (0, 0, 1)),
             ((0, 1, 0), (1, 0, 0), (0, 0, 1)), ((0, -1, 0), (-1, 0, 0), (0, 0, 1)),
             ((0, 0, 1), (0, -1, 0), (-1, 0, 0)), ((0, 0, -1), (0, -1, 0), (1, 0, 0))]
SKY_IN_FAR = 0.9  # the sky sphere's radius is at most this fraction of the far plane


def draw_skybox(renderer, texture: str, size: float) -> None:
    """Six faces ``<texture>_px`` ... ``_nz`` (or one texture on all six) around the eye."""
    textures = renderer.textures
    faces = [f"{texture}_{f}" for f in SKY_FACES]
    if not all(textures.exists(f) for f in faces):
        faces = [texture] * 6
    names = [renderer.texture_name(f, "clamp") for f in faces]
    GL.glPushAttrib(GL.GL_ENABLE_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glDisable(GL.GL_LIGHTING)
    GL.glDisable(GL.GL_FOG)
    GL.glDisable(GL.GL_CULL_FACE)
    GL.glDepthMask(GL.GL_FALSE)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glColor4f(1, 1, 1, 1)
    GL.glPushMatrix()
    eye = renderer.eye
    GL.glTranslatef(eye.x, eye.y, eye.z)
    # centred on the eye with depth writes off, its size only has to beat the far plane
    s = min(float(size), renderer.far / 1.8)
    for (n, right, up), tex in zip(FACE_AXES, names, strict=True):
        n, right, up = glm.vec3(n), glm.vec3(right), glm.vec3(up)
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        GL.glBegin(GL.GL_QUADS)
        for tu, tv in ((0, 0), (1, 0), (1, 1), (0, 1)):
            p = (n + right * (2 * tu - 1) + up * (2 * tv - 1)) * s
            GL.glTexCoord2f(tu, tv)
            GL.glVertex3f(p.x, p.y, p.z)
        GL.glEnd()
    GL.glPopMatrix()
    GL.glPopAttrib()
    renderer.state.forget()


def draw_sky_sphere(renderer, texture: str | None, radius: float) -> float:
    """A textured sphere seen from inside, centred on the eye, inside the far plane;
    returns the radius it was drawn at."""
    GL.glPushAttrib(GL.GL_ENABLE_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glDisable(GL.GL_FOG)
    GL.glDepthMask(GL.GL_FALSE)
    GL.glPushMatrix()
    eye = renderer.eye
    GL.glTranslatef(eye.x, eye.y, eye.z)
    renderer.state.forget()
    renderer.state.set_lighting(False)
    radius = min(float(radius), renderer.far * SKY_IN_FAR)
    renderer.sphere(radius, texture, inside=True)
    GL.glPopMatrix()
    GL.glPopAttrib()
    renderer.state.forget()
    return radius
