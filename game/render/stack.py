"""The model matrix stack of the drawing interface, kept in PyGLM and sent to GL lazily.

Objects describe themselves with ``push``, ``translate``, ``rotate``, ... around
their draws; a figure of seventeen parts makes about a hundred such calls a frame.
Each used to be a GL call as well (glPushMatrix, glTranslatef, ...): a ctypes call,
PyOpenGL's error check and Mesa's matrix work, though most of what a figure draws
is queued (``game.render.shapebatch``, ``game.render.md2batch``) and never reads
GL's matrix at all. Here the stack lives in PyGLM alone (``model``, the model
matrix, world from model) and GL's model-view matrix is loaded with ``view *
model`` only when something is drawn at once (:meth:`MatrixStack.load_model`), and
only when it changed since it was last loaded.

A mixin of :class:`game.render.renderer.GLRenderer`, which provides ``view`` and
``_style``. Code that draws with GL's matrix calls ``load_model()`` first; code
that changes GL's model-view matrix and does not restore it (the sky, centred on
the eye) calls ``matrix_changed()`` after.
"""

from __future__ import annotations

from pyglm import glm

from game.render.glstate import load_matrix

IDENTITY = glm.mat4(1.0)  # the model matrix of world space (shared: never changed in place)


class MatrixStack:
    """``push``/``pop``/``translate``/``rotate``/``rotate_quat``/``scale`` in PyGLM."""

    def reset_model(self) -> None:
        """An empty stack and the identity model matrix (GL holds the view alone)."""
        self.model = IDENTITY  # the model matrix: world from model space
        self._identity = True  # the model matrix is the identity: billboards skip it
        self._stack: list[tuple] = []  # (model, identity, style) saved by push
        self._gl_model = self.model  # what GL's model-view is view * of (None: unknown)

    def load_model(self, m: glm.mat4 | None = None) -> None:
        """GL's model-view matrix = view * ``m`` (the model matrix by default), unless
        it is that already (matrices are never changed in place, so ``is`` tells)."""
        if m is None:
            m = self.model
        if m is not self._gl_model:
            load_matrix(self.view * m)
            self._gl_model = m

    def matrix_changed(self) -> None:
        """GL's model-view matrix was changed behind the stack's back."""
        self._gl_model = None

    def push(self) -> None:
        """Save the model matrix; the style (material, blend mode, line width) is saved too."""
        self._stack.append((self.model, self._identity, self._style))

    def pop(self) -> None:
        """Back to the model matrix and style saved by the matching push."""
        if self._stack:
            self.model, self._identity, self._style = self._stack.pop()
        else:
            self.model, self._identity = IDENTITY, True

    def translate(self, v) -> None:
        """Move the model space by vector ``v``."""
        self.model = glm.translate(self.model, v if type(v) is glm.vec3 else glm.vec3(v))
        self._identity = False

    def rotate(self, angle: float, axis) -> None:
        """Rotate the model space by ``angle`` radians about ``axis``."""
        self.model = glm.rotate(self.model, float(angle),
                                axis if type(axis) is glm.vec3 else glm.vec3(axis))
        self._identity = False

    def rotate_quat(self, q) -> None:
        """Rotate the model space by quaternion ``q`` (model -> world)."""
        self.model = self.model * glm.mat4_cast(q if type(q) is glm.quat else glm.quat(q))
        self._identity = False

    def scale(self, s) -> None:
        """Scale the model space by a number or a vector."""
        v = glm.vec3(s) if not isinstance(s, int | float) else glm.vec3(float(s))
        self.model = glm.scale(self.model, v)
        self._identity = False

    def model_scale(self, m: glm.mat4 | None = None) -> float:
        """The largest factor by which matrix ``m`` (the model matrix) stretches a length."""
        if m is None:
            m = self.model
        return max(glm.length(glm.vec3(m[0])), glm.length(glm.vec3(m[1])),
                   glm.length(glm.vec3(m[2])))


__all__ = ["MatrixStack"]
