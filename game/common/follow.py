"""Steering along a spline path: where a path says to be now, and how to get there.

:class:`PathSteering` is for a body with motion rules of its own; a body that is
simply *placed* on the path each step uses :class:`TimedPath` (``game.core.spline``).

Objects that fly or walk with their own motion rules (ships under a force limit,
trolls at a walking pace) don't snap onto the curve: each step they steer toward the
path's point at the current simulation time. The desired velocity is the path's own
velocity plus a catch-up term, the position error divided by ``catch_up`` seconds and
capped at ``max_catch_up`` units/s. On the path that is exactly the path's velocity;
off it (back from a chase) the object closes the gap at a bounded speed while the path's
clock runs on, so it rejoins where the path is *now*, not where it left it.

Ships add a second stage: the acceleration that brings their velocity to the desired
one within ``response`` seconds, plus the path's own acceleration as a feed-forward term,
so a ship on the path stays on it (the error equation is
``response * e'' + e' + e / catch_up = 0``: critically damped when catch_up = 4 response).

An open path's last key is a place to stay: once it has passed, the path's point stops
there with zero velocity and acceleration.
"""

from __future__ import annotations

from pyglm import glm

from game.core.spline import PathParams, TimedPath

ZERO = glm.vec3(0.0)


class PathSteering:
    """Steering toward a path started at simulation time ``start`` (seconds).

    The path's clock runs on whatever the body does; :meth:`desired_velocity` and
    :meth:`acceleration` say how to get to where the path is *now*. ``timed`` is the
    underlying :class:`TimedPath`.
    """

    def __init__(self, path: PathParams, start: float = 0.0):
        self.path = path
        self.timed = TimedPath(path, start=start)

    @property
    def follower(self) -> TimedPath:
        """The old name of :attr:`timed`."""
        return self.timed

    def point(self, t: float) -> tuple[glm.vec3, glm.vec3, glm.vec3]:
        """(position, velocity, acceleration) the path asks for at simulation time t."""
        f = self.timed
        position = f.position_at(t)
        if f.finished(t):
            return position, glm.vec3(ZERO), glm.vec3(ZERO)
        local = f.spline.start + (t - f.start) * f.speed
        return position, f.velocity_at(t), f.spline.acceleration(local) * f.speed**2

    def finished(self, t: float) -> bool:
        """True once an open path's last key has passed (never for a loop)."""
        return self.timed.finished(t)

    def desired_velocity(self, t: float, position, catch_up: float, max_catch_up: float,
                         planar: bool = False) -> glm.vec3:
        """The path's velocity plus the capped catch-up toward its point, units/s.

        ``planar`` ignores z (a walker whose height the ground gives).
        """
        target, velocity, _ = self.point(t)
        error = target - glm.vec3(position)
        if planar:
            error.z, velocity.z = 0.0, 0.0
        fix = error / catch_up
        if glm.length(fix) > max_catch_up:
            fix = glm.normalize(fix) * max_catch_up
        return velocity + fix

    def acceleration(self, t: float, position, velocity, catch_up: float,
                     max_catch_up: float, response: float) -> glm.vec3:
        """Acceleration that keeps a body with inertia on the path, units/s^2."""
        want = self.desired_velocity(t, position, catch_up, max_catch_up)
        return self.point(t)[2] + (want - glm.vec3(velocity)) / response


PathTracker = PathSteering  # the old name (game.api warns about it)
