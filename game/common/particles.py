"""An emitter's particles in numpy: a buffer of columns, stepped in a few calls.

:class:`Particles` holds what :class:`game.common.emitter.Emitter` emits, one column
per particle (the quantities in :data:`FIELDS`), and steps them all at once;
``Emitter.rows`` is the (n, 20) table of :data:`COLUMNS` the state hash covers.
"""

from __future__ import annotations

import bisect
import heapq

import numpy as np

# one particle is one row of Emitter.rows (what the state hash covers): these columns
COLUMNS = {"pos": slice(0, 3), "vel": slice(3, 6), "age": 6, "life": 7, "size0": 8,
           "size1": 9, "col0": slice(10, 14), "col1": slice(14, 18), "drag": 18, "grav": 19}
WIDTH = 20
# Inside, a particle is one column of Emitter.fields: one row per quantity, so a step is
# a few numpy calls on whole rows (a numpy call costs about as much as a dozen Python
# lines whatever its size; a small emitter's step was a third of a space step). The
# order lets one call do two things: [pos, age] += [vel, 1] * dt, [vel, 1] *= [keep, 1].
FIELDS = {"pos": slice(0, 3), "age": 3, "vel": slice(4, 7), "one": 7, "keep": slice(8, 11),
          "keep_one": 11, "life": 12, "size0": 13, "col0": slice(14, 18), "size1": 18,
          "col1": slice(19, 23), "drag": 23, "grav": 24, "fall": 25}
N_FIELDS = 26
# keep = 1 - drag * dt and fall = gravity * dt (per particle, made once at birth: the
# numbers the step multiplies and subtracts); "one" and "keep_one" are 1.0.
LOOK_START, LOOK_END = slice(13, 18), slice(18, 23)  # size0, col0 -> size1, col1
# the field rows of COLUMNS' columns, in order: Emitter.rows is fields[ROWS_OF].T
ROWS_OF = [0, 1, 2, 4, 5, 6, 3, 12, 13, 18, 14, 15, 16, 17, 19, 20, 21, 22, 23, 24]


KEPT_SCRATCH = 256  # columns: buffers up to this size keep their step's scratch
_AGES: dict[float, list[float]] = {}  # dt -> ages after 0, 1, 2, ... steps of it
MAX_LIFE = 3600.0  # s; a lifetime longer than this is refused (RANGES allow 600)


def steps_lived(life: float, dt: float) -> int:
    """The steps after which a particle of lifetime ``life`` is dead: the first k whose
    age, 0.0 plus dt k times in floating point (as the step adds it), is above life."""
    if life > MAX_LIFE:  # the spec keeps lifetimes within 600 s; the table stays small
        raise ValueError(f"particle lifetime {life} s: above {MAX_LIFE} s")
    ages = _AGES.setdefault(dt, [0.0])
    while ages[-1] <= life:
        ages.append(ages[-1] + dt)
    return bisect.bisect_right(ages, life)


class Particles:
    """An emitter's particles: columns of a buffer (FIELDS), in the order they were born.

    A numpy call costs about as much as a dozen lines of Python whatever its size, so
    a step is a fixed few calls on whole rows, through views made once: the dead stay
    in their columns (they keep moving, unseen) until the buffer is full, and then the
    live ones move to the front, in order. Unused columns have a lifetime of -1, so
    they count as dead.

    Every particle's age is the same sum of steps, so the step it dies at is known at
    its birth (:func:`steps_lived`): ``live`` is counted off a heap of those steps, and
    the mask of the live ones is made only when someone looks. Stepped with another
    ``dt`` than it was made for, it counts by the mask every step instead.

    Nothing in the simulation reads a particle, only the count: so the steps and the
    births wait (a birth as the function that makes its columns) until someone looks
    (:meth:`columns`, :meth:`mask`), and are then run in their order. Each particle
    takes its own steps (the sums are per element), so those that died before anyone
    looked are never made, and the live ones come out bit for bit as if stepped at
    once. A drawn frame looks every step; the ``state`` observations of a gym step
    never do.
    """

    def __init__(self, limit: int, dt: float, capacity: int = 16):
        self.limit = limit  # the emitter's max_particles: the buffer grows to 1.25x it at most
        self.dt: float | None = dt  # s; the step the deaths are counted in (None: by mask)
        self.live = 0  # particles alive
        self.used = 0  # columns in use, live or dead
        self.steps = 0  # steps taken
        self._deaths: list[int] = []  # heap: the step each live particle dies at
        self._applied = 0  # steps the buffer's columns have taken (the rest wait)
        # births not in the buffer yet, oldest first: [born after step, last death step,
        # deaths, columns or the function that makes them]
        self._later: list[list] = []
        self._moves = (False, False)  # dragged, falls of the steps that wait
        self._make(capacity)

    def _make(self, capacity: int, keep: np.ndarray | None = None) -> None:
        self.buf = b = np.zeros((N_FIELDS, capacity))
        b[12] = -1.0  # life: an unused column is dead
        if keep is not None:
            b[:, :keep.shape[1]] = keep
        self._pos_age, self._move, self._keep = b[0:4], b[4:8], b[8:12]
        self._vz, self._fall, self._age, self._life = b[6], b[25], b[3], b[12]
        # a small buffer keeps its step's scratch (numpy's allocation would cost more
        # than the arithmetic); a big one makes it per step, so a level of full
        # emitters does not hold a second copy of their positions
        self._tmp = np.empty((4, capacity)) if capacity <= KEPT_SCRATCH else None
        self._mask = np.empty(capacity, bool)

    def step(self, dt: float, dragged: bool, falls: bool) -> None:
        """Move every particle one step; count the live ones (age <= life)."""
        if dt == self.dt:
            if self._applied == self.steps and not self._later:
                self._moves = (dragged, falls)
            elif self._moves != (dragged, falls):
                self.flush()
                self._moves = (dragged, falls)
            self.steps += 1  # the arithmetic waits for someone to look
            deaths = self._deaths
            while deaths and deaths[0] <= self.steps:
                heapq.heappop(deaths)
                self.live -= 1
            later = self._later
            while later and later[0][1] <= self.steps:  # all dead: never to be made
                del later[0]
            return
        self.flush()
        self._advance(dt, dragged, falls)
        self.steps += 1
        self._applied = self.steps
        # count_nonzero is C at once; ndarray.sum() goes through a Python wrapper
        self.dt = None
        self.live = int(np.count_nonzero(self._mask_now()))

    def _advance(self, dt: float, dragged: bool, falls: bool) -> None:
        """The arithmetic of one step on every column of the buffer."""
        if dragged:  # vel *= 1 - drag * dt (and the 1 beside it stays 1)
            np.multiply(self._move, self._keep, out=self._move)
        if falls:  # vel.z -= gravity * dt
            np.subtract(self._vz, self._fall, out=self._vz)
        moved = np.multiply(self._move, dt, out=self._tmp)  # pos += vel * dt, age += dt
        np.add(self._pos_age, moved, out=self._pos_age)

    def add(self, new) -> None:
        """Append k particles: ``new`` is (N_FIELDS, k), or k lists of N_FIELDS values."""
        if isinstance(new, np.ndarray):
            self.add_later(new[12].tolist(), new)
        else:
            self.add_later([row[12] for row in new], new)

    def add_later(self, lives: list[float], make) -> None:
        """Append len(lives) particles of these lifetimes (s): ``make`` is what
        :meth:`add` takes, or a function returning it, called when someone looks."""
        if self.dt is None:  # counted by the mask: in the buffer at once
            self.flush()
            self._write(make() if callable(make) else make)
            self.live += len(lives)
            return
        dt, now = self.dt, self.steps
        deaths = [now + steps_lived(life, dt) for life in lives]
        for death in deaths:
            heapq.heappush(self._deaths, death)
        self._later.append([now, max(deaths, default=now), deaths, make])
        self.live += len(lives)

    def flush(self) -> None:
        """Run the steps and births that wait, in their order: the buffer as of now."""
        later, now = self._later, self.steps
        if self._applied == now and not later:
            return
        dead_soon = sum(1 for entry in later for d in entry[2] if d <= now)
        if self.live == sum(len(entry[2]) for entry in later) - dead_soon:
            # none of the buffer's particles lives: its columns need no more steps
            self._life[:self.used] = -1.0
            self.used = 0
            self._applied = later[0][0] if later else now
        dragged, falls = self._moves
        i = 0
        for s in range(self._applied, now):
            while i < len(later) and later[i][0] <= s:  # born after step s
                self._write_entry(later[i])
                i += 1
            self._advance(self.dt, dragged, falls)
        for entry in later[i:]:
            self._write_entry(entry)
        self._applied, self._later = now, []

    def _write_entry(self, entry: list) -> None:
        make = entry[3]
        self._write(make() if callable(make) else make)

    def _write(self, new) -> None:
        """Put k particles' columns after the used ones (compacting when full)."""
        k = new.shape[1] if isinstance(new, np.ndarray) else len(new)
        if self.used + k > self.buf.shape[1]:
            live = self.buf[:, self._mask_now()]
            # half full at most, up to 1.25 times the limit: an emitter that keeps its
            # max_particles alive compacts every limit / 4 particles, not every step
            # (more slack costs memory a level's particle budget has to hold: 26
            # float64 rows a column)
            wanted = min(2 * (live.shape[1] + k), self.limit + self.limit // 4)
            capacity = max(self.buf.shape[1], wanted, live.shape[1] + k)
            self._make(capacity, live)
            self.used = live.shape[1]
        at = self.used
        if isinstance(new, np.ndarray):
            self.buf[:, at:at + k] = new
        else:
            self.buf.T[at:at + k] = new
        self.used += k

    def _mask_now(self) -> np.ndarray:
        return np.less_equal(self._age, self._life, out=self._mask)

    def mask(self) -> np.ndarray:
        """Which columns hold live particles (age <= life; unused ones are dead)."""
        self.flush()
        return self._mask_now()

    def columns(self) -> np.ndarray:
        """(N_FIELDS, live) copy of the live particles, in the order they were born."""
        live = self.mask()  # first: the waiting births may make a new buffer
        return self.buf[:, live]

    def remake_steps(self, dt: float) -> None:
        """keep and fall for steps of ``dt`` (and deaths counted in them, while none lives)."""
        self.flush()
        b = self.buf
        b[8:11] = 1.0 - b[23] * dt
        b[25] = b[24] * dt
        if self.live == 0:
            self.dt, self._deaths = dt, []


class LiveColumn:
    """An emitter's ``pos``, ``vel``, ``age``, ... (COLUMNS): those values of its live
    particles, one row each, a copy.

    A descriptor on the class, not a ``__getattr__``: with one, every attribute read
    of an emitter goes through it and the interpreter does not specialise them (3% of a
    space step). Not a data descriptor, so an instance attribute of the name still wins
    over it, as it did over ``__getattr__``.
    """

    def __init__(self, at):
        self.at = at  # the FIELDS rows

    def __get__(self, emitter, owner=None):
        return self if emitter is None else emitter.particles.columns()[self.at].T
