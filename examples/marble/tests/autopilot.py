"""A test pilot: tilts the board through a list of waypoints, reading the marble each step.

It plays through the plugin's LevelRun as a player would, with the gamepad axes;
the axes it sets are recorded, so ``run.save_inputs`` writes a replay of the win.
"""

from __future__ import annotations

import math

SPEED = 2.2  # m/s, cruise speed between waypoints
NEAR = 0.35  # m, a waypoint this close is reached
GAIN = 0.9  # axis per m/s of speed error
BRAKE = 1.2  # 1/s: the wanted speed is at most this times the distance left


def fly(run, waypoints, max_ticks: int = 60 * 90) -> int:
    """Steer the marble named "player" through ``waypoints``; returns the steps taken."""
    marble = run.find("player")
    points = list(waypoints)
    start = run.tick
    while points and run.tick - start < max_ticks and run.outcome == "running":
        tx, ty = points[0]
        dx, dy = tx - marble.position.x, ty - marble.position.y
        dist = math.hypot(dx, dy)
        if dist < NEAR:
            points.pop(0)
            continue
        speed = min(SPEED, BRAKE * dist)
        want_x, want_y = dx / dist * speed, dy / dist * speed
        ax = max(-1.0, min(1.0, GAIN * (want_x - marble.velocity.x)))
        ay = max(-1.0, min(1.0, GAIN * (want_y - marble.velocity.y)))
        run.set_axes(move_x=ax, move_y=ay).step(1)
    run.set_axes(move_x=0.0, move_y=0.0)
    return run.tick - start


LEVEL1 = [(-4.0, 3.5), (-1.2, 3.4), (-1.2, -3.5), (0.0, -3.5), (4.0, -3.5), (3.0, -2.5),
          (3.0, 3.6), (4.2, 3.6)]
LEVEL2 = [(-6.0, 3.0), (-5.0, 0.0), (-1.0, 0.0), (3.0, 0.0), (3.5, 3.0), (6.5, 3.0),
          (9.5, 4.0), (9.5, 2.0), (9.5, -1.0), (9.5, -4.0), (6.5, -4.0), (3.2, -3.8)]
