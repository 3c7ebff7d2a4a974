"""The troll hunt's HUD: health, stones, trolls, the throw's whole flight, feedback.

* The throw arc: dots along the path a stone thrown now would take
  (:meth:`game.troll.avatar.Avatar.predict_flight`, stepped as the stone is and
  ray-queried against the world each step), ending in a ring where it lands, or in
  a green bracket on the troll it would hit.
* "HIT" or "miss" under the aim when a stone lands; a red flash with a wedge toward
  the troll that struck, and the health in red below ``LOW_HEALTH``.
* Trolls that chase or attack are bracketed (edge arrows when behind you); "BEHIND
  YOU!" while one winds up, swings or closes in where you are not looking.

Reads the world only: nothing here changes the simulation.
"""

from __future__ import annotations

import math

from pyglm import glm

from game.api import hurt_flash

HELP = "W/S walk  A/D strafe  mouse or arrows look  Space or click throw  Esc pause"
HELP_SECONDS = 8.0  # s the key help stays on screen at the start
TEXT = (1.0, 1.0, 1.0, 1.0)
LOW = (1.0, 0.3, 0.25, 1.0)
ARC = (1.0, 1.0, 0.4, 0.85)
WOULD_HIT = (0.4, 1.0, 0.4, 1.0)
DANGER = (1.0, 0.3, 0.2, 1.0)
LOW_HEALTH = 0.4  # of full health, below which it shows red
ARC_EVERY = 3  # steps of the flight between two dots of the arc, at least
ARC_SPACING_DEG = 1.2  # degrees seen from the eye between two dots, at least (8 px at 540)
CUE_TICKS = 40  # steps the hit/miss cue stays
HURT_TICKS = 30  # steps the hurt flash fades over
POINTS = 100  # score per troll killed
WARN_REACHES = 2.5  # a chasing troll this many swing reaches away behind you is a warning
BEHIND_DEG = 90.0  # degrees off the avatar's heading beyond which a troll is behind it


def hud(world, renderer) -> None:
    """Health, stones, trolls, score; the throw arc; hit, miss and hurt cues."""
    info = getattr(renderer, "hud_info", {}) or {}
    avatars = world.objects_of("avatar")
    trolls = [t for t in world.objects_of("troll") if t.vulnerable()]
    running = world.outcome == "running"
    if avatars and not avatars[0].dead:  # first, so the text stays on top of it
        hurt_flash(world, renderer, avatars[0], HURT_TICKS)
    if avatars:
        a = avatars[0]
        low = a.health < LOW_HEALTH * a.p.health
        renderer.hud_text(16, 14, f"Health {a.health:.0f}", LOW if low else TEXT)
        renderer.hud_text(16, 38, f"Stones {a.ammo}" + ("" if a.reload <= 0 else " ..."))
        if running and not a.dead and a.ammo > 0:
            throw_arc(a, renderer)
    renderer.hud_text(16, 62, f"Trolls {len(trolls)}")
    renderer.hud_text(16, 86, f"Score {info.get('score_before', 0) + score(world)}")
    for t in trolls:
        if t.state_name in ("chase", "attack"):
            renderer.hud_marker(t.hit_center(), DANGER)
    if running and avatars and not avatars[0].dead and any(behind(t) for t in trolls):
        w, h = renderer.size
        text = "BEHIND YOU!"
        renderer.hud_text(w // 2 - 70, h // 2 - 90, text, DANGER, 30)
    cue(world, renderer)
    if world.time < HELP_SECONDS and running:
        renderer.hud_text(16, 110, HELP, (1.0, 1.0, 0.8, 1.0), 16)
    if not info.get("overlay"):  # the play loop's result menu says it otherwise
        if world.outcome == "won":
            renderer.hud_text(16, 140, "All trolls are dead: you win!", (0.4, 1.0, 0.4, 1.0), 36)
        elif world.outcome == "lost":
            renderer.hud_text(16, 140, "The trolls got you: you lose.", (1.0, 0.4, 0.3, 1.0),
                              36)


def behind(troll) -> bool:
    """A troll about to strike from where the avatar is not looking: winding up or
    swinging behind it, or closing in behind it within a few reaches."""
    if troll.state_name not in ("chase", "attack"):
        return False
    m = troll.measures()
    near = troll.state_name == "attack" or m["dist"] < WARN_REACHES * troll.ai.hit_dist
    return near and m["avatar_angle"] > BEHIND_DEG


def score(world) -> int:
    """``POINTS`` per troll killed (every "killed" event but the avatar's own)."""
    kills = world.event_counts.get("killed", 0)
    avatars = world.objects_of("avatar")
    if avatars and avatars[0].dead:
        kills -= 1
    return max(0, kills) * POINTS


_flights: dict = {}  # id(avatar) -> (avatar, tick, Flight)


def throw_arc(avatar, renderer) -> None:
    """Dots along the predicted flight; a ring where it lands or a bracket on its troll.

    The prediction (up to a few hundred ray queries) is made once per step, not per
    drawn frame: nothing it depends on changes between steps.
    """
    key = (avatar.world.tick, avatar.yaw, avatar.pitch, tuple(avatar.position),
           tuple(avatar.velocity))
    cached = _flights.get(id(avatar))
    if cached is not None and cached[0] is avatar and cached[1] == key:
        flight = cached[2]
    else:
        flight = avatar.predict_flight()
        _flights.clear()  # one avatar plays at a time: keep only its latest
        _flights[id(avatar)] = (avatar, key, flight)
    for point in arc_dots(flight.points, getattr(renderer, "eye", None)):
        renderer.hud_marker(point, ARC, "dot")
    if flight.troll is not None:
        renderer.hud_marker(flight.troll.hit_center(), WOULD_HIT)
        renderer.hud_marker(flight.end, WOULD_HIT, "hit")
    elif flight.end is not None:
        renderer.hud_marker(flight.end, ARC, "reticle")


def arc_dots(points, eye) -> list:
    """The points of the flight that get a dot: every ``ARC_EVERY``-th step, and no two
    closer than ``ARC_SPACING_DEG`` as seen from the eye, so the dots of a flat throw
    seen from behind (looking level, they crowd toward the landing) do not merge into
    a bar."""
    if eye is None:
        return list(points[ARC_EVERY::ARC_EVERY])
    eye = glm.vec3(eye)
    least = math.cos(math.radians(ARC_SPACING_DEG))
    out, last, since = [], None, 0
    for point in points[1:]:
        since += 1
        if since < ARC_EVERY:
            continue
        off = point - eye
        dist = glm.length(off)
        if dist < 1e-6:
            continue
        ray = off / dist
        if last is None or glm.dot(ray, last) <= least:
            out.append(point)
            last, since = ray, 0
    return out


def cue(world, renderer) -> None:
    """HIT or miss for the last stone that came down, fading."""
    for event in reversed(world.events_since(world.tick - CUE_TICKS)):
        if event.kind != "hit" or event.data.get("target") not in ("troll", "ground"):
            continue
        fade = 1.0 - (world.tick - event.tick) / CUE_TICKS
        hit = event.data["target"] == "troll"
        text, color = ("HIT", (0.4, 1.0, 0.4, fade)) if hit else ("miss", (1.0, 1.0, 1.0, fade))
        w, h = renderer.size
        renderer.hud_text(w // 2 + 24, h // 2 + 16, text, color, 26 if hit else 20)
        return
