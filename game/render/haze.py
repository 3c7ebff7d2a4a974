"""Haze over the sky in a fogged level: the sky fades into the fog at the horizon.

GL fog only reaches geometry within ``end`` of the eye; the sky sphere is drawn
without it (far beyond ``end``, fog would paint it flat), so a misty level fogged
its terrain under a clear blue sky. Here the sky is mixed with the fog colour by an
amount that models looking up through a fog layer ``FOG_LAYER`` thick: the line of
sight at elevation ``e`` runs ``FOG_LAYER / sin(e)`` through it and takes GL's
linear fog factor at that distance, so the horizon is all fog and the zenith only
shows thick fog. :func:`game.render.sky.draw_sky_sphere` puts the amount in its
vertices' alpha, at rings that follow the curve (:data:`ELEVATIONS`).
"""

from __future__ import annotations

import math

FOG_LAYER = 40.0  # m, the assumed depth of the fog layer overhead
ELEVATIONS = (-90, -10, 0, 2, 5, 9, 14, 20, 28, 38, 52, 70, 90)  # degrees, dense near 0


def haze_alpha(elevation_deg: float, start: float, end: float) -> float:
    """How much fog covers the sky at an elevation (0: clear, 1: only fog)."""
    s = math.sin(math.radians(elevation_deg))
    if s <= 1e-3:
        return 1.0
    distance = FOG_LAYER / s
    return max(0.0, min(1.0, (distance - start) / max(end - start, 1e-6)))
