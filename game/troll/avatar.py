"""``avatar``: the player on foot: walks, turns, strafes, throws stones, has health.

Keys (pygame names, per action in ``DEFAULT_KEYS``): ``w``/``up`` forward,
``s``/``down`` back, ``left``/``right`` turn, ``a``/``d`` strafe, ``r``/``f`` look
up/down, ``space`` (or gamepad ``pad 0``, mouse ``mouse 1``) throws. Gamepad axes:
``move_y`` forward, ``move_x`` strafe, ``look_x`` turn, ``look_y`` look up/down.
Mouse look: ``mouse_x``/``mouse_y`` are one step's mouse motion, 1.0 meaning
``MOUSE_TURN`` radians of turn (right) or look (down) in that step; the play loop
sets them for one step and back to 0, so a recording replays them exactly. The
avatar walks on the
terrain with its hips at height + leg length; the eye is ``eye_height`` above the
ground. A throw leaves from the eye along the view, pitched up by
``throw_pitch_deg`` more, at ``throw_speed`` plus the avatar's own velocity, and then
needs ``cooldown`` seconds; ``ammo`` limits the throws.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

from pydantic import Field
from pyglm import glm

from game.api import (
    Degrees,
    Finite,
    GameObject,
    NonNegative,
    ObjectParams,
    Positive,
    View,
    ground_height,
    ground_of,
)
from game.troll.bullet import GRAVITY, Bullet

Z = glm.vec3(0.0, 0.0, 1.0)
MAX_PITCH = math.radians(60.0)  # rad, how far the view tilts up or down
MOUSE_TURN = 0.25  # rad of turn or look in one step that a mouse axis of 1.0 means
DEFAULT_KEYS = {  # action -> key names; the play loop maps the player's bindings onto these
    "forward": ["w", "up"],
    "back": ["s", "down"],
    "strafe_left": ["a"],
    "strafe_right": ["d"],
    "turn_left": ["left"],
    "turn_right": ["right"],
    "look_up": ["r"],
    "look_down": ["f"],
    "throw": ["space", "pad 0", "mouse 1"],
}


@dataclass
class Flight:
    """A predicted throw: points a step apart, where it ends, the troll it would hit."""

    points: list
    end: glm.vec3 | None  # None: still in the air after the predicted time
    troll: object | None


class AvatarParams(ObjectParams):
    """Level keys of the avatar."""

    kind: str = "avatar"
    position: tuple[Finite, Finite] = Field((0.0, 0.0), description="(x, y) on the ground, m.")
    yaw_deg: Degrees = 0.0
    speed: float = Field(5.0, ge=0, le=100, description="Walking speed, m/s.")
    strafe_speed: float = Field(4.0, ge=0, le=100, description="Sideways speed, m/s.")
    turn_rate_deg: float = Field(120.0, gt=0, le=3600, description="Turn speed, deg/s.")
    look_rate_deg: float = Field(60.0, gt=0, le=3600, description="Look up/down, deg/s.")
    health: float = Field(100.0, gt=0, le=1e6)
    leg_length: Positive = Field(0.9, le=100, description="Hips above the ground, m.")
    eye_height: Positive = Field(1.7, le=100, description="Eye above the ground, m.")
    radius: Positive = Field(0.4, le=100, description="Bounding sphere, m.")
    camera: Literal["first", "third"] = Field("first", description="First or third person.")
    ammo: int = Field(30, ge=0, le=100_000, description="Stones to throw.")
    cooldown: NonNegative = Field(0.4, le=60, description="Seconds between throws.")
    throw_speed: float = Field(18.0, gt=0, le=1000, description="Throw speed, m/s.")
    throw_pitch_deg: float = Field(8.0, ge=-89, le=89, description="Throw elevation, deg.")
    gravity: NonNegative = Field(GRAVITY, le=1000, description="Gravity on stones, m/s^2.")
    damage: float = Field(1.0, ge=0, le=1e4, description="Troll health one stone takes.")


class Avatar(GameObject):
    """The player: the camera's owner."""

    kind = "avatar"
    Params = AvatarParams
    interacts_with = ("troll",)
    team = "player"

    def __init__(self, p: AvatarParams):
        super().__init__(position=(*p.position, 0.0), radius=p.radius, name=p.name)
        self.p = p
        self.yaw = self.prev_yaw = math.radians(p.yaw_deg)  # rad, heading about +Z
        self.health = p.health
        self.ammo = p.ammo
        self.reload = 0.0  # s until the next throw is allowed
        self.turn = 0.0  # rad/s this step
        self.pitch = self.prev_pitch = 0.0  # rad, view elevation
        self.look = 0.0  # rad/s this step

    @classmethod
    def from_params(cls, p: AvatarParams, world):
        avatar = cls(p)
        avatar.world = world
        avatar.position.z = ground_height(world, *p.position) + p.leg_length
        return avatar

    @property
    def heading(self) -> glm.vec3:
        return glm.vec3(math.cos(self.yaw), math.sin(self.yaw), 0.0)

    @property
    def dead(self) -> bool:
        return self.health <= 0.0

    def die(self, source, cause: str) -> None:
        """Health 0 (``world.damage`` took it): the avatar falls and the level is lost.

        It stays in the world (its view drops to the ground); ``dead`` says so.
        """
        self.health = 0.0

    def eye(self) -> glm.vec3:
        return self.position + glm.vec3(0.0, 0.0, self.p.eye_height - self.p.leg_length)

    # -- phases ----------------------------------------------------------------------
    def control(self, dt):
        inp = self.world.input
        self.reload = max(0.0, self.reload - dt)
        if self.dead:
            self.velocity, self.turn, self.look = glm.vec3(0.0), 0.0, 0.0
            return
        k = DEFAULT_KEYS
        fwd = float(inp.down(*k["forward"])) - float(inp.down(*k["back"])) + inp.axis("move_y")
        side = (float(inp.down(*k["strafe_left"])) - float(inp.down(*k["strafe_right"]))
                - inp.axis("move_x"))
        turn = (float(inp.down(*k["turn_left"])) - float(inp.down(*k["turn_right"]))
                - inp.axis("look_x"))
        look = (float(inp.down(*k["look_up"])) - float(inp.down(*k["look_down"]))
                + inp.axis("look_y"))
        fwd, side, turn, look = (max(-1.0, min(1.0, v)) for v in (fwd, side, turn, look))
        # the mouse is a turn per step, not a rate: it adds its angle over this one step
        mouse = MOUSE_TURN / dt  # rad/s that turns a mouse axis of 1 within this step
        self.turn = turn * math.radians(self.p.turn_rate_deg) - inp.axis("mouse_x") * mouse
        self.look = look * math.radians(self.p.look_rate_deg) - inp.axis("mouse_y") * mouse
        left = glm.vec3(-math.sin(self.yaw), math.cos(self.yaw), 0.0)
        self.velocity = (self.heading * (fwd * self.p.speed)
                         + left * (side * self.p.strafe_speed))
        if inp.down(*k["throw"]) and self.reload <= 0.0 and self.ammo > 0:
            self.throw()

    def interact(self, other):
        """Trolls are solid: this step's motion also backs out of one that overlaps."""
        if not other.vulnerable():
            return
        dx, dy = self.position.x - other.position.x, self.position.y - other.position.y
        dist, least = math.hypot(dx, dy), self.radius + other.radius
        if 1e-9 < dist < least:
            push = (least - dist) / (dist * self.world.dt)  # 1/s: out within one step
            self.velocity += glm.vec3(dx * push, dy * push, 0.0)

    def launch(self) -> tuple[glm.vec3, glm.vec3]:
        """(start, velocity) of a stone thrown now: from the eye along the view, pitched up."""
        pitch = self.pitch + math.radians(self.p.throw_pitch_deg)
        direction = self.heading * math.cos(pitch) + Z * math.sin(pitch)
        start = self.eye() + self.heading * (self.p.radius + 0.2)
        return start, direction * self.p.throw_speed + self.velocity

    def predict_landing(self, max_time: float = 4.0) -> glm.vec3 | None:
        """Where a stone thrown now meets the ground, stepped as the stone will be (HUD aim)."""
        return self.predict_flight(max_time).end

    def predict_flight(self, max_time: float = 4.0) -> Flight:
        """The whole flight of a stone thrown now, stepped as the stone will be (HUD aim).

        The flight is stepped until it goes below the ground (or for ``max_time``);
        then one path query into the world restricted to trolls
        (:func:`game.troll.troll.trolls_on_path`: no smoke, villager or stone stands in
        the way) ends it at the first live troll a step meets. Trolls are taken where
        they stand.
        """
        from game.troll.troll import trolls_on_path

        position, velocity = self.launch()
        accel = glm.vec3(0.0, 0.0, -self.p.gravity)
        dt = self.world.dt
        points = [glm.vec3(position)]
        landed = False
        for _ in range(int(max_time / dt)):
            velocity = velocity + accel * dt
            position = position + velocity * dt
            points.append(glm.vec3(position))
            if position.z < ground_height(self.world, position.x, position.y):
                landed = True
                break
        obj, i, t = trolls_on_path(self.world, points)
        if obj is not None:
            end = points[i] + (points[i + 1] - points[i]) * t
            return Flight(points[:i + 1] + [end], end, obj)
        return Flight(points, glm.vec3(position) if landed else None, None)

    def throw(self) -> Bullet:
        """Join a stone leaving the eye along the view, pitched up."""
        start, velocity = self.launch()
        stone = Bullet(start, velocity, gravity=self.p.gravity, damage=self.p.damage, owner=self)
        self.world.join(stone)
        self.ammo -= 1
        self.reload = self.p.cooldown
        self.world.emit("fired", by=self.id, ammo=self.ammo)
        return stone

    def animate(self, dt):
        self.yaw = math.fmod(self.yaw + self.turn * dt, 2.0 * math.pi)
        self.pitch = max(-MAX_PITCH, min(MAX_PITCH, self.pitch + self.look * dt))
        x = self.position.x + self.velocity.x * dt
        y = self.position.y + self.velocity.y * dt
        terrain = ground_of(self.world)
        if terrain is not None:
            x, y = terrain.clamp(x, y, margin=1.0)
        self.position = glm.vec3(x, y, ground_height(self.world, x, y) + self.p.leg_length)
        self.orientation = glm.angleAxis(self.yaw, Z)

    # -- the view ----------------------------------------------------------------------
    def save_previous(self):
        super().save_previous()
        self.prev_yaw = self.yaw
        self.prev_pitch = self.pitch

    def view_yaw(self, alpha: float) -> float:
        d = math.atan2(math.sin(self.yaw - self.prev_yaw), math.cos(self.yaw - self.prev_yaw))
        return self.prev_yaw + d * alpha

    def view(self, alpha: float) -> View:
        """First person at the eye, or third person behind and above it."""
        yaw = self.view_yaw(alpha)
        heading = glm.vec3(math.cos(yaw), math.sin(yaw), 0.0)
        eye = self.lerp_position(alpha) + Z * (self.p.eye_height - self.p.leg_length)
        pitch = self.prev_pitch + (self.pitch - self.prev_pitch) * alpha
        look = heading * math.cos(pitch) + Z * math.sin(pitch)
        if self.dead:  # fallen over: the view drops toward the ground
            eye = eye - Z * (self.p.eye_height - 0.4)
        if self.p.camera == "third":
            back = eye - heading * 5.0 + Z * 1.5
            return View(back, eye + look * 4.0, fov_deg=60.0, near=0.1, far=2000.0)
        return View(eye, eye + look, fov_deg=70.0, near=0.1, far=2000.0)

    def draw(self, renderer):
        if self.p.camera != "third":
            return  # in first person the player sees no body of its own
        renderer.push()
        renderer.translate(self.lerp_position(renderer.alpha))
        renderer.rotate(self.view_yaw(renderer.alpha), Z)
        renderer.sphere(self.radius, None, (0.3, 0.4, 0.8, 1.0))
        renderer.translate((0.0, 0.0, self.p.eye_height - self.p.leg_length))
        renderer.sphere(0.2, None, (0.9, 0.75, 0.6, 1.0))
        renderer.pop()

    def state(self):
        s = super().state()
        s.update(yaw=self.yaw, pitch=self.pitch, health=self.health, ammo=self.ammo,
                 reload=self.reload)
        return s
