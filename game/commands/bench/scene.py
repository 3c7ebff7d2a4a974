"""The ``scene`` case: spinning textured spheres and drifting billboards, and its floor.

N lit spheres (32 slices x 16 stacks, a 64x64 texture), each its own game object
spinning about +Z, on a square grid facing the camera; M additive billboards, each
its own game object drifting through a box in front of them (or, with
``--particles``, one object drawing all M from numpy arrays). The world steps once
per frame, untimed; the timed part is ``draw_frame`` plus ``glFinish``.

The floor (``--floor``) draws the same scene in the same process the leanest way we
could write in raw PyOpenGL: one display list per sphere called under a pushed
translate and rotate, the texture and material set once, and all billboards as one
client-array draw of quads made in numpy. Its state is copied from the world before
each frame (untimed), so both draw the same picture; the two are timed in
alternating blocks so that load from other processes slows both alike.
"""

from __future__ import annotations

import math

import numpy as np
from pyglm import glm

from game.core.draw import Light, RenderSettings, View
from game.core.gameobject import GameObject
from game.core.world import World

SPHERE_RADIUS = 1.0  # units
SPACING = 2.6  # units between sphere centres on the grid
SPIN = 1.3  # rad/s, spin of every sphere about +Z
BILLBOARD_SIZE = 0.25  # units, half-width of a billboard
DRIFT = 0.8  # units/s, largest drift speed of a billboard
TEXTURE = "bench_checker"  # the spheres' procedural 64x64 texture
GLOW = "glow"  # the billboards' texture (assets/textures/glow.png)
FOV = 60.0  # degrees, vertical
SLICES, STACKS = 32, 16


def checker(size: int = 64, squares: int = 8) -> np.ndarray:
    """An (size, size, 3) uint8 two-colour checker board, the spheres' texture."""
    i = np.arange(size) * squares // size
    board = (i[:, None] + i[None, :]) % 2
    out = np.empty((size, size, 3), np.uint8)
    out[board == 0] = (230, 200, 90)
    out[board == 1] = (60, 90, 170)
    return out


class Spinner(GameObject):
    """A textured sphere spinning about +Z."""

    kind = "bench_sphere"

    def __init__(self, position, phase: float):
        super().__init__(position=position, radius=SPHERE_RADIUS)
        self.angle = self.prev_angle = phase  # rad

    def save_previous(self):
        super().save_previous()
        self.prev_angle = self.angle

    def animate(self, dt):
        self.angle += SPIN * dt

    def draw(self, renderer):
        a = renderer.alpha
        renderer.push()
        renderer.translate(self.position)
        renderer.rotate(self.prev_angle + (self.angle - self.prev_angle) * a, glm.vec3(0, 0, 1))
        renderer.sphere(SPHERE_RADIUS, TEXTURE, slices=SLICES, stacks=STACKS)
        renderer.pop()


class Drifter(GameObject):
    """One additive billboard drifting inside the box, bouncing off its walls."""

    kind = "bench_billboard"
    transparent = True
    depth_sorted = False  # additive: the order changes nothing

    def __init__(self, position, velocity, color, box):
        super().__init__(position=position, velocity=velocity, radius=BILLBOARD_SIZE)
        self.color = tuple(float(c) for c in color)
        self.box = box  # (lo, hi) glm.vec3 corners

    def animate(self, dt):
        p = self.position + self.velocity * dt
        lo, hi = self.box
        for i in range(3):
            if not lo[i] <= p[i] <= hi[i]:
                self.velocity[i] = -self.velocity[i]
                p[i] = min(max(p[i], lo[i]), hi[i])
        self.position = p

    def draw(self, renderer):
        renderer.billboard(self.lerp_position(renderer.alpha), BILLBOARD_SIZE, GLOW, self.color)


class Cloud(GameObject):
    """All billboards as one object with numpy arrays (``--particles``)."""

    kind = "bench_cloud"
    transparent = True
    depth_sorted = False

    def __init__(self, pos, vel, colors, box):
        super().__init__(position=tuple(pos.mean(axis=0)) if len(pos) else (0, 0, 0))
        self.pos, self.vel, self.colors = pos.astype(np.float64), vel.astype(np.float64), colors
        self.prev = self.pos.copy()
        self.lo = np.array(box[0], np.float64)
        self.hi = np.array(box[1], np.float64)
        self.sizes = np.full(len(pos), BILLBOARD_SIZE, np.float32)

    def save_previous(self):
        super().save_previous()
        self.prev = self.pos.copy()

    def animate(self, dt):
        p = self.pos + self.vel * dt
        out = (p < self.lo) | (p > self.hi)
        self.vel[out] = -self.vel[out]
        self.pos = np.clip(p, self.lo, self.hi)

    def lerp(self, alpha):
        return (self.prev + (self.pos - self.prev) * alpha).astype(np.float32)

    def draw(self, renderer):
        renderer.particles(self.lerp(renderer.alpha), self.sizes, self.colors, GLOW)


def layout(spheres: int, billboards: int, seed: int = 0):
    """Sphere centres, billboard positions, velocities, colours, the box and the camera."""
    side = max(1, math.ceil(math.sqrt(spheres)))
    half = (side - 1) * SPACING / 2.0
    centres = [glm.vec3(-half + (k % side) * SPACING, 0.0, half - (k // side) * SPACING)
               for k in range(spheres)]
    extent = half + SPHERE_RADIUS * 1.5
    distance = extent / math.tan(math.radians(FOV / 2)) * 1.15 + SPHERE_RADIUS
    lo = glm.vec3(-extent, -distance * 0.5, -extent)
    hi = glm.vec3(extent, -SPHERE_RADIUS * 1.5, extent)
    rng = np.random.default_rng(seed)
    pos = rng.uniform(tuple(lo), tuple(hi), (billboards, 3))
    vel = rng.uniform(-DRIFT, DRIFT, (billboards, 3))
    colors = np.column_stack([rng.uniform(0.3, 1.0, (billboards, 3)),
                              np.full(billboards, 0.6)]).astype(np.float32)
    camera = View(glm.vec3(0.0, -distance, 0.0), glm.vec3(0.0), glm.vec3(0, 0, 1),
                  fov_deg=FOV, near=0.5, far=distance * 4)
    return centres, pos, vel, colors, (lo, hi), camera


SUN = Light(glm.vec3(0.4, -0.8, 0.5), (1.0, 1.0, 1.0), directional=True)
AMBIENT = (0.2, 0.2, 0.2)
CLEAR = (0.02, 0.02, 0.05)  # the background colour


def build_world(spheres: int, billboards: int, particles: bool, seed: int = 0) -> World:
    """The scene as a world of game objects, seen from a fixed camera."""
    centres, pos, vel, colors, box, camera = layout(spheres, billboards, seed)
    world = World(seed=seed)
    for k, c in enumerate(centres):
        world.join(Spinner(c, phase=0.37 * k))
    if particles:
        world.join(Cloud(pos, vel, colors, box))
    else:
        for p, v, c in zip(pos, vel, colors, strict=True):
            world.join(Drifter(tuple(p), tuple(v), tuple(c), box))
    world.viewer = camera
    world.settings = RenderSettings(clear_color=CLEAR, ambient=AMBIENT, lights=[SUN])
    return world


def floor_frame(world: World, alpha: float):
    """This frame's sphere angles (degrees), billboard positions and colours (untimed)."""
    spheres = [o for o in world.objects if isinstance(o, Spinner)]
    angles = [math.degrees(s.prev_angle + (s.angle - s.prev_angle) * alpha) for s in spheres]
    clouds = [o for o in world.objects if isinstance(o, Cloud)]
    if clouds:
        return angles, clouds[0].lerp(alpha), clouds[0].colors
    drifters = [o for o in world.objects if isinstance(o, Drifter)]
    pos = np.array([tuple(d.lerp_position(alpha)) for d in drifters], np.float32)
    cols = np.array([d.color for d in drifters], np.float32)
    return angles, pos.reshape(-1, 3), cols.reshape(-1, 4)


ALPHA = 0.5  # the interpolation alpha every timed frame is drawn at


def run_scene(spheres: int, billboards: int, particles: bool, size, frames: int,
              floor: bool, profile=None, shots: str | None = None) -> dict:
    """Time the scene through the drawing interface, and its raw-GL floor when asked.

    ``shots``: a path prefix; the last frame of each is saved as ``<shots>-project.png``
    and ``<shots>-floor.png`` (to see that both draw the same picture).
    """
    from game.commands.bench.timing import interleaved, summary
    from game.render import ASSETS
    from game.render.context import Context
    from game.render.floor import Floor, SphereSpec
    from game.render.renderer import GLRenderer
    from game.render.textures import load_pixels

    world = build_world(spheres, billboards, particles)
    ctx = Context(size, resizable=False)
    try:
        r = GLRenderer(ctx.size)
        r.textures.add_array(TEXTURE, checker())
        result = {"case": "scene", "spheres": spheres, "billboards": billboards,
                  "particles": bool(particles), "size": f"{ctx.size[0]}x{ctx.size[1]}"}

        def project():
            r.draw_frame(world, ALPHA)
            r.finish()

        fns, befores, profiles = [project], [world.step], [profile]
        if floor:
            cam = world.viewer
            raw = Floor(ctx.size, [tuple(o.position) for o in world.objects
                                   if isinstance(o, Spinner)],
                        SphereSpec(SPHERE_RADIUS, SLICES, STACKS), checker(),
                        load_pixels(ASSETS / "textures" / f"{GLOW}.png"), BILLBOARD_SIZE,
                        cam, SUN, AMBIENT, CLEAR)

            def sync():
                world.step()
                raw.frame = floor_frame(world, ALPHA)

            fns.append(raw.draw)
            befores.append(sync)
            profiles.append(None)
        times = interleaved(fns, frames, before=befores, profiles=profiles)
        result.update(summary(times[0]))
        if shots:
            project()
            r.screenshot(f"{shots}-project.png")
        if floor:
            result["floor"] = summary(times[1])
            result["ratio"] = round(result["median_ms"] / result["floor"]["median_ms"], 3)
            if shots:
                raw.frame = floor_frame(world, ALPHA)
                raw.draw()
                r.screenshot(f"{shots}-floor.png")
            raw.close()
        r.close()
    finally:
        ctx.close()
    return result
