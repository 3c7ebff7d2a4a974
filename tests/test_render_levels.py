"""Levels through the GL renderer: GL names are freed on unload; the render command."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pygame
import pytest

ROOT = Path(__file__).resolve().parents[1]
LEVEL = ROOT / "levels" / "space" / "level1.toml"
PROBE = 2048  # GL names probed; far more than one level uses


def live_names():
    from OpenGL import GL

    textures = sum(bool(GL.glIsTexture(i)) for i in range(1, PROBE))
    lists = sum(bool(GL.glIsList(i)) for i in range(1, PROBE))
    return textures, lists


def test_loading_and_unloading_a_level_100_times_does_not_grow_the_live_gl_names():
    from game.core.level import load_level
    from game.render.context import Context
    from game.render.renderer import GLRenderer

    ctx = Context((64, 48), resizable=False)
    try:
        r = GLRenderer(ctx.size)
        level = load_level(LEVEL)
        counts = []
        for i in range(100):
            world = level.build()
            r.draw_frame(world, 0.5)
            if i == 0:
                in_use = live_names()
            r.release_level()
            counts.append(live_names())
        assert in_use[0] >= 4 and in_use[1] >= 1  # sky, sun, terra, luna; a sphere list
        assert counts[-1] == counts[0] == (0, 0)
        r.close()
    finally:
        ctx.close()


def render_cli(*args):
    return subprocess.run(
        [sys.executable, "-m", "game", "render", *map(str, args)],
        capture_output=True, text=True, cwd=ROOT, timeout=120,
    )


def test_render_writes_a_png_of_the_scene(tmp_path):
    out = tmp_path / "frame.png"
    proc = render_cli(LEVEL, "--out", out, "--ticks", 60, "--size", "200x120")
    assert proc.returncode == 0, proc.stderr
    surf = pygame.image.load(str(out))
    assert surf.get_size() == (200, 120)
    img = np.frombuffer(pygame.image.tobytes(surf, "RGB"), np.uint8).reshape(120, 200, 3)
    # the sun: a bright orange disc (red > green > blue) covering a good patch
    sunny = (img[..., 0] > 180) & (img[..., 0] > img[..., 2] + 80)
    assert sunny.sum() > 100
    # the black sky with stars around it
    assert (img.max(axis=-1) < 30).mean() > 0.6


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["missing.toml", "--out", "x.png"], "missing.toml: level file not found"),
        ([LEVEL, "--out", "x.jpg"], "--out"),
        ([LEVEL, "--out", "no/such/dir/x.png"], "--out"),
        ([LEVEL, "--out", "x.png", "--size", "big"], "--size"),
        ([LEVEL, "--out", "x.png", "--ticks", "-3"], "--ticks"),
    ],
)
def test_render_bad_arguments_exit_2_with_one_line(args, fragment, tmp_path):
    args = [str(tmp_path / a) if a in ("x.png", "x.jpg") else a for a in args]
    proc = render_cli(*args)
    assert proc.returncode == 2
    assert fragment in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1


def test_asset_paths_resolve_in_the_level_folder_then_in_assets(tmp_path):
    import shutil

    from game.commands.render import render_level

    shutil.copy(ROOT / "assets" / "meshes" / "enemy.obj", tmp_path / "mine.obj")
    level = tmp_path / "paths.toml"
    level.write_text(
        '[level]\ngame = "space"\n'
        '[[objects]]\nkind = "planet"\nradius = 10\nemissive = true\n'
        'texture = "textures/sun.png"\n'  # the docs' example: found under assets/
        '[[objects]]\nkind = "ship"\nposition = [0, -30, 0]\nmesh = "mine.obj"\n'
        '[[objects]]\nkind = "ship"\nposition = [20, -30, 0]\nmesh = "meshes/enemy.obj"\n'
        '[[objects]]\nkind = "camera"\nposition = [0, -60, 10]\n'
    )
    assert subprocess.run([sys.executable, "-m", "game", "validate", str(level)],
                          cwd=ROOT, capture_output=True).returncode == 0
    out = render_level(level, tmp_path / "paths.png", size=(96, 64))
    img = pygame.surfarray.array3d(pygame.image.load(str(out)))
    assert img[..., 0].max() > 200  # the sun's texture is there, bright
