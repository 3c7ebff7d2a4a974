"""The raw-GL floor of ``bench scene``: the scene drawn the leanest way we could write.

No drawing interface, no game objects: one display list per sphere called under a
pushed translate and rotate with the texture and material set once per frame, and
all billboards as one client-array draw of quads made in numpy (the same maths as
game.render.billboards, written for speed). The bench hands it each frame's poses;
its figures are what the project's renderer is measured against.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from OpenGL import GL, GLU
from pyglm import glm

from game.render.textures import upload


@dataclass(frozen=True)
class SphereSpec:
    """The spheres' tessellation: radius (units), GLU slices and stacks."""

    radius: float
    slices: int
    stacks: int


class Floor:
    """The bench scene in raw PyOpenGL: the leanest per-frame loop we could write."""

    def __init__(self, size, centres, sphere: SphereSpec, texture: np.ndarray,
                 glow: np.ndarray, billboard_size: float, camera, sun, ambient, clear):
        self.size = size
        self.tex = upload(texture, "repeat", "mipmap")
        self.glow = upload(glow, "clamp", "mipmap")
        self.bb_size = float(billboard_size)
        self.sun, self.ambient, self.clear = sun, (*ambient, 1.0), (*clear, 1.0)
        quadric = GLU.gluNewQuadric()
        GLU.gluQuadricTexture(quadric, GL.GL_TRUE)
        GLU.gluQuadricNormals(quadric, GLU.GLU_SMOOTH)
        self.lists = []
        for _ in centres:  # one display list per sphere, as a hand-written loop has
            lst = GL.glGenLists(1)
            GL.glNewList(lst, GL.GL_COMPILE)
            GLU.gluSphere(quadric, sphere.radius, sphere.slices, sphere.stacks)
            GL.glEndList()
            self.lists.append(lst)
        GLU.gluDeleteQuadric(quadric)
        self.centres = [tuple(float(x) for x in c) for c in centres]
        # this frame's sphere angles (degrees), billboard positions (N, 3), colours (N, 4)
        self.frame = ([0.0] * len(centres), np.zeros((0, 3), np.float32),
                      np.zeros((0, 4), np.float32))
        w, h = size
        cam = camera
        self.proj = np.asarray(glm.perspective(math.radians(cam.fov_deg), w / h, cam.near,
                                               cam.far), np.float32).T.copy()
        self.view = np.asarray(glm.lookAt(cam.eye, cam.target, cam.up), np.float32).T.copy()
        self.eye = np.array(tuple(cam.eye), np.float32)
        self.uv = None

    def draw(self) -> None:
        """One frame: clear, matrices, light, spheres, billboards, glFinish."""
        GL.glViewport(0, 0, *self.size)
        GL.glClearColor(*self.clear)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadMatrixf(self.proj)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadMatrixf(self.view)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glEnable(GL.GL_CULL_FACE)
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, self.ambient)
        d = self.sun.position
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (d.x, d.y, d.z, 0.0))
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
        GL.glEnable(GL.GL_TEXTURE_2D)
        GL.glBindTexture(GL.GL_TEXTURE_2D, self.tex)
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT_AND_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, (0.25, 0.25, 0.25, 1.0))
        GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 24.0)
        push, pop, tr, rot, call = (GL.glPushMatrix, GL.glPopMatrix, GL.glTranslatef,
                                    GL.glRotatef, GL.glCallList)
        angles, bb_pos, _ = self.frame
        for lst, (x, y, z), angle in zip(self.lists, self.centres, angles, strict=True):
            push()
            tr(x, y, z)
            rot(angle, 0.0, 0.0, 1.0)
            call(lst)
            pop()
        if len(bb_pos):
            self.draw_billboards()
        GL.glFinish()

    def draw_billboards(self) -> None:
        _, pos, colors = self.frame
        size = self.bb_size
        n = len(pos)
        w = self.eye - pos  # each quad faces the eye (r = w x up, u = r x w)
        r = np.empty_like(w)
        r[:, 0], r[:, 1], r[:, 2] = w[:, 1], -w[:, 0], 0.0
        r *= (size / np.sqrt((r * r).sum(1)))[:, None]
        u = np.empty_like(w)
        u[:, 0] = r[:, 1] * w[:, 2]
        u[:, 1] = -r[:, 0] * w[:, 2]
        u[:, 2] = r[:, 0] * w[:, 1] - r[:, 1] * w[:, 0]
        u *= (size / np.sqrt((u * u).sum(1)))[:, None]
        verts = np.empty((n, 4, 3), np.float32)
        verts[:, 0] = pos - r - u
        verts[:, 1] = pos + r - u
        verts[:, 2] = pos + r + u
        verts[:, 3] = pos - r + u
        if self.uv is None or len(self.uv) != 4 * n:
            self.uv = np.tile(np.array([[0, 0], [1, 0], [1, 1], [0, 1]], np.float32), (n, 1))
        cols = np.repeat(colors, 4, axis=0)
        GL.glDisable(GL.GL_LIGHTING)
        GL.glDisable(GL.GL_CULL_FACE)
        GL.glDepthMask(GL.GL_FALSE)
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE)
        GL.glBindTexture(GL.GL_TEXTURE_2D, self.glow)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glEnableClientState(GL.GL_COLOR_ARRAY)
        GL.glVertexPointer(3, GL.GL_FLOAT, 0, verts)
        GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, self.uv)
        GL.glColorPointer(4, GL.GL_FLOAT, 0, cols)
        GL.glDrawArrays(GL.GL_QUADS, 0, 4 * n)
        GL.glDisableClientState(GL.GL_COLOR_ARRAY)
        GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
        GL.glDisable(GL.GL_BLEND)
        GL.glDepthMask(GL.GL_TRUE)
        GL.glEnable(GL.GL_CULL_FACE)  # leave GL as the renderer expects it
        GL.glEnable(GL.GL_LIGHTING)

    def close(self) -> None:
        for lst in self.lists:
            GL.glDeleteLists(lst, 1)
        GL.glDeleteTextures([self.tex, self.glow])
