"""The pictures in the README and docs: one per level, valid PNGs of the stated size, small."""

from __future__ import annotations

import io
import re
import struct
from pathlib import Path

import pygame
import pytest

from game import docimages
from game.editor.app import SIZE as EDITOR_SIZE

ROOT = Path(__file__).resolve().parents[1]
IMAGES = ROOT / "docs" / "images"
MAX_FOLDER_BYTES = 3 * 1024 * 1024  # the whole committed folder


def png_size(data: bytes) -> tuple[int, int]:
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR", "not a PNG"
    return struct.unpack(">II", data[16:24])


def decodes(path: Path) -> pygame.Surface:
    return pygame.image.load(str(path))


@pytest.mark.parametrize("name", [n for n, _ in docimages.all_levels(ROOT)])
def test_every_level_has_its_picture_at_the_stated_size(name):
    path = IMAGES / docimages.image_name(name)
    assert path.is_file(), f"no picture of {name}: run python -m game docs --images"
    assert png_size(path.read_bytes()) == docimages.SIZE
    img = decodes(path)
    colours = {tuple(img.get_at((x, y))) for x in range(0, img.get_width(), 9)
               for y in range(0, img.get_height(), 9)}
    assert len(colours) > 20, f"{path.name} is nearly flat"


def test_the_editor_picture_and_the_contact_sheet_are_there():
    assert png_size((IMAGES / docimages.EDITOR).read_bytes()) == EDITOR_SIZE
    cells = len(docimages.all_levels(ROOT)) + 1
    rows = -(-cells // docimages.COLUMNS)
    w, h = docimages.THUMB
    assert png_size((IMAGES / docimages.SHEET).read_bytes()) == (
        docimages.COLUMNS * w, rows * (h + docimages.LABEL_HEIGHT))


def test_the_folder_stays_small_and_holds_only_pictures_we_make():
    files = sorted(IMAGES.iterdir())
    assert sum(p.stat().st_size for p in files) < MAX_FOLDER_BYTES
    expected = {docimages.image_name(n) for n, _ in docimages.all_levels(ROOT)}
    expected |= {docimages.EDITOR, docimages.SHEET}
    assert {p.name for p in files} == expected  # no stale picture of a removed level


def test_readme_and_level_docs_show_pictures_that_exist():
    for doc in (ROOT / "README.md", ROOT / "docs" / "levels.md"):
        refs = re.findall(r'src="([^"]+\.png)"', doc.read_text())
        assert refs, f"{doc.name} shows no picture"
        for ref in refs:
            assert (doc.parent / ref).is_file(), f"{doc.name}: {ref} does not exist"
    readme = (ROOT / "README.md").read_text()
    assert "troll-" in readme and "space-" in readme and "editor.png" in readme


def test_shrinking_keeps_the_size_and_makes_a_palette_png():
    surface = pygame.Surface((64, 36))
    for x in range(64):
        pygame.draw.line(surface, (x * 4, 255 - x * 4, (x * 37) % 256), (x, 0), (x, 35))
    buf = io.BytesIO()
    pygame.image.save(surface, buf, "x.png")
    small = docimages.shrink(buf.getvalue())
    assert png_size(small) == (64, 36)
    assert small[25] == 3  # IHDR colour type 3: indexed colour
    back = pygame.image.load(io.BytesIO(small), "x.png")
    assert back.get_at((10, 10))[:3] == surface.get_at((10, 10))[:3]  # few colours: exact


def test_the_contact_sheet_lays_pictures_out_in_rows_with_labels():
    cell = pygame.Surface((80, 45))
    cell.fill((200, 30, 30))
    buf = io.BytesIO()
    pygame.image.save(cell, buf, "c.png")
    sheet = docimages.contact_sheet([(f"level {i}", buf.getvalue()) for i in range(4)])
    w, h = docimages.THUMB
    assert png_size(sheet) == (docimages.COLUMNS * w, 2 * (h + docimages.LABEL_HEIGHT))
    img = pygame.image.load(io.BytesIO(sheet), "s.png")
    assert img.get_at((w // 2, h // 2))[:3] == (200, 30, 30)  # the first cell, scaled up
    assert img.get_at((w + w // 2, h + h + docimages.LABEL_HEIGHT))[:3] != (200, 30, 30)
