"""Every command decodes every image, mesh and model a level names, as the game would
(issues 12 and 23).

Broken OBJ, JPEG and PNG bodies once passed validate, which read PNG headers only;
then validate decoded them, but simulate and edit, which read headers only, let a
truncated PNG and a NaN OBJ through. Now one check path serves them all.
"""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from game.core.assetcheck import check_file, check_header, quiet_stderr
from game.core.level import check_file as check_level
from game.md2 import format as _md2  # noqa: F401  (registers the MD2 decoder)

ROOT = Path(__file__).resolve().parents[1]
TROLL_MD2 = ROOT / "assets" / "models" / "troll.md2"


def images(folder: Path) -> dict[str, bytes]:
    """Real small images, and copies broken in ways a header check cannot see."""
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    import pygame

    surface = pygame.Surface((32, 16))
    surface.fill((200, 60, 40))
    pygame.image.save(surface, str(folder / "ok.png"))
    pygame.image.save(surface, str(folder / "ok.jpg"))
    png, jpg = (folder / "ok.png").read_bytes(), (folder / "ok.jpg").read_bytes()
    return {
        "body.png": png[:33] + bytes(len(png) - 33),  # IHDR intact, data zeroed
        "short.png": png[:60],
        "short.jpg": jpg[: len(jpg) // 2],
        "huge.jpg": jpg[:2] + b"\xff\xc0\x00\x11\x08" + (60000).to_bytes(2, "big") * 2 + jpg[11:],
        "garbage.jpg": b"\xff\xd8" + bytes(100),
    }


def level_naming(folder: Path, kind: str, key: str, ref: str, game: str = "space") -> Path:
    path = folder / f"{Path(ref).stem}-{key}.toml"
    extra = '[[objects]]\nkind = "avatar"\n' if game == "troll" else ""
    path.write_text(f'[level]\ngame = "{game}"\n{extra}[[objects]]\nkind = "{kind}"\n'
                    f'{key} = "{ref}"\n')
    return path


def test_good_images_pass_and_broken_bodies_are_refused(tmp_path):
    broken = images(tmp_path)
    assert check_file(tmp_path / "ok.png") is None and check_file(tmp_path / "ok.jpg") is None
    for name, data in broken.items():
        (tmp_path / name).write_bytes(data)
    for name in ("body.png", "short.png", "short.jpg", "garbage.jpg"):
        assert check_file(tmp_path / name).startswith(("not a readable image", "not a JPEG")), name
    assert check_header(tmp_path / "body.png") is None  # its header alone is fine
    # the size of a JPEG comes from its frame header, before anything decodes it
    assert check_header(tmp_path / "huge.jpg") == (
        "60000x60000 pixels, at most 8192 a side and 16777216 in all")


def test_meshes_decode_with_finite_coordinates_and_real_faces(tmp_path):
    good = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
    cases = {
        "good.obj": (good, None),
        "nan.obj": ("v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n", "must be finite"),
        "inf.obj": ("v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n", "must be finite"),
        "points.obj": ("v 0 0 0\nv 1 0 0\n", "no triangle mesh"),
        "binary.obj": ("\x00\x01garbage\xff" * 20, "not a readable OBJ mesh"),
    }
    for name, (text, want) in cases.items():
        (tmp_path / name).write_text(text, encoding="latin-1")
        got = check_file(tmp_path / name)
        assert (got is None) if want is None else (want in got), (name, got)


def test_models_go_through_our_reader(tmp_path):
    data = TROLL_MD2.read_bytes()
    (tmp_path / "ok.md2").write_bytes(data)
    (tmp_path / "cut.md2").write_bytes(data[: len(data) // 2])
    (tmp_path / "bad.md2").write_bytes(data[:4] + (9).to_bytes(4, "little") + data[8:])
    assert check_file(tmp_path / "ok.md2") is None
    assert check_file(tmp_path / "cut.md2") is not None
    assert "version" in check_file(tmp_path / "bad.md2")


@pytest.mark.parametrize("ref, kind, key", [
    ("body.png", "planet", "texture"),
    ("short.png", "planet", "texture"),  # a truncated PNG
    ("short.jpg", "planet", "texture"),
    ("nan.obj", "ship", "mesh"),
    ("big.obj", "ship", "mesh"),  # finite as float64, not as the float32 GL is given
])
def test_every_command_refuses_what_the_game_could_not_draw_in_one_line(tmp_path, ref, kind,
                                                                        key):
    broken = images(tmp_path)
    for name, data in broken.items():
        (tmp_path / name).write_bytes(data)
    (tmp_path / "nan.obj").write_text("v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n")
    (tmp_path / "big.obj").write_text("v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n")
    level = level_naming(tmp_path, kind, key, ref)
    issues = check_level(level)[1]  # one check path: a load decodes as validate does
    assert len(issues) == 1 and f"asset {ref!r}" in str(issues[0]) and issues[0].line == 5
    for args in (["validate", str(level)], ["simulate", str(level), "--ticks", "1"]):
        proc = subprocess.run([sys.executable, "-m", "game", *args], capture_output=True,
                              text=True, cwd=ROOT, timeout=120)
        assert proc.returncode == 2, proc.stderr
        assert proc.stderr.splitlines() == [f"error: {issues[0]}"]  # the same line, no libpng
        assert "Traceback" not in proc.stderr and "overflow" not in proc.stderr


def test_quiet_stderr_swallows_what_c_code_writes_and_restores_it(capfd):
    with quiet_stderr():
        os.write(2, b"libpng warning: iCCP: known incorrect sRGB profile\n")
    os.write(2, b"ours\n")
    assert capfd.readouterr().err == "ours\n"
