"""``bench small`` and ``bench step``: the frame and the step that headless work stands on.

* ``small``: frames per second of every shipped level at 80x60 made the way a
  Gymnasium ``rgb`` observation is made: one simulation step, ``draw_frame`` without
  the HUD, then ``read_pixels`` (glReadPixels of RGB uint8 into numpy). Beside them,
  MiniWorld-Hallway-v0's steps per second with 80x60 observations and random actions,
  timed in a child process (it brings its own GL context, pyglet's) before and after
  ours, for as many steps as all our frames, so a burst of load elsewhere shows as a
  gap between the two; the target is MiniWorld's rate, the aim twice that (issue 21).
* ``step``: steps per second of every shipped level with nothing drawn (no GL
  context), idle input; the target is 4,000 a second on space/level1, and from its
  step time the minutes that a sweep of 1,000 runs of 3,600 ticks takes on 2 workers
  (the bot's own thinking comes on top).

Each figure is the median over single timed frames or steps after a warm-up, with
the 10th-90th percentile spread, as every bench case gives them.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time

SMALL_SIZE = (80, 60)  # pixels: the observation size MiniWorld's figures are quoted at
SMALL_FRAMES = 300  # timed frames per level
STEPS = 3000  # timed steps per level
WARMUP = 20  # frames or steps before timing
STEP_TARGET = 4000.0  # steps per second, space/level1 (issue 21)
SWEEP_RUNS, SWEEP_TICKS, SWEEP_WORKERS = 1000, 3600, 2  # issue 21's sweep
SWEEP_BUDGET = 600.0  # seconds
MINIWORLD_MIN_STEPS = 50  # timed MiniWorld steps per measurement at least
MINIWORLD_TIMEOUT = 300  # seconds for the child process

MINIWORLD_SCRIPT = """
import json, random, statistics, sys, time
import pyglet
pyglet.options["headless"] = True  # an EGL context, no display
try:
    import gymnasium as gym
    import miniworld  # noqa: F401  (registers the environments)
except ImportError as exc:
    print(json.dumps({"missing": str(exc)}))
    sys.exit(0)
env = gym.make("MiniWorld-Hallway-v0", obs_width=80, obs_height=60)
env.reset(seed=0)
rng = random.Random(0)
n = env.action_space.n
times = []
for i in range(int(sys.argv[1]) + 50):
    t = time.perf_counter()
    _, _, terminated, truncated, _ = env.step(rng.randrange(n))
    if terminated or truncated:
        env.reset()
    if i >= 50:
        times.append((time.perf_counter() - t) * 1000.0)
print(json.dumps({"times_ms": times}))
"""


def miniworld(steps: int) -> dict | None:
    """MiniWorld-Hallway-v0's step times in a child process, or None if not installed."""
    from game.commands.bench.timing import summary

    env = {**os.environ, "PYOPENGL_PLATFORM": "egl"}
    env.pop("SDL_VIDEODRIVER", None)
    try:
        proc = subprocess.run([sys.executable, "-c", MINIWORLD_SCRIPT, str(steps)], env=env,
                              capture_output=True, text=True, timeout=MINIWORLD_TIMEOUT)
    except subprocess.TimeoutExpired:
        return {"error": f"timed out after {MINIWORLD_TIMEOUT} s"}
    lines = [ln for ln in proc.stdout.splitlines() if ln.startswith("{")]
    if proc.returncode != 0 or not lines:
        tail = (proc.stderr.strip().splitlines() or ["no output"])[-1]
        return {"error": tail[:200]}
    data = json.loads(lines[-1])
    if "missing" in data:
        return None
    out = summary(data["times_ms"])
    out["per_s"] = round(1000.0 / out["median_ms"], 1)
    return out


def small_frames(path, frames: int, context, sphere_error: float | None = None) -> dict:
    """Figures of one level's small frames: step + draw (no HUD) + read_pixels."""
    from game.commands.bench.timing import summary
    from game.core.level import load_level
    from game.render.renderer import GLRenderer

    world = load_level(path).build()
    r = GLRenderer(context.size)
    r.sphere_error_px = sphere_error
    clock = time.perf_counter
    total, step, draw = [], [], []
    try:
        for i in range(frames + WARMUP):
            t0 = clock()
            world.step()
            t1 = clock()
            r.draw_frame(world, 1.0, hud=False)
            r.read_pixels()
            t2 = clock()
            if i >= WARMUP:
                total.append((t2 - t0) * 1000.0)
                step.append((t1 - t0) * 1000.0)
                draw.append((t2 - t1) * 1000.0)
    finally:
        r.close()
    out = summary(total)
    out["per_s"] = round(1000.0 / out["median_ms"], 1)
    out["step"] = summary(step)
    out["draw"] = summary(draw)
    return out


def run_small(frames: int | None = None, profile=None,
              sphere_error: float | None = None) -> dict:
    """``bench small``: every shipped level's small frames between two MiniWorld runs."""
    from game.core.paths import packaged_levels
    from game.render.context import Context

    frames = frames or SMALL_FRAMES
    # as many MiniWorld samples as ours, all levels together
    steps = max(MINIWORLD_MIN_STEPS, frames * len(packaged_levels()))
    before = miniworld(steps)
    levels = {}
    ctx = Context(SMALL_SIZE, resizable=False)
    try:
        with profile if profile is not None else _Null():
            for name, path in packaged_levels():
                levels[name] = small_frames(path, frames, ctx, sphere_error)
    finally:
        ctx.close()
    after = miniworld(steps) if before is not None else None
    result = {"case": "small", "size": f"{SMALL_SIZE[0]}x{SMALL_SIZE[1]}", "levels": levels,
              "miniworld": None if before is None else [before, after],
              "raster_threads": os.environ.get("LP_NUM_THREADS"),
              "sphere_error_px": sphere_error}
    first = levels[min(levels)]
    result.update({k: first[k] for k in ("median_ms", "p10_ms", "p90_ms", "samples")})
    return result


def run_steps(steps: int | None = None, profile=None) -> dict:
    """``bench step``: every shipped level's steps per second, nothing drawn."""
    from game.commands.bench.timing import sample, summary
    from game.core.level import load_level
    from game.core.paths import packaged_levels

    steps = steps or STEPS
    levels = {}
    for name, path in packaged_levels():
        world = load_level(path).build()
        s = summary(sample(world.step, steps, WARMUP, profile))
        s["per_s"] = round(1000.0 / s["median_ms"], 1)
        levels[name] = s
    result = {"case": "step", "levels": levels}
    ref = levels.get("space/level1") or levels[min(levels)]
    result.update({k: ref[k] for k in ("median_ms", "p10_ms", "p90_ms", "samples")})
    result["sweep_minutes"] = round(
        SWEEP_RUNS * SWEEP_TICKS * ref["median_ms"] / 1000.0 / SWEEP_WORKERS / 60.0, 2)
    return result


class _Null:
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False


def describe_small(r: dict) -> list[str]:
    """The lines ``bench small`` prints: MiniWorld, then each level against it."""
    mw = r["miniworld"]
    threads = r.get("raster_threads")
    lod = r.get("sphere_error_px")
    lines = [f"small      frames at {r['size']} without the HUD: step + draw + glReadPixels "
             f"(RGB uint8); rasteriser threads: {'the default' if threads is None else threads}"
             f"; spheres: {'as asked' if lod is None else f'coarser within {lod:g} px'}"]
    if mw is None:
        lines.append("           MiniWorld: not installed (pip install miniworld), no "
                     "reference")
        target = None
    else:
        for when, m in zip(("before", "after"), mw, strict=True):
            if m is None or "error" in m:
                lines.append(f"           MiniWorld-Hallway-v0 {when}: failed "
                             f"({(m or {}).get('error', 'no result')})")
            else:
                lines.append(f"           MiniWorld-Hallway-v0 {when}: {m['per_s']:.0f} steps/s "
                             f"({m['median_ms']:.3f} ms; p10 {m['p10_ms']:.3f}, "
                             f"p90 {m['p90_ms']:.3f})")
        rates = [m["per_s"] for m in mw if m and "per_s" in m]
        target = sum(rates) / len(rates) if rates else None
    for name, s in r["levels"].items():
        verdict = ""
        if target:
            ratio = s["per_s"] / target
            verdict = (f"; {ratio:.2f}x MiniWorld ({'ok' if ratio >= 1.0 else 'MISSED'}"
                       f"{', aim 2x met' if ratio >= 2.0 else ''})")
        lines.append(f"           {name:14s} {s['per_s']:6.0f} frames/s ({s['median_ms']:.3f} ms: "
                     f"step {s['step']['median_ms']:.3f} + draw and read "
                     f"{s['draw']['median_ms']:.3f}; p10 {s['p10_ms']:.3f}, "
                     f"p90 {s['p90_ms']:.3f}){verdict}")
    return lines


def describe_steps(r: dict) -> list[str]:
    """The lines ``bench step`` prints: each level, the target and the sweep estimate."""
    lines = ["step       simulation steps per second, nothing drawn, idle input"]
    for name, s in r["levels"].items():
        target = ""
        if name == "space/level1":
            target = (f"  target >= {STEP_TARGET:.0f}/s "
                      f"{'ok' if s['per_s'] >= STEP_TARGET else 'MISSED'}")
        lines.append(f"           {name:14s} {s['per_s']:7.0f} steps/s ({s['median_ms']:.4f} ms; "
                     f"p10 {s['p10_ms']:.4f}, p90 {s['p90_ms']:.4f}){target}")
    minutes = r["sweep_minutes"]
    lines.append(f"           a sweep of {SWEEP_RUNS} runs x {SWEEP_TICKS} ticks of space/level1 "
                 f"on {SWEEP_WORKERS} workers at this step: {minutes:.1f} min (target < "
                 f"{SWEEP_BUDGET / 60:.0f} min {'ok' if minutes * 60 < SWEEP_BUDGET else 'MISSED'};"
                 " the bot's thinking comes on top)")
    return lines
