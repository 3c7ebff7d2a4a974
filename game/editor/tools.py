"""Editor helpers with no window: the grid's step and snapping, label placement, and
starting the game for a play-test."""

from __future__ import annotations

import math
import subprocess

import pygame

GRID_PX = 40  # pixels at least between grid lines; snapping uses the same step


def grid_step(scale: float) -> float:
    """The grid's step in units at ``scale`` pixels per unit: a power of ten."""
    return 10 ** math.ceil(math.log10(GRID_PX / scale))


def snap(value: float, step: float) -> float:
    return round(value / step) * step + 0.0  # + 0.0: no -0.0 in the file


def place_labels(boxes, sizes) -> list:
    """Label rectangles beside circles, overlapping no other label and no other circle;
    None where no spot is free.

    ``boxes`` are (x, y, r) circles in pixels, ``sizes`` the labels' (w, h); labels
    are placed in the given order (the selection first, so it always gets one). The
    spots tried: right, left, above, below.
    """
    circles = [pygame.Rect(round(x - r), round(y - r), round(2 * r), round(2 * r))
               for x, y, r in boxes]
    placed, out = [], []
    for i, ((x, y, r), (w, h)) in enumerate(zip(boxes, sizes, strict=True)):
        others = circles[:i] + circles[i + 1:]
        spots = ((x + r + 3, y - h / 2), (x - r - 3 - w, y - h / 2),
                 (x - w / 2, y - r - 2 - h), (x - w / 2, y + r + 2))
        for sx, sy in spots:
            rect = pygame.Rect(round(sx), round(sy), w, h)
            if rect.collidelist(placed) < 0 and rect.collidelist(others) < 0:
                placed.append(rect)
                out.append(rect)
                break
        else:
            out.append(None)
    return out


def run_game(command: list[str], stop=None) -> int:
    """Run the game as its own process (its GL window beside this 2D one); wait for it.

    ``stop`` (a :class:`~game.ui.signals.StopSignals`) passes a SIGTERM or SIGINT the
    editor gets on to the game, so that both end."""
    try:
        with subprocess.Popen(command) as proc:
            if stop is not None:
                stop.forward(proc)
            return proc.wait()
    except OSError:
        return 127
