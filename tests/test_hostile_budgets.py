"""Hostile levels against their budgets: memory per level (textures, particles, sounds,
render buffers) and time (the worst crowd of each kind at its limit, the largest height
map, a flood of problems) (issue 23, failures 5 and 6).

Each failure of issue 23 (the second hardening round) has a test that runs it as
the user did and checks the end with :func:`tests.hostile_util.game`: exit 0 or 2, at
most one stderr line, no traceback, in bounded memory. Timeouts are hang guards only;
how long the worst inputs take is what ``python -m game bench hostile`` prints.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from game.commands.bench.hostile import crowd_level, heightmap_png
from game.core import registry
from game.core.level import check_file, check_text
from game.core.levelcheck import MAX_LEVEL_BYTES
from tests.hostile_util import LEVEL1, game


# -- 5. a memory budget per level ------------------------------------------------------
def big_texture(path: Path, side: int = 4096, color=(40, 100, 200)) -> None:
    import pygame

    surface = pygame.Surface((side, side))
    surface.fill(color)
    pygame.image.save(surface, str(path))


def texture_level(folder: Path, count: int) -> Path:
    for i in range(count):
        big_texture(folder / f"big{i}.png", color=(40 * i, 100, 200))
    planets = "".join(f'[[objects]]\nkind = "planet"\nposition = [{10 * i}, 30, 0]\n'
                      f'radius = 4.0\ntexture = "big{i}.png"\n' for i in range(1, count))
    path = folder / f"textures{count}.toml"
    path.write_text(f'[level]\ngame = "space"\n[settings]\nskybox = "big0.png"\n{planets}')
    return path


def test_textures_at_the_budget_render_in_bounded_memory_and_past_it_are_refused(tmp_path):
    under = texture_level(tmp_path, 2)  # two 4096x4096 textures: 170 MB with mipmaps
    proc, mb = game("render", under, "--out", tmp_path / "o.png", "--size", "320x240")
    assert proc.returncode == 0
    over = texture_level(tmp_path, 3)
    proc, _ = game("validate", over)
    assert proc.returncode == 2 and "MB once loaded" in proc.line and "(line " in proc.line
    proc, _ = game("simulate", over, "--ticks", 1)  # one check path: the same line
    assert proc.returncode == 2 and "MB once loaded" in proc.line


def emitter_level(folder: Path, particles: int, count: int) -> Path:
    path = folder / f"emitters{particles}.toml"
    path.write_text('[level]\ngame = "space"\n' + "".join(
        f'[[objects]]\nkind = "emitter"\nposition = [{(i % 32) * 4.0}, {(i // 32) * 4.0}, 0]\n'
        f'max_particles = {particles}\nrate = {{mean = 100000.0}}\n'
        "lifetime = {mean = 100.0}\n" for i in range(count)))
    return path


def test_emitters_at_the_budget_fill_up_in_bounded_memory_and_past_it_are_refused(tmp_path):
    from game.common.emitter import Emitter
    from game.core.draw import PARTICLE_BYTES

    n = Emitter.max_count  # as many emitters as a level may have, each as full as it may be
    most = (MAX_LEVEL_BYTES // n - Emitter.memory_bytes) // PARTICLE_BYTES
    proc, _ = game("render", emitter_level(tmp_path, most - 5, n), "--ticks", 3,
                   "--out", tmp_path / "e.png", "--size", "320x240")
    assert proc.returncode == 0
    proc, _ = game("validate", emitter_level(tmp_path, most + 5, n))
    assert proc.returncode == 2 and "MB once loaded" in proc.line


def wav(path: Path, seconds: float, rate: int = 8000) -> None:
    import wave

    with wave.open(str(path), "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(1)
        w.setframerate(rate)
        w.writeframes(bytes(int(seconds * rate)))


def test_a_sound_beside_a_level_is_size_checked_and_counted(tmp_path):
    level = tmp_path / "loud.toml"
    level.write_text('[level]\ngame = "space"\n')
    wav(tmp_path / "explosion.wav", 400)  # 3.2 MB of file, 70 MB decoded at 44.1 kHz
    proc, _ = game("validate", level)
    assert proc.returncode == 2 and "explosion" in proc.line and "(line 2)" in proc.line
    wav(tmp_path / "explosion.wav", 2)
    (tmp_path / "explosion.wav").write_bytes((tmp_path / "explosion.wav").read_bytes()[:-100])
    proc, _ = game("validate", level)  # cut short: refused too
    assert proc.returncode == 2 and "truncated" in proc.line
    wav(tmp_path / "explosion.wav", 2)
    proc, _ = game("validate", level)
    assert proc.returncode == 0


def test_render_refuses_a_size_whose_buffers_pass_the_budget(tmp_path):
    proc, _ = game("render", LEVEL1, "--out", tmp_path / "x.png", "--size", "8192x8192")
    assert proc.returncode == 2 and "--size" in proc.line
    assert not (tmp_path / "x.png").exists()


# -- 6. every input within the limits in bounded time -----------------------------------
@pytest.mark.parametrize("game_name, kind", [("space", "ship"), ("troll", "troll"),
                                             ("space", "emitter")])
def test_the_worst_crowd_of_a_kind_at_its_limit_finishes(tmp_path, game_name, kind):
    path = tmp_path / f"{kind}.toml"
    path.write_text(crowd_level(game_name, kind))
    proc, _ = game("simulate", path, "--ticks", 60)
    assert proc.returncode == 0
    cls = registry.get(game_name).kinds[kind]
    level, _ = check_file(path)
    assert sum(p.kind == kind for p in level.objects) == cls.max_count
    one_more = crowd_level(game_name, kind, cls.max_count) + f'[[objects]]\nkind = "{kind}"\n'
    _, issues = check_text(one_more, tmp_path / "more.toml")
    assert any(f"a level may place at most {cls.max_count}" in str(i) for i in issues)


def test_a_paeth_height_map_of_the_largest_size_decodes_with_libpng(tmp_path):
    from game.core.heightmap import read_gray_png

    (tmp_path / "paeth.png").write_bytes(heightmap_png())
    heights = read_gray_png(tmp_path / "paeth.png")
    assert heights.shape == (1025, 1025) and 0.0 <= heights.min() < heights.max() <= 1.0
    level = tmp_path / "paeth.toml"
    level.write_text(crowd_level("troll", "troll", 0).replace(
        'kind = "terrain"', 'kind = "terrain"\nheightmap = "paeth.png"', 1))
    proc, _ = game("simulate", level, "--ticks", 10)
    assert proc.returncode == 0


def test_missing_textures_stop_after_fifty_problems(tmp_path):
    level = tmp_path / "missing.toml"
    level.write_text('[level]\ngame = "space"\n' + "".join(
        f'[[objects]]\nkind = "emitter"\ntexture = "none{i}"\n' for i in range(998)))
    _, issues = check_file(level)
    assert len(issues) == 51 and issues[-1].message in ("... 1 more",
                                                       "stopped after 50 problems; fix these first")
    proc, _ = game("simulate", level, "--ticks", 1)
    assert proc.returncode == 2 and proc.line == f"error: {issues[0]} (and 50 more; run: " \
        "python -m game validate)"
    proc, _ = game("validate", level, most_lines=51)  # a line per problem, at most 50 and one
    assert proc.returncode == 2
