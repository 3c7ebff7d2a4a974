"""Ship collisions: two bounding spheres that touch bounce apart, and it costs hull.

At one instant two spheres collide when |p1 - p2| < r1 + r2 (the seed's test). The
bounce is an impulse along the line of centres: with closing speed
``v = -(v1 - v2) . n`` (n from 2 to 1) and restitution e, each body's velocity changes
by ``(1 + e) v m_other / (m1 + m2)`` along +-n, so momentum is kept and the bodies
part at e times the speed they met with; an immovable body (a planet) takes none of
it. Then they are moved apart along n until they just touch, shared by mass, so the
same contact is not met again next step. Bodies already moving apart only separate.

The damage, in hull points, is ``HULL_PER_SPEED`` times the closing speed: a graze
scratches, a head-on crash at cruise speed destroys.
"""

from __future__ import annotations

from pyglm import glm

RESTITUTION = 0.5  # fraction of the closing speed the bodies part with
HULL_PER_SPEED = 0.1  # hull points lost per unit/s of closing speed
SKIN = 0.01  # units of gap left between bodies after separating them


def bounce(a, b, restitution: float = RESTITUTION, b_mass: float | None = None) -> float:
    """Bounce ``a`` off ``b`` if their spheres touch; return the closing speed (0 if none).

    ``b_mass`` None means b is immovable (a planet); otherwise both move (ships).
    """
    off = a.position - b.position
    dist = glm.length(off)
    reach = a.radius + b.radius
    if dist >= reach:
        return 0.0
    if dist > 1e-9:
        n = off / dist
    else:  # on the same spot: part along a's side, by id, so the pair agrees
        n = glm.vec3(0.0, 1.0 if a.id > b.id else -1.0, 0.0)
    closing = -glm.dot(a.velocity - b.velocity, n)
    ma = getattr(a, "mass", 1.0)
    if b_mass is None:
        share_a, share_b = 1.0, 0.0
    else:
        share_a, share_b = b_mass / (ma + b_mass), ma / (ma + b_mass)
    if closing > 0.0:
        j = (1.0 + restitution) * closing
        a.velocity = a.velocity + n * (j * share_a)
        if share_b:
            b.velocity = b.velocity - n * (j * share_b)
    gap = reach + SKIN - dist
    a.position = a.position + n * (gap * share_a)
    if share_b:
        b.position = b.position - n * (gap * share_b)
    return max(closing, 0.0)
