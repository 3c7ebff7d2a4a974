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
    """

    def __init__(self, limit: int, dt: float, capacity: int = 16):
        self.limit = limit  # the emitter's max_particles: the buffer grows to 1.5x it at most
        self.dt: float | None = dt  # s; the step the deaths are counted in (None: by mask)
        self.live = 0  # particles alive
        self.used = 0  # columns in use, live or dead
        self.steps = 0  # steps taken
        self._deaths: list[int] = []  # heap: the step each live particle dies at
        self._make(capacity)

    def _make(self, capacity: int, keep: np.ndarray | None = None) -> None:
        self.buf = b = np.zeros((N_FIELDS, capacity))
        b[12] = -1.0  # life: an unused column is dead
        if keep is not None:
            b[:, :keep.shape[1]] = keep
        self._pos_age, self._move, self._keep = b[0:4], b[4:8], b[8:12]
        self._vz, self._fall, self._age, self._life = b[6], b[25], b[3], b[12]
        self._tmp = np.empty((4, capacity))
        self._mask = np.empty(capacity, bool)

    def step(self, dt: float, dragged: bool, falls: bool) -> None:
        """Move every particle one step; count the live ones (age <= life)."""
        if dragged:  # vel *= 1 - drag * dt (and the 1 beside it stays 1)
            np.multiply(self._move, self._keep, out=self._move)
        if falls:  # vel.z -= gravity * dt
            np.subtract(self._vz, self._fall, out=self._vz)
        np.multiply(self._move, dt, out=self._tmp)  # pos += vel * dt, age += 1 * dt
        np.add(self._pos_age, self._tmp, out=self._pos_age)
        self.steps += 1
        if dt == self.dt:
            deaths = self._deaths
            while deaths and deaths[0] <= self.steps:
                heapq.heappop(deaths)
                self.live -= 1
        else:  # count_nonzero is C at once; ndarray.sum() goes through a Python wrapper
            self.dt = None
            self.live = int(np.count_nonzero(self.mask()))

    def add(self, new) -> None:
        """Append k particles: ``new`` is (N_FIELDS, k), or k lists of N_FIELDS values."""
        k = new.shape[1] if isinstance(new, np.ndarray) else len(new)
        if self.used + k > self.buf.shape[1]:
            live = self.columns()
            # half full at most, up to 1.5 times the limit: an emitter that keeps its
            # max_particles alive compacts every limit / 2 particles, not every step
            wanted = min(2 * (live.shape[1] + k), self.limit + self.limit // 2)
            capacity = max(self.buf.shape[1], wanted, live.shape[1] + k)
            self._make(capacity, live)
            self.used = live.shape[1]
        at = self.used
        if isinstance(new, np.ndarray):
            self.buf[:, at:at + k] = new
            lives = new[12].tolist()
        else:
            self.buf.T[at:at + k] = new
            lives = [row[12] for row in new]
        if self.dt is not None:
            for life in lives:
                heapq.heappush(self._deaths, self.steps + steps_lived(life, self.dt))
        self.used += k
        self.live += k

    def mask(self) -> np.ndarray:
        """Which columns hold live particles (age <= life; unused ones are dead)."""
        return np.less_equal(self._age, self._life, out=self._mask)

    def columns(self) -> np.ndarray:
        """(N_FIELDS, live) copy of the live particles, in the order they were born."""
        return self.buf[:, self.mask()]

    def remake_steps(self, dt: float) -> None:
        """keep and fall for steps of ``dt`` (and deaths counted in them, while none lives)."""
        b = self.buf
        b[8:11] = 1.0 - b[23] * dt
        b[25] = b[24] * dt
        if self.live == 0:
            self.dt, self._deaths = dt, []
