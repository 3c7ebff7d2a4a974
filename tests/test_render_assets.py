"""Generated textures and meshes: deterministic, committed up to date, shaped as promised."""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np
import pygame

from game.commands.assets import GENERATORS, generate_all

ROOT = Path(__file__).resolve().parents[1]
MINE = ["textures", "meshes"]


def digests(paths, base):
    return {str(p.relative_to(base)): hashlib.sha256(p.read_bytes()).hexdigest() for p in paths}


def test_regenerating_gives_the_committed_bytes(tmp_path):
    assert all(name in GENERATORS for name in MINE)
    files = generate_all(tmp_path, MINE)
    made = digests(files, tmp_path)
    committed = {k: hashlib.sha256((ROOT / "assets" / k).read_bytes()).hexdigest() for k in made}
    assert made == committed  # committed by another process: the bytes do not vary


def test_the_textures_the_games_name_exist_and_load():
    names = ["sun", "terra", "luna", "mars", "gas", "ice", "starfield", "glow", "grass",
             "rock", "sky"]
    for name in names:
        surf = pygame.image.load(str(ROOT / "assets" / "textures" / f"{name}.png"))
        w, h = surf.get_size()
        assert w >= 64 and h >= 64
    glow = pygame.image.load(str(ROOT / "assets" / "textures" / "glow.png"))
    alpha = np.frombuffer(pygame.image.tobytes(glow, "RGBA"), np.uint8).reshape(64, 64, 4)[..., 3]
    assert alpha[32, 32] > 240 and alpha[0, 0] < 5  # bright centre, clear corners


def test_planet_maps_wrap_around_without_a_seam():
    from game.assetgen.textures import planet

    img = planet("mars").astype(int)
    seam = np.abs(img[:, 0] - img[:, -1]).mean()
    inside = np.abs(img[:, 100] - img[:, 101]).mean()
    assert seam < 2 * inside + 2


def obj(name):
    lines = (ROOT / "assets" / "meshes" / f"{name}.obj").read_text().splitlines()
    v = np.array([[float(x) for x in ln.split()[1:]] for ln in lines if ln.startswith("v ")])
    vn = np.array([[float(x) for x in ln.split()[1:]] for ln in lines if ln.startswith("vn ")])
    vt = [ln for ln in lines if ln.startswith("vt ")]
    faces = [ln for ln in lines if ln.startswith("f ")]
    return v, vn, vt, faces


def test_the_ship_faces_plus_x_with_up_plus_z_and_outward_normals():
    for name in ("ship", "enemy"):
        v, vn, vt, faces = obj(name)
        assert len(vt) == len(v) == len(vn) and len(faces) > 50
        assert all(len(f.split()) == 4 and f.count("/") == 6 for f in faces)
        centre = v.mean(axis=0)
        assert (np.einsum("ij,ij->i", v - centre, vn) > 0).mean() > 0.8
        nose = v[v[:, 0] > v[:, 0].max() - 0.1]
        assert np.ptp(nose[:, 1]) < 0.3  # the front tapers to a point
    v, _, _, _ = obj("ship")
    assert np.ptp(v[:, 0]) > np.ptp(v[:, 2])  # long along X
    assert v[:, 2].max() > -v[:, 2].min()  # the tail fin goes up (+Z)
