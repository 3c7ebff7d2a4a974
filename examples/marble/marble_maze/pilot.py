"""Marble's ``pilot`` bot and its ``state`` observation, through the public API alone.

The pilot plays any marble level with the gamepad's stick (``move_x``, ``move_y``), as
a player would. It plans on a grid of the board (cells ``CELL`` m wide): a cell is
free when the marble's centre there is over a floor, clear of every wall and bumper
by the marble's radius and ``MARGIN``, and clear of every hole by ``HOLE_MARGIN``.
A shortest path over free cells (Dijkstra, 8 neighbours) leads to the nearest gem
left, then the next, then the goal; the path is cut to the corners that see each
other, and the marble is steered through them: the wanted velocity points at the
next corner at the cruise speed (less when the corner is near, so it arrives slowly),
and the tilt is proportional to the gap between the wanted and the actual velocity.

Its seed sets its cruise speed; everything else follows from the level.
"""

from __future__ import annotations

import heapq
import math
import random

from game.api import InputState, Observation

CELL = 0.25  # m, the planning grid
MARGIN = 0.15  # m of clearance beyond the marble's radius from walls and bumpers
HOLE_MARGIN = 0.45  # m beyond a hole's rim the marble's centre keeps away
EDGE = 0.3  # m inside a floor's edge the marble's centre keeps
NEAR = 0.35  # m, a corner this close is reached
GAIN = 0.9  # axis per m/s of speed error
DECEL = 0.8  # m/s^2: the wanted speed lets the marble stop at the corner at this rate
RETRY = 30  # ticks before it plans again when no path was found
SPEED = (1.9, 2.4)  # m/s, the cruise speed between corners (seeded)
LOOK = 0.1  # m between the samples of a line-of-sight test
SIDE = 0.2  # m to each side of a straight roll that must be free too


class Board:
    """The free cells of a level's board, for the marble in it."""

    def __init__(self, world, marble):
        self.floors = world.objects_of("floor")
        r = marble.radius + MARGIN
        self.walls = [(w.lo[0] - r, w.lo[1] - r, w.hi[0] + r, w.hi[1] + r)
                      for w in world.objects_of("wall")]
        self.round = [(b.position.x, b.position.y, b.radius + r)
                      for b in world.objects_of("bumper")]
        self.round += [(h.position.x, h.position.y, h.radius + HOLE_MARGIN)
                       for h in world.objects_of("hole")]
        lo = [min(f.lo[i] for f in self.floors) for i in (0, 1)]
        hi = [max(f.hi[i] for f in self.floors) for i in (0, 1)]
        self.origin = (lo[0], lo[1])
        self.shape = (int((hi[0] - lo[0]) / CELL) + 1, int((hi[1] - lo[1]) / CELL) + 1)
        self.free = {(i, j) for i in range(self.shape[0]) for j in range(self.shape[1])
                     if self.clear(*self.point((i, j)))}

    def point(self, cell) -> tuple[float, float]:
        return (self.origin[0] + cell[0] * CELL, self.origin[1] + cell[1] * CELL)

    def cell(self, x: float, y: float) -> tuple[int, int]:
        return (round((x - self.origin[0]) / CELL), round((y - self.origin[1]) / CELL))

    def clear(self, x: float, y: float) -> bool:
        """Whether the marble's centre may be at (x, y)."""
        for px, py in ((x, y), (x - EDGE, y), (x + EDGE, y), (x, y - EDGE), (x, y + EDGE)):
            if not any(f.under(px, py) for f in self.floors):  # floors that meet are one
                return False
        if any(x0 <= x <= x1 and y0 <= y <= y1 for x0, y0, x1, y1 in self.walls):
            return False
        return not any(math.hypot(x - cx, y - cy) < cr for cx, cy, cr in self.round)

    def nearest_free(self, x: float, y: float):
        """The free cell nearest (x, y), or None on a board with none."""
        if not self.free:
            return None
        return min(self.free, key=lambda c: (math.hypot(*(a - b for a, b in zip(
            self.point(c), (x, y), strict=True))), c))

    def path(self, start, goal) -> list[tuple[float, float]] | None:
        """The corners of a shortest free path from point ``start`` to point ``goal``."""
        a, b = self.nearest_free(*start), self.nearest_free(*goal)
        if a is None or b is None:
            return None
        dist, came, todo = {a: 0.0}, {}, [(0.0, a)]
        while todo:
            d, c = heapq.heappop(todo)
            if c == b:
                break
            if d > dist[c]:
                continue
            for di in (-1, 0, 1):
                for dj in (-1, 0, 1):
                    n = (c[0] + di, c[1] + dj)
                    if n == c or n not in self.free:
                        continue
                    nd = d + math.hypot(di, dj)
                    if nd < dist.get(n, math.inf):
                        dist[n], came[n] = nd, c
                        heapq.heappush(todo, (nd, n))
        if b not in dist:
            return None
        cells = [b]
        while cells[-1] != a:
            cells.append(came[cells[-1]])
        points = [self.point(c) for c in reversed(cells)] + [goal]
        return self.corners(points)

    def sees(self, p, q) -> bool:
        """Whether the straight roll p -> q stays on free ground, ``SIDE`` m to each side
        too (the marble strays from the line a little)."""
        length = math.hypot(q[0] - p[0], q[1] - p[1])
        steps = max(1, int(length / LOOK))
        side = SIDE / length if length else 0.0
        nx, ny = (p[1] - q[1]) * side, (q[0] - p[0]) * side
        for k in range(1, steps):
            x, y = p[0] + (q[0] - p[0]) * k / steps, p[1] + (q[1] - p[1]) * k / steps
            if not (self.clear(x, y) and self.clear(x + nx, y + ny) and self.clear(x - nx, y - ny)):
                return False
        return True

    def corners(self, points) -> list[tuple[float, float]]:
        """The points that must be visited: each the farthest the one before sees."""
        out, i = [], 0
        while i < len(points) - 1:
            j = len(points) - 1
            while j > i + 1 and not self.sees(points[i], points[j]):
                j -= 1
            out.append(points[j])
            i = j
        return out


def _marble(world):
    marbles = world.objects_of("marble")
    return marbles[0] if marbles else None


def pilot(seed: int):
    """The ``pilot`` bot: a policy that collects every gem and rolls into the goal."""
    speed = random.Random(f"marble pilot {int(seed)}").uniform(*SPEED)
    plan = {"board": None, "corners": [], "target": None, "retry": -1}

    def next_target(world, marble):
        gems = world.objects_of("gem")
        here = (marble.position.x, marble.position.y)
        board = plan["board"]
        options = [(g.position.x, g.position.y) for g in gems] or [
            (g.position.x, g.position.y) for g in world.objects_of("goal")]
        best = None
        for spot in options:
            corners = board.path(here, spot)
            if corners is None:
                continue
            length = sum(math.dist(p, q) for p, q in zip([here, *corners], corners, strict=False))
            if best is None or length < best[0]:
                best = (length, spot, corners)
        plan["target"], plan["corners"] = (best[1], best[2]) if best else (None, [])

    def policy(world) -> InputState:
        marble = _marble(world)
        if marble is None or not marble.rolling:
            plan["corners"] = []  # falling: plan again from where it starts over
            return InputState()
        if plan["board"] is None:
            plan["board"] = Board(world, marble)
        target = plan["target"]
        gone = target is not None and not any(
            math.dist(target, (g.position.x, g.position.y)) < 1e-6
            for g in [*world.objects_of("gem"), *world.objects_of("goal")])
        if (not plan["corners"] and world.tick >= plan["retry"]) or gone:
            next_target(world, marble)
            plan["retry"] = world.tick + RETRY
        corners = plan["corners"]
        while corners:
            dx, dy = corners[0][0] - marble.position.x, corners[0][1] - marble.position.y
            dist = math.hypot(dx, dy)
            if dist >= NEAR or len(corners) == 1:
                break
            corners.pop(0)
        if not corners:
            return InputState()
        dx, dy = corners[0][0] - marble.position.x, corners[0][1] - marble.position.y
        dist = max(math.hypot(dx, dy), 1e-6)
        want = min(speed, math.sqrt(2.0 * DECEL * dist))
        ax = max(-1.0, min(1.0, GAIN * (dx / dist * want - marble.velocity.x)))
        ay = max(-1.0, min(1.0, GAIN * (dy / dist * want - marble.velocity.y)))
        return InputState(axes={"move_x": ax, "move_y": ay})

    return policy


def observe(world) -> dict:
    """The ``state`` observation: the marble, the board's tilt, the nearest gem and the goal."""
    marble = _marble(world)
    gems = world.objects_of("gem")
    goals = world.objects_of("goal")
    out = {"position": (0.0, 0.0), "velocity": (0.0, 0.0), "tilt": (0.0, 0.0),
           "gem": (0.0, 0.0), "goal": (0.0, 0.0), "gems": float(len(gems)), "lives": 0.0}
    if marble is None:
        return out
    x, y = marble.position.x, marble.position.y
    out.update(position=(x, y), velocity=(marble.velocity.x, marble.velocity.y),
               tilt=(marble.tilt.x, marble.tilt.y), lives=float(max(marble.lives, 0)))
    if gems:
        g = min(gems, key=lambda g: (math.hypot(g.position.x - x, g.position.y - y), g.id))
        out["gem"] = (g.position.x - x, g.position.y - y)
    if goals:
        out["goal"] = (goals[0].position.x - x, goals[0].position.y - y)
    return out


INF = math.inf
OBSERVATION = Observation({
    "position": (2, -INF, INF), "velocity": (2, -INF, INF), "tilt": (2, -INF, INF),
    "gem": (2, -INF, INF), "goal": (2, -INF, INF), "gems": (1, 0.0, INF),
    "lives": (1, 0.0, INF),
}, observe)
