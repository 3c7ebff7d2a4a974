"""``render``: draw the frame after N simulated ticks into a PNG, with no display."""

from __future__ import annotations

import argparse

from game.commands import integer


def add_parser(sub) -> None:
    p = sub.add_parser(
        "render",
        help="render a level headlessly into a PNG",
        description="Simulate LEVEL for N ticks (as `simulate` does), then draw that frame "
        "on an offscreen EGL context and write it to FILE.png atomically.",
    )
    p.add_argument("level", metavar="LEVEL",
                   help="level file (TOML) or level name (space/level1)")
    p.add_argument("--out", required=True, metavar="PNG", help="the PNG file to write")
    p.add_argument("--ticks", type=integer, default=0, metavar="N",
                   help="simulation steps before the frame")
    p.add_argument("--seed", type=integer, default=None, metavar="SEED",
                   help="random seed (default: the input file's, else the level's)")
    p.add_argument("--inputs", default=None, metavar="FILE",
                   help="input file (JSON lines) to replay")
    p.add_argument("--size", default="960x540", metavar="WxH", help="image size in pixels")
    p.add_argument("--no-hud", action="store_true", help="leave out the HUD overlay")
    p.set_defaults(run=run)


def render_level(level_path, out, ticks=0, seed=None, inputs=None, size=(960, 540), hud=True):
    """Load, simulate and draw one frame into ``out``; the caller chose offscreen."""
    from game.core.inputs import InputScript
    from game.core.level import load_level
    from game.render.context import Context
    from game.render.renderer import GLRenderer
    from game.sim import run

    level = load_level(level_path)
    script = InputScript.load(inputs) if inputs else InputScript()
    world = level.build(script.seed if seed is None else seed)
    run(world, ticks, script)
    ctx = Context(size, title="retro3d render", resizable=False)
    try:
        renderer = GLRenderer(ctx.size)
        renderer.set_level_folder(level.path.parent)
        renderer.draw_frame(world, 1.0 - 1e-9, hud=hud)
        path = renderer.screenshot(out)
        renderer.close()
        return path
    finally:
        ctx.close()


def run(args: argparse.Namespace) -> int:
    from pathlib import Path

    from game.core.errors import UserError
    from game.render import use_offscreen
    from game.sim import MAX_TICKS

    if not 0 <= args.ticks <= MAX_TICKS:
        raise UserError(f"--ticks: expected 0 to {MAX_TICKS}, got {args.ticks}")
    if args.seed is not None and not 0 <= args.seed < 2**63:
        raise UserError(f"--seed: expected 0 to 2^63-1, got {args.seed}")
    out = Path(args.out)
    if out.suffix.lower() != ".png":
        raise UserError(f"--out: expected a .png file name, got {args.out!r}")
    if not out.parent.is_dir():
        raise UserError(f"--out: folder {str(out.parent)!r} does not exist")
    use_offscreen()
    from game.render.context import parse_size

    size = parse_size(args.size)
    render_level(args.level, out, args.ticks, args.seed, args.inputs, size, not args.no_hud)
    print(out)
    return 0
