"""The world: the objects, the step, deferred kills and joins, rays, events, RNG."""

from __future__ import annotations

import math
import operator
import random
import warnings
from collections import Counter, deque
from collections.abc import Callable
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import TYPE_CHECKING

import numpy as np
from pyglm import glm

from game.core.assets import Assets
from game.core.broadphase import MIN_OBJECTS, BroadPhase, box_candidates, ray_candidates
from game.core.clock import DT
from game.core.draw import RenderSettings
from game.core.errors import UserError
from game.core.faults import (
    PluginError,
    failed_object,
    object_error,
    object_failure,
    spec_failure,
)
from game.core.gameobject import HITTABLE, GameObject
from game.core.inputs import InputState
from game.core.physics import ray_sphere

if TYPE_CHECKING:
    from pathlib import Path

    from game.core.spec import GameSpec

MAX_EVENTS = 10_000  # events kept in world.events (the HUD and tests read recent ones)
NO_INPUT = InputState(axes=MappingProxyType({}))  # a step given none: nothing held, read-only
_BY_ID = operator.attrgetter("id")  # sort key: C, not a lambda a call


@dataclass(frozen=True)
class Event:
    """Something that happened: ``kind`` is spawned, hit, killed, scored, fired, ..."""

    tick: int
    kind: str
    data: dict = field(default_factory=dict)


class World:
    """All game objects and the rules that step them.

    Iteration order is the join order (object ids increase), so every run visits
    objects identically. ``join`` takes effect after the current step; ``kill`` is
    deferred: dead objects leave between phases, never mid-iteration.

    The world owns the only random generators the simulation may use: ``rng``
    (``random.Random``) for single draws and ``np_rng`` (numpy PCG64) for arrays,
    both seeded from ``seed``.

    The attributes annotated below are what a game reads (and its setup sets:
    ``rules``, ``viewer``, ``settings``); docs/api.md lists them from these lines.
    """

    # -- attributes (the table in docs/api.md is made from these lines) ----------------
    seed: int  # the seed the generators were made from (the level's, or --seed)
    dt: float  # s; one step, DT (1/60)
    tick: int  # steps done so far; the time is tick * dt (the `time` property)
    objects: list[GameObject]  # the objects in join order; the world replaces it: don't edit
    input: InputState  # this step's keys and axes (the engine sets it before each step)
    outcome: str  # "running", "won" or "lost": what `rules` last said (then it stays)
    rng: random.Random  # the only generator for single draws (seeded: use no other)
    np_rng: np.random.Generator  # the only generator for arrays (numpy PCG64, seeded)
    events: deque[Event]  # the newest MAX_EVENTS events, oldest first
    event_counts: Counter[str]  # every event ever emitted, counted by kind
    rules: Callable | None  # the game's setup sets it: rules(world) -> outcome, after each step
    viewer: object | None  # setup sets it: anything with view(alpha) -> View; None: framed
    settings: RenderSettings  # setup sets it: sky, fog, lights, clear colour
    assets: Assets  # the one resolver of asset names: level folder, game's, shared
    game: str  # the name of the game the level names ([level] game)
    spec: GameSpec | None  # the GameSpec the level was built with (HUD, sounds), or None
    level_path: Path | None  # the level file it was built from (for messages), or None
    level_objects: list[GameObject]  # the object each [[objects]] entry made, in file order
    broad_phase: bool  # prune interactions and rays (same results; False: visit all pairs)

    def __init__(self, seed: int = 0, dt: float = DT, game: str = ""):
        self.seed = int(seed)
        self.dt = dt
        self.game = game
        self.spec = None  # the GameSpec the level was built with (HUD, sounds), if any
        self.level_path = None  # the level file it was built from, for messages
        self.level_objects: list[GameObject] = []  # the object of each [[objects]] entry
        self.tick = 0
        self.objects: list[GameObject] = []
        self._by_kind: dict[str, list[GameObject]] = {}
        self._pending: list[GameObject] = []
        self._hittable_kinds: list[str] = []  # in order of first join: a stable order
        self._partners: dict[type, tuple[str, ...]] = {}  # class -> kinds it interacts with
        # class -> (partner kinds, how the control phase meets them: see partners)
        self._plans: dict[type, tuple[tuple[str, ...], int]] = {}
        self._next_id = 1
        self._stepping = False
        self.rng = random.Random(self.seed)
        self.np_rng = np.random.default_rng(self.seed)
        # The newest events; counts are kept whole in event_counts. Bounded so that a
        # ten-million-tick simulate does not hold every shot ever fired.
        self.events: deque[Event] = deque(maxlen=MAX_EVENTS)
        self.event_counts: Counter[str] = Counter()
        self.input = InputState()
        self.outcome = "running"  # "running", "won" or "lost"
        self.rules = None  # callable(world) -> outcome, run after every step
        self.viewer = None  # what the renderer looks through: has view(alpha) -> View
        self.settings = RenderSettings()  # how the world looks: sky, fog, lights, ...
        self.assets = Assets()  # where asset names resolve: level folder, game, shared
        # Prune interactions and ray queries with game.core.broadphase; False visits
        # all pairs (same results and state hash, only slower: tests compare both).
        self.broad_phase = True

    @property
    def time(self) -> float:
        """Simulation time in seconds: ticks times DT."""
        return self.tick * self.dt

    # -- membership ----------------------------------------------------------------
    def join(self, obj: GameObject) -> GameObject:
        """Add an object; during a step it joins after the step, else at once."""
        obj.world = self
        obj.id = self._next_id
        self._next_id += 1
        if self._stepping:
            self._pending.append(obj)
        else:
            self._add(obj)
        return obj

    def _add(self, obj: GameObject) -> None:
        self.objects.append(obj)
        self._by_kind.setdefault(obj.kind, []).append(obj)
        if obj.hittable and obj.kind not in self._hittable_kinds:
            self._hittable_kinds.append(obj.kind)
            self._partners, self._plans = {}, {}

    def partners(self, obj: GameObject) -> tuple[str, ...]:
        """The kinds ``obj`` interacts with: ``interacts_with``, HITTABLE expanded."""
        cls = type(obj)
        kinds = self._partners.get(cls)
        if kinds is None:
            kinds = []
            for kind in cls.interacts_with:
                for k in (self._hittable_kinds if kind == HITTABLE else (kind,)):
                    if k not in kinds:
                        kinds.append(k)
            kinds = self._partners[cls] = tuple(kinds)
            # 0: none; 1: interact, pair by pair; 2: its own interact_all, a kind at a
            # time; 3: all kinds in one call (a kind whose interact_all never kills it
            # says so: a bullet only notes its hit)
            how = (0 if not kinds else 1 if cls.interact_all is GameObject.interact_all
                   else 3 if getattr(cls, "_interact_all_kinds", False) else 2)
            self._plans[cls] = (kinds, how)
        return kinds

    def objects_of(self, kind: str) -> list[GameObject]:
        """The live objects of one kind, in iteration order (a shared list: don't edit)."""
        return self._by_kind.get(kind, [])

    def find(self, name: str) -> GameObject | None:
        """The first object with this name, or None."""
        for obj in self.objects:
            if obj.name == name:
                return obj
        return None

    def _reap(self) -> None:
        """Remove dead objects (and the children of dead parents)."""
        for obj in self.objects:  # the usual case, everyone alive: one pass to see it
            if not obj.alive or (obj.parent is not None and not obj.parent.alive):
                break
        else:
            return
        changed = True
        while changed:  # a dead parent kills its children, transitively
            changed = False
            for obj in self.objects:
                if obj.alive and obj.parent is not None and not obj.parent.alive:
                    obj.alive = False
                    changed = True
        if all(obj.alive for obj in self.objects):
            return
        self.objects = [o for o in self.objects if o.alive]
        self._by_kind = {}
        for obj in self.objects:
            self._by_kind.setdefault(obj.kind, []).append(obj)

    # -- the step ------------------------------------------------------------------
    def step(self, input_state: InputState | None = None) -> None:
        """Run one fixed step: control (+interact), reap, animate, reap, join, rules."""
        self.input = input_state if input_state is not None else NO_INPUT
        dt = self.dt
        self._stepping = True
        try:
            plain, vec3, quat = GameObject.save_previous, glm.vec3, glm.quat
            for obj in self.objects:
                if type(obj).save_previous is plain:  # written out: a call less an object
                    p, q = obj.position, obj.orientation
                    # unary plus copies a vec3 or a quat at a third of the constructor's cost
                    obj.prev_position = +p if type(p) is vec3 else vec3(p)
                    obj.prev_orientation = +q if type(q) is quat else quat(q)
                else:
                    obj.save_previous()
            if self.broad_phase:
                self._control_pruned(dt)
            else:
                self._control_all(dt)
            self._reap()
            for obj in self.objects:
                obj.animate(dt)
            self._reap()
        except UserError:
            raise
        except Exception as exc:  # a kind's bug: one line naming it (game.core.faults)
            obj, phase = failed_object(exc, World.step.__code__, World._control_pruned.__code__,
                                       World._control_all.__code__)
            if obj is None:
                raise
            raise object_failure(self, obj, phase, exc) from exc
        finally:
            self._stepping = False
        self.tick += 1
        if self._pending:
            pending, self._pending = self._pending, []
            for obj in pending:
                if obj.alive:
                    self._add(obj)
            if any(obj.parent is not None for obj in pending):
                self._reap()  # a parent that died this step takes the children it joined
        if self.rules is not None and self.outcome == "running":
            try:
                self.outcome = self.rules(self)
            except UserError:
                raise
            except Exception as exc:
                raise spec_failure(self, "rules", exc, self.rules) from exc

    def _control_pruned(self, dt: float) -> None:
        """The control phase through the broad phase: the all-pairs loop's visits, in
        its order, minus the pairs the broad phase proves idle (game.core.broadphase)."""
        objects, by_kind = self.objects, self._by_kind
        if max(map(len, by_kind.values()), default=0) < MIN_OBJECTS:
            self._control_all(dt)  # no kind to prune (BroadPhase would make no lists)
            return
        bp = BroadPhase(self)
        if not bp.base:  # no kind is large enough to prune: every pair, without the checks
            self._control_all(dt)
            return
        for i, obj in enumerate(objects):
            if not obj.alive:
                continue
            obj.control(dt)
            bp.moved(obj)  # control may move its own object
            bp.refresh(objects, i)
            picks, tracked = bp.picks_for(obj), bp.tracked
            mine = obj.kind in tracked
            for kind in self.partners(obj):
                everyone = by_kind.get(kind, ())
                chosen = picks.get(kind)
                if chosen is None:  # every object of the kind
                    theirs = kind in tracked
                    for other in everyone:
                        if other is not obj and other.alive and obj.alive:
                            obj.interact(other)
                            if mine:
                                bp.moved(obj)
                            if theirs:
                                bp.moved(other)
                    continue
                for j in chosen:
                    other = everyone[j]
                    if other is not obj and other.alive and obj.alive:
                        obj.interact(other)
                        if bp.moved(obj) | bp.moved(other):  # lists stale: the rest in full
                            for other in everyone[j + 1:]:
                                if other is not obj and other.alive and obj.alive:
                                    obj.interact(other)
                            picks = {}  # and this querier's other kinds in full too
                            break

    def _control_all(self, dt: float) -> None:
        """The control phase visiting every pair (what the broad phase keeps when no
        kind has enough objects to prune: no list is made, none can go stale)."""
        by_kind, plans = self._by_kind, self._plans
        joined: dict[tuple, list] = {}  # kinds -> their objects kind after kind, this phase
        for obj in self.objects:
            if not obj.alive:
                continue
            obj.control(dt)
            plan = plans.get(type(obj))  # what partners(obj) found, without the call
            if plan is None:
                self.partners(obj)
                plan = plans[type(obj)]
            kinds, how = plan
            if not how:
                continue
            if how == 3:  # no member joins or leaves in the phase: one list serves all
                others = joined.get(kinds)
                if others is None:
                    others = joined[kinds] = [o for k in kinds for o in by_kind.get(k, ())]
                obj.interact_all(others)
                continue
            if how == 2:  # its own interact_all does the loop below
                for kind in kinds:
                    if obj.alive:
                        obj.interact_all(by_kind.get(kind, ()))
                continue
            interact = obj.interact
            for kind in kinds:
                for other in by_kind.get(kind, ()):
                    if other is not obj and other.alive and obj.alive:
                        interact(other)

    # -- queries -------------------------------------------------------------------
    def _of_kinds(self, wanted: frozenset | None) -> list[GameObject]:
        """The objects a query looks at, in world order: with the broad phase on, only
        those of the ``wanted`` kinds (callers still check the kind without it)."""
        if wanted is None or not self.broad_phase:
            return self.objects
        lists = [self._by_kind.get(k, ()) for k in wanted]
        return lists[0] if len(lists) == 1 else sorted(
            (o for objs_ in lists for o in objs_), key=_BY_ID)

    def intersect(self, origin, direction, max_t: float = math.inf, ignore=(), kinds=None):
        """Nearest object hit by the ray origin + t*direction, t in [0, max_t].

        Returns ``(object, t)`` or ``(None, None)``. ``ignore`` holds objects to skip
        (the shooter, say); ``kinds``, when given, the only kinds that count (a lock
        looks for ships and the planets that hide them, not for bullets or smoke).
        """
        origin = glm.vec3(origin)
        direction = glm.vec3(direction)
        best, best_t = None, max_t
        wanted = None if kinds is None else frozenset(kinds)
        objs = self._of_kinds(wanted)
        if self.broad_phase and len(objs) >= MIN_OBJECTS:
            objs = ray_candidates(objs, origin, direction, max_t)
        plain = GameObject.intersect  # the bounding sphere's: its ray_sphere called here
        for obj in objs:
            if not obj.alive or obj in ignore or (wanted is not None and obj.kind not in wanted):
                continue
            t = (ray_sphere(origin, direction, obj.position, obj.radius)
                 if type(obj).intersect is plain else obj.intersect(origin, direction))
            if t is not None and t <= best_t:
                best, best_t = obj, t
        return (best, best_t) if best is not None else (None, None)

    def intersect_path(self, points, ignore=(), kinds=None):
        """The first object hit along a polyline: ``(object, segment, t)`` or
        ``(None, None, None)``.

        The same answer as asking :meth:`intersect` segment by segment (origin
        ``points[i]``, direction ``points[i+1] - points[i]``, ``max_t`` 1) and stopping
        at the first hit, with the candidates gathered once for the whole path: a
        thrown stone's predicted flight is dozens of short segments, and each
        :meth:`intersect` would look at every object again.
        """
        pts = [glm.vec3(p) for p in points]
        if len(pts) < 2:
            return None, None, None
        wanted = None if kinds is None else frozenset(kinds)
        objs = [o for o in self._of_kinds(wanted) if o.alive and o not in ignore
                and (wanted is None or o.kind in wanted)]
        if self.broad_phase and len(objs) >= MIN_OBJECTS:
            objs = box_candidates(objs, pts)
        for i in range(len(pts) - 1):
            origin, direction = pts[i], pts[i + 1] - pts[i]
            best, best_t = None, 1.0
            for obj in objs:
                t = obj.intersect(origin, direction)
                if t is not None and t <= best_t:
                    best, best_t = obj, t
            if best is not None:
                return best, i, best_t
        return None, None, None

    # -- damage --------------------------------------------------------------------
    def damage(self, target: GameObject, amount: float, source: GameObject | None = None, *,
               cause: str = "hit", friendly_fire: bool = False) -> bool:
        """Hurt ``target`` by ``amount`` health points dealt by ``source``: the one damage
        path every kind takes, in the manner of Quake 2's ``T_Damage``. True if it landed.

        In order:

        1. nothing happens (False) when the target is not alive, not ``vulnerable()``
           or already at ``health`` <= 0, or when ``source`` is on its team
           (``source.hostile_to(target)`` is False) unless ``friendly_fire`` (wingmen
           colliding hurt each other);
        2. ``target.health`` goes down by ``amount``; ``hurt_tick`` and ``hurt_from``
           (where the source stood) record it for the HUD's hurt flash;
        3. with health left, ``target.pain(amount, source, cause)``; at 0 or below, the
           event ``killed`` (``what``, ``id``, ``name``, ``cause``) and then
           ``target.die(source, cause)``, whose default is ``kill()``.

        ``cause`` says how ("shot", "collision", "ram", ...): the hooks and the event
        carry it. The caller emits what it is (a ``hit``, a ``crashed``) itself.
        """
        if not target.alive or not target.vulnerable():
            return False
        if source is not None and not friendly_fire and not source.hostile_to(target):
            return False
        if type(target).take_damage is not GameObject.take_damage:
            warnings.warn(f"{type(target).__name__}.take_damage is deprecated: let "
                          "world.damage lower health and override pain() and die()",
                          DeprecationWarning, stacklevel=2)
            target.take_damage(amount, source)
            return True
        if target.health <= 0.0:
            return False
        target.health -= amount
        target.hurt_tick = self.tick
        target.hurt_from = glm.vec3(source.position) if source is not None else None
        if target.health > 0.0:
            target.pain(amount, source, cause)
        else:
            self.emit("killed", what=target.kind, id=target.id, name=target.name, cause=cause)
            target.die(source, cause)
        return True

    # -- events --------------------------------------------------------------------
    def emit(self, kind: str, **data) -> Event:
        """Log an event for games, the HUD and tests."""
        event = Event(self.tick, kind, data)
        self.events.append(event)
        self.event_counts[kind] += 1
        return event

    def events_since(self, tick: int) -> list[Event]:
        """The events logged at or after ``tick`` (the HUD reads one frame's worth)."""
        out = []
        for event in reversed(self.events):
            if event.tick < tick:
                break
            out.append(event)
        out.reverse()
        return out

    # -- drawing -------------------------------------------------------------------
    def draw(self, renderer) -> None:
        """Draw opaque objects in order, then transparent ones back to front.

        When every transparent object is of a kind with ``depth_sorted = False``
        (additive glows: their sum does not depend on the order) they keep the world's
        order and the sort is skipped.
        """
        try:
            self._draw(renderer)
        except Exception as exc:  # a kind's bug: one line naming it (game.core.faults)
            obj, phase = failed_object(exc, World._draw.__code__)
            if obj is None or isinstance(exc, PluginError):
                raise
            if isinstance(exc, UserError):  # a missing texture its draw names, say
                raise object_error(self, obj, phase, exc) from None
            raise object_failure(self, obj, phase, exc) from exc

    def _draw(self, renderer) -> None:
        eye = glm.vec3(getattr(renderer, "eye", (0.0, 0.0, 0.0)))
        transparent = []
        for obj in self.objects:
            if obj.transparent:
                transparent.append(obj)
            else:
                obj.draw(renderer)
        if any(o.depth_sorted for o in transparent):
            transparent.sort(key=lambda o: -glm.distance2(o.position, eye))
        renderer.begin_transparent()
        for obj in transparent:
            obj.draw(renderer)
        renderer.end_transparent()

    def lights(self) -> list:
        """The lights of this frame: level lights, then those objects cast."""
        out = list(self.settings.lights)
        for obj in self.objects:
            light = obj.light()
            if light is not None:
                out.append(light)
        return out

    def counts(self) -> dict[str, int]:
        """Live objects per kind, sorted by kind."""
        c = Counter(obj.kind for obj in self.objects)
        return dict(sorted(c.items()))
