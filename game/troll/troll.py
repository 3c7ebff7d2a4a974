"""``troll``: an MD2 keyframe monster driven by the seed's AI state machine.

States (data in ``STATES``, in :mod:`game.troll.ai`): dont_care (stands), escape (runs
away), chase (runs at the avatar), attack (swings; the avatar is damaged on the attack
clip's hit frame) and dying (plays death, sinks into the ground over ``corpse_time``,
then leaves the world). Transitions (data in ``TRANSITIONS``) compare three measures with the
thresholds of ``AIParams``, which a level overrides per troll
(``ai = {notice_dist = 12}``):

* ``dist``: horizontal distance avatar - troll, m;
* ``avatar_angle``: angle between the avatar's heading and the direction from the
  avatar to the troll, degrees (small: the troll is being looked at);
* ``facing_angle``: angle between the troll's heading and the direction to the avatar.

The slide's "Chase -> Attack: avatar_angle < 20" is read as the troll facing its
target (``facing_angle``): a troll swings at what is in front of it. A bullet hit that
leaves health plays the pain clip (no steering meanwhile); the last hit starts dying.

A hit troll reacts from any distance: for ``alert_time`` after a stone it goes for the
avatar (or flees, once at or below ``flee_health`` of its health), so there is no
sniping from beyond its notice distance. An attack starts with a wind-up: the troll
squares up for ``windup`` seconds (the stand clip, turned to its target; a ``windup``
event, which the HUD and the sounds announce) before its first swing, whose hit frame
comes after; so a blow from behind leaves the player over a second to react.
A dead avatar counts as infinitely far away. The avatar keeps trolls out of its body,
so the attack distance in use is at least where the bodies touch (troll radius +
avatar radius + ``REACH_PAD``): the seed's 1 m is less than that at the default radii.

Patrols: a troll with a ``path`` starts on it and, in dont_care, walks it (x, y from
the path at the current time, z from the ground + legs; the keys' z is unused) with
the run clip while it moves; other states are unchanged, and back in dont_care it
walks to where the path is by then (``game.api.PathSteering``, catch-up at most
``run_speed``). Its body turns toward the walk at ``turn_rate_deg``.
"""

from __future__ import annotations

import math
import re
from typing import Literal

from pydantic import Field
from pyglm import glm

from game.api import (
    Animator,
    Assets,
    Degrees,
    Emitter,
    Finite,
    GameObject,
    Md2Model,
    ModelRef,
    Move,
    Name,
    ObjectParams,
    PathParams,
    PathSteering,
    Positive,
    TextureRef,
    UserError,
    find_clip,
    ground_height,
    ground_of,
    load_model,
    ray_sphere,
    warn,
)
from game.troll.ai import STATES, TRANSITIONS, AIParams, angle_between, next_state
from game.troll.effects import SMOKE

MODEL_SCALE = 1.0 / 32.0  # m per MD2 unit: the troll model is made at 32 units per metre
Z = glm.vec3(0.0, 0.0, 1.0)
PATROL_CATCH_UP = 1.0  # s; off its path a patrolling troll closes the gap over about this
WALKING = 0.05  # m/s; a patrol slower than this stands (stand clip, heading kept)
REACH_PAD = 0.1  # m; a troll attacks from at least this far beyond touching its target
BEHIND_DEG = 90.0  # degrees off the avatar's heading beyond which a troll is behind it
SINK_DEPTH = 1.6  # m (at size 1) a corpse sinks into the ground before it leaves


# move name -> how it is made from the model's clips (the hit frame comes from Params)
MOVES = {
    "stand": {"clip": "stand"},
    "run": {"clip": "run"},
    "attack": {"clip": "attack", "on_end": "swing_done"},
    "pain": {"clip": "pain", "loop": False, "on_end": "pain_done"},
    "death": {"clip": "death", "loop": False, "on_end": "death_done"},
}
MoveName = Literal["stand", "run", "attack", "pain", "death"]
DEFAULT_SKIN = "troll_skin"  # drawn when a model's own skin is not found
_PLAIN = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.\-]*$")  # a texture name a resolver can find


def move_clips(p: TrollParams, model: Md2Model, where: str, level: str) -> dict[str, str]:
    """Move -> the model's clip that plays it.

    A level's ``clips`` table first (an unknown clip there is an error naming the
    model's clips); then the move's name or a Quake 2 spelling of it (``attak``,
    ``death1``...: ``game.api.find_clip``); failing those, the stand clip,
    with one warning line per level and model (``level`` starts it; ``where``, naming
    the troll, starts errors). A model without stand stands in its first clip.
    """
    names = ", ".join(list(model.clips)[:12]) + (", ..." if len(model.clips) > 12 else "")
    out, missing = {}, []
    for move in MOVES:
        if move in p.clips:
            if p.clips[move] not in model.clips:
                raise UserError(f"{where}: clips.{move}: model {p.model!r} has no clip "
                                f"{p.clips[move]!r} (its clips: {names})")
            out[move] = p.clips[move]
        else:
            out[move] = find_clip(model.clips, move)
            if out[move] is None:
                missing.append(move)
    stand = out["stand"] or next(iter(model.clips))
    for move in missing:
        out[move] = stand
    if missing:
        warn(f"{level}: model {p.model!r} has no clip for {', '.join(missing)} (its clips: "
             f"{names}); {'they play' if len(missing) > 1 else 'it plays'} {stand!r}; "
             f"choose one with clips = {{{missing[0]} = \"...\"}}")
    return out


def skin_of(p: TrollParams, model: Md2Model, level: str, assets: Assets) -> str:
    """The skin texture: the level's, else the model's own if the resolver finds it,
    else ``DEFAULT_SKIN`` with one warning line (a real Quake 2 model names skins
    like ``models/monsters/.../skin.pcx`` that are not there)."""
    if p.skin:
        return p.skin
    name = model.skin
    if name and _PLAIN.match(name) and _find_texture(assets, name):
        return name
    warn(f"{level}: model {p.model!r} names the skin {name!r}, which is not among the "
         f"textures; it is drawn with {DEFAULT_SKIN!r} (set skin = \"...\")")
    return DEFAULT_SKIN


_FOUND: dict[int, tuple[Assets, dict[str, bool]]] = {}  # id(assets) -> (assets, name -> found)


def _find_texture(assets: Assets, name: str) -> bool:
    """Whether the resolver finds the texture; asked once per level build, not per troll
    (a lookup follows links: 10,000 trolls took seconds)."""
    if id(assets) not in _FOUND:
        if len(_FOUND) > 8:  # a build's Assets lives as long as its world; keep a few
            _FOUND.clear()
        _FOUND[id(assets)] = (assets, {})  # the Assets is kept, so its id is not reused
    found = _FOUND[id(assets)][1]
    if name not in found:
        found[name] = assets.find(name, "textures") is not None
    return found[name]


class TrollParams(ObjectParams):
    """Level keys of a troll."""

    kind: str = "troll"
    position: tuple[Finite, Finite] = Field((10.0, 0.0), description="(x, y) on the ground, m.")
    yaw_deg: Degrees = 180.0
    model: ModelRef = Field("troll", description="MD2 model name (models/<name>.md2).")
    skin: TextureRef | None = Field(None, description="Skin texture; default: the model's.")
    size: float = Field(1.0, gt=0.1, le=10, description="Scale of model, legs and radius.")
    leg_length: Positive = Field(0.9, le=100, description="Hip above the ground, m (size 1).")
    radius: Positive = Field(0.75, le=100, description="Bounding sphere, m (size 1).")
    health: float = Field(3.0, gt=0, le=1e4, description="Hits (bullet damage) it takes.")
    damage: float = Field(20.0, ge=0, le=1e4, description="Health one swing takes.")
    run_speed: float = Field(3.0, ge=0, le=100, description="Chase speed, m/s.")
    escape_speed: float = Field(3.5, ge=0, le=100, description="Flee speed, m/s.")
    turn_rate_deg: float = Field(180.0, gt=0, le=3600, description="Turn speed, deg/s.")
    hit_frame: int = Field(5, ge=0, le=511, description="Frame of the attack clip that hits.")
    corpse_time: float = Field(1.5, ge=0, le=60, description="Lies dead this long, s.")
    ai: AIParams = Field(default_factory=AIParams)
    clips: dict[MoveName, Name] = Field(
        default_factory=dict, description="Which clip of the model plays a move, e.g. "
        '{attack = "attak"}; a move not given plays its own name or a Quake 2 spelling.')
    path: PathParams | None = Field(
        None, description="Patrol path walked in dont_care (the keys' x, y; the ground "
        "gives z); the troll starts on it, position unused.")


class Troll(GameObject):
    """A walking MD2 monster with a state machine."""

    kind = "troll"
    max_count = 1000  # most of them a level may place: 60 steps of a crowd take under 10 s
    memory_bytes = 160 * 1024  # bytes: the troll, the 300 particles of smoke when it falls
    Params = TrollParams
    interacts_with = ("troll",)
    hittable = True
    team = "trolls"
    top_speed_key = "run_speed"  # a patrol path faster than its run leaves it behind
    path_on_ground = True  # it walks the path's x, y; the terrain gives the height

    def __init__(self, p: TrollParams, model: Md2Model, where: str = "troll", level: str = "",
                 assets: Assets | None = None):
        super().__init__(position=(*p.position, 0.0), radius=p.radius * p.size, name=p.name)
        self.p, self.ai, self.model = p, p.ai, model
        self.yaw = self.prev_yaw = math.radians(p.yaw_deg)
        self.health = p.health
        self.leg = p.leg_length * p.size
        self.state_name = "dont_care"
        self.target = None  # the avatar, linked by the game's setup
        self.in_pain = False
        self.swing = 0  # 1 when an attack swing has just ended
        self.corpse_timer = -1.0  # s left lying dead; -1 while the death still plays
        self.alert = 0.0  # s left going for the avatar after a hit, from any distance
        self.windup_left = 0.0  # s left squaring up before an attack's first swing
        self.moves = {}
        level = level or where
        for key, clip in move_clips(p, model, where, level).items():
            spec = {k: v for k, v in MOVES[key].items() if k != "clip"}
            if key == "attack":
                length = model.clips[clip][1] - model.clips[clip][0] + 1
                hit = p.hit_frame
                if hit >= length and "hit_frame" not in p.model_fields_set:
                    hit = length - 1  # the default frame 5 of a shorter swing: its last
                if hit >= length:
                    raise UserError(f"{where}: hit_frame: beyond the attack clip")
                spec["events"] = {hit: "hit_frame"}
            self.moves[key] = Move.from_clip(model.clips, clip, name=key, **spec)
        self.skin = skin_of(p, model, level, assets or Assets())
        self.anim = Animator(self, self.moves["stand"])
        self.patrol: PathSteering | None = None
        self._reach_ai: AIParams | None = None  # self.ai with attack_dist raised to contact

    def follow(self, path: PathParams, start: float) -> None:
        """Patrol ``path`` from simulation time ``start``, standing on its first point."""
        self.patrol = PathSteering(path, start)
        point = self.patrol.point(start)[0]
        self.position = glm.vec3(point.x, point.y, self.position.z)

    @classmethod
    def from_params(cls, p: TrollParams, world):
        level = str(world.level_path or "<level>")
        where = f"{level}: troll {p.name or ''}".rstrip()
        model = load_model(world.assets, p.model, MODEL_SCALE, where)  # one per file, shared
        troll = cls(p, model, where, level, world.assets)
        if p.path is not None:
            troll.follow(p.path, world.time)
        troll.settle(world)
        return troll

    def settle(self, world) -> None:
        """Stand on the ground: hips at terrain height + leg length."""
        self.world = self.world or world
        self.position.z = ground_height(world, self.position.x, self.position.y) + self.leg

    # -- animation callbacks (named in MOVES) ------------------------------------------
    def hit_frame(self):
        m = self.measures()
        if m["dist"] < self.ai.hit_dist and m["facing_angle"] < 90.0:
            self.world.emit("hit", target="avatar", by=self.id, damage=self.p.damage)
            self.world.damage(self.target, self.p.damage, self, cause="club")

    def swing_done(self):
        self.swing = 1

    def pain_done(self):
        self.in_pain = False
        self.anim.move = self.state_move()

    def state_move(self) -> Move:
        """The move the state plays: its own, or standing while an attack winds up."""
        if self.state_name == "attack" and self.windup_left > 0.0:
            return self.moves["stand"]
        return self.moves[STATES[self.state_name][0]]

    def death_done(self):
        self.corpse_timer = self.p.corpse_time

    # -- the state machine ---------------------------------------------------------------
    def vulnerable(self) -> bool:
        """Stones hit a troll until it starts dying; the corpse is not solid either."""
        return self.alive and self.state_name != "dying"

    def hit_center(self) -> glm.vec3:
        return self.position + glm.vec3(0.0, 0.0, 0.3 * self.p.size)

    def ray_bound(self):
        """Rays meet a troll only in the sphere around its hit centre."""
        return self.hit_center(), self.radius

    def intersect(self, origin, direction):
        """Ray query against the sphere stones hit (around ``hit_center``); none once dying."""
        if not self.vulnerable():
            return None
        return ray_sphere(origin, direction, self.hit_center(), self.radius)

    def measures(self) -> dict:
        t = self.target
        if t is None or not t.alive or getattr(t, "health", 1.0) <= 0.0:
            return {"dist": math.inf, "avatar_angle": 180.0, "facing_angle": 180.0,
                    "swing_done": self.swing, "alerted": 0.0,
                    "health_frac": self.health / self.p.health}
        dx, dy = self.position.x - t.position.x, self.position.y - t.position.y
        return {"dist": math.hypot(dx, dy), "avatar_angle": angle_between(t.yaw, dx, dy),
                "facing_angle": angle_between(self.yaw, -dx, -dy), "swing_done": self.swing,
                "alerted": 1.0 if self.alert > 0.0 else 0.0,
                "health_frac": self.health / self.p.health}

    def thresholds(self) -> AIParams:
        """The level's thresholds, with attack_dist at least where the bodies touch.

        The avatar pushes itself out of a troll (radius + radius: 1.15 m at the
        defaults), so a smaller attack_dist could never be reached.
        """
        t = self.target
        if t is None:
            return self.ai
        reach = self.radius + t.radius + REACH_PAD
        if self.ai.attack_dist >= reach:
            return self.ai
        if self._reach_ai is None or self._reach_ai.attack_dist != reach:
            self._reach_ai = self.ai.model_copy(update={"attack_dist": reach})
        return self._reach_ai

    def set_state(self, state: str) -> None:
        if state == self.state_name:
            return
        self.world.emit("ai", id=self.id, old=self.state_name, new=state)
        self.state_name = state
        if state == "dying":
            self.in_pain = False
            self.windup_left = 0.0
            Emitter.on(self, SMOKE, offset=(0.0, 0.0, 0.3 * self.p.size))  # smoke off the body
        elif state == "attack":
            self.windup_left = self.ai.windup
            if self.windup_left > 0.0:
                m = self.measures()  # the avatar looking away from it: a blow from behind
                self.world.emit("windup", id=self.id, seconds=self.windup_left,
                                behind=m["avatar_angle"] > BEHIND_DEG)
        if not self.in_pain:
            self.anim.move = self.state_move()

    def pain(self, amount: float, source, cause: str) -> None:
        """A stone's hit that leaves health (``world.damage``): the pain clip, and the
        troll is alerted (it goes for the avatar, or flees, from any distance)."""
        self.in_pain = True
        self.alert = self.ai.alert_time
        self.anim.move = self.moves["pain"]

    def die(self, source, cause: str) -> None:
        """The last hit: start dying (the death clip, then the corpse sinks and leaves)."""
        self.set_state("dying")

    def control(self, dt):
        if self.state_name == "dying":
            self.velocity = glm.vec3(0.0)
            if self.corpse_timer >= 0.0:
                self.corpse_timer -= dt
                if self.corpse_timer < 0.0:
                    self.world.emit("removed", what="troll", id=self.id)
                    self.kill()
            return
        self.alert = max(0.0, self.alert - dt)
        m = self.measures()
        ai = self.thresholds()
        self.set_state(next_state(self.state_name, m, ai))
        self.swing = 0
        if self.windup_left > 0.0:  # squaring up, turned to the target; then the swing
            self.windup_left = max(0.0, self.windup_left - dt)
            if self.windup_left == 0.0 and self.state_name == "attack" and not self.in_pain:
                self.anim.move = self.moves["attack"]
        steer = "none" if self.in_pain else STATES[self.state_name][1]
        speed, desired, walk = 0.0, self.yaw, None
        if steer == "idle" and self.patrol is not None:
            walk = self.patrol.desired_velocity(self.world.time, self.position,
                                                PATROL_CATCH_UP, self.p.run_speed, planar=True)
            speed = glm.length(walk)
            desired = math.atan2(walk.y, walk.x) if speed > WALKING else self.yaw
            move = self.moves["run" if speed > WALKING else "stand"]
            if self.anim.move is not move:
                self.anim.move = move
        elif steer in ("seek", "face", "flee") and math.isfinite(m["dist"]):
            dx = self.target.position.x - self.position.x
            dy = self.target.position.y - self.position.y
            desired = math.atan2(dy, dx) + (math.pi if steer == "flee" else 0.0)
            speed = {"seek": self.p.run_speed, "flee": self.p.escape_speed}.get(steer, 0.0)
            if steer == "seek":  # don't run through the avatar: stop at the reach
                speed = min(speed, max(0.0, m["dist"] - 0.5 * ai.attack_dist) / dt)
        err = math.atan2(math.sin(desired - self.yaw), math.cos(desired - self.yaw))
        step = math.radians(self.p.turn_rate_deg) * dt
        self.yaw = math.fmod(self.yaw + max(-step, min(step, err)), 2.0 * math.pi)
        self.velocity = glm.vec3(math.cos(self.yaw), math.sin(self.yaw), 0.0) * speed
        if walk is not None:  # on a patrol the feet follow the path; the body turns after
            self.velocity = walk if speed > WALKING else glm.vec3(0.0)
        self.orientation = glm.angleAxis(self.yaw, Z)

    planar_reach = True  # interact measures the distance on the ground (x, y)

    def reach(self, kind):
        """Trolls push apart only when their circles on the ground overlap."""
        return self.radius if kind == "troll" else math.inf

    def interact(self, other):
        """Trolls don't walk into each other: an overlap is pushed apart within one step."""
        if not (self.vulnerable() and other.vulnerable()):
            return
        dx, dy = self.position.x - other.position.x, self.position.y - other.position.y
        dist, least = math.hypot(dx, dy), self.radius + other.radius
        if dist <= 1e-9:  # on the same spot: no direction, so part them along x by id
            dx, dy, dist = (1e-9 if self.id > other.id else -1e-9), 0.0, 1e-9
        if dist < least:
            push = 0.5 * (least - dist) / (dist * self.world.dt)  # 1/s; the other does half
            self.velocity += glm.vec3(dx * push, dy * push, 0.0)

    def animate(self, dt):
        self.anim.advance(dt)
        x = self.position.x + self.velocity.x * dt
        y = self.position.y + self.velocity.y * dt
        terrain = ground_of(self.world)
        if terrain is not None:
            x, y = terrain.clamp(x, y, margin=self.radius)
        self.position = glm.vec3(x, y, ground_height(self.world, x, y) + self.leg)

    # -- drawing -------------------------------------------------------------------------
    def save_previous(self):
        super().save_previous()
        self.prev_yaw = self.yaw

    def draw(self, renderer):
        a = renderer.alpha
        d = math.atan2(math.sin(self.yaw - self.prev_yaw), math.cos(self.yaw - self.prev_yaw))
        frame_a, frame_b, t = self.anim.blend()
        renderer.push()
        renderer.translate(self.lerp_position(a) - Z * self.sink())
        renderer.rotate(self.prev_yaw + d * a, Z)
        if self.p.size != 1.0:
            renderer.scale(self.p.size)
        renderer.md2(self.model, frame_a, frame_b, t, self.skin)
        renderer.pop()

    def sink(self) -> float:
        """How far a corpse has sunk into the ground, m: from 0 when it comes to lie
        (the death clip done) to ``SINK_DEPTH`` (times size) when it leaves the world,
        so a dead troll goes down and out of sight instead of vanishing."""
        if self.state_name != "dying" or self.corpse_timer < 0.0 or self.p.corpse_time <= 0:
            return 0.0
        gone = 1.0 - max(0.0, self.corpse_timer) / self.p.corpse_time
        return SINK_DEPTH * self.p.size * gone * gone  # slow at first, as if settling

    def state(self):
        s = super().state()
        s.update(ai=self.state_name, health=self.health, yaw=self.yaw, pain=self.in_pain,
                 corpse=self.corpse_timer, swing=self.swing, anim=self.anim.state(),
                 alert=self.alert, windup=self.windup_left)
        return s


def troll_on_ray(world, origin, direction, max_t: float = math.inf, ignore=()):
    """(troll, t): the first live troll the ray origin + t*direction meets, t <= max_t.

    The world's ray query restricted to trolls, so smoke, villagers, stones and the
    avatar never stand in the way; (None, None) when it meets none. A stone's flight
    asks it step by step with ``direction`` = the step's displacement and max_t = 1.
    """
    return world.intersect(origin, direction, max_t, ignore, kinds=("troll",))


def trolls_on_path(world, points, ignore=()):
    """(troll, segment, t): the first live troll a polyline meets, as
    :func:`troll_on_ray` asked segment by segment; (None, None, None) when none."""
    return world.intersect_path(points, ignore, kinds=("troll",))


# the state machine lives in game.troll.ai; its names stay importable from here
__all__ = ["STATES", "TRANSITIONS", "AIParams", "Troll", "TrollParams", "angle_between",
           "next_state", "troll_on_ray", "trolls_on_path"]
