"""The world: deferred joins and kills, dispatch, ray queries, events, order."""

from pyglm import glm

from game.core.gameobject import GameObject
from game.core.world import World


class Logger(GameObject):
    kind = "logger"

    def __init__(self, log, label, **kw):
        super().__init__(**kw)
        self.log, self.label = log, label

    def control(self, dt):
        self.log.append(("control", self.label))

    def animate(self, dt):
        self.log.append(("animate", self.label))


def test_phases_run_control_for_all_then_animate_for_all_in_join_order():
    log = []
    w = World()
    for label in "abc":
        w.join(Logger(log, label))
    w.step()
    assert log == [
        ("control", "a"),
        ("control", "b"),
        ("control", "c"),
        ("animate", "a"),
        ("animate", "b"),
        ("animate", "c"),
    ]


class Spawner(GameObject):
    kind = "spawner"

    def control(self, dt):
        self.child = self.world.join(GameObject(position=(1, 2, 3)))
        self.seen_during_step = len(self.world.objects)


def test_join_during_step_takes_effect_after_the_step():
    w = World()
    s = w.join(Spawner())
    w.step()
    assert s.seen_during_step == 1
    assert s.child in w.objects
    assert s.child.id > s.id


class Suicide(GameObject):
    kind = "suicide"

    def control(self, dt):
        self.kill()


def test_kill_is_deferred_and_dead_objects_are_not_animated():
    log = []
    w = World()
    a = w.join(Suicide())
    b = w.join(Logger(log, "b"))
    w.step()
    assert a not in w.objects and b in w.objects
    assert w.objects_of("suicide") == []


def test_children_die_with_their_parent():
    w = World()
    parent = w.join(GameObject())
    child = w.join(GameObject())
    child.parent = parent
    parent.kill()
    w.step()
    assert child not in w.objects and not child.alive


class Dropper(GameObject):
    """Joins a child of its own and dies in the same step (a ship leaving a wreck)."""

    kind = "dropper"

    def control(self, dt):
        self.child = self.world.join(Logger([], "child"))
        self.child.parent = self
        self.kill()


def test_a_child_joined_in_the_step_its_parent_dies_never_enters_the_world():
    w = World()
    dropper = w.join(Dropper())
    w.step()
    assert dropper not in w.objects
    assert dropper.child not in w.objects and not dropper.child.alive
    log = dropper.child.log
    w.step()
    assert log == []  # it never ran a phase with a dead parent


class Hunter(GameObject):
    kind = "hunter"
    interacts_with = ("prey",)

    def __init__(self):
        super().__init__()
        self.met = []

    def interact(self, other):
        self.met.append(other.kind)


class Prey(GameObject):
    kind = "prey"


class Rock(GameObject):
    kind = "rock"


def test_interaction_dispatch_only_reaches_declared_kinds():
    w = World()
    h = w.join(Hunter())
    w.join(Prey())
    w.join(Rock())
    w.join(Prey())
    w.step()
    assert h.met == ["prey", "prey"]


def test_intersect_returns_nearest_and_respects_ignore_and_max_t():
    w = World()
    near = w.join(GameObject(position=(10, 0, 0), radius=1))
    far = w.join(GameObject(position=(20, 0, 0), radius=1))
    obj, t = w.intersect((0, 0, 0), (1, 0, 0))
    assert obj is near and abs(t - 9) < 1e-6
    obj, t = w.intersect((0, 0, 0), (1, 0, 0), ignore=(near,))
    assert obj is far and abs(t - 19) < 1e-6
    assert w.intersect((0, 0, 0), (1, 0, 0), max_t=5) == (None, None)


def test_events_are_logged_with_tick_and_counted():
    w = World()
    w.step()
    w.emit("hit", damage=3)
    w.emit("hit", damage=1)
    w.emit("scored", points=100)
    assert w.event_counts["hit"] == 2
    assert [e.kind for e in w.events_since(1)] == ["hit", "hit", "scored"]
    assert w.events[0].tick == 1 and w.events[0].data == {"damage": 3}


def test_world_rng_is_seeded_and_private():
    import random

    random.seed(0)
    a = [World(seed=9).rng.random() for _ in range(2)]
    random.seed(1)
    b = [World(seed=9).rng.random() for _ in range(2)]
    assert a == b
    assert World(seed=9).np_rng.random() == World(seed=9).np_rng.random()
    assert World(seed=9).rng.random() != World(seed=10).rng.random()


def test_interpolated_position_between_steps():
    w = World()
    o = w.join(GameObject(velocity=(60, 0, 0)))
    o.animate = lambda dt: setattr(o, "position", o.position + o.velocity * dt)
    w.step()
    assert o.lerp_position(0.5) == glm.vec3(0.5, 0, 0)


def test_the_generators_buffered_draws_are_part_of_the_state_hash():
    import numpy as np

    from game.core.statehash import state_hash

    # One 32-bit draw leaves half of a 64-bit word buffered; a second uses it up
    # without moving the generator: equal core states, different next draws.
    a, b = World(seed=3), World(seed=3)
    a.np_rng.integers(0, 10, dtype=np.int32)
    b.np_rng.integers(0, 10, dtype=np.int32)
    b.np_rng.integers(0, 10, dtype=np.int32)
    assert state_hash(a) != state_hash(b)
    # random.gauss makes normals in pairs and keeps the second for the next call
    c, d = World(seed=3), World(seed=3)
    c.rng.gauss()
    d.rng.gauss()
    d.rng.gauss()
    assert state_hash(c) != state_hash(d)


def test_the_event_log_keeps_the_newest_events_and_counts_them_all():
    from game.core.world import MAX_EVENTS

    w = World()
    for i in range(MAX_EVENTS + 5):
        w.emit("fired", n=i)
    assert len(w.events) == MAX_EVENTS
    assert w.events[0].data["n"] == 5 and w.events[-1].data["n"] == MAX_EVENTS + 4
    assert w.event_counts["fired"] == MAX_EVENTS + 5
    assert [e.data["n"] for e in w.events_since(0)][-2:] == [MAX_EVENTS + 3, MAX_EVENTS + 4]


class Target(GameObject):
    kind = "target"


def test_a_kind_with_its_own_interact_all_meets_the_same_partners_in_the_same_order():
    """The world hands a kind that overrides interact_all each partner kind's list;
    the default interact_all (and the world's own loop) skip the dead and stop once
    the object dies: the same calls either way."""

    class Seeker(GameObject):
        kind = "seeker"
        interacts_with = ("target", "rock")

        def __init__(self, budget):
            super().__init__()
            self.budget, self.met = budget, []

        def interact(self, other):
            self.met.append(other.id)
            if len(self.met) == self.budget:
                self.kill()  # dies mid-kind: the rest of it and the rocks are skipped

    class Batched(Seeker):
        kind = "batched"

        def interact_all(self, others):
            self.calls = getattr(self, "calls", 0) + 1
            super().interact_all(others)

    met = {}
    for cls in (Seeker, Batched):
        for budget in (2, 99):
            world = World()
            targets = [world.join(Target()) for _ in range(5)]
            rocks = [world.join(Rock()) for _ in range(2)]
            targets[1].alive = False
            seeker = world.join(cls(budget))
            world.step()
            met[cls, budget] = seeker.met
            if cls is Batched:
                assert seeker.calls == (1 if budget == 2 else 2)
    live = [t.id for t in targets if t.alive]
    assert met[Seeker, 2] == met[Batched, 2] == live[:2]
    assert met[Seeker, 99] == met[Batched, 99] == live + [r.id for r in rocks]


def test_the_step_start_pose_is_a_copy_of_the_pose():
    """prev_position and prev_orientation are copies (a pose changed in place later
    leaves them), vec3 and quat even where a kind keeps its pose as tuples."""
    w = World()
    o = w.join(GameObject(position=(1, 2, 3)))
    loose = w.join(GameObject())
    loose.position, loose.orientation = (4.0, 5.0, 6.0), (1.0, 0.0, 0.0, 0.0)
    w.step()
    o.position.x += 7.0
    o.orientation.w = 0.5
    assert o.prev_position == glm.vec3(1, 2, 3) and o.prev_orientation == glm.quat()
    assert type(loose.prev_position) is glm.vec3 and loose.prev_position == glm.vec3(4, 5, 6)
    assert type(loose.prev_orientation) is glm.quat and loose.prev_orientation == glm.quat()


def test_a_kind_whose_interact_all_never_kills_it_gets_every_partner_kind_in_one_call():
    """A kind that sets _interact_all_kinds (a bullet: it only notes its hit) is handed
    the objects of all its partner kinds in one list, kind after kind in world order,
    once a step; the others still get a call a kind."""

    class Sweeper(GameObject):
        kind = "sweeper"
        interacts_with = ("rock", "target")
        _interact_all_kinds = True

        def __init__(self):
            super().__init__()
            self.calls = []

        def interact_all(self, others):
            self.calls.append([o.id for o in others])

    class PerKind(Sweeper):
        kind = "perkind"
        _interact_all_kinds = False

    world = World()
    targets = [world.join(Target()) for _ in range(3)]
    rock = world.join(Rock())
    sweepers = [world.join(Sweeper()), world.join(Sweeper()), world.join(PerKind())]
    world.step()
    ids = [rock.id, *(t.id for t in targets)]
    assert sweepers[0].calls == sweepers[1].calls == [ids]
    assert sweepers[2].calls == [[rock.id], [t.id for t in targets]]
