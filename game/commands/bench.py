"""``bench``: print speed figures on the offscreen context (never asserted in tests)."""

from __future__ import annotations

import argparse
import time

from game.commands.play import DEFAULT_LEVEL

BILLBOARDS = 2000  # billboard() calls per timed frame, at most --particles


def add_parser(sub) -> None:
    p = sub.add_parser(
        "bench",
        help="print simulation and drawing speed figures (offscreen)",
        description="Time simulation steps of LEVEL, drawn frames of it, and frames of "
        "N particles and billboards on the offscreen EGL context; print the figures.",
    )
    p.add_argument("level", nargs="?", default=str(DEFAULT_LEVEL),
                   help="level file (TOML) or shipped level name (space/level1)")
    p.add_argument("--steps", type=int, default=600, help="simulation steps to time")
    p.add_argument("--frames", type=int, default=60, help="frames to time per case")
    p.add_argument("--particles", type=int, default=10_000, help="particles per frame")
    p.add_argument("--size", default="960x540", help="viewport WxH in pixels")
    p.set_defaults(run=run)


def timed(fn, n: int) -> float:
    """Mean milliseconds per call of fn over n calls (after one warm-up call)."""
    fn()
    start = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - start) * 1000.0 / max(n, 1)


def run(args: argparse.Namespace) -> int:
    from game.core.errors import UserError
    from game.render import use_offscreen

    for name in ("steps", "frames", "particles"):
        if not 1 <= getattr(args, name) <= 10_000_000:
            raise UserError(f"--{name}: expected 1 to 10000000, got {getattr(args, name)}")
    use_offscreen()
    import numpy as np

    from game.core.gameobject import GameObject
    from game.core.level import load_level
    from game.core.world import World
    from game.render.context import Context, parse_size
    from game.render.renderer import GLRenderer

    level = load_level(args.level)
    world = level.build()
    step_ms = timed(world.step, args.steps)
    ctx = Context(parse_size(args.size), resizable=False)
    try:
        r = GLRenderer(ctx.size)
        r.set_level_folder(level.path.parent)

        def frame(w):
            r.draw_frame(w, 0.5)
            r.finish()  # count the GPU work, not just the queueing

        frame_ms = timed(lambda: frame(world), args.frames)
        n = args.particles
        rng = np.random.default_rng(0)
        pos = rng.uniform(-20, 20, (n, 3)).astype(np.float32)
        cols = rng.uniform(0, 1, (n, 4)).astype(np.float32)
        sizes = np.full(n, 0.3, np.float32)

        class Cloud(GameObject):
            transparent = True

            def draw(self, renderer):
                renderer.particles(pos, sizes, cols)

        class Sprites(Cloud):
            def draw(self, renderer):
                for p in pos[:BILLBOARDS]:
                    renderer.billboard(p, 0.3)

        def scene(obj):
            w = World(seed=0)
            w.join(obj)
            return w

        particle_ms = timed(lambda: frame(scene(Cloud())), args.frames)
        billboard_ms = timed(lambda: frame(scene(Sprites())), args.frames)
        r.close()
    finally:
        ctx.close()
    print(f"level            {args.level}")
    print(f"simulation step  {step_ms:8.3f} ms  ({len(world.objects)} objects)")
    print(f"drawn frame      {frame_ms:8.3f} ms  at {ctx.size[0]}x{ctx.size[1]}")
    print(f"particle frame   {particle_ms:8.3f} ms  ({n} particles, one array draw)")
    print(f"billboard frame  {billboard_ms:8.3f} ms  ({min(n, BILLBOARDS)} billboard() calls, "
          "batched)")
    return 0
