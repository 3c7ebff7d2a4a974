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
    """A numpy array left for :func:`_write` to round and write in chunks."""

    def __init__(self, array: np.ndarray):
        self.array = array


def canonical(value, lazy: bool = False):
    """Turn a state value into JSON-ready data with rounded floats.

    With ``lazy`` an array stays an :class:`_Array` (for the streaming hash).
    """
    if isinstance(value, bool) or value is None or isinstance(value, str | int):
        return value
    if isinstance(value, float):
        return _round(value)
    if isinstance(value, glm.vec2 | glm.vec3 | glm.vec4 | glm.quat):
        return [_round(float(c)) for c in value]
    if isinstance(value, np.ndarray):
        if lazy:
            return [repr(value.shape), _Array(value)]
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


def world_state(world, lazy: bool = False) -> dict:
    """The canonical data the hash covers (arrays as :class:`_Array` with ``lazy``)."""
    return {
        "tick": world.tick,
        "outcome": world.outcome,
        "events": dict(sorted(world.event_counts.items())),
        "objects": [[o.id, o.kind, canonical(o.state(), lazy)] for o in world.objects],
        # The generators are state too: the same seed and draws give the same streams.
        # Both also buffer: random.gauss keeps the second normal of a pair, and numpy keeps
        # the unused half of a 64-bit word after a 32-bit draw; those change the next draws.
        "rng": canonical([list(world.rng.getstate()[1]), world.rng.getstate()[2]]),
        "np_rng": canonical(_np_state(world.np_rng.bit_generator.state)),
    }


def _np_state(state: dict) -> dict:
    """A bit generator's state without its name; PCG64's buffered word included."""
    return {k: v for k, v in state.items() if k != "bit_generator"}


def state_hash(world) -> str:
    """SHA-256 hex digest of :func:`world_state` as compact JSON with sorted keys."""
    h = hashlib.sha256()
    out: list[str] = []
    _write(world_state(world, lazy=True), out, h)
    h.update("".join(out).encode("utf-8"))
    return h.hexdigest()


_dumps = json.JSONEncoder(sort_keys=True, separators=(",", ":")).encode


def _write(value, out: list[str], h) -> None:
    """Append ``value`` as ``json.dumps(value, sort_keys=True, separators=(",", ":"))``
    writes it, flushing ``out`` into the hash ``h`` whenever an array is written."""
    if isinstance(value, dict):
        out.append("{")
        for i, key in enumerate(sorted(value)):
            out.append(("," if i else "") + _dumps(key) + ":")
            _write(value[key], out, h)
        out.append("}")
    elif isinstance(value, list):
        out.append("[")
        for i, item in enumerate(value):
            if i:
                out.append(",")
            _write(item, out, h)
        out.append("]")
    elif isinstance(value, _Array):
        flat = value.array.ravel()
        out.append("[")
        for start in range(0, len(flat), CHUNK):
            part = flat[start:start + CHUNK]
            if part.dtype.kind in "fc":
                part = np.round(part.astype(np.float64), DECIMALS) + 0.0
            out.append(("," if start else "") + _dumps(part.tolist())[1:-1])
            h.update("".join(out).encode("utf-8"))
            out.clear()
        out.append("]")
    else:
        out.append(_dumps(value))
