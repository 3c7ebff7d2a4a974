"""``planet``: a textured, lit sphere that spins and orbits its parent.

Orbits are hierarchical (sun -> planet -> moon) and lie in the XY plane. The angles
come from the tick count (angle = phase + 2*pi*t/period), not from summing
``speed*dt``, so a planet is exactly back at its start after one period and never
drifts. Drawing walks the same hierarchy on the matrix stack, as the seed does:
rotate(rev_angle), translate(distance), rotate(rot_angle), sphere.

Planets push ships away instead of pulling them (the choice the slides suggest):
around every planet lies a repulsion zone, ``ZONE_FACTOR`` radii plus ``ZONE_PAD``
units from its centre, inside which a ship feels an outward acceleration that grows
linearly from 0 at the zone's edge to ``REPULSION_ACCEL`` at the surface (and keeps
growing inside). Gravity would make every orbit a trap for the AI and for a new
player; a repulsion zone is the AI's first line of avoidance and keeps the game
readable. A ship that still touches the surface is destroyed (the avatar takes
damage and bounces off).
"""

from __future__ import annotations

import math

from pydantic import Field
from pyglm import glm

from game.api import (
    Color,
    GameObject,
    Light,
    Name,
    NonNegative,
    ObjectParams,
    Positive,
    TextureRef,
    Vec3,
)

Z = glm.vec3(0.0, 0.0, 1.0)
ZONE_FACTOR = 1.6  # planet radii; the repulsion zone's radius, besides ZONE_PAD
ZONE_PAD = 6.0  # units added to the zone radius, so small moons still push
REPULSION_ACCEL = 40.0  # units/s^2, outward, felt at the surface


class PlanetParams(ObjectParams):
    """Level keys of a planet."""

    kind: str = "planet"
    position: Vec3 = Field((0.0, 0.0, 0.0), description="Centre (units) when it has no parent.")
    parent: Name | None = Field(None, description="Name of the planet it orbits.")
    radius: Positive = Field(5.0, description="Sphere radius, units.")
    distance: NonNegative = Field(0.0, description="Orbit radius around the parent, units.")
    orbit_period: float = Field(
        0.0, ge=-1e5, le=1e5, description="Seconds per orbit; 0 = fixed; negative = clockwise."
    )
    spin_period: float = Field(
        0.0, ge=-1e5, le=1e5, description="Seconds per turn about its own axis; 0 = no spin."
    )
    phase_deg: float = Field(0.0, ge=-360, le=360, description="Orbit angle at t = 0, degrees.")
    texture: TextureRef | None = Field(None, description="Surface texture name or PNG path.")
    color: Color = Field((1.0, 1.0, 1.0), description="Tint multiplied with the texture.")
    emissive: bool = Field(False, description="A sun: glows and lights the scene.")

    def references(self):
        """Keys that name other objects."""
        return ("parent",)

    def chains(self):
        """Reference keys that form a hierarchy: no loops, at most MAX_CHAIN_DEPTH deep."""
        return ("parent",)


class Planet(GameObject):
    """A sphere on a (possibly nested) circular orbit."""

    kind = "planet"
    max_count = 5000  # most of them a level may place: 60 steps of a crowd take under 10 s
    Params = PlanetParams
    hittable = True  # shots stop at a planet (it takes no damage: no team, no health)

    def __init__(
        self,
        radius=5.0,
        position=(0, 0, 0),
        distance=0.0,
        orbit_period=0.0,
        spin_period=0.0,
        phase_deg=0.0,
        texture=None,
        color=(1, 1, 1),
        emissive=False,
        name=None,
    ):
        super().__init__(position=position, radius=radius, name=name)
        self.base_position = glm.vec3(position)
        self.distance = float(distance)
        self.orbit_period = float(orbit_period)
        self.spin_period = float(spin_period)
        self.phase = math.radians(phase_deg)
        self.texture = texture
        self.color = tuple(color)
        self.emissive = bool(emissive)
        self.parent_name = None
        self.rev_angle = self.phase  # radians, orbit angle about the parent
        self.rot_angle = 0.0  # radians, spin angle
        self._pose = (None, None, None)  # (t, centre, centre 1 ms later) last made
        self.update_pose(0.0)

    @classmethod
    def from_params(cls, p: PlanetParams, world):
        planet = cls(
            radius=p.radius,
            position=p.position,
            distance=p.distance,
            orbit_period=p.orbit_period,
            spin_period=p.spin_period,
            phase_deg=p.phase_deg,
            texture=p.texture,
            color=p.color,
            emissive=p.emissive,
            name=p.name,
        )
        planet.parent_name = p.parent
        return planet

    def link(self, by_name: dict) -> None:
        """Resolve the parent by name (called by the game's setup)."""
        if self.parent_name:
            self.parent = by_name[self.parent_name]
            self.update_pose(self.world.time if self.world else 0.0)

    # -- angles and positions, all functions of time ------------------------------
    def angles_at(self, t: float) -> tuple[float, float]:
        """(orbit angle, spin angle) in radians at time t seconds."""
        return self.phase + _turns(t, self.orbit_period), _turns(t, self.spin_period)

    def lineage(self) -> list[Planet]:
        """This planet and the planets it orbits, outermost (the root) first.

        A loop is refused when the level is checked, and the depth is at most
        ``MAX_CHAIN_DEPTH``; the walk is a loop, not a recursion, whatever the depth.
        """
        chain, p = [], self
        while isinstance(p, Planet):
            chain.append(p)
            p = p.parent
        chain.reverse()
        return chain

    def position_at(self, t: float) -> glm.vec3:
        """World-space centre at time t, through the whole parent chain."""
        chain = self.lineage()
        centre = chain[0].base_position
        for p in chain:  # the root's centre plus each orbit's offset, root first
            rev, _ = p.angles_at(t)
            centre = centre + glm.vec3(math.cos(rev), math.sin(rev), 0.0) * p.distance
        return centre

    def update_pose(self, t: float) -> None:
        """Set angles, position and velocity for time t.

        The velocity is numeric: the centre 1 ms later, less the centre now, per second.
        Both centres are summed in one walk of the chain (as :meth:`position_at` sums
        each), root first; when the parent has just made its own for the same t (the
        step moves parents first), they are its sums plus this orbit's offset, the
        same float32 operations in the same order.
        """
        self.rev_angle, self.rot_angle = self.angles_at(t)
        t_later = t + 1e-3
        parent = self.parent
        if isinstance(parent, Planet) and parent._pose[0] == t:
            _, now, later = parent._pose
            chain = (self,)
        else:
            chain = self.lineage()
            now = later = chain[0].base_position
        cos, sin = math.cos, math.sin
        for p in chain:
            rev = p.phase + _turns(t, p.orbit_period)
            now = now + glm.vec3(cos(rev), sin(rev), 0.0) * p.distance
            rev = p.phase + _turns(t_later, p.orbit_period)
            later = later + glm.vec3(cos(rev), sin(rev), 0.0) * p.distance
        self._pose = (t, glm.vec3(now), later)  # for its moons (position may be moved)
        self.position = now
        self.velocity = (later - now) * 1e3  # units/s

    def animate(self, dt):
        """Advance to the time of the next tick."""
        self.update_pose((self.world.tick + 1) * dt)

    # -- the repulsion zone ---------------------------------------------------------
    def zone_radius(self) -> float:
        """Radius of the repulsion zone around the centre, units."""
        return self.radius * ZONE_FACTOR + ZONE_PAD

    def pushes(self, dist: float) -> bool:
        """Whether :meth:`repulsion` is other than zero for a body ``dist`` units from
        the centre (always True for a kind with its own repulsion: ask it)."""
        cls = type(self)
        if cls.repulsion is not Planet.repulsion:
            return True
        # zone_radius() written out unless a kind overrides it (twelve asks a space step)
        zone = self.radius * ZONE_FACTOR + ZONE_PAD if cls.zone_radius is _ZONE_RADIUS \
            else self.zone_radius()
        return not (dist >= zone or dist < 1e-6)

    def repulsion(self, position: glm.vec3) -> glm.vec3:
        """Outward acceleration (units/s^2) a ship at ``position`` feels from this planet."""
        offset = position - self.position
        dist = glm.length(offset)
        zone = self.zone_radius()
        if dist >= zone or dist < 1e-6:
            return glm.vec3(0.0)
        depth = (zone - dist) / (zone - self.radius)  # 0 at the edge, 1 at the surface
        return offset * (REPULSION_ACCEL * depth / dist)

    # -- drawing -------------------------------------------------------------------
    def _apply_orbit(self, renderer, t: float) -> None:
        chain = self.lineage()
        renderer.translate(chain[0].base_position)
        for p in chain:  # the seed's nesting, root first, on one matrix stack level
            rev, _ = p.angles_at(t)
            renderer.rotate(rev, Z)
            renderer.translate((p.distance, 0.0, 0.0))
            renderer.rotate(-rev, Z)  # keep the spin axis and texture seam fixed in space

    def draw(self, renderer):
        """Matrix-stack hierarchy, then the spinning textured sphere."""
        t = (self.world.tick - 1 + renderer.alpha) * self.world.dt if self.world else 0.0
        _, rot = self.angles_at(t)
        renderer.push()
        self._apply_orbit(renderer, t)
        renderer.rotate(rot, Z)
        emission = self.color if self.emissive else (0.0, 0.0, 0.0)
        renderer.sphere(self.radius, self.texture, (*self.color, 1.0), emission)
        renderer.pop()

    def light(self):
        """A sun lights the scene from its centre."""
        if not self.emissive:
            return None
        return Light(glm.vec3(self.position), color=(1.0, 0.95, 0.85))

    def state(self):
        s = super().state()
        s.update(rev_angle=self.rev_angle, rot_angle=self.rot_angle)
        return s


_ZONE_RADIUS = Planet.zone_radius


def _turns(t: float, period: float) -> float:
    """2*pi times the fraction of a period that t is into it (negative: clockwise), rad.

    fmod(t, period) is exact, so this stays finite for any period where t / period
    could overflow (a level may give a period of 1e-311 s).
    """
    if not period:
        return 0.0
    return 2.0 * math.pi * (math.fmod(t, period) / period)
