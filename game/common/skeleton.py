"""A tree of rigid parts joined at joints: forward kinematics and chains for IK.

Each part hangs from its parent at ``joint`` (a point in the parent's frame, units
before the figure's scale) and turns there by ``rest * pose``: a fixed rest rotation
and the animated one. So, walking the tree from the root as the matrix stack does::

    position_j = position_parent + rotation_parent * (joint_j * scale)
    rotation_j = rotation_parent * rest_j * pose_j

The root's parent is the figure itself (its ground point and yaw). A part's ``tip``
is the end of its bone in its own frame: where the next joint of a limb is, or the
effector of a chain. Parts come parents first, so one pass computes them all.

An IK solver (:mod:`game.core.ik`) moves a chain's joint positions;
:meth:`Skeleton.apply_chain` turns those back into pose rotations, bone by bone from
the root of the chain, each by the shortest rotation from its old direction to its
new one (so a limb keeps its twist).
"""

from __future__ import annotations

from dataclasses import dataclass

from pyglm import glm

from game.core.ik import rotation_between


@dataclass
class Part:
    """One rigid part: where it joins its parent, how it rests, what it looks like."""

    name: str
    parent: int  # index of the parent part, -1 for the root
    joint: glm.vec3  # in the parent's frame, units
    rest: glm.quat
    shape: str  # "box", "sphere", "cylinder", "mesh" or "none"
    size: glm.vec3  # extents of the shape, units
    center: glm.vec3  # the shape's centre in the part's frame, units
    tip: glm.vec3  # the end of the bone in the part's frame, units
    color: tuple[float, float, float, float]
    mesh: str | None = None


class Skeleton:
    """The parts of a figure in tree order (every parent before its children)."""

    def __init__(self, parts: list[Part]):
        self.parts = parts
        self.index = {p.name: i for i, p in enumerate(parts)}
        for i, p in enumerate(parts):
            if p.parent >= i:
                raise ValueError(f"part {p.name!r} comes before its parent")
        self.children = [[j for j, q in enumerate(parts) if q.parent == i]
                         for i in range(len(parts))]

    def __len__(self) -> int:
        return len(self.parts)

    def rest_pose(self) -> list[glm.quat]:
        """Identity pose rotations: every part at rest."""
        return [glm.quat() for _ in self.parts]

    def world(self, origin: glm.vec3, turn: glm.quat, pose, scale: float = 1.0,
              only=None):
        """(positions, rotations) of every joint in world space.

        ``only``, a tuple of part indices, limits the walk to those parts and their
        parents (the others are None): the same sums for them, for a fraction of the
        work when IK asks about one limb of many.
        """
        if only is not None:
            return self._world_of(self._lineage(only), origin, turn, pose, scale)
        pos: list[glm.vec3] = []
        rot: list[glm.quat] = []
        for part, q in zip(self.parts, pose, strict=True):
            if part.parent < 0:
                ppos, prot = origin, turn
            else:
                ppos, prot = pos[part.parent], rot[part.parent]
            pos.append(ppos + prot * (part.joint * scale))
            rot.append(prot * part.rest * q)
        return pos, rot

    def _lineage(self, only: tuple) -> list[int]:
        """The parts in ``only`` and all their parents, in tree order (remembered)."""
        cache = self.__dict__.setdefault("_lineages", {})
        found = cache.get(only)
        if found is None:
            keep = set()
            for i in only:
                while i >= 0 and i not in keep:
                    keep.add(i)
                    i = self.parts[i].parent
            found = cache[only] = sorted(keep)
        return found

    def _world_of(self, indices, origin, turn, pose, scale):
        n = len(self.parts)
        if len(pose) != n:
            raise ValueError(f"a pose of {len(pose)} rotations for {n} parts")
        pos: list = [None] * n
        rot: list = [None] * n
        parts = self.parts
        for i in indices:
            part = parts[i]
            if part.parent < 0:
                ppos, prot = origin, turn
            else:
                ppos, prot = pos[part.parent], rot[part.parent]
            pos[i] = ppos + prot * (part.joint * scale)
            rot[i] = prot * part.rest * pose[i]
        return pos, rot

    def tip(self, i: int, pos, rot, scale: float = 1.0) -> glm.vec3:
        """World position of part i's tip."""
        return pos[i] + rot[i] * (self.parts[i].tip * scale)

    def chain_points(self, chain: list[int], pos, rot, scale: float = 1.0) -> list[glm.vec3]:
        """Joint positions of a chain of parts (each the parent of the next), then its tip."""
        return [glm.vec3(pos[i]) for i in chain] + [self.tip(chain[-1], pos, rot, scale)]

    def check_chain(self, chain: list[int]) -> None:
        """Raise ValueError unless each part of ``chain`` is the parent of the next."""
        for a, b in zip(chain, chain[1:], strict=False):
            if self.parts[b].parent != a:
                raise ValueError(f"{self.parts[b].name!r} does not hang from "
                                 f"{self.parts[a].name!r}")

    def apply_chain(self, chain: list[int], points, origin, turn, pose,
                    scale: float = 1.0) -> list[glm.quat]:
        """A new pose whose chain joints lie at ``points`` (same bone lengths), tip last."""
        pose = list(pose)
        limb = (chain[-1],)  # the chain hangs from one line of parents: walk only that
        for k, i in enumerate(chain):
            pos, rot = self.world(origin, turn, pose, scale, only=limb)
            end = pos[chain[k + 1]] if k + 1 < len(chain) else self.tip(i, pos, rot, scale)
            delta = rotation_between(end - pos[i], glm.vec3(points[k + 1]) - glm.vec3(points[k]))
            parent = self.parts[i].parent
            prot = turn if parent < 0 else rot[parent]
            pose[i] = glm.normalize(glm.inverse(self.parts[i].rest) * glm.inverse(prot)
                                    * delta * rot[i])
        return pose

    def set_world_rotation(self, i: int, want: glm.quat, origin, turn, pose,
                           scale: float = 1.0) -> list[glm.quat]:
        """A new pose in which part i has world rotation ``want`` (its parents unchanged)."""
        pose = list(pose)
        _, rot = self.world(origin, turn, pose, scale)
        parent = self.parts[i].parent
        prot = turn if parent < 0 else rot[parent]
        pose[i] = glm.normalize(glm.inverse(self.parts[i].rest) * glm.inverse(prot) * want)
        return pose
