"""Haze over the sky in a fogged level: the sky fades into the fog at the horizon.

GL fog only reaches geometry within ``end`` of the eye; the sky sphere is drawn
without it (far beyond ``end``, fog would paint it flat), so a misty level fogged
its terrain under a clear blue sky. Here a dome around the eye is drawn over the
sky, before the world, in the fog colour with an alpha that models looking up
through a fog layer ``FOG_LAYER`` thick: the line of sight at elevation ``e`` runs
``FOG_LAYER / sin(e)`` through it and takes GL's linear fog factor at that distance,
so the horizon is all fog and the zenith only shows thick fog.
"""

from __future__ import annotations

import math

from OpenGL import GL

FOG_LAYER = 40.0  # m, the assumed depth of the fog layer overhead
ELEVATIONS = (-90, -10, 0, 2, 5, 9, 14, 20, 28, 38, 52, 70, 90)  # degrees, dome rings
SEGMENTS = 24  # around the dome


def haze_alpha(elevation_deg: float, start: float, end: float) -> float:
    """How much fog covers the sky at an elevation (0: clear, 1: only fog)."""
    s = math.sin(math.radians(elevation_deg))
    if s <= 1e-3:
        return 1.0
    distance = FOG_LAYER / s
    return max(0.0, min(1.0, (distance - start) / max(end - start, 1e-6)))


def _dome(rr: float, color, start: float, end: float) -> None:
    """The dome's quad strips around the origin (compiled into a display list)."""
    r, g, b = color
    for lo, hi in zip(ELEVATIONS, ELEVATIONS[1:], strict=False):
        GL.glBegin(GL.GL_QUAD_STRIP)
        for i in range(SEGMENTS + 1):
            a = 2 * math.pi * i / SEGMENTS
            for e in (lo, hi):
                c = math.cos(math.radians(e))
                GL.glColor4f(r, g, b, haze_alpha(e, start, end))
                GL.glVertex3f(rr * c * math.cos(a), rr * c * math.sin(a),
                              rr * math.sin(math.radians(e)))
        GL.glEnd()


def draw_haze(renderer, radius: float, fog) -> None:
    """The haze dome, centred on the eye, inside a sky of ``radius``; depth writes off.

    ``fog`` is a :class:`game.core.draw.Fog`. The dome's 600 vertices are compiled
    once per radius and fog into a display list (drawn vertex by vertex from Python
    they cost about 2 ms a frame).
    """
    color = tuple(float(c) for c in tuple(fog.color)[:3])
    start, end = float(fog.start), float(fog.end)
    rr = radius * 0.98  # just inside the sky sphere
    lst = renderer.lists.get(("haze", rr, color, start, end),
                             lambda: _dome(rr, color, start, end))
    eye = renderer.eye
    GL.glPushAttrib(GL.GL_ENABLE_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_COLOR_BUFFER_BIT)
    GL.glDisable(GL.GL_LIGHTING)
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glDisable(GL.GL_FOG)
    GL.glDisable(GL.GL_CULL_FACE)
    GL.glDepthMask(GL.GL_FALSE)
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    GL.glPushMatrix()
    GL.glTranslatef(eye.x, eye.y, eye.z)
    GL.glCallList(lst)
    GL.glPopMatrix()
    GL.glPopAttrib()
    renderer.state.forget()  # colours, switches and the blend function changed
