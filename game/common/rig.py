"""A figure's rig: its parts and clips in level form, built and posed by IK.

The ``figure`` kind (:mod:`game.common.figure`) is its behaviour; this is its body.
The level form of a figure's parts and keyframe clips (``PartParams``, ``ClipParams``
and their keys), the checks that the parts make a tree and that clips and chains
name parts that exist, and what a figure builds from them: a
:class:`~game.common.skeleton.Skeleton` and runtime :class:`~game.core.keyframes.Clip`
objects.

On top of a clip's pose the limbs are solved by inverse kinematics
(:mod:`game.core.ik`): ``plant_legs`` puts each ankle over the ground under it (two
bones each, analytic), ``reach_arm`` turns a chain's hand toward a point (two parts:
analytic; more: CCD within per-joint limits).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Literal

from pydantic import Field, model_validator
from pyglm import glm

from game.common.skeleton import Part, Skeleton
from game.core import ik
from game.core.keyframes import Clip, Track, euler_deg, slerp_short
from game.core.schema import (
    AssetRef,
    Color,
    Degrees,
    Model,
    Name,
    NonNegative,
    Positive,
    Seconds,
    Vec3,
)

if TYPE_CHECKING:
    from game.common.figure import FigureParams

MAX_PARTS = 64  # parts of one figure
MAX_KEYS = 256  # keys of one track
CCD_ITERATIONS = 12  # sweeps of the reaching arm's CCD per step
CCD_TOLERANCE = 0.005  # m; the hand is close enough


class PartParams(Model):
    """One part of a figure: its joint, rest rotation, shape, size and colour."""

    name: Name = Field(description="The part's name, for parent, tracks, legs and arm.")
    parent: Name | None = Field(None, description="The part it hangs from; none: the root "
                                "(the first part, and only it).")
    joint: Vec3 = Field((0.0, 0.0, 0.0), description="Where it joins its parent, in the "
                        "parent's frame (the root: above the figure's ground point), m.")
    rest_deg: tuple[Degrees, Degrees, Degrees] = Field(
        (0.0, 0.0, 0.0), description="Rest rotation, Euler angles (x, y, z), degrees.")
    shape: Literal["box", "sphere", "cylinder", "mesh", "none"] = "box"
    size: tuple[Positive, Positive, Positive] = Field(
        (0.2, 0.2, 0.2), description="Extents of the shape (a sphere or cylinder fills this "
        "box; a cylinder runs along z; a mesh is scaled by it), m.")
    center: Vec3 = Field((0.0, 0.0, 0.0), description="The shape's centre in the part's "
                         "frame, m.")
    tip: Vec3 | None = Field(None, description="End of the bone in the part's frame (an "
                             "effector for IK), m; none: twice the centre.")
    color: Color = (0.8, 0.8, 0.8)
    mesh: AssetRef | None = Field(None, description="Mesh of a shape = \"mesh\" part.")


class JointKey(Model):
    """One key of a track: the joint's rotation at a time."""

    time: Seconds = Field(description="Seconds into the clip.")
    angles_deg: tuple[Degrees, Degrees, Degrees] = Field(
        description="Euler angles (x, y, z) on top of the rest rotation, degrees.",
        examples=[(0, -20, 0)])


class TrackParams(Model):
    """The keys of one part in a clip."""

    part: Name = Field(description="The part the keys turn.")
    keys: list[JointKey] = Field(min_length=1, max_length=MAX_KEYS,
                                 description="Keys in increasing time.")

    @model_validator(mode="after")
    def _times_increase(self):
        for a, b in zip(self.keys, self.keys[1:], strict=False):
            if b.time <= a.time:
                raise ValueError(f"key times must increase: {b.time:g} follows {a.time:g}")
        return self


class ClipParams(Model):
    """A keyframe clip: tracks of joint rotations, slerped between keys."""

    name: Literal["idle", "walk", "wave"] = Field(description="What the clip is for.")
    duration: float = Field(gt=0, le=600, description="Length, seconds; a loop wraps from "
                            "its last key to its first here.", examples=[1.0])
    loop: bool = True
    speed: NonNegative = Field(0.0, le=100, description="The ground speed a walk is made "
                               "for, m/s; it plays faster or slower to match.")
    tracks: list[TrackParams] = Field(default_factory=list, max_length=MAX_PARTS)

    @model_validator(mode="after")
    def _keys_inside(self):
        for tr in self.tracks:
            last = tr.keys[-1].time
            if last > self.duration or (self.loop and last >= self.duration):
                raise ValueError(f"track {tr.part!r}: key at {last:g} s is past the clip's "
                                 f"duration {self.duration:g} s")
        return self


# -- checks ----------------------------------------------------------------------------
def check_tree(parts: list[PartParams]) -> None:
    """ValueError unless the parts make one tree, listed parents first."""
    if not parts:
        raise ValueError("a figure needs at least one part")
    seen: set[str] = set()
    for i, p in enumerate(parts):
        if p.name in seen:
            raise ValueError(f"[{i}]: a second part named {p.name!r}")
        if (p.parent is None) != (i == 0):
            raise ValueError(f"[{i}] ({p.name}): only the first part has no parent")
        if p.parent is not None and p.parent not in seen:
            raise ValueError(f"[{i}] ({p.name}): parent {p.parent!r} is not a part "
                             "before it")
        if p.shape == "mesh" and p.mesh is None:
            raise ValueError(f"[{i}] ({p.name}): shape = \"mesh\" needs a mesh")
        seen.add(p.name)


def check_names(parts: list[PartParams], clips: list[ClipParams], chains: list) -> None:
    """ValueError unless every track names a part and each chain's parts hang in a line."""
    seen = {p.name for p in parts}
    for clip in clips:
        for tr in clip.tracks:
            if tr.part not in seen:
                raise ValueError(f"clip {clip.name}: no part is named {tr.part!r}")
    for chain in chains:
        for a, b in zip(chain, chain[1:], strict=False):
            part_b = next((p for p in parts if p.name == b), None)
            if a not in seen or part_b is None:
                raise ValueError(f"chain {list(chain)}: no part is named "
                                 f"{a if a not in seen else b!r}")
            if part_b.parent != a:
                raise ValueError(f"chain {list(chain)}: {b!r} does not hang from {a!r}")


# -- building --------------------------------------------------------------------------
def build_skeleton(p: FigureParams) -> Skeleton:
    """The skeleton of a figure's parts."""
    parts = p.all_parts()
    index = {q.name: i for i, q in enumerate(parts)}
    out = []
    for q in parts:
        center = glm.vec3(q.center)
        color = p.palette.get(q.name, q.color)
        out.append(Part(
            q.name, index[q.parent] if q.parent else -1, glm.vec3(q.joint),
            euler_deg(q.rest_deg), q.shape, glm.vec3(q.size), center,
            glm.vec3(q.tip) if q.tip is not None else center * 2.0, (*color, 1.0), q.mesh))
    return Skeleton(out)


def build_clip(c: ClipParams) -> Clip:
    """A runtime clip from its level form."""
    tracks = {tr.part: Track([k.time for k in tr.keys], [euler_deg(k.angles_deg)
                                                         for k in tr.keys])
              for tr in c.tracks}
    return Clip(c.name, c.duration, tracks, c.loop, c.speed)


# -- IK ----------------------------------------------------------------------------------
def plant_legs(sk: Skeleton, legs: list[list[int]], pose, origin: glm.vec3, turn: glm.quat,
               s: float, ground) -> tuple[list[glm.quat], float]:
    """(pose, hip drop): legs solved so each ankle is the clip's height above the ground.

    ``ground(x, y)`` is the ground's height; the drop (0 or negative) is how far the
    hips go down from ``origin``.
    """
    flat = glm.vec3(origin.x, origin.y, 0.0)
    feet = tuple(leg[-1] for leg in legs)  # forward kinematics of the legs alone
    pos, rot = sk.world(flat, turn, pose, s, only=feet)
    rest_pos, rest_rot = sk.world(glm.vec3(0.0), glm.quat(), sk.rest_pose(), s, only=feet)
    ankles = [sk.tip(leg[-1], pos, rot, s) for leg in legs]
    rest_ankle = min(sk.tip(leg[-1], rest_pos, rest_rot, s).z for leg in legs)
    lowest = min(a.z for a in ankles)
    targets = []
    for a in ankles:  # the clip's lift above its lowest ankle, over the ground here
        targets.append(glm.vec3(a.x, a.y, ground(a.x, a.y) + rest_ankle + (a.z - lowest)))
    # the hips drop until the foot that needs it most can reach
    drop = min(t.z - a.z for t, a in zip(targets, ankles, strict=True))
    root = glm.vec3(origin.x, origin.y, drop)
    for leg, target in zip(legs, targets, strict=True):
        pos, rot = sk.world(root, turn, pose, s, only=(leg[-1],))
        points = sk.chain_points(leg, pos, rot, s)
        mid = (points[0] + points[-1]) * 0.5
        bend = points[1] - mid
        pole = bend if glm.length(bend) > 1e-4 * s else turn * glm.vec3(1.0, 0.0, 0.0)
        pose = sk.apply_chain(leg, ik.two_bone(*points, target, pole), root, turn, pose, s)
    return pose, drop - origin.z


def reach_arm(sk: Skeleton, arm: list[int], limits: list, pose, origin: glm.vec3,
              turn: glm.quat, s: float, aim: glm.vec3, weight: float) -> list[glm.quat]:
    """The pose with the ``arm`` chain's hand turned toward ``aim``, by ``weight`` (0..1).

    ``limits`` are the CCD's per-joint bounds, radians or None; ``pose`` is changed
    in place and returned.
    """
    pos, rot = sk.world(origin, turn, pose, s, only=(arm[-1],))
    points = sk.chain_points(arm, pos, rot, s)
    if len(arm) == 2:
        pole = turn * glm.vec3(-1.0, 0.0, -1.0)  # elbow back and down
        solved = ik.two_bone(*points, aim, pole)
    else:
        solved = ik.ccd(points, aim, CCD_ITERATIONS, CCD_TOLERANCE * s, limits)
    reached = sk.apply_chain(arm, solved, origin, turn, pose, s)
    w = weight * weight * (3.0 - 2.0 * weight)  # smoothstep: the arm eases in and out
    for i in arm:
        pose[i] = slerp_short(pose[i], reached[i], w)
    return pose
