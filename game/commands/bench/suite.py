"""``bench`` with no case: every case at the sizes of issue 13's targets, as a table.

The sizes are chosen to finish in about a minute on a 2-core machine; each row says
its target and whether this run met it (a benchmark's verdict, never a test's).
"""

from __future__ import annotations

import argparse

FRAME_BUDGET = 1000.0 / 60.0  # ms per frame at 60 fps


def run_suite(args, profile, printer=None) -> list[dict]:
    """Run the suite; ``printer(label, result, target, ok)`` gets each row when ready."""
    from game.commands.bench import run_one

    printer = printer or (lambda *a, **k: None)
    printer(None)
    results = []

    def case(label, target, ok, **opts):
        ns = argparse.Namespace(**{**vars(args), **opts})
        out = run_one(opts["case"], ns, profile)
        for r in out:
            r["label"] = label if len(out) == 1 else f"{label} {r['ships']}"
            results.append(r)
            printer(r["label"], r, target, ok(r) if ok else None)
        return out

    def within(limit):
        return lambda r: r["ratio"] <= limit

    for spheres, billboards, particles, frames in ((20, 200, False, 60), (100, 1000, False, 40),
                                                   (300, 10000, True, 20)):
        kind = "particles" if particles else "objects"
        case(f"scene {spheres}/{billboards} {kind} vs floor", "<= 1.25x floor", within(1.25),
             case="scene", spheres=spheres, billboards=billboards,
             particles=particles, floor=True, frames=frames, size=args.size)
    case("sim ships", "1000: < 16 ms/step and <= 12x 100",
         lambda r: r["ships"] < 1000 or (r["median_ms"] < 16.0 and r["ratio"] <= 12),
         case="sim", ships=[100, 1000], steps=60)
    case("trolls 50", "< 16.7 ms/frame", lambda r: r["median_ms"] < FRAME_BUDGET,
         case="trolls", count=50, frames=60, size=args.size)
    case("particles 100k vs numpy", "<= 1.5x kernel", within(1.5), case="particles",
         count=100_000, steps=100)
    case("startup (play, first frame)", "< 1.0 s", lambda r: r["median_s"] < 1.0,
         case="startup", runs=3, level=None)
    from game.core.paths import packaged_levels

    for name, path in packaged_levels():
        case(f"level {name}", ">= 60 fps", lambda r: r["median_ms"] < FRAME_BUDGET,
             case=str(path), frames=40, steps=60, size=args.size)
    return results
