"""``avatar``: the player's ship, flown from ``world.input``, with a chase camera.

Controls (key names as pygame's ``key.name()``; every action's keys can be set in
the level with ``keys = { action = ["key", ...] }``):

* thrust ``up``/``w``, brake ``down``/``s``: force along the ship's own nose;
* left ``left``/``a``, right ``right``/``d``: yaw about the ship's own up axis;
* climb ``e``/``page up``, dive ``q``/``page down``: pitch about its own right axis;
* fire ``space`` (held: repeats at the fire cooldown);
* lock ``t``: lock onto the ship under the reticle, then cycle through the others
  (:mod:`game.space.lock`, by the world's ray query).

A gamepad adds: axis ``move_x`` yaws, ``move_y`` thrusts (+) or brakes (-),
``look_y`` pitches; button ``pad 0`` fires. The mouse (when the player's options
let it steer) gives ``mouse_x``/``mouse_y``, one step's motion with 1.0 meaning a
full step's turn at ``yaw_rate_deg``/``pitch_rate_deg`` (more is capped there),
and ``mouse 1`` fires.

Flight is arcade-like on top of the seed's Euler step: a linear drag makes the
thrust's terminal speed ``max_speed``, and a lateral grip bleeds off velocity
across the nose so the ship goes where it points. A slow self-righting roll keeps
the ship's up near world +Z, so the chase camera stays level.

Health: bullets, rams and planets take health points; at 0 the ship explodes and
the game is over (no respawn: ``world.outcome`` becomes "lost"). Touching a planet
costs ``PLANET_DAMAGE`` and bounces the ship off the surface.
"""

from __future__ import annotations

import math

from pydantic import Field, field_validator
from pyglm import glm

from game.api import (
    Degrees,
    GameObject,
    NonNegative,
    ObjectParams,
    Positive,
    Vec3,
    View,
    euler_step,
)
from game.space.bullet import Bullet
from game.space.explosion import Explosion
from game.space.lock import TargetLock

X = glm.vec3(1.0, 0.0, 0.0)
Y = glm.vec3(0.0, 1.0, 0.0)
Z = glm.vec3(0.0, 0.0, 1.0)
DEFAULT_KEYS = {
    "thrust": ["up", "w"],
    "brake": ["down", "s"],
    "left": ["left", "a"],
    "right": ["right", "d"],
    "climb": ["e", "page up"],
    "dive": ["q", "page down"],
    "fire": ["space", "pad 0", "mouse 1"],
    "lock": ["t"],
}
GRIP = 2.5  # 1/s; how fast sideways velocity decays
RIGHTING = 1.5  # 1/s; rate of the self-righting roll
PLANET_DAMAGE = 30.0  # health points lost touching a planet
BOUNCE = 0.5  # fraction of the inward speed kept, reversed, after touching a planet
CAM_BACK = 11.0  # units behind the ship
CAM_UP = 3.5  # units above it, along the ship's own up
CAM_AHEAD = 20.0  # units ahead: the point the camera looks at
PLAYER_BULLET_COLOR = (0.5, 0.9, 1.0)
IDLE_THROTTLE = 0.15  # the engine's burn (0..1) with no thrust held
# rad; the play loop scales mouse motion so that a mouse axis of 1.0 is this much (one
# step of the default 90 deg/s yaw): the mouse steers like a full stick, capped there
MOUSE_TURN = math.radians(90.0) / 60.0


class AvatarParams(ObjectParams):
    """Level keys of the player's ship."""

    kind: str = "avatar"
    position: Vec3 = Field((0.0, 0.0, 0.0), description="Start, units.")
    heading_deg: Degrees = Field(0.0, description="Initial yaw of the nose, degrees.")
    speed: NonNegative = Field(0.0, description="Initial speed along the nose, units/s.")
    mass: Positive = Field(1.0, description="Mass, tonnes.")
    thrust: Positive = Field(30.0, description="Engine force, tonne*units/s^2.")
    max_speed: Positive = Field(30.0, description="Terminal speed under full thrust, units/s.")
    yaw_rate_deg: Positive = Field(90.0, le=3600, description="Turn rate, degrees/s.")
    pitch_rate_deg: Positive = Field(70.0, le=3600, description="Climb/dive rate, degrees/s.")
    health: Positive = Field(100.0, description="Health points.")
    radius: Positive = Field(1.5, description="Bounding sphere, units.")
    fire_cooldown: Positive = Field(0.18, description="Seconds between shots.")
    bullet_speed: Positive = Field(120.0, description="Bullet speed relative to the ship.")
    bullet_damage: NonNegative = Field(1.0, description="Hull points a hit takes.")
    keys: dict[str, list[str]] = Field(default_factory=dict,
                                       description="Action -> key names, overriding defaults.")

    @field_validator("keys")
    @classmethod
    def _known_actions(cls, keys):
        for action, names in keys.items():
            if action not in DEFAULT_KEYS:
                raise ValueError(f"unknown action {action!r}; expected one of "
                                 f"{', '.join(DEFAULT_KEYS)}")
            if len(names) > 8 or not all(0 < len(n) <= 32 for n in names):
                raise ValueError(f"{action}: expected up to 8 key names")
        return keys


class Avatar(GameObject):
    """The player's ship."""

    kind = "avatar"
    max_count = 1000  # most of them a level may place: 60 steps of a crowd take under 10 s
    memory_bytes = 128 * 1024  # bytes: the avatar, its exhaust's 200 particles, its shots
    interacts_with = ("planet",)
    Params = AvatarParams
    hittable = True
    team = "player"

    def __init__(self, p: AvatarParams | None = None, **keys):
        """The ship from its level keys: ``p``, or the keys themselves (``Avatar(health=5)``).

        The defaults live in AvatarParams alone.
        """
        p = p if p is not None else AvatarParams(**keys)
        super().__init__(position=p.position, radius=p.radius, name=p.name)
        self.p = p
        self.orientation = glm.angleAxis(math.radians(p.heading_deg), Z)
        self.velocity = self.orientation * X * p.speed
        self.mass, self.thrust, self.max_speed = p.mass, p.thrust, p.max_speed
        self.yaw_rate = math.radians(p.yaw_rate_deg)  # rad/s
        self.pitch_rate = math.radians(p.pitch_rate_deg)  # rad/s
        self.health = self.max_health = p.health
        self.fire_cooldown, self.cooldown = p.fire_cooldown, 0.0  # s
        self.bullet_speed, self.bullet_damage = p.bullet_speed, p.bullet_damage
        self.keys = {**DEFAULT_KEYS, **p.keys}
        self.force = glm.vec3(0.0)
        self.score = 0
        self.throttle = IDLE_THROTTLE  # 0..1, how hard the engine burns (its exhaust reads it)
        self.lock = TargetLock()

    @classmethod
    def from_params(cls, p: AvatarParams, world):
        return cls(p)

    def nose(self) -> glm.vec3:
        return self.orientation * X

    def _held(self, action: str) -> float:
        # input.down(*keys) as one set operation (seven actions are asked every step)
        return 0.0 if self.world.input.held.isdisjoint(self.keys[action]) else 1.0

    # -- input and forces --------------------------------------------------------------
    def control(self, dt):
        """Read the input: turn, thrust, fire."""
        inp = self.world.input
        self.force = glm.vec3(0.0)
        self.cooldown = max(0.0, self.cooldown - dt)
        self.lock.update(self)
        if not inp.pressed.isdisjoint(self.keys["lock"]):  # inp.hit(*keys), as one set test
            self.lock.cycle(self)
        turn = _clamp(self._held("left") - self._held("right") - inp.axis("move_x")
                      - inp.axis("mouse_x"))
        pitch = _clamp(self._held("climb") - self._held("dive") + inp.axis("look_y")
                       - inp.axis("mouse_y"))
        q = self.orientation * glm.angleAxis(turn * self.yaw_rate * dt, Z)
        q = q * glm.angleAxis(-pitch * self.pitch_rate * dt, Y)  # -Y rotation lifts the nose
        self.orientation = glm.normalize(self._righted(q, dt))
        nose = self.nose()
        throttle = _clamp(self._held("thrust") - self._held("brake") + inp.axis("move_y"))
        speed = glm.length(self.velocity)
        self.throttle = IDLE_THROTTLE + (1.0 - IDLE_THROTTLE) * max(0.0, throttle)
        if throttle > 0.0:
            self.force += nose * (self.thrust * throttle)
        elif throttle < 0.0 and speed > 0.1:
            self.force -= self.velocity / speed * (self.thrust * -throttle)
        self.force -= self.velocity * (self.thrust / self.max_speed)  # drag
        sideways = self.velocity - nose * glm.dot(self.velocity, nose)
        self.force -= sideways * (self.mass * GRIP)
        if self._held("fire") and self.cooldown <= 0.0:
            Bullet.fire(self, self.bullet_speed, self.bullet_damage, PLAYER_BULLET_COLOR)
            self.cooldown = self.fire_cooldown

    def _righted(self, q: glm.quat, dt: float) -> glm.quat:
        """Roll ``q`` a little about its nose toward world-up."""
        nose, up = q * X, q * Z
        level_up = Z - nose * glm.dot(Z, nose)
        if glm.length(level_up) < 0.2:  # nose near vertical: no sensible level
            return q
        level_up = glm.normalize(level_up)
        angle = math.atan2(glm.dot(glm.cross(up, level_up), nose), glm.dot(up, level_up))
        return glm.angleAxis(angle * min(1.0, RIGHTING * dt), nose) * q

    def interact(self, planet):
        """Feel the planet's repulsion; bounce off (and lose health) on touching it."""
        off = self.position - planet.position
        dist = glm.length(off)
        if planet.pushes(dist):  # else zero (force, a sum from +0, is never -0)
            self.force += planet.repulsion(self.position) * self.mass
        if dist < self.radius + planet.radius and dist > 1e-6:
            normal = off / dist
            self.position = planet.position + normal * (self.radius + planet.radius + 0.01)
            inward = glm.dot(self.velocity - planet.velocity, normal)
            if inward < 0.0:
                self.velocity -= normal * (inward * (1.0 + BOUNCE))
            self.world.emit("crashed", what=self.kind, into=planet.name)
            self.world.damage(self, PLANET_DAMAGE, planet, cause="planet")

    def animate(self, dt):
        """The seed's Euler step."""
        self.acceleration = self.force / self.mass
        self.position, self.velocity = euler_step(self.position, self.velocity,
                                                  self.acceleration, dt)

    # -- health ------------------------------------------------------------------------
    def die(self, source, cause: str) -> None:
        """Health 0 (``world.damage`` took it): explode; the game is over."""
        self.health = 0.0
        self.kill()
        self.world.join(Explosion(self.position, self.world.np_rng, self.velocity * 0.3))

    # -- view ----------------------------------------------------------------------------
    def view(self, alpha: float) -> View:
        """Chase camera: behind and above, looking along the heading, ship's own up."""
        if not self.alive:  # no more steps: hold still over the wreck instead of jittering
            alpha = 1.0
        p = self.lerp_position(alpha)
        q = self.lerp_orientation(alpha)
        nose, up = q * X, q * Z
        eye = p - nose * CAM_BACK + up * CAM_UP
        return View(eye, p + nose * CAM_AHEAD, up, fov_deg=60.0, near=0.5, far=3000.0)

    def draw(self, renderer):
        """The player's mesh at the interpolated pose (once dead, nothing)."""
        if not self.alive:
            return
        renderer.push()
        renderer.translate(self.lerp_position(renderer.alpha))
        renderer.rotate_quat(self.lerp_orientation(renderer.alpha))
        renderer.scale(self.radius)
        renderer.mesh("ship")
        renderer.pop()

    def state(self):
        s = super().state()
        s.update(health=self.health, cooldown=self.cooldown, score=self.score, force=self.force,
                 lock=self.lock.target)
        return s


def _clamp(x: float) -> float:
    return max(-1.0, min(1.0, x))
