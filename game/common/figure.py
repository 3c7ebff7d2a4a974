"""``figure``: a hierarchical figure animated at run time, with keyframes and IK.

The seed's Pman: a tree of rigid parts (boxes, spheres, cylinders or meshes) joined
at joints (:mod:`game.common.skeleton`), drawn on the matrix stack (push, translate
to the joint, rotate, draw the part, its children, pop). Without ``parts`` it is the
built-in villager (:mod:`game.common.villager`). The parts and clips in level form,
their checks and the IK below are its rig (:mod:`game.common.rig`); this module is
the kind: its level keys, behaviour, pose and drawing.

Each joint is animated by keyframe clips (``idle``, ``walk``, ``wave``): per part, keys
of Euler angles that the figure turns into quaternions and slerps between
(:mod:`game.core.keyframes`); a change of clip cross-fades over ``FADE`` seconds.
On top of the clip, inverse kinematics (:mod:`game.core.ik`):

* feet: each leg (thigh, shin) is solved analytically (two bones) so its ankle
  lands where the clip puts it above flat ground, but on the terrain under it; the
  hips drop as far as the lower foot needs, the other knee bends (``plant_feet``);
* a reaching arm: when the ``target`` is nearer than ``reach_dist``, the ``arm``
  chain reaches its hand toward it (two parts: analytic; more: CCD, the spine only
  leaning by up to 25 degrees).

Behaviour: with a ``path`` the figure walks it (x, y from the path at the current
time, the ground gives z; off the path it walks back to where the path is by then,
as a troll does); it plays ``walk`` while it moves, at the clip's rate scaled to its
speed, else ``idle``. When the target (by default the game's avatar) comes nearer
than ``wave_dist`` it stops, turns to face it and waves; nearer than ``reach_dist``
it reaches out a hand. The ground is the terrain, or the plane z = ``position[2]``
in a world without one (a space level).
"""

from __future__ import annotations

import math

from pydantic import Field, field_validator, model_validator
from pyglm import glm

from game.common import villager
from game.common.follow import PathSteering
from game.common.ground import ground_height, ground_of
from game.common.rig import (
    MAX_PARTS,
    ClipParams,
    PartParams,
    build_clip,
    build_skeleton,
    check_names,
    check_tree,
    plant_legs,
    reach_arm,
)
from game.core.gameobject import GameObject
from game.core.keyframes import blend, slerp_short
from game.core.physics import ray_sphere
from game.core.schema import Color, Degrees, Name, NonNegative, ObjectParams, Vec3
from game.core.spline import PathParams

Z = glm.vec3(0.0, 0.0, 1.0)
FADE = 0.3  # s, cross-fade between clips
REACH_FADE = 0.4  # s, for the reaching arm to come up or go down
CATCH_UP = 1.0  # s; off its path the figure closes the gap over about this
WALKING = 0.05  # m/s; slower than this the figure stands
BODY_RADIUS = 0.9  # m at scale 1: the bounding sphere, around the middle of a 1.8 m body


class FigureParams(ObjectParams):
    """Level keys of a figure."""

    kind: str = "figure"
    position: Vec3 = Field((0.0, 0.0, 0.0), description="Ground point, m (z: the ground's "
                           "height where there is no terrain).")
    yaw_deg: Degrees = Field(0.0, description="Heading, degrees.")
    scale: float = Field(1.0, gt=0.1, le=10, description="Size; 1 = the villager's 1.8 m.")
    parts: list[PartParams] | None = Field(
        None, max_length=MAX_PARTS, description="The parts, parents first; none: the "
        "villager (pelvis, chest, head, hat, arms, hands, legs, feet).")
    clips: list[ClipParams] = Field(
        default_factory=list, max_length=3,
        description="Clips; each replaces the villager's of the same name.")
    palette: dict[Name, Color] = Field(default_factory=dict,
                                       description="Part name -> colour, over the parts'.")
    path: PathParams | None = Field(None, description="A path it walks (x, y; the ground "
                                    "gives z); it starts on it, position unused.")
    target: Name | None = Field(None, description="Whom it waves at and reaches for; none: "
                                "the game's avatar.")
    wave_dist: NonNegative = Field(10.0, le=1000, description="Stops and waves when the "
                                   "target is nearer, m; 0: never.")
    reach_dist: NonNegative = Field(2.5, le=100, description="Reaches a hand toward the "
                                    "target when nearer, m; 0: never.")
    turn_rate_deg: float = Field(240.0, gt=0, le=3600, description="Turn speed, deg/s.")
    plant_feet: bool = Field(True, description="Solve the legs so the feet stand on the "
                             "terrain.")
    legs: list[tuple[Name, Name]] | None = Field(
        None, max_length=8, description="(thigh, shin) chains planted on the ground; none: "
        "the villager's two.")
    arm: list[Name] | None = Field(
        None, min_length=2, max_length=8, description="The chain that reaches, root first; "
        "none: the villager's chest, r_upper_arm, r_forearm.")

    def references(self):
        """Keys that name other objects."""
        return ("target",)

    @field_validator("parts")
    @classmethod
    def _a_tree(cls, parts):
        if parts is not None:
            check_tree(parts)
        return parts

    @model_validator(mode="after")
    def _parts_fit(self):
        chains = list(self.legs if self.legs is not None else
                      ([] if self.parts is not None else villager.LEGS))
        arm = self.arm if self.arm is not None else (None if self.parts else villager.ARM)
        check_names(self.all_parts(), self.clips, chains + ([arm] if arm else []))
        return self

    def all_parts(self) -> list[PartParams]:
        """The level's parts, or the villager's."""
        if self.parts is not None:
            return list(self.parts)
        return [PartParams(**p) for p in villager.PARTS]

    def all_clips(self) -> dict[str, ClipParams]:
        """Clips by name: the villager's (for a villager) with the level's over them."""
        base = {} if self.parts is not None else {
            c["name"]: ClipParams(**c) for c in villager.CLIPS}
        base.update({c.name: c for c in self.clips})
        return base


class Figure(GameObject):
    """A villager (or any tree of parts) animated by clips and IK."""

    kind = "figure"
    Params = FigureParams

    def __init__(self, p: FigureParams):
        super().__init__(position=p.position, radius=BODY_RADIUS * p.scale, name=p.name)
        self.p = p
        self.scale = float(p.scale)
        self.skeleton = build_skeleton(p)
        self.clips = {name: build_clip(c) for name, c in p.all_clips().items()}
        idx = self.skeleton.index
        legs = p.legs if p.legs is not None else ([] if p.parts is not None else villager.LEGS)
        self.legs = [[idx[a], idx[b]] for a, b in legs]
        arm = p.arm if p.arm is not None else (None if p.parts is not None else villager.ARM)
        self.arm = [idx[a] for a in arm] if arm else []
        self.arm_limits = [math.radians(villager.ARM_LIMITS_DEG[n])
                           if p.parts is None and n in villager.ARM_LIMITS_DEG else None
                           for n in (arm or [])]
        self.base_z = float(p.position[2])  # the ground with no terrain
        self.yaw = self.prev_yaw = math.radians(p.yaw_deg)
        self.mode = "idle"  # idle, walk, wave or reach
        self.clip, self.clip_time = "idle", 0.0
        self.prev_clip, self.prev_clip_time, self.fade = "idle", 0.0, 1.0  # fade 1: done
        self.reach = 0.0  # weight of the reaching arm, 0..1
        self.speed = 0.0  # m/s over the ground this step
        self.patrol: PathSteering | None = None
        self.target = None  # resolved on the first step
        self.pose = self.skeleton.rest_pose()
        self.prev_pose = list(self.pose)
        self.root_z = 0.0  # m, the hips' drop from planting the feet (0 or negative)

    @classmethod
    def from_params(cls, p: FigureParams, world):
        fig = cls(p)
        fig.world = world
        if p.path is not None:
            fig.patrol = PathSteering(p.path, world.time)
            point = fig.patrol.point(world.time)[0]
            fig.position = glm.vec3(point.x, point.y, fig.position.z)
        fig.settle()
        return fig

    # -- ground ----------------------------------------------------------------------
    def ground(self, x: float, y: float) -> float:
        return ground_height(self.world, x, y, self.base_z)

    def settle(self) -> None:
        """Stand on the ground and take the pose of this moment."""
        self.position.z = self.ground(self.position.x, self.position.y)
        self.update_pose()
        self.save_previous()

    # -- behaviour -------------------------------------------------------------------
    def find_target(self):
        if self.p.target is not None:
            return self.world.find(self.p.target)
        avatars = self.world.objects_of("avatar")
        return avatars[0] if avatars else None

    def target_point(self) -> glm.vec3 | None:
        """Where the target is to be waved at and reached for (None: no live target)."""
        t = self.target
        if t is None or not t.alive or getattr(t, "dead", False):
            return None
        eye = getattr(t, "eye", None)
        return (t.position + eye()) * 0.5 if callable(eye) else glm.vec3(t.position)

    def control(self, dt):
        if self.target is None or not self.target.alive:
            self.target = self.find_target()
        aim = self.target_point()
        dist = math.inf if aim is None else math.hypot(aim.x - self.position.x,
                                                       aim.y - self.position.y)
        desired, walk = self.yaw, glm.vec3(0.0)
        if dist < self.p.reach_dist:
            self.mode = "reach"
        elif dist < self.p.wave_dist:
            self.mode = "wave"
        elif self.patrol is not None:
            walk = self.patrol.desired_velocity(self.world.time, self.position, CATCH_UP,
                                                self.max_speed(), planar=True)
            self.mode = "walk" if glm.length(walk) > WALKING else "idle"
        else:
            self.mode = "idle"
        if self.mode in ("reach", "wave"):
            desired = math.atan2(aim.y - self.position.y, aim.x - self.position.x)
        elif self.mode == "walk":
            desired = math.atan2(walk.y, walk.x)
        else:
            walk = glm.vec3(0.0)
        err = math.atan2(math.sin(desired - self.yaw), math.cos(desired - self.yaw))
        step = math.radians(self.p.turn_rate_deg) * dt
        self.yaw = math.fmod(self.yaw + max(-step, min(step, err)), 2.0 * math.pi)
        self.velocity = glm.vec3(walk.x, walk.y, 0.0)
        self.speed = glm.length(self.velocity)
        self.orientation = glm.angleAxis(self.yaw, Z)

    def max_speed(self) -> float:
        walk = self.clips.get("walk")
        return 2.0 * (walk.speed if walk is not None and walk.speed > 0 else 1.0) * self.scale

    def want_clip(self) -> str:
        want = {"walk": "walk", "wave": "wave", "reach": "wave"}.get(self.mode, "idle")
        return want if want in self.clips else "idle" if "idle" in self.clips else ""

    def animate(self, dt):
        x = self.position.x + self.velocity.x * dt
        y = self.position.y + self.velocity.y * dt
        terrain = ground_of(self.world)
        if terrain is not None and hasattr(terrain, "clamp"):
            x, y = terrain.clamp(x, y, margin=self.radius)
        self.position = glm.vec3(x, y, self.ground(x, y))
        want = self.want_clip()
        if want != self.clip:
            self.prev_clip, self.prev_clip_time = self.clip, self.clip_time
            self.clip, self.clip_time, self.fade = want, 0.0, 0.0
        self.clip_time += dt * self.clip_rate(self.clip, self.speed)
        self.prev_clip_time += dt * self.clip_rate(self.prev_clip, self.speed)
        self.fade = min(1.0, self.fade + dt / FADE)
        goal = 1.0 if self.mode == "reach" else 0.0
        self.reach += max(-dt / REACH_FADE, min(dt / REACH_FADE, goal - self.reach))
        self.update_pose()

    def clip_rate(self, name: str, speed: float) -> float:
        """How fast a clip plays: a walk at the figure's speed over the one it is made for."""
        clip = self.clips.get(name)
        if clip is None or name != "walk" or clip.speed <= 0:
            return 1.0
        return speed / (clip.speed * self.scale)

    # -- the pose --------------------------------------------------------------------
    def clip_pose(self) -> list[glm.quat]:
        def sample(name, t):
            clip = self.clips.get(name)
            return clip.sample(t) if clip is not None else {}

        pose = sample(self.clip, self.clip_time)
        if self.fade < 1.0:
            pose = blend(sample(self.prev_clip, self.prev_clip_time), pose, self.fade)
        return [pose.get(part.name, glm.quat()) for part in self.skeleton.parts]

    def frame(self) -> tuple[glm.vec3, glm.quat]:
        """The figure's own frame: its ground point and heading."""
        return glm.vec3(self.position), glm.angleAxis(self.yaw, Z)

    def update_pose(self) -> None:
        """Clip pose, then the legs planted on the ground and the arm reaching (IK)."""
        pose = self.clip_pose()
        origin, turn = self.frame()
        self.root_z = 0.0
        if self.p.plant_feet and self.legs:
            pose = self.plant(pose, origin, turn)
            origin = origin + Z * self.root_z
        if self.arm and self.reach > 0.0:
            aim = self.target_point()
            if aim is not None:
                pose = reach_arm(self.skeleton, self.arm, self.arm_limits, pose, origin, turn,
                                 self.scale, aim, self.reach)
        self.pose = pose

    def plant(self, pose, origin, turn) -> list[glm.quat]:
        """Legs solved so each ankle is the clip's height above the ground under it."""
        pose, self.root_z = plant_legs(self.skeleton, self.legs, pose, origin, turn,
                                       self.scale, self.ground)
        return pose

    # -- drawing ---------------------------------------------------------------------
    def save_previous(self):
        super().save_previous()
        self.prev_yaw = self.yaw
        self.prev_pose = list(self.pose)
        self.prev_root_z = self.root_z

    def draw(self, renderer):
        a = renderer.alpha
        d = math.atan2(math.sin(self.yaw - self.prev_yaw), math.cos(self.yaw - self.prev_yaw))
        pose = [slerp_short(q0, q1, a) for q0, q1 in zip(self.prev_pose, self.pose,
                                                          strict=True)]
        root_z = self.prev_root_z + (self.root_z - self.prev_root_z) * a
        renderer.push()
        renderer.translate(self.lerp_position(a) + Z * root_z)
        renderer.rotate(self.prev_yaw + d * a, Z)
        if self.scale != 1.0:
            renderer.scale(self.scale)
        for i, part in enumerate(self.skeleton.parts):
            if part.parent < 0:
                self._draw_part(renderer, i, pose)
        renderer.pop()

    def _draw_part(self, renderer, i: int, pose) -> None:
        part = self.skeleton.parts[i]
        renderer.push()
        renderer.translate(part.joint)
        renderer.rotate_quat(part.rest * pose[i])
        if part.shape != "none":
            renderer.push()
            renderer.translate(part.center)
            if part.shape == "box":
                renderer.box(part.size, part.color)
            elif part.shape == "cylinder":
                renderer.scale(glm.vec3(part.size.x, part.size.y, 1.0))
                renderer.cylinder(0.5, part.size.z, part.color)
            elif part.shape == "sphere":
                renderer.scale(part.size * 0.5)
                renderer.sphere(1.0, None, part.color, slices=14, stacks=10)
            else:
                renderer.scale(part.size)
                renderer.mesh(part.mesh, part.color)
            renderer.pop()
        for child in self.skeleton.children[i]:
            self._draw_part(renderer, child, pose)
        renderer.pop()

    # -- queries ---------------------------------------------------------------------
    def intersect(self, origin, direction):
        """Ray query against the body's bounding sphere, centred half way up it."""
        centre = self.position + Z * (self.radius + self.root_z)
        return ray_sphere(glm.vec3(origin), glm.vec3(direction), centre, self.radius)

    def world_pose(self):
        """(positions, rotations) of every joint now, in world space (for tests and tools)."""
        origin, turn = self.frame()
        return self.skeleton.world(origin + Z * self.root_z, turn, self.pose, self.scale)

    def tip_of(self, name: str) -> glm.vec3:
        """World position of a part's tip (an ankle, a wrist)."""
        pos, rot = self.world_pose()
        return self.skeleton.tip(self.skeleton.index[name], pos, rot, self.scale)

    def state(self):
        s = super().state()
        s.update(yaw=self.yaw, mode=self.mode, clip=self.clip, clip_time=self.clip_time,
                 prev_clip=self.prev_clip, prev_clip_time=self.prev_clip_time, fade=self.fade,
                 reach=self.reach, root_z=self.root_z, pose=list(self.pose),
                 target=self.target)
        return s


__all__ = ["Figure", "FigureParams"]
