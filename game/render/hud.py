"""The 2D overlay: text rendered by pygame.font into cached textures, and markers.

HUD items are queued during the frame and drawn last, in pixel coordinates from
the top-left corner (glOrtho with y down), unlit, without depth test.
"""

from __future__ import annotations

from collections import OrderedDict

import numpy as np
import pygame
from OpenGL import GL

from game.render.textures import upload

TEXT_CACHE = 256  # strings kept as textures; the FPS line changes every frame
BRACKET = 14  # pixels, half-size of the on-screen marker
ARROW = 16  # pixels, length of the edge arrow
EDGE = 28  # pixels, how far from the border the edge arrow sits
SHADOW_DIV = 12  # the text shadow's offset is the font size over this, in pixels (>= 1)
SHADOW_ALPHA = 0.75  # opacity of the text shadow


class Hud:
    """Queued overlay items of one frame and the text texture cache."""

    def __init__(self, renderer):
        self.renderer = renderer
        self.items: list[tuple] = []
        self.fonts: dict[int, pygame.font.Font] = {}
        self.texts: OrderedDict = OrderedDict()  # (text, size) -> (tex, w, h)

    def queue(self, item) -> None:
        self.items.append(item)

    def font(self, size: int):
        if size not in self.fonts:
            if not pygame.font.get_init():
                pygame.font.init()
            self.fonts[size] = pygame.font.Font(None, size)
        return self.fonts[size]

    def text_texture(self, text: str, size: int):
        """(texture, width, height) of white text; rows top first (t = 0 at the top)."""
        key = (text, size)
        hit = self.texts.get(key)
        if hit is not None:
            self.texts.move_to_end(key)
            return hit
        surf = self.font(size).render(text or " ", True, (255, 255, 255))
        w, h = surf.get_size()
        pixels = np.frombuffer(pygame.image.tobytes(surf, "RGBA", False), np.uint8)
        tex = upload(pixels.reshape(h, w, 4), "clamp", "linear")
        self.texts[key] = (tex, w, h)
        if len(self.texts) > TEXT_CACHE:
            old, _, _ = self.texts.popitem(last=False)[1]
            GL.glDeleteTextures([old])
        return self.texts[key]

    def release(self) -> None:
        if self.texts:
            GL.glDeleteTextures([t[0] for t in self.texts.values()])
        self.texts = OrderedDict()

    def draw(self) -> None:
        items, self.items = self.items, []
        if not items:
            return
        w, h = self.renderer.size
        GL.glPushAttrib(
            GL.GL_ENABLE_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_COLOR_BUFFER_BIT | GL.GL_LINE_BIT
        )
        GL.glDisable(GL.GL_LIGHTING)
        GL.glDisable(GL.GL_DEPTH_TEST)
        GL.glDisable(GL.GL_CULL_FACE)
        GL.glDisable(GL.GL_FOG)
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glPushMatrix()
        GL.glLoadIdentity()
        GL.glOrtho(0, w, h, 0, -1, 1)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glPushMatrix()
        GL.glLoadIdentity()
        for item in items:
            if item[0] == "text":
                self._text(*item[1:])
            else:
                self._marker(*item[1:])
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glPopMatrix()
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glPopMatrix()
        GL.glPopAttrib()

    def _text(self, x, y, text, color, size) -> None:
        tex, tw, th = self.text_texture(text, size)
        GL.glEnable(GL.GL_TEXTURE_2D)
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        # a dark drop shadow first, so light text stays readable over clouds and suns
        d = max(1, size // SHADOW_DIV)
        for (ox, oy), c in (((d, d), (0.0, 0.0, 0.0, SHADOW_ALPHA * color[3])), ((0, 0), color)):
            GL.glColor4f(*c)
            GL.glBegin(GL.GL_QUADS)
            for u, v in ((0, 0), (1, 0), (1, 1), (0, 1)):
                GL.glTexCoord2f(u, v)
                GL.glVertex2f(x + ox + u * tw, y + oy + v * th)
            GL.glEnd()

    def _marker(self, projected, color) -> None:
        x, y, on_screen = projected
        GL.glDisable(GL.GL_TEXTURE_2D)
        GL.glColor4f(*color)
        GL.glLineWidth(2.0)
        if on_screen:
            b, c = BRACKET, BRACKET // 2  # half-size, corner leg length
            GL.glBegin(GL.GL_LINES)
            for sx in (-1, 1):
                for sy in (-1, 1):
                    cx, cy = x + sx * b, y + sy * b
                    GL.glVertex2f(cx, cy)
                    GL.glVertex2f(cx - sx * c, cy)
                    GL.glVertex2f(cx, cy)
                    GL.glVertex2f(cx, cy - sy * c)
            GL.glEnd()
            return
        w, h = self.renderer.size
        dx, dy = x, y  # a unit direction, y down
        # walk from the centre along the direction to the border, minus a margin
        sx = (w / 2 - EDGE) / abs(dx) if abs(dx) > 1e-9 else float("inf")
        sy = (h / 2 - EDGE) / abs(dy) if abs(dy) > 1e-9 else float("inf")
        k = max(0.0, min(sx, sy))
        tip_x, tip_y = w / 2 + dx * k, h / 2 + dy * k
        bx, by = tip_x - dx * ARROW, tip_y - dy * ARROW  # arrow base centre
        px, py = -dy * ARROW * 0.5, dx * ARROW * 0.5
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glVertex2f(tip_x, tip_y)
        GL.glVertex2f(bx + px, by + py)
        GL.glVertex2f(bx - px, by - py)
        GL.glEnd()
