"""A canonical SHA-256 over the world state, for determinism checks.

Canonical form: objects in world order, each as ``[id, kind, state]`` where state is
the object's ``state()`` dict with keys sorted. Floats (Python, numpy, PyGLM
components) are rounded to ``DECIMALS`` decimal places with Python's ``round``
(half to even), and -0.0 becomes 0.0, so that a last-bit difference in a maths
library cannot change the hash while any real difference (1e-6 units or more) does.
The world's tick, outcome, event counts and random generator states are hashed
too. The whole is serialised
as compact JSON and hashed as UTF-8.

:func:`state_hash` writes that JSON straight into the hash, arrays a chunk at a time,
so a million particles cost a few megabytes to hash rather than the gigabyte their
Python lists would; the digest is the one of ``json.dumps(world_state(world))``.
"""

from __future__ import annotations

import hashlib
import json
import math

import numpy as np
from pyglm import glm

DECIMALS = 6  # decimal places kept of every float
CHUNK = 16_384  # array elements rounded and written at a time while hashing


def _round(x: float):
    if not math.isfinite(x):
        return repr(x)
    r = round(x, DECIMALS)
    return 0.0 if r == 0 else r


class _Array:
    """A big numpy array left for :func:`_write` to round and write in chunks."""

    def __init__(self, array: np.ndarray):
        self.array = array


class _Plain:
    """JSON-ready data (no :class:`_Array` inside): :func:`_write` writes it with one
    call of the C encoder."""

    def __init__(self, data):
        self.data = data


_lazy_made = [0]  # arrays canonical() has left lazy or plain: does a value hold one?


def canonical(value, lazy: bool = False):
    """Turn a state value into JSON-ready data with rounded floats.

    With ``lazy`` (the streaming hash) an array of more than ``CHUNK`` elements stays
    an :class:`_Array` and a smaller one becomes a :class:`_Plain` list.
    """
    if isinstance(value, bool) or value is None or isinstance(value, str | int):
        return value
    if isinstance(value, float):
        return _round(value)
    if isinstance(value, glm.vec2 | glm.vec3 | glm.vec4 | glm.quat):
        return [_round(float(c)) for c in value]
    if isinstance(value, np.ndarray):
        if lazy:
            _lazy_made[0] += 1
            if value.size > CHUNK:
                return [repr(value.shape), _Array(value)]
            return _Plain(canonical(value))
        if value.dtype.kind in "fc":
            arr = np.round(value.astype(np.float64), DECIMALS) + 0.0
            return [repr(arr.shape), arr.ravel().tolist()]
        return [repr(value.shape), value.ravel().tolist()]
    if isinstance(value, np.generic):
        return canonical(value.item())
    if isinstance(value, dict):
        return {str(k): canonical(v, lazy) for k, v in sorted(value.items())}
    if isinstance(value, list | tuple):
        return [canonical(v, lazy) for v in value]
    if hasattr(value, "id") and hasattr(value, "kind"):  # a reference to another object
        return ["ref", value.id]
    raise TypeError(f"state value of type {type(value).__name__} cannot be hashed")


def world_state(world, lazy: bool = False, objects: bool = True) -> dict:
    """The canonical data the hash covers.

    With ``lazy`` (the streaming hash) big arrays are :class:`_Array` and each object
    without one is :class:`_Plain`, to be written whole; ``objects=False`` leaves the
    objects out (the streaming hash makes them one at a time).
    """
    state = {
        "tick": world.tick,
        "outcome": world.outcome,
        "events": dict(sorted(world.event_counts.items())),
        # The generators are state too: the same seed and draws give the same streams.
        # Both also buffer: random.gauss keeps the second normal of a pair, and numpy keeps
        # the unused half of a 64-bit word after a 32-bit draw; those change the next draws.
        "rng": canonical([list(world.rng.getstate()[1]), world.rng.getstate()[2]]),
        "np_rng": canonical(_np_state(world.np_rng.bit_generator.state)),
    }
    if objects:
        state["objects"] = [_entry(o, lazy) for o in world.objects]
    return state


def _entry(obj, lazy: bool):
    before = _lazy_made[0]
    entry = [obj.id, obj.kind, canonical(obj.state(), lazy)]
    return _Plain(entry) if lazy and _lazy_made[0] == before else entry


def _np_state(state: dict) -> dict:
    """A bit generator's state without its name; PCG64's buffered word included."""
    return {k: v for k, v in state.items() if k != "bit_generator"}


def state_hash(world) -> str:
    """SHA-256 hex digest of :func:`world_state` as compact JSON with sorted keys.

    Written into the hash as it is made, one object at a time, so the canonical form
    of the whole world is never held at once.
    """
    out = _Out()
    rest = world_state(world, lazy=True, objects=False)
    out.write("{")
    for i, key in enumerate(sorted([*rest, "objects"])):
        out.write(("," if i else "") + _dumps(key) + ":")
        if key != "objects":
            out.write(_dumps(rest[key]))
            continue
        out.write("[")
        for j, obj in enumerate(world.objects):
            if j:
                out.write(",")
            entry = _entry(obj, lazy=True)
            _write(entry, out)
        out.write("]")
    out.write("}")
    return out.hexdigest()


_dumps = json.JSONEncoder(sort_keys=True, separators=(",", ":")).encode
FLUSH = 1 << 20  # characters gathered before they go into the hash


class _Out:
    """Text fed into SHA-256 in pieces of about ``FLUSH`` characters."""

    def __init__(self):
        self.hash = hashlib.sha256()
        self.parts: list[str] = []
        self.size = 0

    def write(self, text: str) -> None:
        self.parts.append(text)
        self.size += len(text)
        if self.size >= FLUSH:
            self.flush()

    def flush(self) -> None:
        self.hash.update("".join(self.parts).encode("utf-8"))
        self.parts, self.size = [], 0

    def hexdigest(self) -> str:
        self.flush()
        return self.hash.hexdigest()


def _write(value, out: _Out) -> None:
    """Write ``value`` as ``json.dumps(value, sort_keys=True, separators=(",", ":"))``
    would, big arrays a chunk at a time."""
    if isinstance(value, _Plain):
        out.write(_dumps(value.data))
    elif isinstance(value, dict):
        out.write("{")
        for i, key in enumerate(sorted(value)):
            out.write(("," if i else "") + _dumps(key) + ":")
            _write(value[key], out)
        out.write("}")
    elif isinstance(value, list):
        out.write("[")
        for i, item in enumerate(value):
            if i:
                out.write(",")
            _write(item, out)
        out.write("]")
    elif isinstance(value, _Array):
        flat = value.array.ravel()
        out.write("[")
        for start in range(0, len(flat), CHUNK):
            part = flat[start:start + CHUNK]
            if part.dtype.kind in "fc":
                part = np.round(part.astype(np.float64), DECIMALS) + 0.0
            out.write(("," if start else "") + _dumps(part.tolist())[1:-1])
        out.write("]")
    else:
        out.write(_dumps(value))
