"""``bench gym``: steps per second of the Gymnasium environments, beside MiniWorld's.

For space/level1 and troll/level1 (or the levels given with ``--level``), random
actions (seeded) through :class:`game.gym.RetroEnv`: ``obs="rgb"`` at 80x60 and
``obs="state"``, each with frame_skip 1 and 4, one environment in this process and
a ``gymnasium.vector.AsyncVectorEnv`` of two (forkserver processes, one GL context
each). The figure is environment steps per second (both environments' steps for the
vector), the best of ROUNDS timed rounds, with the median round's beside it. When
miniworld is installed, ``MiniWorld-Hallway-v0`` with 80x60 RGB observations runs in
the same invocation, in a process of its own (pyglet makes its own GL context), single
and as a vector of two, as it comes and again with its rasteriser in the calling
thread (as retro3d's small frames are drawn, see :mod:`game.gym.frames`); when it is
not installed, the bench says so.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time

WARMUP = 20  # steps before timing
SIZE = (80, 60)  # pixels
LEVELS = ("space/level1", "troll/level1")
STEPS = {"rgb": 300, "state": 2000}  # timed steps per round by default
ROUNDS = 3  # timed rounds per case: the best is the figure, the median beside it
MINIWORLD_ENV = "MiniWorld-Hallway-v0"


def _time_steps(env, steps: int, vector: bool) -> list[float]:
    """Steps per second of random (seeded) actions in each of ROUNDS rounds of
    ``steps``, after a warm-up.

    The actions are drawn before the clock starts (the same seeded sequence): the
    figure is the environment's, not Gymnasium's sampler's, which costs a MultiBinary
    space several microseconds a draw (3% of a ``state`` step) and a Discrete one less.
    Rounds, because a shared machine's other work slows one round by a third now and
    then: the best round is what the code costs (as timeit takes its best).
    """
    env.action_space.seed(0)
    env.reset(seed=0)
    for _ in range(WARMUP):
        _step(env, env.action_space.sample(), vector)
    rates = []
    for _ in range(ROUNDS):
        actions = [env.action_space.sample() for _ in range(steps)]
        start = time.perf_counter()
        for action in actions:
            _step(env, action, vector)
        elapsed = time.perf_counter() - start
        rates.append(steps * (env.num_envs if vector else 1) / elapsed)
    return rates


def _figures(rates: list[float]) -> dict:
    """The best round's steps per second and ms a step, and the median round's rate."""
    best = max(rates)
    return {"steps_per_s": round(best, 1), "ms_per_step": round(1000.0 / best, 3),
            "median_steps_per_s": round(sorted(rates)[len(rates) // 2], 1)}


def _step(env, action, vector: bool) -> None:
    _, _, terminated, truncated, _ = env.step(action)
    if not vector and (terminated or truncated):
        env.reset()


def run_case(level: str, obs: str, frame_skip: int, envs: int, steps: int) -> dict:
    """One figure: ``level`` with ``obs`` and ``frame_skip``, 1 env or a vector of ``envs``."""
    from functools import partial

    from game.gym import RetroEnv

    make = partial(RetroEnv, level, obs=obs, size=SIZE, frame_skip=frame_skip)
    if envs == 1:
        env = make()
        rates = _time_steps(env, steps, vector=False)
    else:
        from gymnasium.vector import AsyncVectorEnv

        env = AsyncVectorEnv([make] * envs, context="forkserver")
        rates = _time_steps(env, max(1, steps // envs), vector=True)
    env.close()
    return {"case": "gym", "env": level, "obs": obs, "size": f"{SIZE[0]}x{SIZE[1]}",
            "frame_skip": frame_skip, "envs": envs, **_figures(rates)}


def miniworld_cases(steps: int) -> list[dict]:
    """MiniWorld-Hallway-v0's figures from a process of its own, or one saying why none:
    as it comes (llvmpipe's worker threads) and, unless ``LP_NUM_THREADS`` is set for
    both, rasterising in the calling thread as retro3d's small frames do."""
    out = []
    modes = [None] if "LP_NUM_THREADS" in os.environ else [None, "0"]
    for threads in modes:
        env = dict(os.environ)
        if threads is not None:
            env["LP_NUM_THREADS"] = threads
        proc = subprocess.run([sys.executable, "-m", "game.commands.bench.gym", str(steps)],
                              capture_output=True, text=True, timeout=600, env=env)
        lines = [ln for ln in proc.stdout.splitlines() if ln.startswith("{")]
        if proc.returncode != 0 or not lines:
            tail = (proc.stderr.strip().splitlines() or ["no output"])[-1]
            return out + [{"case": "gym", "env": MINIWORLD_ENV, "missing": f"failed: {tail}"}]
        for r in map(json.loads, lines):
            if threads is not None and "steps_per_s" in r:
                r["raster"] = "calling thread"
            out.append(r)
        if any("missing" in r for r in out):
            break
    return out


def make_miniworld():
    """MiniWorld-Hallway-v0 at 80x60, headless (pyglet on EGL); in any process."""
    import pyglet

    pyglet.options["headless"] = True  # EGL, no display: before pyglet.gl loads
    import gymnasium as gym
    import gymnasium.logger
    import miniworld  # noqa: F401  (registers the MiniWorld environments)

    gymnasium.logger.min_level = gymnasium.logger.ERROR
    return gym.make(MINIWORLD_ENV, obs_width=SIZE[0], obs_height=SIZE[1])


def _miniworld_main(steps: int) -> int:
    """In its own process: MiniWorld-Hallway-v0 at 80x60, single and a vector of two."""
    import importlib.util

    from gymnasium.vector import AsyncVectorEnv

    if importlib.util.find_spec("miniworld") is None:  # not imported: pyglet would start
        print(json.dumps({"case": "gym", "env": MINIWORLD_ENV,
                          "missing": "miniworld is not installed (pip install miniworld)"}))
        return 0
    make = make_miniworld
    for envs in (1, 2):
        env = make() if envs == 1 else AsyncVectorEnv([make] * envs, context="forkserver")
        rates = _time_steps(env, steps if envs == 1 else steps // envs, vector=envs > 1)
        env.close()
        print(json.dumps({"case": "gym", "env": MINIWORLD_ENV, "obs": "rgb",
                          "size": f"{SIZE[0]}x{SIZE[1]}", "frame_skip": 1, "envs": envs,
                          **_figures(rates)}), flush=True)
    return 0


def run_gym(levels=None, steps: int | None = None):
    """Every case's figures (a dict each) as they are measured, MiniWorld's first."""
    try:
        import gymnasium  # noqa: F401
    except ImportError:
        from game.core.errors import UserError

        raise UserError("bench gym: needs gymnasium (python -m pip install "
                        "'retro3d[gym]')") from None
    results = []
    for r in miniworld_cases(steps or STEPS["rgb"]):
        results.append(r)
        yield r
    for level in levels or LEVELS:
        for obs in ("rgb", "state"):
            for frame_skip in (1, 4):
                for envs in (1, 2):
                    results.append(run_case(level, obs, frame_skip, envs, steps or STEPS[obs]))
                    compare(results)
                    yield results[-1]


def describe(r: dict) -> str:
    """One line of a gym figure, with the ratio to MiniWorld's when it ran."""
    if "missing" in r:
        return f"gym        {r['env']}: not measured, {r['missing']}"
    env = f"{r['env']} {r['obs']}" + (f" {r['size']}" if r["obs"] == "rgb" else "")
    if r.get("raster"):
        env += " (in-thread)"  # rasterised in the calling thread
    return (f"gym        {env:44s} frame_skip {r['frame_skip']}  {r['envs']} env"
            f"{'s' if r['envs'] > 1 else ' '}: {r['steps_per_s']:8.1f} steps/s "
            f"({r['ms_per_step']:.3f} ms a step, median {r['median_steps_per_s']:.0f})"
            + (f"  {r['vs']}" if "vs" in r else ""))


def compare(results: list[dict]) -> None:
    """Add ``vs``: each rgb frame_skip 1 figure against MiniWorld's with as many envs (and
    against MiniWorld rasterising in the calling thread, when that ran too)."""
    mini = {(r["envs"], r.get("raster")): r["steps_per_s"] for r in results
            if r["env"] == MINIWORLD_ENV and "steps_per_s" in r}
    for r in results:
        if r["env"] != MINIWORLD_ENV and r.get("obs") == "rgb" and r["frame_skip"] == 1 \
                and (r["envs"], None) in mini:
            r["vs"] = f"{r['steps_per_s'] / mini[(r['envs'], None)]:.2f}x MiniWorld"
            own = mini.get((r["envs"], "calling thread"))
            if own:
                r["vs"] += f", {r['steps_per_s'] / own:.2f}x its calling-thread figure"


if __name__ == "__main__":
    sys.exit(_miniworld_main(int(sys.argv[1]) if len(sys.argv) > 1 else STEPS["rgb"]))
