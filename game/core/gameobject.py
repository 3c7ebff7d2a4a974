"""GameObject: the base of every kind of thing in a world.

An object holds state only (position, velocity, orientation, ...). Each simulation
step the world calls, in this fixed order over all objects:

1. ``control(dt)`` on every object, each followed by ``interact(other)`` for the
   objects whose kinds it lists in ``interacts_with``;
2. ``animate(dt)`` on every object.

Then each drawn frame calls ``draw(renderer)``. Every phase is a no-op by default.

Kinds declare what they are instead of being listed in other kinds' files:
``hittable`` (projectiles aim at it), ``team`` (projectiles never hit their owner's
team), and they take damage through one path, ``world.damage(target, amount,
source)`` (:meth:`game.core.world.World.damage`, in the manner of Quake 2's
``T_Damage``): it checks the team and ``vulnerable()``, lowers ``health``, records the
hurt for the HUD, emits ``killed`` and calls the kind's ``pain`` or ``die`` hook. A
projectile lists :data:`HITTABLE` in ``interacts_with`` to meet every hittable kind of
its game.

The instance attributes below (annotated on the class, with their units) are the
engine's part of every object; docs/api.md lists them from these lines. Those in
:data:`ENGINE_OWNED` only the engine writes. A kind must not redefine any of them
as a class attribute, property or method: registration refuses it
(:func:`shadowed_attributes`), where it used to crash at the first step.
"""

from __future__ import annotations

import math
import warnings
from typing import TYPE_CHECKING, Any, ClassVar

from pyglm import glm

from game.core.physics import ray_sphere

if TYPE_CHECKING:
    from game.core.draw import Renderer
    from game.core.world import World

HITTABLE = "*hittable"  # in interacts_with: every kind whose class sets hittable = True
# Instance attributes only the engine writes (join, kill, save_previous, world.damage);
# a kind reads them.
ENGINE_OWNED = frozenset({"alive", "world", "id", "prev_position", "prev_orientation",
                          "hurt_tick", "hurt_from"})


class GameObject:
    """A thing in the world with position, velocity, acceleration and orientation.

    Class attributes a kind sets:

    * ``kind``: the key this class has in level files and in the registry.
    * ``interacts_with``: kinds whose objects this one's ``interact`` is called with.
    * ``transparent``: drawn in the blended pass, after all opaque objects.
    * ``depth_sorted``: a transparent object that must be drawn back to front (alpha
      blending); False for additive glows, whose order changes nothing.
    * ``Params``: a pydantic model of the level-file keys (an ``ObjectParams``).
    * ``hittable``: projectiles (kinds that list :data:`HITTABLE`) test against it.
    * ``team``: a side ("player", "raiders"); a projectile never hits objects of its
      owner's team, nor does ``world.damage`` let a source hurt its own side. None: no
      side, hit by everyone's shots.
    * ``max_count``: how many of this kind one level may place, so that any level
      within the limits simulates in bounded time (``bench hostile`` measures them).
    * ``planar_reach``: ``reach()`` is measured in the x-y plane (walkers).
    * ``top_speed_key``: the level key that bounds how fast the object moves
      (``"max_speed"``, units/s); ``validate`` warns where a path asks for more. None:
      it follows a path at any speed (a camera).
    * ``path_on_ground``: it walks only a path's x, y (the ground sets its height), so
      path advice measures the path's speed in the x-y plane.

    The instance attributes are in the table below; a kind sets its own in
    ``__init__`` (after ``super().__init__``) and must not redefine the engine's.
    """

    kind: ClassVar[str] = "object"
    interacts_with: ClassVar[tuple[str, ...]] = ()
    planar_reach: ClassVar[bool] = False  # reach() is measured in the x-y plane
    transparent: ClassVar[bool] = False
    depth_sorted: ClassVar[bool] = True
    Params: ClassVar[Any] = None
    hittable: ClassVar[bool] = False
    team: ClassVar[str | None] = None
    top_speed_key: ClassVar[str | None] = None  # level key of the top speed, units/s
    path_on_ground: ClassVar[bool] = False  # a path's x, y only (path advice)
    max_count: ClassVar[int] = 10_000  # objects; the level-wide limit, MAX_OBJECTS
    memory_bytes: ClassVar[int] = 4096  # bytes an object of the kind holds (measured)

    # -- instance attributes (the table in docs/api.md is made from these lines) -------
    position: glm.vec3  # units, world frame; the kind moves it (in animate)
    velocity: glm.vec3  # units/s; the kind sets it; the broad phase and sweeps read it
    acceleration: glm.vec3  # units/s^2; the kind sets it when it integrates forces
    orientation: glm.quat  # model -> world rotation; identity faces +X, +Z up
    radius: float  # units; the bounding sphere (rays, the broad phase, projectiles)
    name: str | None  # the level's name for it (`name = "..."`), or None
    parent: GameObject | None  # the object it dies with (the world kills it then)
    health: float = math.inf  # points; the kind sets the start, world.damage lowers it; inf: unhurt
    alive: bool  # False once kill() was called; the world removes it after the phase
    world: World | None  # the world it joined (World.join sets it), None before
    id: int  # unique in its world, increasing in join order (0 before joining)
    prev_position: glm.vec3  # units; position at the start of this step (for lerp_position)
    prev_orientation: glm.quat  # orientation at the start of this step
    hurt_tick: int  # the tick world.damage last hurt it; -1: never
    hurt_from: glm.vec3 | None  # units; where that damage's source stood, None: no source

    def __init__(
        self,
        position=(0.0, 0.0, 0.0),
        velocity=(0.0, 0.0, 0.0),
        radius: float = 1.0,
        name: str | None = None,
    ):
        self.position = glm.vec3(position)
        self.velocity = glm.vec3(velocity)
        self.acceleration = glm.vec3(0.0)
        self.orientation = glm.quat()  # model -> world rotation; identity faces +X
        self.radius = float(radius)  # bounding sphere, units
        self.name = name
        self.alive = True
        self.world: World | None = None
        self.id = 0  # assigned by World.join; also the stable iteration order
        self.parent: GameObject | None = None  # killed with its parent
        self.prev_position = glm.vec3(self.position)
        self.prev_orientation = glm.quat(self.orientation)
        self.hurt_tick = -1
        self.hurt_from: glm.vec3 | None = None

    # -- construction from a level -------------------------------------------------
    @classmethod
    def from_params(cls, params, world: World) -> GameObject:
        """Build an object from its validated ``Params`` (a level-file entry)."""
        raise NotImplementedError(f"{cls.__name__} cannot be placed in a level")

    @classmethod
    def memory(cls, params) -> int:
        """Bytes an object of these params holds, toward the level's memory budget.

        ``memory_bytes`` by default; a kind that keeps buffers of its own (particles,
        a height field) adds them here. Shared assets (textures, meshes, models) are
        counted once per file by the level check, not here.
        """
        return cls.memory_bytes

    # -- the phases ----------------------------------------------------------------
    def control(self, dt: float) -> None:
        """Think and obey the world's laws: AI decisions, forces, input, firing.

        Reset per-step accumulators (force) here; ``interact`` calls follow.
        Do not move the object here: that is ``animate``'s job.
        """

    def interact(self, other: GameObject) -> None:
        """React to one other object of a kind listed in ``interacts_with``.

        Called right after this object's ``control`` in the same step: add forces
        (gravity, avoidance), test collisions, aim at targets.
        """

    def interact_all(self, others) -> None:
        """``interact`` with each of ``others`` (the objects of one partner kind, in
        world order) that is not this one and is alive, while this one is alive.

        The world calls it with a whole kind when it visits every pair; the broad
        phase, when it prunes, calls ``interact`` with each candidate instead. A kind
        overrides it only to do the same faster: a projectile testing every target
        reads its own values once, not once a pair.
        """
        for other in others:
            if other is not self and other.alive and self.alive:
                self.interact(other)

    def reach(self, kind: str) -> float:
        """How far this object's ``interact`` reaches objects of ``kind``, in units.

        A promise for the world's broad phase (``game.core.broadphase``): interact
        with an object of that kind does nothing while the centres are farther apart
        than ``reach + other.radius + |other.velocity| * dt`` (plus how far the other's
        ``hit_center`` lies from its centre). The default, ``math.inf``, visits them
        all. With ``planar_reach = True`` on the kind the distance is measured in the
        x-y plane only (walkers: the ground's height differs under them).

        The broad phase follows objects that ``control`` (its own object only) and
        ``interact`` (both) move, so bounces and pushes keep the results exact.
        """
        return math.inf

    def animate(self, dt: float) -> None:
        """Move: integrate acceleration and velocity, advance angles and keyframes."""

    def draw(self, renderer: Renderer) -> None:
        """Describe how the object looks through ``renderer`` (a ``game.api.Renderer``).

        Use ``self.lerp_position(renderer.alpha)`` for smooth motion. Never call
        OpenGL from here: the renderer owns all GL state.
        """

    def intersect(self, origin: glm.vec3, direction: glm.vec3) -> float | None:
        """Ray query: the t at which origin + t*direction first meets the object.

        The default tests the bounding sphere.
        """
        return ray_sphere(origin, direction, self.position, self.radius)

    def ray_bound(self):
        """(centre, radius): a sphere holding everything ``intersect`` can hit, or None.

        The world's ray queries skip objects whose sphere the ray misses. The default
        is the bounding sphere for the default ``intersect``; a kind with its own
        ``intersect`` gives None (always asked) unless it says better.
        """
        if type(self).intersect is GameObject.intersect:
            return self.position, self.radius
        return None

    def light(self):
        """A ``game.api.Light`` this object casts (a sun), or None."""
        return None

    # -- damage: world.damage(target, amount, source) calls these hooks ----------------
    def pain(self, amount: float, source: GameObject | None, cause: str) -> None:
        """Damage landed and the object lives on (``health`` > 0): react (a pain clip).

        Called by ``world.damage`` after ``health`` went down by ``amount``; ``source``
        is who dealt it (a shooter, a troll, a planet) or None; ``cause`` how ("shot",
        "collision", ...). The default does nothing.
        """

    def die(self, source: GameObject | None, cause: str) -> None:
        """Damage brought ``health`` to 0 or below: the default kills the object.

        Called by ``world.damage`` once, after the ``killed`` event; a kind overrides
        it to explode, play a death clip (and kill itself later), credit a score, ...
        """
        self.kill()

    def take_damage(self, amount: float, source: GameObject | None = None, **info) -> None:
        """Deprecated: call ``self.world.damage(self, amount, source)`` instead.

        Kept for one release for outside code that calls it; a kind that still defines
        its own ``take_damage`` is called by ``world.damage`` (with a warning) in place
        of the engine's health, ``pain`` and ``die``.
        """
        if type(self).take_damage is not GameObject.take_damage:
            return  # a kind's own take_damage called super(): the old default did nothing
        warnings.warn("GameObject.take_damage is deprecated; call world.damage(target, "
                      "amount, source)", DeprecationWarning, stacklevel=2)
        if self.world is not None:
            self.world.damage(self, amount, source, **info)

    def vulnerable(self) -> bool:
        """Whether a hit now lands (``world.damage`` asks; projectiles too): a dying troll
        lets stones pass. Default: alive."""
        return self.alive

    def hit_center(self) -> glm.vec3:
        """The centre of the sphere (of ``radius``) that projectiles test against."""
        return self.position

    def hostile_to(self, other: GameObject) -> bool:
        """Whether this object's shots may hit ``other``: not itself, not its own team."""
        if other is self:
            return False
        return self.team is None or other.team is None or self.team != other.team

    # -- helpers -------------------------------------------------------------------
    def kill(self) -> None:
        """Mark the object dead; the world removes it between phases (deferred)."""
        self.alive = False

    def save_previous(self) -> None:
        """Remember this step's start pose, for interpolated drawing."""
        self.prev_position = glm.vec3(self.position)
        self.prev_orientation = glm.quat(self.orientation)

    def lerp_position(self, alpha: float) -> glm.vec3:
        """Position between the previous and the current step, alpha in [0, 1]."""
        return glm.mix(self.prev_position, self.position, alpha)

    def lerp_orientation(self, alpha: float) -> glm.quat:
        """Orientation between the previous and the current step (slerp)."""
        return glm.slerp(self.prev_orientation, self.orientation, alpha)

    def state(self) -> dict:
        """The simulation state that the state hash covers; kinds extend it."""
        return {
            "position": self.position,
            "velocity": self.velocity,
            "orientation": self.orientation,
            "alive": self.alive,
        }

    def __repr__(self) -> str:
        label = f" {self.name!r}" if self.name else ""
        return f"<{type(self).__name__}#{self.id}{label} at {tuple(self.position)}>"


def instance_attributes(cls=GameObject) -> list[str]:
    """The names of the engine's instance attributes of ``cls`` (its annotated, non-
    ClassVar class-body lines), in order: what docs/api.md lists and kinds may not shadow."""
    return [name for name, kind in cls.__dict__.get("__annotations__", {}).items()
            if not str(kind).startswith(("ClassVar", "typing.ClassVar"))]


def shadowed_attributes(cls) -> list[tuple[type, str]]:
    """(defining class, name) for each engine instance attribute a kind redefines.

    A class attribute, property or method of that name, on the kind or any base below
    GameObject, shadows what the engine sets in every object (an ``alive`` property
    without a setter crashed the first ``kill()``). ``health`` may be a plain number
    (a class-wide start value); as anything else it is shadowed too.
    """
    owned = instance_attributes()
    out = []
    for base in cls.__mro__:
        if base is GameObject or not issubclass(base, GameObject):
            continue
        for name in owned:
            if name not in vars(base):
                continue
            value = vars(base)[name]
            if name == "health" and isinstance(value, int | float) and not isinstance(value, bool):
                continue
            out.append((base, name))
    return out
