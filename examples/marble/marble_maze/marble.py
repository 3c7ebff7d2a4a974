"""``marble``: the player's ball, rolled by tilting the board.

The arrow keys (or WASD, or the left stick) tilt the board up to ``max_tilt_deg``;
the tilt follows the keys at ``tilt_rate_deg`` per second, so a tap is a nudge. A
solid ball rolling without slipping down a slope of angle a accelerates at
5/7 g sin(a) (the rest of gravity's pull spins it up), and rolling resistance
takes ``drag`` of its speed per second.

It bounces off walls and bumpers (``bounce`` of the speed into the wall is kept):
the step is cut into pieces no longer than a quarter of the radius, so no speed
tunnels through a thin wall. Over a hole, or off every floor, it falls (event
``fell``) for ``FALL_TIME`` seconds, loses a life and starts again where the level
put it (event ``respawned``) until it has none left.

It is also the viewer: the camera looks down at it from behind (``view(alpha)``).
"""

from __future__ import annotations

import math

from pydantic import Field
from pyglm import glm

from game.api import Coord, GameObject, ObjectParams, View

Z = glm.vec3(0.0, 0.0, 1.0)
ROLL = 5.0 / 7.0  # share of the slope's pull that speeds a rolling solid ball up
FALL_TIME = 1.0  # s, from dropping to starting again
KNOCK_SPEED = 1.0  # m/s, an impact at least this fast is an event "bumped" (a sound)
MAX_SUBSTEPS = 32  # pieces a step is cut into at most (64 m/s for a 0.4 m marble)


class MarbleParams(ObjectParams):
    """Level keys of the marble."""

    kind: str = "marble"
    position: tuple[Coord, Coord] = Field((0.0, 0.0), description="Start on the board, m.")
    radius: float = Field(0.4, gt=0.05, le=5, description="Radius of the ball, m.")
    max_tilt_deg: float = Field(12.0, gt=0, le=45, description="Steepest tilt, degrees.")
    tilt_rate_deg: float = Field(60.0, gt=0, le=1000,
                                 description="How fast the tilt follows the keys, degrees/s.")
    drag: float = Field(0.3, ge=0, le=20, description="Rolling resistance, 1/s.")
    bounce: float = Field(0.5, ge=0, le=1,
                          description="Share of the speed into a wall kept after hitting it.")
    lives: int = Field(3, ge=1, le=99, description="Tries before the level is lost.")
    view_distance: float = Field(14.0, gt=1, le=500, description="Camera distance, m.")
    view_pitch_deg: float = Field(60.0, ge=10, le=89,
                                  description="Camera elevation above the board, degrees.")


class Marble(GameObject):
    """The player's ball, rolled by tilting the board; also the level's viewer."""

    kind = "marble"
    interacts_with = ("floor", "wall", "bumper")
    Params = MarbleParams

    def __init__(self, p: MarbleParams, gravity: float = 9.81):
        super().__init__(position=(*p.position, p.radius), radius=p.radius, name=p.name)
        self.p = p
        self.start = glm.vec3(self.position)
        self.gravity = gravity  # m/s^2, the game's setup sets the level's
        self.tilt = glm.vec2(0.0)  # rad, board tilt toward +x and +y
        self.lives = p.lives
        self.score = 0
        self.falling = False  # dropping into a hole or off an edge
        self.fall_time = 0.0  # s since it dropped
        self.pit = None  # the hole it is falling into, None off an edge
        self._solids: list = []  # walls and bumpers met this step
        self._supported = False  # some floor is under it this step

    @classmethod
    def from_params(cls, p: MarbleParams, world):
        return cls(p)

    @property
    def rolling(self) -> bool:
        """True while on the board (not falling, not out of lives)."""
        return not self.falling and self.lives > 0

    # -- the step ----------------------------------------------------------------------
    def control(self, dt):
        """Tilt toward the keys; the slope and the drag give the acceleration."""
        self._solids = []
        self._supported = False
        if not self.rolling:
            self.acceleration = glm.vec3(0.0, 0.0, -self.gravity)
            return
        inp = self.world.input
        want = glm.vec2(
            inp.down("right", "d") - inp.down("left", "a") + inp.axis("move_x"),
            inp.down("up", "w") - inp.down("down", "s") + inp.axis("move_y"))
        limit = math.radians(self.p.max_tilt_deg)
        want = glm.clamp(want, -1.0, 1.0) * limit
        rate = math.radians(self.p.tilt_rate_deg) * dt
        self.tilt = self.tilt + glm.clamp(want - self.tilt, -rate, rate)
        slope = ROLL * self.gravity * glm.vec3(math.sin(self.tilt.x), math.sin(self.tilt.y), 0)
        self.acceleration = slope - self.velocity * self.p.drag

    def interact(self, other):
        """Note what is under and around it; ``animate`` moves through them."""
        if other.kind == "floor":
            self._supported = self._supported or other.under(self.position.x, self.position.y)
        else:
            self._solids.append(other)

    def animate(self, dt):
        if self.falling or self.lives <= 0:
            self._fall(dt)
            return
        if not self._supported:
            self.fall(into=None)
            self._fall(dt)
            return
        self.velocity += self.acceleration * dt
        travel = glm.length(self.velocity) * dt
        pieces = min(MAX_SUBSTEPS, max(1, math.ceil(travel / (0.25 * self.radius))))
        for _ in range(pieces):
            self.position += self.velocity * (dt / pieces)
            for solid in self._solids:
                self._collide(solid)
        self._roll(dt)

    def _collide(self, solid) -> None:
        hit = solid.contact(self.position, self.radius)
        if hit is None:
            return
        normal, depth = hit
        self.position += normal * depth
        into = glm.dot(self.velocity, normal)
        if into < 0.0:
            self.velocity -= (1.0 + self.p.bounce) * into * normal
            if -into >= KNOCK_SPEED and solid.kind == "wall":
                self.world.emit("bumped", by=solid.name or solid.kind, speed=round(-into, 3))
            solid.bounce(self, normal, -into)

    def _roll(self, dt) -> None:
        """Turn the ball as far as it rolled: the texture shows it rolling."""
        flat = glm.vec3(self.velocity.x, self.velocity.y, 0.0)
        speed = glm.length(flat)
        if speed > 1e-9:
            axis = glm.normalize(glm.cross(Z, flat))
            self.orientation = glm.normalize(
                glm.angleAxis(speed * dt / self.radius, axis) * self.orientation)

    # -- falling -----------------------------------------------------------------------
    def fall(self, into=None) -> None:
        """Start dropping, into a hole (pulled to its centre) or off an edge."""
        if not self.rolling:
            return
        self.falling = True
        self.fall_time = 0.0
        self.pit = into
        self.world.emit("fell", into=(into.name or into.kind) if into else "edge",
                        lives=self.lives - 1)

    def _fall(self, dt) -> None:
        if self.lives <= 0:
            return
        if self.pit is not None:  # slide to the pit's middle as it drops
            to_mid = glm.vec3(self.pit.position.x, self.pit.position.y, 0) - glm.vec3(
                self.position.x, self.position.y, 0)
            self.velocity = glm.vec3(to_mid.x * 6.0, to_mid.y * 6.0, self.velocity.z)
        self.velocity.z -= self.gravity * dt
        self.position += self.velocity * dt
        self.fall_time += dt
        if self.fall_time >= FALL_TIME:
            self.lives -= 1
            if self.lives > 0:
                self.respawn()

    def respawn(self) -> None:
        """Back to the start, at rest, the board level."""
        self.position = glm.vec3(self.start)
        self.prev_position = glm.vec3(self.start)  # no streak across the board
        self.velocity = glm.vec3(0.0)
        self.tilt = glm.vec2(0.0)
        self.falling = False
        self.pit = None
        self.world.emit("respawned", lives=self.lives)

    # -- looks -------------------------------------------------------------------------
    def draw(self, renderer):
        """The textured ``marble`` sphere, turned as it has rolled."""
        if self.position.z < -30.0:  # long gone down the hole
            return
        renderer.push()
        renderer.translate(self.lerp_position(renderer.alpha))
        renderer.rotate_quat(self.lerp_orientation(renderer.alpha))
        renderer.sphere(self.radius, "marble", (1.0, 1.0, 1.0, 1.0))
        renderer.pop()

    def view(self, alpha: float) -> View:
        """From behind and above, tilted a little with the board so the tilt shows."""
        at = self.lerp_position(alpha)
        at = glm.vec3(at.x, at.y, max(at.z, 0.0))  # a falling marble drops out of view
        pitch = math.radians(self.p.view_pitch_deg)
        d = self.p.view_distance
        eye = at + glm.vec3(0.0, -d * math.cos(pitch), d * math.sin(pitch))
        up = glm.normalize(glm.vec3(-0.6 * self.tilt.x, 0.0, 1.0))  # the horizon leans
        return View(eye, at, up, fov_deg=50.0, near=0.1, far=300.0)

    def state(self):
        s = super().state()
        s.update(tilt=list(self.tilt), lives=self.lives, score=self.score,
                 falling=self.falling, fall_time=self.fall_time, pit=self.pit)
        return s
