"""The 2D overlay: text (``game.render.text``) in cached textures, markers, shapes.

HUD items are queued during the frame and drawn last, in pixel coordinates from
the top-left corner (glOrtho with y down), unlit, without depth test, in the order
they were queued (so a menu queued after the game's HUD covers it).

Items: ``text``; ``marker`` (a world position: a bracket, a reticle, a lead diamond,
a hit cross or a dot, or an edge arrow for a bracket off screen); ``rect`` (filled or
outlined); ``lines`` (a pixel polyline); ``hurt`` (a red vignette with a wedge at the
edge toward where the damage came from).
"""

from __future__ import annotations

import math
from collections import OrderedDict

import numpy as np
from OpenGL import GL

from game.render import load_pygame
from game.render import text as hudtext
from game.render.textures import upload

pygame = load_pygame()

TEXT_CACHE = 256  # strings kept as textures; the FPS line changes every frame
BRACKET = 14  # pixels, half-size of the on-screen marker
ARROW = 16  # pixels, length of the edge arrow
EDGE = 28  # pixels, how far from the border the edge arrow sits
SHADOW_DIV = 12  # the text shadow's offset is the font size over this, in pixels (>= 1)
SHADOW_ALPHA = 0.75  # opacity of the text shadow
RETICLE = 12  # pixels, radius of the gun reticle
LEAD = 8  # pixels, half-diagonal of the lead diamond
HIT = 10  # pixels, half-size of the hit cross
DOT = 2.5  # pixels, half-size of a dot of the throw arc
VIGNETTE = 0.18  # of the smaller window side: how deep the hurt flash reaches in
WEDGE = 70  # pixels, half-width of the hurt wedge at the edge


class Hud:
    """Queued overlay items of one frame and the text texture cache."""

    def __init__(self, renderer):
        self.renderer = renderer
        self.items: list[tuple] = []
        self.texts: OrderedDict = OrderedDict()  # (text, size) -> (tex, w, h)

    def queue(self, item) -> None:
        self.items.append(item)

    def font(self, size: int):
        return hudtext.font(size)

    def text_size(self, text: str, size: int) -> tuple[int, int]:
        """(width, height) in pixels of a HUD line, as it will be drawn."""
        return hudtext.text_size(text, size)

    def text_texture(self, text: str, size: int):
        """(texture, width, height) of white text; rows top first (t = 0 at the top)."""
        key = (text, size)
        hit = self.texts.get(key)
        if hit is not None:
            self.texts.move_to_end(key)
            return hit
        surf = hudtext.render(text, size)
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
        draw = {"text": self._text, "marker": self._marker, "rect": self._rect,
                "lines": self._lines, "hurt": self._hurt}
        k = 0
        while k < len(items):
            item = items[k]
            if item[0] == "marker" and item[3] == "dot":
                run = k + 1  # a dotted arc: its dots of one colour in one draw
                while (run < len(items) and items[run][0] == "marker"
                       and items[run][3] == "dot" and items[run][2] == item[2]):
                    run += 1
                self._dots([it[1] for it in items[k:run]], item[2])
                k = run
                continue
            draw[item[0]](*item[1:])
            k += 1
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glPopMatrix()
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glPopMatrix()
        GL.glPopAttrib()
        self.renderer.state.forget()  # its own textures, colours and switches

    def _text(self, x, y, text, color, size) -> None:
        tex, tw, th = self.text_texture(text, size)
        GL.glEnable(GL.GL_TEXTURE_2D)
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        # a dark drop shadow first, so light text stays readable over clouds and suns
        d = max(1, size // SHADOW_DIV)
        GL.glBegin(GL.GL_QUADS)  # both in one draw: a draw costs more than its pixels
        for (ox, oy), c in (((d, d), (0.0, 0.0, 0.0, SHADOW_ALPHA * color[3])), ((0, 0), color)):
            GL.glColor4f(*c)
            for u, v in ((0, 0), (1, 0), (1, 1), (0, 1)):
                GL.glTexCoord2f(u, v)
                GL.glVertex2f(x + ox + u * tw, y + oy + v * th)
        GL.glEnd()

    def _rect(self, x, y, w, h, color, filled, width) -> None:
        GL.glDisable(GL.GL_TEXTURE_2D)
        GL.glColor4f(*color)
        if filled:
            GL.glBegin(GL.GL_QUADS)
        else:
            GL.glLineWidth(width)
            GL.glBegin(GL.GL_LINE_LOOP)
        for vx, vy in ((x, y), (x + w, y), (x + w, y + h), (x, y + h)):
            GL.glVertex2f(vx, vy)
        GL.glEnd()

    def _lines(self, points, color, width, loop) -> None:
        GL.glDisable(GL.GL_TEXTURE_2D)
        GL.glColor4f(*color)
        GL.glLineWidth(width)
        GL.glBegin(GL.GL_LINE_LOOP if loop else GL.GL_LINE_STRIP)
        for vx, vy in points:
            GL.glVertex2f(vx, vy)
        GL.glEnd()

    def _shape(self, x, y, style) -> None:
        """A marker drawn on screen at (x, y) other than the bracket."""
        if style == "reticle":  # a ring with four ticks: where the guns' shots meet
            r = RETICLE
            GL.glBegin(GL.GL_LINE_LOOP)
            for i in range(24):
                a = i * math.tau / 24
                GL.glVertex2f(x + r * math.cos(a), y + r * math.sin(a))
            GL.glEnd()
            GL.glBegin(GL.GL_LINES)
            for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                GL.glVertex2f(x + dx * r * 0.5, y + dy * r * 0.5)
                GL.glVertex2f(x + dx * r * 1.5, y + dy * r * 1.5)
            GL.glEnd()
        elif style == "lead":  # a diamond: aim the reticle here to hit
            GL.glBegin(GL.GL_LINE_LOOP)
            for dx, dy in ((0, -LEAD), (LEAD, 0), (0, LEAD), (-LEAD, 0)):
                GL.glVertex2f(x + dx, y + dy)
            GL.glEnd()
        elif style == "hit":  # a diagonal cross: a shot landed
            GL.glBegin(GL.GL_LINES)
            for sx, sy in ((1, 1), (1, -1), (-1, 1), (-1, -1)):
                GL.glVertex2f(x + sx * HIT * 0.4, y + sy * HIT * 0.4)
                GL.glVertex2f(x + sx * HIT, y + sy * HIT)
            GL.glEnd()
        elif style == "dot":
            GL.glBegin(GL.GL_QUADS)
            for dx, dy in ((-DOT, -DOT), (DOT, -DOT), (DOT, DOT), (-DOT, DOT)):
                GL.glVertex2f(x + dx, y + dy)
            GL.glEnd()

    def _dots(self, projected, color) -> None:
        """Dot markers (see :meth:`_shape`) of one colour, those on screen, in one draw."""
        GL.glDisable(GL.GL_TEXTURE_2D)
        GL.glColor4f(*color)
        GL.glBegin(GL.GL_QUADS)
        for x, y, on_screen in projected:
            if on_screen:
                for dx, dy in ((-DOT, -DOT), (DOT, -DOT), (DOT, DOT), (-DOT, DOT)):
                    GL.glVertex2f(x + dx, y + dy)
        GL.glEnd()

    def _hurt(self, projected, strength) -> None:
        """Red edges fading inward; a brighter wedge on the side the damage came from."""
        w, h = self.renderer.size
        depth = VIGNETTE * min(w, h)
        a = max(0.0, min(1.0, strength))
        GL.glDisable(GL.GL_TEXTURE_2D)
        GL.glBegin(GL.GL_QUADS)
        edges = (((0, 0), (w, 0), (w - depth, depth), (depth, depth)),
                 ((w, 0), (w, h), (w - depth, h - depth), (w - depth, depth)),
                 ((w, h), (0, h), (depth, h - depth), (w - depth, h - depth)),
                 ((0, h), (0, 0), (depth, depth), (depth, h - depth)))
        for outer_a, outer_b, inner_b, inner_a in edges:
            GL.glColor4f(0.9, 0.05, 0.0, 0.45 * a)
            GL.glVertex2f(*outer_a)
            GL.glVertex2f(*outer_b)
            GL.glColor4f(0.9, 0.05, 0.0, 0.0)
            GL.glVertex2f(*inner_b)
            GL.glVertex2f(*inner_a)
        GL.glEnd()
        if projected is None:
            return
        x, y, on_screen = projected
        dx, dy = (x - w / 2, y - h / 2) if on_screen else (x, y)
        n = math.hypot(dx, dy)
        if n < 1e-6:
            return
        dx, dy = dx / n, dy / n
        tip_x, tip_y = self._edge_point(dx, dy, 0.0)
        px, py = -dy * WEDGE, dx * WEDGE
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glColor4f(1.0, 0.1, 0.0, 0.85 * a)
        GL.glVertex2f(tip_x + px, tip_y + py)
        GL.glVertex2f(tip_x - px, tip_y - py)
        GL.glColor4f(1.0, 0.1, 0.0, 0.0)
        GL.glVertex2f(tip_x - dx * depth * 1.5, tip_y - dy * depth * 1.5)
        GL.glEnd()

    def _edge_point(self, dx, dy, margin) -> tuple[float, float]:
        """Where the ray from the centre along the unit (dx, dy) meets the border less margin."""
        w, h = self.renderer.size
        sx = (w / 2 - margin) / abs(dx) if abs(dx) > 1e-9 else float("inf")
        sy = (h / 2 - margin) / abs(dy) if abs(dy) > 1e-9 else float("inf")
        k = max(0.0, min(sx, sy))
        return w / 2 + dx * k, h / 2 + dy * k

    def _marker(self, projected, color, style="bracket") -> None:
        x, y, on_screen = projected
        GL.glDisable(GL.GL_TEXTURE_2D)
        GL.glColor4f(*color)
        GL.glLineWidth(2.0)
        if style != "bracket":
            if on_screen:
                self._shape(x, y, style)
            return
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
        dx, dy = x, y  # a unit direction, y down
        tip_x, tip_y = self._edge_point(dx, dy, EDGE)
        bx, by = tip_x - dx * ARROW, tip_y - dy * ARROW  # arrow base centre
        px, py = -dy * ARROW * 0.5, dx * ARROW * 0.5
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glVertex2f(tip_x, tip_y)
        GL.glVertex2f(bx + px, by + py)
        GL.glVertex2f(bx - px, by - py)
        GL.glEnd()
