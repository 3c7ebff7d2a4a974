"""``bench``: speed figures on the offscreen context (printed, never asserted in tests).

``python -m game bench CASE|LEVEL ... [options] [--json]`` runs each named case (or
level file) in turn and prints its figures: the median and the 10th-90th percentile
spread over the timed frames or steps, after a warm-up, with the GPU's work finished
(``glFinish``) inside every timed frame. ``--json`` prints one JSON object per case
instead, one per line, whose ``median_ms`` is the headline figure (``median_s`` for
``startup``). With no case, every case runs at the sizes of the targets (issue 13)
that finish in about a minute, as a table. The cases (one module each):

* ``scene`` (scene.py): spheres and billboards through the drawing interface;
  ``--floor`` adds the same scene in raw GL and the ratio of the two;
* ``sim`` (sim.py): N AI ships around an idle avatar, ms per step;
* ``trolls`` (trolls.py): N MD2 trolls on troll level 1, ms per step plus frame;
* ``particles`` (sim.py): the explosion update against a bare numpy kernel;
* ``startup`` (startup.py): seconds to the first presented frame of ``play``;
* ``hostile`` (hostile.py): the worst levels and files within the limits (the most
  objects of each kind, a Paeth height map, long recordings), each run in a process
  of its own: seconds and peak memory against the 10 s target;
* a level file or shipped level name (level.py): ms per step and per drawn frame;
* ``small`` (small.py): every shipped level's 80x60 frames (step, draw without the
  HUD, glReadPixels) per second beside MiniWorld-Hallway-v0's steps per second;
* ``step`` (small.py): every shipped level's simulation steps per second, nothing drawn.
* ``gym`` (gym.py): Gymnasium environment steps per second, beside MiniWorld's.
* ``explosion`` (explosion.py): the eye inside the biggest explosion the games make, at
  960x540: the frame as drawn, with the near-particle cap off, and with no explosion.

The options apply to every case that has them (``--count`` to trolls and particles,
``--frames`` to scene, trolls and levels, ``--steps`` to sim, particles and levels).
"""

from __future__ import annotations

import argparse
import json
import sys

from game.commands import integer
from game.commands.bench.startup import STARTUP_LEVEL

CASES = ("scene", "sim", "trolls", "particles", "startup", "hostile", "small", "step", "gym",
         "explosion")
LIMIT = 10_000_000  # the largest count any option takes
DEFAULTS = {  # per case, for the options given as None
    "frames": 60,  # scene, trolls, levels
    "sim_steps": 200,
    "particle_steps": 100,
    "level_steps": 600,
    "troll_count": 50,
    "particle_count": 100_000,
    "explosion_frames": 30,  # per variant and age
}
BENCH_SIZE = "800x600"  # the --size default (explosion: 960x540 unless --size is given)


def add_parser(sub) -> None:
    p = sub.add_parser(
        "bench",
        help="print speed figures of benchmark cases or levels (offscreen)",
        description="Time benchmark cases (scene, sim, trolls, particles, startup) or level "
        "files on the offscreen EGL context and print medians with their spread. No case: "
        "all of them at the target sizes, as a table (about a minute).",
    )
    p.add_argument("targets", nargs="*", metavar="CASE|LEVEL",
                   help=f"cases ({', '.join(CASES)}), level files (TOML) or level "
                   "names (space/level1); none: all cases, as a table")
    p.add_argument("--json", action="store_true", help="one JSON object per case, per line")
    p.add_argument("--profile", metavar="FILE", help="write a cProfile dump of the timed parts")
    p.add_argument("--size", default=BENCH_SIZE, metavar="WxH",
                   help="viewport in pixels (default: 800x600; explosion: 960x540)")
    p.add_argument("--frames", type=integer, metavar="N",
                   help="frames to time (default: 60; scene, trolls, levels; small: 300 per "
                   "level)")
    p.add_argument("--steps", type=integer, metavar="N",
                   help="steps to time (default: sim 200, particles 100, levels 600; step: "
                   "3000 per level; gym: rgb 300, state 2000 a round, best of 3 rounds)")
    p.add_argument("--spheres", type=integer, default=20, metavar="N", help="scene: spheres")
    p.add_argument("--billboards", type=integer, default=200, metavar="N",
                   help="scene: billboards")
    p.add_argument("--particles", action="store_true",
                   help="scene: the billboards as one particle array, not one object each")
    p.add_argument("--floor", action="store_true",
                   help="scene: also draw it in raw GL in this process, and the ratio")
    p.add_argument("--shots", metavar="PREFIX",
                   help="scene: save the last frames as PREFIX-project.png, PREFIX-floor.png; "
                   "explosion: PREFIX-ageN-capped.png, -uncapped.png, -none.png")
    p.add_argument("--ships", default="100", metavar="N[,M...]",
                   help="sim: AI ships; several, as 100,1000, alternate in one run")
    p.add_argument("--count", type=integer, metavar="N",
                   help="trolls: trolls (default: 50); particles: particles (default: 100000)")
    p.add_argument("--runs", type=integer, default=5, metavar="N",
                   help="startup: timed processes")
    p.add_argument("--raster-threads", type=int, default=None, metavar="N",
                   help="llvmpipe's rasteriser threads (LP_NUM_THREADS); 0: in the calling "
                   "thread (the same pixels); default: the driver's")
    p.add_argument("--sphere-error", type=float, default=None, metavar="PX",
                   help="small: draw small spheres coarser within PX pixels (the renderer's "
                   "sphere_error_px; default: every sphere as asked)")
    p.add_argument("--level", default=None, action="append", metavar="LEVEL",
                   help=f"startup: the level play opens (default: {STARTUP_LEVEL}); gym: a "
                   "level to measure (again for more; default space/level1 and troll/level1)")
    p.add_argument("--only", default=None, metavar="TEXT",
                   help="hostile: only the inputs whose label holds TEXT (space ship, Paeth)")
    p.set_defaults(run=run)


def check(args) -> None:
    """Refuse out-of-range options with one line naming the option; parse --ships."""
    from game.core.errors import UserError

    if isinstance(args.ships, str):
        try:  # "100" or "100,1000"
            args.ships = [int(part) for part in args.ships.split(",")]
        except ValueError:
            raise UserError(f"--ships: expected N or N,M,... such as 100,1000, got "
                            f"{args.ships!r}") from None

    for name, low in (("frames", 1), ("steps", 1), ("spheres", 0), ("billboards", 0),
                      ("ships", 0), ("count", 1), ("runs", 1), ("raster_threads", 0)):
        value = getattr(args, name)
        for v in value if isinstance(value, list) else [value]:
            if v is not None and not low <= v <= LIMIT:
                raise UserError(f"--{name}: expected {low} to {LIMIT}, got {v}")
    if args.sphere_error is not None and not 0.0 < args.sphere_error <= 100.0:
        raise UserError(f"--sphere-error: expected pixels in (0, 100], got {args.sphere_error}")
    from game.core.files import check_writable
    from game.core.level import load_level
    from game.core.levelmsg import suggest
    from game.core.paths import level_names
    from game.render.context import parse_size

    parse_size(args.size)
    if args.profile:
        check_writable(args.profile, "--profile")
    if args.shots:
        check_writable(f"{args.shots}-project.png", "--shots")
    for target in args.targets:
        if target in CASES:
            continue
        if not (target.endswith(".toml") or "/" in target or "\\" in target):
            raise UserError(f"bench: unknown case {target!r}"
                            f"{suggest(target, [*CASES, *level_names()])}; expected a case "
                            f"({', '.join(CASES)}), a level file (.toml) or a level name")
        load_level(target)  # a missing or broken level: one line, before anything runs
    for level in args.level or ():
        load_level(level)


def run_one(target: str, args, profile) -> list[dict]:
    """The figures of one case or level: a dict (what --json prints) per size."""
    from game.render.context import parse_size

    size = parse_size(args.size)
    frames = args.frames or DEFAULTS["frames"]
    if target == "scene":
        from game.commands.bench.scene import run_scene

        return [run_scene(args.spheres, args.billboards, args.particles, size, frames,
                         args.floor, profile, args.shots)]
    if target == "sim":
        from game.commands.bench.sim import run_sims

        return run_sims(args.ships, args.steps or DEFAULTS["sim_steps"], profile)
    if target == "trolls":
        from game.commands.bench.trolls import run_trolls

        return [run_trolls(args.count or DEFAULTS["troll_count"], frames, size, profile)]
    if target == "particles":
        from game.commands.bench.sim import run_particles

        return [run_particles(args.count or DEFAULTS["particle_count"],
                              args.steps or DEFAULTS["particle_steps"], profile)]
    if target == "hostile":
        from game.commands.bench.hostile import describe, run_hostile

        return run_hostile(args.only, None if args.json else lambda r: print(describe(r),
                                                                              flush=True))
    if target == "startup":
        from game.commands.bench.startup import run_startup

        return [run_startup((args.level or [STARTUP_LEVEL])[0], args.size, args.runs)]
    if target == "explosion":
        from game.commands.bench.explosion import DEFAULT_SIZE, run_explosion

        explicit = args.size != BENCH_SIZE  # the case's own size unless --size gives one
        return [run_explosion(parse_size(args.size if explicit else DEFAULT_SIZE),
                              args.frames or DEFAULTS["explosion_frames"], profile, args.shots)]
    if target in ("small", "step"):
        from game.commands.bench.small import run_small, run_steps

        return [run_small(args.frames, profile, args.sphere_error) if target == "small"
                else run_steps(args.steps, profile)]
    if target == "gym":
        from game.commands.bench.gym import run_gym

        return run_gym(args.level, args.steps)
    from game.commands.bench.level import run_level

    return [run_level(target, args.steps or DEFAULTS["level_steps"], frames, size, profile)]


def run(args: argparse.Namespace) -> int:
    from game.commands.bench.report import describe, print_table
    from game.commands.bench.suite import run_suite
    from game.commands.bench.timing import Profile
    from game.render import use_offscreen

    check(args)
    use_offscreen(args.raster_threads)
    profile = Profile(args.profile)
    if not args.targets:
        results = run_suite(args, profile, None if args.json else print_table)
    else:
        results = []
        for target in args.targets:
            for result in run_one(target, args, profile):
                results.append(result)
                if args.json:
                    print(json.dumps(result), flush=True)
                elif result["case"] != "hostile":  # shown as each ran
                    print("\n".join(describe(result)), flush=True)
    if args.json and not args.targets:
        for result in results:
            print(json.dumps(result))
    profile.save()
    sys.stdout.flush()
    return 0
