"""A 2D camera: a window on the world (centre, scale) mapped to a viewport on screen.

As in the seed's 2D editor: world -> screen is the window-to-viewport transform,
and ``screen_to_world`` is its inverse, used to turn mouse positions into world
coordinates. World +Y is up; screen y grows downward.
"""

from __future__ import annotations

MIN_SCALE = 1e-3  # pixels per unit; zoomed out as far as this
MAX_SCALE = 1e3  # pixels per unit; zoomed in as far as this
MIN_FIT_SPAN = 40.0  # units; fitting an empty or one-object level still shows its ground


class Camera2D:
    """Window centre ``(cx, cy)`` in world units, ``scale`` pixels per unit, viewport rect."""

    def __init__(self, viewport=(0, 0, 800, 600), center=(0.0, 0.0), scale=4.0):
        self.viewport = tuple(int(v) for v in viewport)  # x, y, width, height in pixels
        self.cx, self.cy = float(center[0]), float(center[1])
        self.scale = float(scale)

    @property
    def window(self) -> tuple[float, float, float, float]:
        """The world rectangle shown: (xmin, ymin, xmax, ymax)."""
        _, _, w, h = self.viewport
        hw, hh = w / 2 / self.scale, h / 2 / self.scale
        return self.cx - hw, self.cy - hh, self.cx + hw, self.cy + hh

    def world_to_screen(self, x: float, y: float) -> tuple[float, float]:
        vx, vy, w, h = self.viewport
        return vx + w / 2 + (x - self.cx) * self.scale, vy + h / 2 - (y - self.cy) * self.scale

    def screen_to_world(self, sx: float, sy: float) -> tuple[float, float]:
        """The inverse of :meth:`world_to_screen`."""
        vx, vy, w, h = self.viewport
        return self.cx + (sx - vx - w / 2) / self.scale, self.cy - (sy - vy - h / 2) / self.scale

    def contains(self, sx: float, sy: float) -> bool:
        vx, vy, w, h = self.viewport
        return vx <= sx < vx + w and vy <= sy < vy + h

    def pan(self, dx_pixels: float, dy_pixels: float) -> None:
        """Move the view with the mouse: the world follows the pointer."""
        self.cx -= dx_pixels / self.scale
        self.cy += dy_pixels / self.scale

    def zoom_at(self, sx: float, sy: float, factor: float) -> None:
        """Zoom by ``factor`` keeping the world point under (sx, sy) where it is."""
        wx, wy = self.screen_to_world(sx, sy)
        self.scale = min(max(self.scale * factor, MIN_SCALE), MAX_SCALE)
        nx, ny = self.screen_to_world(sx, sy)
        self.cx += wx - nx
        self.cy += wy - ny

    def fit(self, xmin: float, ymin: float, xmax: float, ymax: float, margin=0.1) -> None:
        """Show the rectangle, with ``margin`` (a fraction) around it."""
        _, _, w, h = self.viewport
        self.cx, self.cy = (xmin + xmax) / 2, (ymin + ymax) / 2
        span_x = max(xmax - xmin, MIN_FIT_SPAN) * (1 + 2 * margin)
        span_y = max(ymax - ymin, MIN_FIT_SPAN) * (1 + 2 * margin)
        self.scale = min(max(min(w / span_x, h / span_y), MIN_SCALE), MAX_SCALE)
