"""Levels of detail of round shapes by their error on screen, in pixels.

A software rasteriser pays for every triangle whether it covers 3 pixels or 300
(about 600 instructions each in llvmpipe's vertex and set-up stages), so a sphere
of 1,280 triangles that is a dot at 80x60 costs as much as a near one. With
``GLRenderer.sphere_error_px`` set (None, the default, draws every shape as
authored), spheres (planets, a figure's head), capped cylinders (limbs, poles) and
the sky sphere are drawn with the fewest slices and stacks whose picture stays
within that many pixels of the one asked for, and never with more than asked:

* a sphere or cylinder seen from outside: its outline is a polygon inscribed in the
  true circle; with n sides round a circle of r pixels it is at most r (1 - cos(pi
  / n)) inside it (n is ``slices`` round the axis, ``2 stacks`` across the poles);
* the sky sphere, seen from its centre: every direction lands on some facet, so its
  outline is nowhere, but the texture slides across a flat facet: a point of the
  chord that spans an angle d is seen at atan(u tan(d / 2)) where the texture puts
  it at u d / 2 (u in -1..1), and that gap times the pixels per radian is its error.

A coarser sphere changes the pixels of its rim even when its outline moves by a
tenth of a pixel, so the option is off unless asked for: Gymnasium observations
ask (``game.gym``, 0.25 px). The terrain has its own rule (a height error of
:data:`game.render.terrain.LOD_ERROR_PX`, inside a textured surface, where it is
far less visible than on an outline against the sky), always on.
"""

from __future__ import annotations

import functools
import math

SPHERE_LEVELS = ((6, 4), (8, 6), (12, 8), (16, 10), (24, 15))  # (slices, stacks), coarsest first
ROUND_LEVELS = (6, 8, 10, 12, 16, 24)  # slices of a cylinder or of the sky, coarsest first


def outline_error(radius_px: float, sides: int) -> float:
    """Pixels by which a regular polygon of ``sides`` falls inside a circle of ``radius_px``."""
    return radius_px * (1.0 - math.cos(math.pi / sides))


def sphere_detail(slices: int, stacks: int, radius_px: float,
                  error_px: float | None) -> tuple[int, int]:
    """The coarsest (slices, stacks), at most those asked for, whose outline lies within
    ``error_px`` of the circle of ``radius_px`` pixels (None: as asked)."""
    if error_px is not None:
        for s, t in SPHERE_LEVELS:
            if s >= slices and t >= stacks:
                break
            if outline_error(radius_px, min(s, 2 * t)) <= error_px:
                return s, t
    return slices, stacks


def round_detail(slices: int, radius_px: float, error_px: float | None) -> int:
    """The fewest slices, at most ``slices``, round a circle of ``radius_px`` pixels whose
    outline lies within ``error_px`` of it (a cylinder's; None: as asked)."""
    if error_px is not None:
        for s in ROUND_LEVELS:
            if s >= slices:
                break
            if outline_error(radius_px, s) <= error_px:
                return s
    return slices


@functools.cache
def facet_slide(angle: float) -> float:
    """Radians by which a texture slides across a flat facet spanning ``angle`` radians
    seen from the sphere's centre, at most (the gap between atan(u tan(d/2)) and u d/2)."""
    half = angle / 2.0
    return max(abs(math.atan(u * math.tan(half)) - u * half) for u in
               (k / 64.0 for k in range(65)))


def sky_detail(slices: int, pixels_per_radian: float,
               error_px: float | None) -> int:
    """The fewest slices, at most ``slices``, of a sky sphere round the eye whose texture
    slides at most ``error_px`` on screen (None: as asked)."""
    if error_px is not None:
        for s in ROUND_LEVELS:
            if s >= slices:
                break
            if facet_slide(2.0 * math.pi / s) * pixels_per_radian <= error_px:
                return s
    return slices
