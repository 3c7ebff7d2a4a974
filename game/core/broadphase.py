"""The broad phase: which pairs of objects can interact this step, found in numpy.

A kind opts in per target kind through :meth:`GameObject.reach`: "interact(other)
does nothing while the centres are farther apart than ``reach + other's bound``",
the bound being ``radius + |velocity| * dt`` (plus the offset of ``hit_center``). A
kind whose ``planar_reach`` is True measures that distance in the x-y plane (walkers
on a terrain, whose heights differ). For every target kind with at least
:data:`MIN_OBJECTS` objects, the queriers that give a finite reach get the list of
targets that may be that close; everybody else keeps visiting every object of the
kind, so small kinds cost nothing extra.

The candidates are a superset of the pairs that do something (the distances carry a
relative slack far above float32 rounding and a margin, below), sorted in the world's
iteration order, so each object's ``interact`` sees the same others in the same order
as the all-pairs loop: forces sum in the same order, the same nearest hit wins, the
state hash is the same bit for bit (tests compare both on random scenes).

Objects may move during the control phase: ``control`` moves its own object,
``interact`` may move both (ships bounce apart). The lists are made with a margin,
and :class:`BroadPhase` follows every object an interaction touched: while none has
moved (or sped up) by more than half the margin since the lists were made, they
still hold every pair that can interact. When one has, the object being served
visits the rest of its partners in full, and the lists are made again from the
present state for the objects after it; after :data:`MAX_REBUILDS` in one step the
step finishes with all pairs. Either way the result is the all-pairs one.

The search is a uniform grid of cubes of side ``max reach + max bound`` over the
targets, so every pair within reach lies in neighbouring cells (see
:func:`_grid_pairs`). A few outliers (a target much larger than the rest, a querier
with a far reach) would make every cell huge; they are paired with everything by
brute force instead.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
from pyglm import glm

from game.core.gameobject import GameObject

MIN_OBJECTS = 24  # targets of a kind below which all pairs are visited (no arrays)
SLACK = 1e-4  # relative; glm works in float32, the broad phase in float64
OUTLIER = 4.0  # a reach or bound this many times the median is paired by brute force
BRUTE_PAIRS = 4096  # below this many query-target pairs, test them all at once
MAX_CELLS = 2**20  # cells per axis of the grid; beyond, the cell size grows to fit
COLUMNS = [(dx, dy) for dx in (-1, 0, 1) for dy in (-1, 0, 1)]
MAX_REBUILDS = 3  # list rebuilds in one step before the rest of it visits all pairs


def vectors(objs, attr: str) -> np.ndarray:
    """(n, 3) float64 array of a glm.vec3 attribute of each object."""
    n = len(objs)
    flat = np.fromiter(itertools.chain.from_iterable([getattr(o, attr) for o in objs]),
                       np.float64, 3 * n)
    return flat.reshape(n, 3)


class Snapshot:
    """Every object's position and velocity as float64 arrays, read once.

    A build asks for the same vectors of overlapping lists several times (the
    targets' positions and speeds, the queriers', the bounds); reading them from the
    glm vectors once and gathering rows is the same numbers for a fraction of the
    attribute look-ups.
    """

    def __init__(self, objs):
        self.row = {id(o): i for i, o in enumerate(objs)}
        self.arrays = {"position": vectors(objs, "position"),
                       "velocity": vectors(objs, "velocity")}

    def get(self, objs, attr: str) -> np.ndarray:
        """(n, 3) ``attr`` of ``objs``, as :func:`vectors` would read them now."""
        row = self.row
        try:
            idx = np.fromiter([row[id(o)] for o in objs], np.intp, len(objs))
        except KeyError:  # an object the snapshot has not seen: read them all
            return vectors(objs, attr)
        return self.arrays[attr][idx]


def bounds_of(objs, dt: float, snap: Snapshot | None = None) -> np.ndarray:
    """(n,) bounds: radius + |velocity| * dt, plus how far hit_center lies from the
    centre for the kinds that move it (a troll is hit at its chest)."""
    vel = vectors(objs, "velocity") if snap is None else snap.get(objs, "velocity")
    out = np.fromiter([o.radius for o in objs], np.float64, len(objs))
    out += np.sqrt((vel * vel).sum(1)) * dt
    for k, o in enumerate(objs):
        if type(o).hit_center is not GameObject.hit_center:
            out[k] += glm.distance(o.hit_center(), o.position)
    return out


def _grid_pairs(pq, rq, pt, bt):
    """Candidate (query, target) index pairs from a uniform grid (unsorted, unique).

    Cells are numbered x-major, z fastest (with a free border, so a neighbour never
    wraps into another row), and the targets sorted by cell: the three cells along z
    of each of the 9 (x, y) neighbour columns are then one contiguous run, found by
    two ``searchsorted`` over all queriers at once.
    """
    lo = np.minimum(pq.min(0), pt.min(0))
    span = float(np.maximum(pq.max(0), pt.max(0)).max() - lo.min()) if len(pq) else 0.0
    h = float(rq.max() + bt.max())
    if not math.isfinite(h) or h <= 0.0:
        h = 1.0
    h = max(h, span / (MAX_CELLS - 4))  # keeps cell numbers inside int64
    tcell = np.floor((pt - lo) / h).astype(np.int64) + 1
    qcell = np.floor((pq - lo) / h).astype(np.int64) + 1
    dims = np.maximum(tcell.max(0), qcell.max(0)) + 2
    ny, nz = int(dims[1]), int(dims[2])
    tkey = (tcell[:, 0] * ny + tcell[:, 1]) * nz + tcell[:, 2]
    order = np.argsort(tkey, kind="stable")
    keys = tkey[order]
    qkey = (qcell[:, 0] * ny + qcell[:, 1]) * nz + qcell[:, 2]
    qorder = np.argsort(qkey, kind="stable")  # sorted queries search three times faster
    qkey = qkey[qorder]
    qs, ts = [], []
    for dx, dy in COLUMNS:
        centre = qkey + (dx * ny + dy) * nz
        first = np.searchsorted(keys, centre - 1, "left")
        count = np.searchsorted(keys, centre + 1, "right") - first
        hit = np.nonzero(count)[0]
        if not len(hit):
            continue
        cnt = count[hit]
        total = int(cnt.sum())
        base = np.repeat(first[hit] - np.cumsum(cnt) + cnt, cnt)  # start of each run
        qs.append(np.repeat(qorder[hit], cnt))
        ts.append(order[base + np.arange(total)])
    if not qs:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    return np.concatenate(qs), np.concatenate(ts)


def candidate_pairs(pq, rq, pt, bt):
    """Sorted unique (query, target) pairs with |pq - pt| <= rq + bt (with slack)."""
    m, n = len(pq), len(pt)
    if m == 0 or n == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    if m * n <= BRUTE_PAIRS:
        qi, ti = np.divmod(np.arange(m * n, dtype=np.int64), n)
    else:
        big_q = rq > OUTLIER * max(float(np.median(rq)), 1e-9)
        big_t = bt > OUTLIER * max(float(np.median(bt)), 1e-9)
        sq, st = np.nonzero(~big_q)[0], np.nonzero(~big_t)[0]
        gq, gt = _grid_pairs(pq[sq], rq[sq], pt[st], bt[st])
        parts_q, parts_t = [sq[gq]], [st[gt]]
        for q in np.nonzero(big_q)[0]:  # far-reaching queriers: every target
            parts_q.append(np.full(n, q, np.int64))
            parts_t.append(np.arange(n, dtype=np.int64))
        bt_idx = np.nonzero(big_t)[0]
        if len(bt_idx):  # large targets: every querier
            parts_q.append(np.repeat(np.arange(m, dtype=np.int64), len(bt_idx)))
            parts_t.append(np.tile(bt_idx, m))
        qi, ti = np.concatenate(parts_q), np.concatenate(parts_t)
    d = pq[qi] - pt[ti]
    lim = (rq[qi] + bt[ti]) * (1.0 + SLACK) + SLACK
    keep = (d * d).sum(1) <= lim * lim
    key = np.unique(qi[keep] * n + ti[keep])  # sorted by query, then target order
    return key // n, key % n


class BroadPhase:
    """One step's pruned partner lists, kept right while objects move (see the module).

    The world asks :meth:`picks_for` which objects of a kind a querier must visit
    (None: all of them), and after every interaction :meth:`moved` for the objects it
    may have moved (both, when their kinds are in ``tracked``); :meth:`refresh`
    before each querier makes new lists once the old ones went stale.
    """

    def __init__(self, world):
        self.world = world
        self.dt = world.dt
        self.rebuilds = 0
        self.off = False  # after too many rebuilds: all pairs for the rest of the step
        self.build(world.objects)

    def build(self, queriers_from) -> None:
        """Lists for the queriers among ``queriers_from``, from the state as it is now."""
        world = self.world
        by_kind = world._by_kind
        self.picks: dict = {}  # id(querier) -> {kind: indices into by_kind[kind]}
        self.base: dict = {}  # id(obj) -> [x, y, z, speed] when the lists were made
        self.tracked: set[str] = set()  # kinds whose objects the lists depend on
        self.stale = False
        self.margin = self.limit = 0.0
        large = {kind for kind, objs in by_kind.items() if len(objs) >= MIN_OBJECTS}
        if not large:
            return
        queriers: dict[str, list] = {}
        for obj in queriers_from:
            if obj.alive:
                for kind in world.partners(obj):
                    if kind in large:
                        queriers.setdefault(kind, []).append(obj)
        snap = self.snap = Snapshot(world.objects)
        jobs = []
        for kind, qs in queriers.items():
            reach = np.fromiter([q.reach(kind) for q in qs], np.float64, len(qs))
            finite = np.isfinite(reach)
            if finite.any():
                if not finite.all():
                    qs = [q for q, f in zip(qs, finite.tolist(), strict=True) if f]
                    reach = reach[finite]
                jobs.append((kind, qs, reach, bounds_of(by_kind[kind], self.dt, snap)))
        if not jobs:
            return
        # the margin: the smallest kind's largest bound (at least a millimetre's worth)
        self.margin = max(min(float(b.max()) for *_, b in jobs), 1e-3)
        self.limit = self.margin / 2.0  # what one object may move before lists go stale
        for kind, qs, reach, bound in jobs:
            self._pairs(kind, qs, reach, bound)
            self._track(qs)
            base = self.base  # the targets the queriers did not bring (often none)
            self._track([t for t in by_kind[kind] if id(t) not in base])
            self.tracked.add(kind)
            self.tracked.update(q.kind for q in qs)

    def _track(self, objs) -> None:
        """Remember where the objects are and how fast they go, all at once."""
        if not objs:
            return
        pos, vel = self.snap.get(objs, "position"), self.snap.get(objs, "velocity")
        rows = np.column_stack([pos, np.sqrt((vel * vel).sum(1))]).tolist()
        self.base.update(zip(map(id, objs), rows, strict=True))

    def _pairs(self, kind, qs, reach, bound) -> None:
        targets = self.world._by_kind[kind]
        pt_all = self.snap.get(targets, "position")
        planar = np.fromiter([q.planar_reach for q in qs], bool, len(qs))
        picks = self.picks
        for flat_z in (False, True):  # reaches in space, then those in the x-y plane
            pick = planar if flat_z else ~planar
            if not pick.any():
                continue
            sub = qs if pick.all() else [q for q, p in zip(qs, pick.tolist(), strict=True) if p]
            pq, pt = self.snap.get(sub, "position"), pt_all
            if flat_z:  # distances in the plane: the same search with z set to 0
                pq, pt = pq * (1.0, 1.0, 0.0), pt * (1.0, 1.0, 0.0)
            qi, ti = candidate_pairs(pq, reach[pick] + self.margin, pt, bound)
            flat = ti.tolist()
            ends = np.searchsorted(qi, np.arange(len(sub) + 1)).tolist()
            for q, a, b in zip(sub, ends, ends[1:], strict=False):
                mine = picks.get(id(q))
                if mine is None:
                    picks[id(q)] = {kind: flat[a:b]}
                else:
                    mine[kind] = flat[a:b]

    def picks_for(self, obj) -> dict:
        """{kind: indices into the kind's objects that ``obj`` must visit}; a kind not
        in it (or an empty dict, once the lists are stale) means all of them."""
        if self.stale or self.off:
            return {}
        return self.picks.get(id(obj), {})

    def moved(self, o) -> bool:
        """Whether ``o`` has moved or sped up past the limit; then the lists are stale."""
        if self.stale:  # stays so until the lists are made again
            return True
        b = self.base.get(id(o))
        if b is None:
            return False
        p = o.position
        dx, dy, dz = p.x - b[0], p.y - b[1], p.z - b[2]
        e = math.sqrt(dx * dx + dy * dy + dz * dz)
        speed = glm.length(o.velocity)
        if speed > b[3]:
            e += (speed - b[3]) * self.dt
        if e > self.limit:
            self.stale = True
        return self.stale

    def refresh(self, objects, start: int) -> None:
        """Before serving ``objects[start]``: new lists if the old ones went stale."""
        if self.stale and not self.off:
            self.rebuilds += 1
            if self.rebuilds > MAX_REBUILDS:
                self.off = True
                self.tracked = set()
            else:
                self.build(objects[start:])


def near_lists(world) -> dict:
    """``{(id(querier), kind): [targets]}``: the lists a step would start with (tests)."""
    bp = BroadPhase(world)
    out = {}
    for qid, kinds in bp.picks.items():
        for kind, idx in kinds.items():
            objs = world._by_kind[kind]
            out[(qid, kind)] = [objs[j] for j in idx]
    return out


def ray_bounds(objs) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """(centres (n, 3), radii (n,), keep) of the objects' ``ray_bound()`` spheres;
    ``keep`` marks those with no bound (their own ``intersect`` decides), None when
    every object has one."""
    bounds = [o.ray_bound() for o in objs]
    if None in bounds:
        keep = np.array([b is None for b in bounds])
        bounds = [(o.position, 0.0) if b is None else b for o, b in zip(objs, bounds,
                                                                          strict=True)]
    else:
        keep = None
    n = len(objs)
    centres = np.fromiter(itertools.chain.from_iterable([b[0] for b in bounds]),
                          np.float64, 3 * n).reshape(n, 3)
    radius = np.fromiter([b[1] for b in bounds], np.float64, n)
    return centres, radius, keep


def _kept(objs, near: np.ndarray, keep: np.ndarray | None) -> list:
    if keep is not None:
        near |= keep
    return [objs[i] for i in np.flatnonzero(near).tolist()]


def ray_candidates(objs, origin, direction, max_t: float) -> list:
    """The objects a ray may hit, in order: those whose ``ray_bound()`` sphere comes
    within reach of the segment, and those with no bound (their own ``intersect``)."""
    centres, radius, keep = ray_bounds(objs)
    d = np.array((direction.x, direction.y, direction.z))
    oc = np.array((origin.x, origin.y, origin.z)) - centres
    a = float(d @ d)
    if a > 0.0:
        t = -(oc @ d) / a
        np.clip(t, 0.0, max_t if math.isfinite(max_t) else np.inf, out=t)
        oc += t[:, None] * d
    lim = radius * (1.0 + SLACK) + SLACK
    return _kept(objs, np.einsum("ij,ij->i", oc, oc) <= lim * lim, keep)


def box_candidates(objs, points) -> list:
    """The objects a polyline through ``points`` may hit, in order: those whose
    ``ray_bound()`` sphere reaches into the path's bounding box, and those with no
    bound (their own ``intersect`` decides)."""
    centres, radius, keep = ray_bounds(objs)
    path = np.array([(p.x, p.y, p.z) for p in points], np.float64)
    lim = (radius * (1.0 + SLACK) + SLACK)[:, None]
    near = np.all((centres >= path.min(axis=0) - lim) & (centres <= path.max(axis=0) + lim),
                  axis=1)
    return _kept(objs, near, keep)
