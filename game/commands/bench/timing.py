"""Timing helpers of the bench cases: samples, medians and spread, an optional profile.

Figures are medians over many timed calls after a warm-up, because the machines this
runs on are shared: a mean is pulled up by every pause another process causes, a
median is not. The spread is given as the 10th and 90th percentiles.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable


class Profile:
    """A cProfile of the timed parts only (``--profile FILE``); inert without a file."""

    def __init__(self, path: str | None):
        self.path = path
        self.profiler = None
        if path:
            import cProfile

            self.profiler = cProfile.Profile()

    def __enter__(self):
        if self.profiler is not None:
            self.profiler.enable()
        return self

    def __exit__(self, *exc):
        if self.profiler is not None:
            self.profiler.disable()

    def save(self) -> None:
        """Write the dump (``python -m pstats FILE`` or snakeviz reads it)."""
        if self.profiler is not None:
            import marshal

            from game.core.errors import UserError
            from game.core.files import atomic_write_bytes

            self.profiler.create_stats()
            try:  # pstats' own format: the marshalled stats dict
                atomic_write_bytes(self.path, marshal.dumps(self.profiler.stats))
            except OSError as exc:
                raise UserError(f"--profile: cannot write {self.path} ({exc.strerror})") from None


class Times(list):
    """Wall-clock milliseconds per call, with ``cpu``: the process's CPU milliseconds
    per call over all its threads (the rasteriser's too).

    On a shared machine the two tell load from cost: with two rasteriser threads a
    frame that has the cores to itself takes less wall time than CPU time; when the
    wall time is as large as the CPU time, other processes had the second core.
    """

    def __init__(self, *args):
        super().__init__(*args)
        self.cpu: list[float] = []

    def extend(self, other) -> None:
        super().extend(other)
        self.cpu.extend(getattr(other, "cpu", []))


def sample(fn: Callable[[], object], count: int, warmup: int = 3,
           profile: Profile | None = None, before: Callable[[], object] | None = None
           ) -> Times:
    """Milliseconds of each of ``count`` calls of ``fn``, after ``warmup`` untimed calls.

    ``before()``, when given, runs untimed before every call (and is not profiled).
    """
    for _ in range(warmup):
        if before is not None:
            before()
        fn()
    times = Times()
    clock, cpu = time.perf_counter, time.process_time
    prof = profile or Profile(None)
    for _ in range(count):
        if before is not None:
            before()
        with prof:
            start, start_cpu = clock(), cpu()
            fn()
            times.append((clock() - start) * 1000.0)
            times.cpu.append((cpu() - start_cpu) * 1000.0)
    return times


def interleaved(fns: list[Callable[[], object]], count: int, block: int = 5, warmup: int = 3,
                profiles: list[Profile | None] | None = None,
                before: list[Callable[[], object] | None] | None = None) -> list[Times]:
    """Time several functions in alternating blocks of ``block`` calls.

    Comparing two ways of doing one thing (the project and its raw-GL floor) on a
    shared machine: a burst of load elsewhere then slows both alike, so their ratio
    stays meaningful even when the absolute figures move.
    """
    profiles = profiles or [None] * len(fns)
    before = before or [None] * len(fns)
    for fn, pre in zip(fns, before, strict=True):
        sample(fn, 0, warmup, None, pre)
    out: list[Times] = [Times() for _ in fns]
    done = 0
    while done < count:
        n = min(block, count - done)
        for fn, times, prof, pre in zip(fns, out, profiles, before, strict=True):
            times.extend(sample(fn, n, 0, prof, pre))
        done += n
    return out


def percentile(sorted_values: list[float], q: float) -> float:
    """The q-quantile (0..1) of sorted values, by linear interpolation."""
    if not sorted_values:
        return float("nan")
    k = (len(sorted_values) - 1) * q
    lo = int(k)
    hi = min(lo + 1, len(sorted_values) - 1)
    return sorted_values[lo] + (sorted_values[hi] - sorted_values[lo]) * (k - lo)


def summary(times: list[float], unit: str = "ms") -> dict:
    """``median_<unit>``, ``p10_<unit>``, ``p90_<unit>``, the sample count, and for
    :class:`Times` ``cpu_ms``: the median CPU time per call over all threads."""
    s = sorted(times)
    out = {
        f"median_{unit}": round(statistics.median(s), 4) if s else float("nan"),
        f"p10_{unit}": round(percentile(s, 0.1), 4),
        f"p90_{unit}": round(percentile(s, 0.9), 4),
        "samples": len(s),
    }
    cpu = getattr(times, "cpu", None)
    if cpu:
        out["cpu_ms"] = round(statistics.median(cpu), 4)
    return out
