"""The space shooter's HUD: score, health, enemies, where the guns hit, feedback.

* The reticle sits where the guns' shots are after the flight time to the targeted
  enemy (``AIM_TIME`` with none): bullets leave along the nose at ``bullet_speed``
  plus the ship's own velocity, so that point is exactly where they go.
* The lead diamond on the targeted enemy is where a shot meets it if the enemy
  keeps its velocity: put the reticle on the diamond and fire. The targeted enemy
  is the avatar's lock (T, ``avatar.lock.target``) when it has one, else the enemy
  nearest the nose within ``AIM_CONE_DEG``; the lock's name and distance show too.
* Enemy brackets are hidden while a planet (or sun) stands between the eye and the
  enemy; off screen they become edge arrows.
* A hit cross flashes on the reticle when the player's shot lands; a red flash with
  a wedge toward the attacker when the ship is hurt.

Reads the world only: nothing here changes the simulation.
"""

from __future__ import annotations

import math

from pyglm import glm

from game.api import hurt_flash, ray_sphere

HUD_COLOR = (0.7, 1.0, 0.8, 1.0)
LOW_HEALTH_COLOR = (1.0, 0.35, 0.25, 1.0)
MARKER_COLOR = (1.0, 0.3, 0.2, 1.0)
TARGET_COLOR = (1.0, 0.9, 0.2, 1.0)  # the locked (or aimed-at) ship: its bracket, lead and line
RETICLE_COLOR = (0.6, 1.0, 0.9, 0.9)
HIT_COLOR = (1.0, 1.0, 1.0, 1.0)
AIM_TIME = 0.5  # s of bullet flight at which the reticle sits with no target
MAX_LEAD_TIME = 3.0  # s; an enemy a shot cannot reach sooner gets no lead marker
AIM_CONE_DEG = 30.0  # degrees off the nose within which the nearest enemy is targeted
HIT_TICKS = 15  # steps a hit cross stays
HURT_TICKS = 30  # steps the hurt flash fades over
LOW_HEALTH = 0.3  # of full health, below which it shows red


def intercept_time(rel_pos, rel_vel, speed: float) -> float | None:
    """The smallest t > 0 with |rel_pos + rel_vel t| = speed t (None: never)."""
    a = glm.dot(rel_vel, rel_vel) - speed * speed
    b = 2.0 * glm.dot(rel_pos, rel_vel)
    c = glm.dot(rel_pos, rel_pos)
    if abs(a) < 1e-9:
        return -c / b if b < 0 else None
    disc = b * b - 4 * a * c
    if disc < 0:
        return None
    roots = sorted(((-b - math.sqrt(disc)) / (2 * a), (-b + math.sqrt(disc)) / (2 * a)))
    return next((t for t in roots if t > 1e-6), None)


def targeted(avatar, ships):
    """The avatar's lock (T) if it has a live one, else the enemy nearest the nose."""
    lock = getattr(getattr(avatar, "lock", None), "target", None)
    if lock is not None and getattr(lock, "alive", False):
        return lock
    nose = avatar.nose()
    best, best_angle = None, math.radians(AIM_CONE_DEG)
    for ship in ships:
        off = ship.position - avatar.position
        d = glm.length(off)
        if d < 1e-6:
            continue
        angle = math.acos(max(-1.0, min(1.0, glm.dot(off / d, nose))))
        if angle < best_angle:
            best, best_angle = ship, angle
    return best


def occluded(eye, point, planets) -> bool:
    """Whether a planet's sphere cuts the line from the eye to ``point``."""
    eye, point = glm.vec3(eye), glm.vec3(point)
    span = point - eye
    dist = glm.length(span)
    if dist < 1e-6:
        return False
    direction = span / dist
    for planet in planets:
        t = ray_sphere(eye, direction, planet.position, planet.radius)
        if t is not None and 0.0 < t < dist:
            return True
    return False


def aim(avatar, target, alpha: float):
    """(reticle point, lead point or None) at this frame's interpolated pose."""
    p = avatar.lerp_position(alpha)
    nose = avatar.lerp_orientation(alpha) * glm.vec3(1.0, 0.0, 0.0)
    speed = avatar.bullet_speed
    t, lead = AIM_TIME, None
    if target is not None:
        tp = target.lerp_position(alpha)
        hit = intercept_time(tp - p, target.velocity - avatar.velocity, speed)
        if hit is not None and hit <= MAX_LEAD_TIME:
            t = hit
            lead = tp + target.velocity * t
    return p + (avatar.velocity + nose * speed) * t, lead


def hud(world, renderer) -> None:
    """Score, health, enemies left, the aim, a marker per visible enemy, feedback."""
    from game.space import SpaceRules

    info = getattr(renderer, "hud_info", {}) or {}
    rules = world.rules if isinstance(world.rules, SpaceRules) else None
    avatar = rules.avatar if rules else None
    ships = world.objects_of("ship")
    alpha = renderer.alpha
    planets = world.objects_of("planet")
    eye = getattr(renderer, "eye", glm.vec3(0.0))
    target = None
    if avatar is not None and avatar.alive:  # first, so the text stays on top of it
        hurt_flash(world, renderer, avatar, HURT_TICKS)
    if avatar is not None:
        low = avatar.health < LOW_HEALTH * avatar.max_health
        score = info.get("score_before", 0) + avatar.score
        renderer.hud_text(16, 12, f"SCORE {score}", HUD_COLOR, 22)
        renderer.hud_text(16, 40, f"HEALTH {avatar.health:.0f}",
                          LOW_HEALTH_COLOR if low else HUD_COLOR, 22)
    if avatar is not None:  # with no player (an attract mode) there is nothing to count
        renderer.hud_text(16, 68, f"ENEMIES {len(ships)}", HUD_COLOR, 22)
    if avatar is not None and avatar.alive and world.outcome == "running":
        target = targeted(avatar, ships)
    for ship in ships:
        pos = ship.lerp_position(alpha)
        if occluded(eye, pos, planets):
            continue  # behind a planet: no bracket showing through it
        renderer.hud_marker(pos, TARGET_COLOR if ship is target else MARKER_COLOR)
    locked = getattr(getattr(avatar, "lock", None), "target", None)
    if locked is not None and avatar.alive:
        dist = glm.distance(locked.position, avatar.position)
        renderer.hud_text(16, 124, f"LOCK {locked.name or 'ship'} {dist:.0f}", TARGET_COLOR, 22)
    if target is not None:
        reticle, lead = aim(avatar, target, alpha)
        if lead is not None and not occluded(eye, lead, planets):
            renderer.hud_marker(lead, TARGET_COLOR, "lead")
    elif avatar is not None and avatar.alive and world.outcome == "running":
        reticle, _ = aim(avatar, None, alpha)
    else:
        reticle = None
    if reticle is not None:
        renderer.hud_marker(reticle, RETICLE_COLOR, "reticle")
        hits = [e for e in world.events_since(world.tick - HIT_TICKS)
                if e.kind == "hit" and e.data.get("by") == "avatar"]
        if hits:
            age = world.tick - hits[-1].tick
            renderer.hud_marker(reticle, (*HIT_COLOR[:3], 1.0 - age / HIT_TICKS), "hit")
    if world.outcome != "running" and not info.get("overlay"):
        # the play loop's result menu says it otherwise; ``render`` shows this line
        text = "ALL ENEMIES DESTROYED" if world.outcome == "won" else "SHIP LOST"
        renderer.hud_text(16, 96, text, HUD_COLOR if world.outcome == "won" else
                          LOW_HEALTH_COLOR, 22)
