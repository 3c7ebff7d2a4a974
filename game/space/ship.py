"""``ship``: an enemy fighter with mass, thrust, a turning nose and an AI pilot.

Motion is the seed's Euler step: acceleration = force / mass, velocity +=
acceleration dt, position += velocity dt (:func:`game.api.euler_step`).
The force is the AI's steering (a "seek" toward a desired velocity, capped at
``force``) plus the planets' repulsion.

The model's nose (+X) follows the velocity: each step the orientation slerps
toward the rotation that carries the nose onto the velocity along the shortest arc,
limited to ``turn_rate`` per second, so the model never snaps. When the velocity
points straight behind the nose (the antiparallel case, where the shortest arc is
undefined) it turns about the ship's own up axis.

AI, in ``control``: fly toward the avatar, keeping ``SEPARATION`` from other
ships; break off and fly past when closer than ``breakoff`` units, until
``BREAK_OUT`` times that far out (``BREAK_TIME`` seconds at most); steer away from
planets whose repulsion zone lies ahead; rather than braking to reverse, turn in an
arc when the target is behind; fire when
the shot (the ship's velocity plus the bullet's along the nose) points within
``fire_angle`` of the avatar and the avatar is within ``fire_range``, at most once
per ``fire_cooldown``. With no avatar left (it was shot down) the ships break off
and patrol: those with a path go back to it, the others circle ``PATROL_RADIUS``
round the point they started from.

Collisions (:mod:`game.space.collide`): a ship that touches a planet or another ship
bounces off it and loses hull points in proportion to the speed they met at; a ship
whose hull reaches 0 explodes, and one that rams the avatar explodes too. The avatar
scores the ship's ``score`` when its bullets did it.

Patrols: a ship with a ``path`` starts on it and flies it (mode "patrol") while the
avatar is farther than ``engage_range`` (or there is none); when the avatar comes
closer it leaves the path and attacks as above, and once the avatar is more than
``DISENGAGE`` times that far again it flies back to where the path is by then. With
``path_only`` it never leaves the path. On the path the ship is *steered*, not placed:
the same force limit and Euler step apply, with the path's acceleration fed forward
(``game.api.PathSteering``), so the nose still follows the velocity at the turn rate,
planets still push, and leaving or rejoining the path is as smooth as any other
manoeuvre. A path must therefore be flyable: its acceleration within ``force / mass``
and clear of planets' repulsion zones. A ship fires when aimed in every mode.
"""

from __future__ import annotations

import math

from pydantic import Field, model_validator
from pyglm import glm

from game.api import (
    Degrees,
    GameObject,
    MeshRef,
    NonNegative,
    ObjectParams,
    PathParams,
    PathSteering,
    Positive,
    Vec3,
    euler_step,
)
from game.space.bullet import Bullet
from game.space.collide import HULL_PER_SPEED, bounce
from game.space.explosion import Explosion
from game.space.steering import turn_toward

X = glm.vec3(1.0, 0.0, 0.0)
Y = glm.vec3(0.0, 1.0, 0.0)
Z = glm.vec3(0.0, 0.0, 1.0)
MIN_SPEED = 0.05  # units/s; below this the nose keeps its direction
RESPONSE = 0.5  # s; the seek steering closes a velocity error over about this long
BREAK_TIME = 6.0  # s at most of flying past after coming too close
BREAK_OUT = 2.5  # breakoff distances; a pass ends this far out, to line up a new run
LOOKAHEAD = 2.0  # s; planets whose zone the ship would reach this soon are avoided
RAM_DAMAGE = 25.0  # avatar health points lost when a ship rams it
SEPARATION = 10.0  # units; wingmen closer than this steer apart
ENEMY_BULLET_COLOR = (1.0, 0.35, 0.2)
IDLE_THROTTLE = 0.35  # the engine's burn (0..1) at cruise, with no steering force
DISENGAGE = 1.5  # engage ranges; a patrolling ship that attacked goes back beyond this
PATH_RESPONSE = 0.25  # s; on a path the velocity error closes over about this long
PATROL_RADIUS = 30.0  # units; with no avatar, a ship without a path circles its start
CATCH_UP = 1.0  # s; off the path, the position error closes over about this (4 responses:
# critically damped)


class ShipParams(ObjectParams):
    """Level keys of an enemy ship."""

    kind: str = "ship"
    position: Vec3 = Field((0.0, 0.0, 0.0), description="Start, units.")
    heading_deg: Degrees = Field(0.0, description="Initial yaw of the nose, degrees.")
    speed: NonNegative = Field(0.0, description="Initial speed along the nose, units/s.")
    mass: Positive = Field(1.0, description="Mass, tonnes.")
    force: NonNegative = Field(18.0, description="Largest steering force, tonne*units/s^2.")
    max_speed: Positive = Field(16.0, description="Cruise speed, units/s.")
    turn_rate_deg: Positive = Field(120.0, le=3600, description="Nose turn rate, degrees/s.")
    hull: Positive = Field(3.0, description="Hit points.")
    radius: Positive = Field(2.0, description="Bounding sphere, units.")
    fire_range: NonNegative = Field(70.0, description="Fires when the avatar is this close.")
    fire_angle_deg: float = Field(8.0, ge=0, le=180,
                                  description="Fires when aimed this well, degrees.")
    fire_cooldown: Positive = Field(1.5, description="Seconds between shots.")
    bullet_speed: Positive = Field(70.0, description="Bullet speed relative to the ship.")
    bullet_damage: NonNegative = Field(6.0, description="Avatar health a hit takes.")
    breakoff: NonNegative = Field(25.0, description="Flies past when closer, units.")
    score: int = Field(100, ge=0, le=1_000_000, description="Points for destroying it.")
    mesh: MeshRef = Field("enemy", description="Mesh name (assets/meshes/<name>.obj).")
    path: PathParams | None = Field(
        None, description="Patrol path, flown while the avatar is beyond engage_range; the "
        "ship starts on it (position, heading_deg and speed are then unused).")
    engage_range: NonNegative = Field(
        80.0, description="With a path: leaves it to attack when the avatar is this close, "
        "units; flies back once it is 1.5 times as far.")
    path_only: bool = Field(False, description="With a path: never leave it (still fires).")

    @model_validator(mode="after")
    def _path_only_needs_a_path(self):
        if self.path_only and self.path is None:
            raise ValueError("path_only = true needs a path")
        return self


class Ship(GameObject):
    """An AI-flown enemy ship."""

    kind = "ship"
    max_count = 300  # most of them a level may place: 60 steps of a crowd take under 10 s
    memory_bytes = 128 * 1024  # bytes: the ship, its exhaust's 200 particles, its shots
    interacts_with = ("planet", "avatar", "ship")
    Params = ShipParams
    hittable = True
    team = "raiders"
    top_speed_key = "max_speed"  # a path faster than its cruise speed leaves it behind

    def __init__(self, p: ShipParams | None = None, **keys):
        """A ship from its level keys: ``p``, or the keys themselves (``Ship(hull=1)``).

        The defaults live in ShipParams alone; a ``path`` is followed by from_params.
        """
        p = p if p is not None else ShipParams(**keys)
        super().__init__(position=p.position, radius=p.radius, name=p.name)
        self.p = p
        self.orientation = glm.angleAxis(math.radians(p.heading_deg), Z)
        self.velocity = self.orientation * X * p.speed
        self.mass, self.max_force, self.max_speed = p.mass, p.force, p.max_speed
        self.turn_rate = math.radians(p.turn_rate_deg)  # rad/s
        self.health = p.hull  # hit points of the hull (also ``hull``)
        self.fire_range, self.fire_angle = p.fire_range, math.radians(p.fire_angle_deg)
        self.fire_cooldown, self.cooldown = p.fire_cooldown, 0.0  # s
        self.bullet_speed, self.bullet_damage = p.bullet_speed, p.bullet_damage
        self.breakoff, self.score, self.mesh = p.breakoff, p.score, p.mesh
        self.force = glm.vec3(0.0)
        self.mode = "attack"  # or "break"
        self.mode_timer = 0.0  # s left in "break"
        self.desired = self.orientation * X  # unit direction the AI wants to fly
        self.engage_range, self.path_only = p.engage_range, p.path_only
        self.patrol: PathSteering | None = None  # set by follow()
        self.throttle = 1.0  # 0..1, how hard the engine burns (its exhaust reads it)
        self.home = glm.vec3(self.position)  # where it circles when there is no avatar

    @classmethod
    def from_params(cls, p: ShipParams, world):
        ship = cls(p)
        if p.path is not None:
            ship.follow(p.path, world.time)
        return ship

    def follow(self, path: PathParams, start: float) -> None:
        """Patrol ``path`` from simulation time ``start``, beginning on it, nose along it."""
        self.patrol = PathSteering(path, start)
        position, velocity, _ = self.patrol.point(start)
        spline = self.patrol.timed.spline
        up = glm.vec3(path.up) if path.up is not None else Z  # level flight unless told
        self.position, self.velocity = glm.vec3(position), glm.vec3(velocity)
        self.orientation = spline.orientation(spline.start, up)
        self.save_previous()
        self.desired = self.nose()
        self.mode = "patrol"

    @property
    def hull(self) -> float:
        """The hull's hit points left: the ship's ``health``."""
        return self.health

    @hull.setter
    def hull(self, value: float) -> None:
        self.health = value

    def nose(self) -> glm.vec3:
        """Unit vector along the model's +X in world space."""
        return self.orientation * X

    # -- AI ----------------------------------------------------------------------------
    def control(self, dt):
        """Fly the path or choose a direction and steer toward it; fire when aimed."""
        self.force = glm.vec3(0.0)
        self.cooldown = max(0.0, self.cooldown - dt)
        avatars = [a for a in self.world.objects_of("avatar") if a.alive]
        fwd = self.nose()
        to = avatars[0].position - self.position if avatars else None
        dist = glm.length(to) if avatars else math.inf
        if self.patrolling(dist):
            self.fly_path()
        elif not avatars:
            self.circle_home(fwd)
        else:
            self.think(dt, to, dist, fwd)
        if avatars:
            shot = glm.normalize(self.velocity + fwd * self.bullet_speed)  # where bullets go
            if (self.cooldown <= 0.0 and dist < self.fire_range and dist > 1e-6
                    and glm.dot(shot, to / dist) > math.cos(self.fire_angle)):
                Bullet.fire(self, self.bullet_speed, self.bullet_damage, ENEMY_BULLET_COLOR)
                self.cooldown = self.fire_cooldown
        if not (self.mode == "patrol" and self.patrol is not None):
            self.seek(fwd)

    def circle_home(self, fwd: glm.vec3) -> None:
        """No one to fight: fly a level circle of PATROL_RADIUS round the home point."""
        if self.mode != "patrol":
            self.mode = "patrol"
            self.world.emit("patrolling", id=self.id, name=self.name)
        out = self.position - self.home
        out.z = 0.0
        r = glm.length(out)
        out = out / r if r > 1e-6 else glm.normalize(glm.vec3(fwd.x, fwd.y, 0.0) +
                                                      glm.vec3(1e-6, 0.0, 0.0))
        along = glm.cross(Z, out)  # counter-clockwise seen from above
        back = max(-1.0, min(1.0, 2.0 * (r - PATROL_RADIUS) / PATROL_RADIUS))
        climb = max(-0.5, min(0.5, (self.home.z - self.position.z) / PATROL_RADIUS))
        self.desired = glm.normalize(along - out * back + Z * climb)

    def patrolling(self, dist: float) -> bool:
        """Whether the ship flies its path this step (switching modes at the ranges)."""
        if self.patrol is None:
            return False
        if self.path_only:
            self.mode = "patrol"
        elif self.mode == "patrol" and dist < self.engage_range:
            self.mode = "attack"
            self.world.emit("engaged", id=self.id, name=self.name)
        elif self.mode != "patrol" and dist > self.engage_range * DISENGAGE:
            self.mode = "patrol"
            self.world.emit("patrolling", id=self.id, name=self.name)
        return self.mode == "patrol"

    def fly_path(self) -> None:
        """The force that keeps the ship on its path (planets and wingmen add theirs)."""
        accel = self.patrol.acceleration(self.world.time, self.position, self.velocity,
                                         CATCH_UP, self.max_speed, PATH_RESPONSE)
        steer = accel * self.mass
        if glm.length(steer) > self.max_force:
            steer = glm.normalize(steer) * self.max_force
        self.force += steer
        speed = glm.length(self.velocity)
        self.desired = self.velocity / speed if speed > MIN_SPEED else self.nose()

    def seek(self, fwd: glm.vec3) -> None:
        """Steer toward ``desired`` at cruise speed, arcing round rather than braking."""
        self.avoid_planets()
        desired = self.desired
        if glm.dot(desired, fwd) < -0.3:  # behind: arc round instead of braking through 0
            side = desired - fwd * glm.dot(desired, fwd)
            side = glm.normalize(side) if glm.length(side) > 0.05 else self.orientation * Z
            desired = glm.normalize(side + fwd * 0.3)
        steer = (desired * self.max_speed - self.velocity) * (self.mass / RESPONSE)
        if glm.length(steer) > self.max_force:
            steer = glm.normalize(steer) * self.max_force
        self.force += steer

    def think(self, dt, to: glm.vec3, dist: float, fwd: glm.vec3) -> None:
        """Attack, or break off and fly past after coming too close."""
        if self.mode == "attack" and dist < self.breakoff:
            self.mode, self.mode_timer = "break", BREAK_TIME
        elif self.mode == "break":
            self.mode_timer -= dt
            if self.mode_timer <= 0.0 or dist > self.breakoff * BREAK_OUT:
                self.mode = "attack"
        if self.mode == "attack" or dist < 1e-6:
            self.desired = to / dist if dist > 1e-6 else fwd
        else:  # fly past: across the line to the avatar, a little away from it
            away = -to / dist
            side = fwd - away * glm.dot(fwd, away)
            side = glm.normalize(side) if glm.length(side) > 0.05 else self.orientation * Z
            self.desired = glm.normalize(side + away * 0.5)

    def avoid_planets(self) -> None:
        """Bend the desired direction away from planets the ship is heading into."""
        desired = self.desired
        ahead = glm.length(self.velocity) * LOOKAHEAD  # the same for every planet
        for planet in self.world.objects_of("planet"):
            off = self.position - planet.position
            dist = glm.length(off)
            reach = planet.zone_radius() + ahead
            if dist < reach and dist > 1e-6 and glm.dot(self.velocity, off) < 0.0:
                desired = desired + off / dist * (2.0 * (reach - dist) / reach)
        if glm.length(desired) > 1e-6:
            self.desired = glm.normalize(desired)

    def reach(self, kind):
        """Wingmen closer than SEPARATION push apart and touching ones bounce, the avatar
        is rammed on touching; planets push from any distance."""
        if kind == "ship":
            return max(SEPARATION, self.radius)
        if kind == "avatar":
            return self.radius
        return math.inf

    def interact(self, other):
        """Planets push; ships and planets bounce and damage; ramming the avatar destroys."""
        if other.kind == "planet":
            # the offset repulsion and bounce both measure: past the zone the push is
            # zero (force, a sum from +0, is never -0: adding zero leaves it) and
            # apart the bounce is none
            dist = glm.length(self.position - other.position)
            if other.pushes(dist):
                self.force += other.repulsion(self.position) * self.mass
            speed = 0.0 if dist >= self.radius + other.radius else bounce(self, other)
            if speed > 0.0:
                self.world.emit("crashed", what=self.kind, id=self.id, into=other.name)
                self.world.damage(self, speed * HULL_PER_SPEED, other, cause="planet")
        elif other.kind == "ship":  # wingmen keep apart rather than fly through each other
            if self.id < other.id and other.alive:  # each touching pair once a step
                speed = bounce(self, other, b_mass=other.mass)
                if speed > 0.0:
                    self.world.emit("crashed", what=self.kind, id=self.id, into=other.name)
                    hurt = speed * HULL_PER_SPEED  # wingmen hurt each other: friendly fire
                    self.world.damage(self, hurt, other, cause="collision", friendly_fire=True)
                    self.world.damage(other, hurt, self, cause="collision", friendly_fire=True)
            dist = glm.distance(self.position, other.position)  # after any bounce
            if dist < SEPARATION:
                if dist > 1e-6:
                    away = (self.position - other.position) / dist
                else:  # on the same spot: no direction, so part sideways, by id
                    away = self.orientation * Y * (1.0 if self.id > other.id else -1.0)
                self.force += away * (self.max_force * (1.0 - dist / SEPARATION))
        elif glm.distance(self.position, other.position) < self.radius + other.radius:
            self.world.damage(other, RAM_DAMAGE, self, cause="ram")
            self.destroy(cause="ram")

    # -- motion ------------------------------------------------------------------------
    def animate(self, dt):
        """Euler step, then the nose follows the velocity at the turn rate."""
        burn = min(1.0, glm.length(self.force) / self.max_force) if self.max_force else 0.0
        self.throttle = IDLE_THROTTLE + (1.0 - IDLE_THROTTLE) * burn
        acceleration = self.force / self.mass
        self.acceleration = acceleration
        self.position, self.velocity = euler_step(self.position, self.velocity, acceleration, dt)
        speed = glm.length(self.velocity)
        if speed > MIN_SPEED:
            self.orientation = turn_toward(self.orientation, self.velocity / speed,
                                           self.turn_rate * dt)

    # -- damage ------------------------------------------------------------------------
    def destroy(self, source=None, cause: str = "shot") -> None:
        """Explode now (a ram): the damage of the whole hull, by ``source`` or no one."""
        self.world.damage(self, self.health, source, cause=cause, friendly_fire=True)

    def die(self, source, cause: str) -> None:
        """The hull is gone (``world.damage`` took it): explode and credit the avatar
        whose shot it was."""
        self.kill()
        world = self.world
        world.join(Explosion(self.position, world.np_rng, self.velocity * 0.3))
        if getattr(source, "kind", None) == "avatar":
            source.score += self.score
            world.emit("scored", points=self.score, total=source.score)

    def draw(self, renderer):
        """The mesh at the interpolated pose, scaled to the bounding radius."""
        renderer.push()
        renderer.translate(self.lerp_position(renderer.alpha))
        renderer.rotate_quat(self.lerp_orientation(renderer.alpha))
        renderer.scale(self.radius)
        renderer.mesh(self.mesh)
        renderer.pop()

    def state(self):
        s = super().state()
        s.update(hull=self.health, cooldown=self.cooldown, mode=self.mode,
                 mode_timer=self.mode_timer, force=self.force)
        return s
