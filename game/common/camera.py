"""``camera``: a level's own view: an eye on a spline path (or fixed), looking somewhere.

Both games register this kind. The eye is on ``path`` at the simulation time (exactly:
``view(alpha)`` evaluates the spline between steps, it does not interpolate), or at
``position`` when there is no path. It looks at, in this order of preference:

* ``target``: the object of that name (its interpolated position; a destroyed object
  is looked at where it was last);
* ``look_at``: a fixed point;
* neither: along the path, with the path's orientation (``path.up`` made
  perpendicular, or the curve's Frenet frame without it; see :mod:`game.core.spline`);
  a camera with no path either looks at the origin.

The view's up is the path's ``up`` (world +Z without one) when looking at a point.

How it meets the avatar's camera: the game's setup first gives the view to the avatar,
then :func:`take_view` gives it to the level's ``active`` camera (at most one may be
active). So a level with an active camera and no avatar is a fly-through (an attract
mode); with an avatar it is an intro: when the camera's open path has passed its
last key and ``hand_over`` is set, the view goes back to the avatar (event
``view``). A looping path never ends, so its camera keeps the view. An inactive
camera does nothing (it is kept for editing). The player's input reaches the avatar
either way.
"""

from __future__ import annotations

from pydantic import Field, model_validator
from pyglm import glm

from game.core.draw import View
from game.core.gameobject import GameObject
from game.core.schema import Name, ObjectParams, Vec3
from game.core.spline import PathParams, TimedPath

X = glm.vec3(1.0, 0.0, 0.0)
Y = glm.vec3(0.0, 1.0, 0.0)
Z = glm.vec3(0.0, 0.0, 1.0)
MIN_LOOK = 1e-4  # units; a target closer to the eye than this is looked past along +X


class CameraParams(ObjectParams):
    """Level keys of a camera."""

    kind: str = "camera"
    position: Vec3 = Field((0.0, -60.0, 30.0), description="The eye without a path, units.")
    path: PathParams | None = Field(None, description="The eye flies this path (from time 0).")
    target: Name | None = Field(None, description="Name of the object to look at.")
    look_at: Vec3 | None = Field(
        None, description="A fixed point to look at, units; default: along the path, or the "
        "origin without one.")
    active: bool = Field(True, description="The level's view is this camera's, not the avatar's.")
    hand_over: bool = Field(
        True, description="When the open path ends, the view goes back to the avatar (if any).")
    fov_deg: float = Field(60.0, ge=5, le=170, description="Vertical field of view, degrees.")
    near: float = Field(0.5, gt=0, le=1000, description="Near clipping plane, units.")
    far: float = Field(3000.0, gt=0, le=1e5, description="Far clipping plane, units.")

    def references(self):
        """Keys that name other objects (the level checker resolves them)."""
        return ("target",)

    @model_validator(mode="after")
    def _consistent(self):
        if self.target is not None and self.look_at is not None:
            raise ValueError("give target or look_at, not both")
        if self.far <= self.near:
            raise ValueError(f"far ({self.far:g}) must exceed near ({self.near:g})")
        return self


class LevelCamera(GameObject):
    """A level's own view: an eye on a path (or fixed) looking at a target, a point or ahead.

    While active it is the level's view instead of the avatar's: with no avatar a
    fly-through, with one an intro that hands the view back when its open path ends.
    """

    kind = "camera"
    Params = CameraParams
    in_template = False  # a new level should show the avatar's view, not a fly-through

    def __init__(self, p: CameraParams):
        super().__init__(position=p.position, radius=0.0, name=p.name)
        self.p = p
        self.follower = TimedPath(p.path) if p.path is not None else None
        self.up = glm.vec3(p.path.up) if p.path is not None and p.path.up is not None else Z
        self.target = None  # the object named by p.target, linked by take_view
        self.fallback = None  # the view before this camera took it (the avatar)
        if self.follower is not None:
            self.position = self.follower.position_at(0.0)
            self.orientation = self.follower.orientation_at(0.0)
            self.save_previous()

    @classmethod
    def from_params(cls, p: CameraParams, world):
        return cls(p)

    @property
    def viewing(self) -> bool:
        return self.world is not None and self.world.viewer is self

    # -- the phases ------------------------------------------------------------------
    def control(self, dt):
        """Hand the view back to the avatar once an open path has ended."""
        if (self.viewing and self.p.hand_over and self.fallback is not None
                and self.follower is not None and self.follower.finished(self.world.time)):
            self.world.viewer = self.fallback
            self.world.emit("view", id=self.id, name=self.name, to=self.fallback.id)

    def animate(self, dt):
        """Move the eye to the path's point at the end of this step."""
        if self.follower is not None:
            t = self.world.time + dt
            self.position = self.follower.position_at(t)
            self.velocity = self.follower.velocity_at(t)
            self.orientation = self.follower.orientation_at(t)

    def intersect(self, origin, direction):
        """Nothing hits a camera: it has no body."""
        return None

    # -- the view --------------------------------------------------------------------
    def eye_at(self, t: float) -> glm.vec3:
        """Where the eye is at simulation time t."""
        return self.follower.position_at(t) if self.follower else glm.vec3(self.p.position)

    def view(self, alpha: float) -> View:
        """The view at ``alpha`` of the way through the last step."""
        t = self.world.time - (1.0 - alpha) * self.world.dt if self.world else 0.0
        eye = self.eye_at(max(t, 0.0))
        up = glm.vec3(self.up)
        if self.target is not None:
            look = self.target.lerp_position(alpha)
        elif self.p.look_at is not None or self.follower is None:
            look = glm.vec3(self.p.look_at or (0.0, 0.0, 0.0))
        else:
            q = self.follower.orientation_at(max(t, 0.0))
            look, up = eye + q * X, q * Z
        if glm.length(look - eye) < MIN_LOOK:
            look = eye + X
        forward = glm.normalize(look - eye)
        if glm.length(glm.cross(forward, up)) < 1e-3:  # looking straight up or down
            up = Y if abs(forward.y) < 0.9 else X
        return View(eye, look, up, fov_deg=self.p.fov_deg, near=self.p.near, far=self.p.far)

    def state(self):
        s = super().state()
        s.update(viewing=self.viewing)
        return s


def check_cameras(objects: list, report) -> None:
    """Validation (a GameSpec.check helper): no camera looks at itself; one is active."""
    active = 0
    for i, p in enumerate(objects):
        if not isinstance(p, CameraParams):
            continue
        if p.target is not None and p.target == p.name:
            report(("objects", i, "target"), "a camera cannot look at itself")
        if p.active:
            active += 1
            if active == 2:
                report(("objects", i, "active"), "only one camera may be active")


def take_view(world, by_name: dict) -> None:
    """Link cameras to their targets and give the view to the active one.

    Games call this at the end of their setup, after giving the view to the avatar;
    their check calls :func:`check_cameras`, so the level's cameras are sound here.
    """
    cameras = [o for o in world.objects if isinstance(o, LevelCamera)]
    for cam in cameras:
        if cam.p.target is not None:
            cam.target = by_name[cam.p.target]
    active = [c for c in cameras if c.p.active]
    if active:
        active[0].fallback = world.viewer
        world.viewer = active[0]
