"""``flag``: a cloth on a pole, waving in the wind: a parametric surface made into quads.

The cloth is the surface r(u, v, t) over u in [0, 1] (from the pole to the free edge)
and v in [0, 1] (from its bottom to its top), in the flag's own frame (x downwind,
z up, the pole's foot at the origin):

    x = W u
    y = a(u) sin(theta),  a(u) = A u,  theta = k (W u - c t) + q H v
    z = top - H + H v - D u^2

A travelling wave (wave number k = 2 pi / wavelength, speed c) runs from the pole to
the free edge; its amplitude grows from nothing at the pole, where the cloth is tied,
to A at the free edge; its crests lean (q = SLANT k per metre of height); the free
edge droops by D. The normal at each vertex is the cross product of the analytic
partial derivatives dr/du x dr/dv, normalised (:meth:`Cloth.partials`; each frame
:class:`ClothGrid` evaluates the same expressions), never a difference of neighbouring
vertices. The time t is simulated time, the tick count
times DT, taken between the last two steps by the frame's alpha as every kind's pose
is, so the same tick draws the same cloth on every run.

Drawn as one ``quads`` call: a grid of ``columns`` x ``rows`` quads, lit and
textured, twice: the front (the side dr/du x dr/dv points to, counter-clockwise) and
the back (the same corners in the other order, the normals negated), so both sides
are lit as they face the sun while back faces stay culled. The texture therefore
reads mirrored from behind, as a printed cloth does. The pole is a cylinder with a
ball on top.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from pydantic import Field, model_validator
from pyglm import glm

from game.api import (
    DT,
    Color,
    Degrees,
    Finite,
    GameObject,
    NonNegative,
    ObjectParams,
    TextureRef,
    ground_height,
)

Z = glm.vec3(0.0, 0.0, 1.0)
SLANT = 0.35  # the crests' lean: phase per metre of height over phase per metre of length
POLE_RADIUS = 0.05  # m
POLE_COLOR = (0.45, 0.33, 0.22, 1.0)  # weathered wood
FINIAL_RADIUS = 0.09  # m, the ball on top of the pole
FINIAL_COLOR = (0.85, 0.68, 0.25, 1.0)  # brass
CLOTH_SPECULAR = (0.06, 0.06, 0.06)  # cloth is dull: a faint, broad highlight
CLOTH_SHININESS = 6.0  # Phong exponent


class FlagParams(ObjectParams):
    """Level keys of a flag."""

    kind: str = "flag"
    position: tuple[Finite, Finite] = Field((0.0, 0.0), description="(x, y) of the pole's "
                                            "foot on the ground, m.")
    yaw_deg: Degrees = Field(0.0, description="Where the wind blows the cloth: its heading "
                             "from the pole to the free edge, degrees counter-clockwise "
                             "from +x.")
    pole_height: float = Field(5.0, ge=0.5, le=50, description="Height of the pole above "
                               "the ground, m; the cloth hangs from its top.")
    width: float = Field(2.4, ge=0.1, le=20, description="Length of the cloth from the pole "
                         "to its free edge, m.")
    height: float = Field(1.3, ge=0.1, le=20, description="Height of the cloth along the "
                          "pole, m (with droop, at most pole_height).")
    amplitude: NonNegative = Field(0.22, le=5, description="How far the cloth swings out at "
                                   "its free edge, m; it grows from 0 at the pole.")
    wavelength: float = Field(1.6, ge=0.05, le=100, description="Distance between two crests "
                              "along the cloth, m.")
    wave_speed: float = Field(2.4, ge=0, le=100, description="How fast the crests run from "
                              "the pole to the free edge, m/s (0: a frozen wave).")
    droop: NonNegative = Field(0.12, le=5, description="How far the free edge hangs below "
                               "the pole's end of the cloth, m.")
    columns: int = Field(24, ge=1, le=128, description="Quads along the cloth (more: "
                         "smoother waves).")
    rows: int = Field(8, ge=1, le=128, description="Quads up the cloth.")
    texture: TextureRef = Field("banner", description="Texture of the cloth, from the pole "
                                "(its left edge) to the free edge; the same seen mirrored "
                                "from the back.")
    color: Color = Field((1.0, 1.0, 1.0), description="Tint of the cloth, times its texture.")

    @model_validator(mode="after")
    def _cloth_on_the_pole(self):
        if self.height + self.droop > self.pole_height:  # it would hang into the ground
            raise ValueError(f"height + droop ({self.height + self.droop:g}) must be at most "
                             f"pole_height ({self.pole_height:g})")
        return self


@dataclass(frozen=True)
class Cloth:
    """The waving surface r(u, v, t) in the flag's frame (see the module's docstring)."""

    width: float  # m, W: from the pole to the free edge
    height: float  # m, H: up the pole
    top: float  # m, where the cloth's top edge is tied to the pole, above its foot
    amplitude: float  # m, A: the swing at the free edge
    wavelength: float  # m, between two crests
    speed: float  # m/s, c: how fast the crests run out
    droop: float  # m, D: how far the free edge hangs

    @property
    def k(self) -> float:
        """The wave number, radians per metre along the cloth."""
        return 2.0 * math.pi / self.wavelength

    def phase(self, u, v, t: float):
        """theta(u, v, t) in radians: the travelling wave's phase."""
        k = self.k
        return k * (self.width * u - self.speed * t) + SLANT * k * self.height * v

    def position(self, u, v, t: float) -> np.ndarray:
        """r(u, v, t): points (..., 3), m, for arrays u, v in [0, 1] and time t, s."""
        u, v = np.asarray(u, np.float64), np.asarray(v, np.float64)
        swing = self.amplitude * u * np.sin(self.phase(u, v, t))
        z = self.top - self.height + self.height * v - self.droop * u * u
        return np.stack(np.broadcast_arrays(self.width * u, swing, z), axis=-1)

    def partials(self, u, v, t: float) -> tuple[np.ndarray, np.ndarray]:
        """(dr/du, dr/dv), each (..., 3): the analytic partial derivatives of r."""
        u, v = np.asarray(u, np.float64), np.asarray(v, np.float64)
        theta = self.phase(u, v, t)
        s, c = np.sin(theta), np.cos(theta)
        a, k, w, h = self.amplitude, self.k, self.width, self.height
        zero = np.zeros_like(theta)
        du = np.stack(np.broadcast_arrays(
            w + zero, a * s + a * u * c * k * w, -2.0 * self.droop * u + zero), axis=-1)
        dv = np.stack(np.broadcast_arrays(zero, a * u * c * SLANT * k * h, h + zero), axis=-1)
        return du, dv

    def normals(self, u, v, t: float) -> np.ndarray:
        """Unit normals (..., 3): dr/du x dr/dv, normalised (the front side's)."""
        du, dv = self.partials(u, v, t)
        n = np.cross(du, dv)
        return n / np.linalg.norm(n, axis=-1, keepdims=True)


class ClothGrid:
    """A :class:`Cloth` sampled at fixed (u, v): what time does not change is kept.

    ``fill`` writes r and the unit normal at time t with one sine and cosine per vertex
    and the cross product of the partials written out: the same numbers as
    ``Cloth.position`` and ``Cloth.normals`` (a test checks it) in a sixth of the time
    (about 80 against 550 us a frame for the 25 x 9 vertices of troll/level1's flag).
    """

    def __init__(self, cloth: Cloth, u: np.ndarray, v: np.ndarray):
        k, w, h, a = cloth.k, cloth.width, cloth.height, cloth.amplitude
        self.omega = k * cloth.speed  # rad/s
        self.space = cloth.phase(u, v, 0.0)  # theta at t = 0
        self.au = a * u  # the swing's amplitude at each vertex, m
        self.x = w * u
        self.z = cloth.top - h + h * v - cloth.droop * u * u
        self.pz = -2.0 * cloth.droop * u  # z of dr/du
        self.wh = w * h  # -y of the normal before normalising: W H
        self.kw, self.qh = k * w, SLANT * k * h
        self.a, self.w, self.h = a, w, h

    def fill(self, t: float, vertices: np.ndarray, normals: np.ndarray) -> None:
        """Front rows then back rows of (2N, 3) ``vertices`` and ``normals`` at time t."""
        n = len(self.x)
        theta = self.space - self.omega * t
        s, c = np.sin(theta), np.cos(theta)
        auc = self.au * c
        py = self.a * s + auc * self.kw  # y of dr/du
        qy = auc * self.qh  # y of dr/dv
        nx = py * self.h - self.pz * qy  # dr/du x dr/dv, with dr/du = (W, py, pz) and
        nz = self.w * qy  # dr/dv = (0, qy, H)
        inv = 1.0 / np.sqrt(nx * nx + self.wh * self.wh + nz * nz)
        front, back = vertices[:n], vertices[n:]
        front[:, 0], front[:, 1], front[:, 2] = self.x, self.au * s, self.z
        back[:] = front
        nf, nb = normals[:n], normals[n:]
        nf[:, 0], nf[:, 1], nf[:, 2] = nx * inv, -self.wh * inv, nz * inv
        np.negative(nf, out=nb)


def grid(columns: int, rows: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(u, v, quads) of a (rows + 1) x (columns + 1) vertex grid.

    u and v are flat arrays over the vertices (row by row, u fastest); each quad's four
    indices run (u, v), (u + 1, v), (u + 1, v + 1), (u, v + 1): counter-clockwise seen
    from the side dr/du x dr/dv points to.
    """
    u, v = np.meshgrid(np.linspace(0.0, 1.0, columns + 1), np.linspace(0.0, 1.0, rows + 1))
    i = np.arange((rows + 1) * (columns + 1)).reshape(rows + 1, columns + 1)
    quads = np.stack([i[:-1, :-1], i[:-1, 1:], i[1:, 1:], i[1:, :-1]], axis=-1).reshape(-1, 4)
    return u.ravel(), v.ravel(), quads


class Flag(GameObject):
    """A flag on a pole whose cloth waves in the wind (decoration: nothing hits it)."""

    kind = "flag"
    Params = FlagParams

    def __init__(self, p: FlagParams, ground: float = 0.0):
        # the radius is its reach seen from above (the editor's footprint): the circle the
        # cloth sweeps round the pole as the wind turns; nothing collides with a flag
        super().__init__(position=(*p.position, ground), radius=p.width + p.amplitude,
                         name=p.name)
        self.p = p
        self.yaw = math.radians(p.yaw_deg)
        self.orientation = glm.angleAxis(self.yaw, Z)
        self.prev_orientation = glm.quat(self.orientation)
        self.cloth = Cloth(p.width, p.height, p.pole_height, p.amplitude, p.wavelength,
                           p.wave_speed, p.droop)
        self.u, self.v, quads = grid(p.columns, p.rows)
        self.sampled = ClothGrid(self.cloth, self.u, self.v)
        n = len(self.u)
        # both sides in one draw: the back's corners in the other order, on copies of the
        # vertices whose normals are negated
        self.indices = np.ascontiguousarray(
            np.concatenate([quads, quads[:, ::-1] + n]), np.uint32)
        uv = np.stack([self.u, self.v], axis=-1)
        self.texcoords = np.ascontiguousarray(np.concatenate([uv, uv]), np.float32)
        self.vertices = np.zeros((2 * n, 3), np.float32)  # filled by each draw
        self.normals = np.zeros((2 * n, 3), np.float32)
        self.settled = False

    @classmethod
    def from_params(cls, p: FlagParams, world):
        flag = cls(p, ground_height(world, *p.position))
        flag.world = world
        return flag

    def control(self, dt):
        if not self.settled:  # the terrain may come after the flag in the file
            self.position.z = ground_height(self.world, self.position.x, self.position.y)
            self.prev_position = glm.vec3(self.position)
            self.settled = True

    # -- drawing ---------------------------------------------------------------------
    def wave_time(self, alpha: float) -> float:
        """Simulated time of this frame, s: between the last two steps by ``alpha``."""
        tick = self.world.tick if self.world is not None else 0
        return max(0.0, tick - 1.0 + alpha) * DT

    def cloth_arrays(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """(vertices, normals) of both sides at time t, in the flag's frame, float32."""
        self.sampled.fill(t, self.vertices, self.normals)
        return self.vertices, self.normals

    def draw(self, renderer):
        p = self.p
        vertices, normals = self.cloth_arrays(self.wave_time(renderer.alpha))
        renderer.push()
        renderer.translate(self.lerp_position(renderer.alpha))
        renderer.rotate(self.yaw, Z)
        renderer.push()
        renderer.translate((0.0, 0.0, p.pole_height / 2.0))
        renderer.cylinder(POLE_RADIUS, p.pole_height, POLE_COLOR, slices=10)
        renderer.translate((0.0, 0.0, p.pole_height / 2.0 + FINIAL_RADIUS * 0.6))
        renderer.sphere(FINIAL_RADIUS, None, FINIAL_COLOR, slices=10, stacks=6)
        renderer.pop()
        renderer.material(specular=CLOTH_SPECULAR, shininess=CLOTH_SHININESS)
        renderer.quads(vertices, normals, self.texcoords, texture=p.texture,
                       color=(*p.color, 1.0), indices=self.indices)
        renderer.pop()


__all__ = ["Cloth", "ClothGrid", "Flag", "FlagParams", "grid"]
