"""The pictures in the README and docs: one per shipped level, the editor, a contact sheet.

``python -m game docs --images`` renders each level with the project's own ``render``
command (offscreen, deterministic: the level's seed, a fixed tick and, where a level
ships a recording, its inputs), the editor with ``edit --screenshot``, and a contact
sheet of them all, labelled. Each picture is quantised to a 256-colour palette and
written atomically, so the folder stays small enough to commit.

Every render runs in a subprocess of its own: each needs a fresh GL context, and a
crash in one leaves the others standing.
"""

from __future__ import annotations

import io
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

from game.core.errors import UserError
from game.core.files import atomic_write_bytes
from game.core.paths import packaged_levels

SIZE = (800, 450)  # pixels; reads well on a web page and keeps the files small
THUMB = (400, 225)  # pixels; one cell of the contact sheet
COLUMNS = 3  # cells per row of the contact sheet
LABEL_HEIGHT = 28  # pixels under each cell for its name
COLOURS = 256  # palette size of the written PNGs
EDITOR_LEVEL = "troll/level1"  # the level the editor picture shows
SHEET = "contact-sheet.png"
EDITOR = "editor.png"


@dataclass(frozen=True)
class Shot:
    """The moment a level's picture shows."""

    ticks: int = 180  # steps simulated before the frame: 3 s at 60 Hz
    inputs: str | None = None  # a recording beside the level to replay up to then


# Moments chosen to show each level's point; levels not listed get Shot().
SHOTS = {
    "space/level1": Shot(ticks=400, inputs="level1.win.jsonl"),  # in the fight, two kills
    "space/flyby": Shot(ticks=300),
    "troll/level1": Shot(ticks=240),
}


def image_name(level_name: str) -> str:
    """``space/level1`` -> ``space-level1.png``."""
    return level_name.replace("/", "-") + ".png"


def example_levels(root: Path) -> list[tuple[str, Path]]:
    """Levels of the example games in a checkout (``examples/NAME/PACKAGE/levels/*.toml``)."""
    return [(f"{p.parents[2].name}/{p.stem}", p)
            for p in sorted(root.glob("examples/*/*/levels/*.toml"))]


def all_levels(root: Path) -> list[tuple[str, Path]]:
    """Every level that gets a picture: the shipped ones (an installed example's among
    them), then the checkout's examples that are not installed."""
    shipped = packaged_levels()
    names = {name for name, _ in shipped}
    return shipped + [(n, p) for n, p in example_levels(root) if n not in names]


def _run(args: list[str], what: str) -> None:
    proc = subprocess.run([sys.executable, "-m", "game", *args], capture_output=True,
                          text=True, timeout=300)
    if proc.returncode != 0:
        last = (proc.stderr.strip().splitlines() or ["no message"])[-1]
        raise UserError(f"{what}: {last}")


def shrink(png: bytes) -> bytes:
    """The same picture as an optimised palette PNG (about a third of the bytes)."""
    from PIL import Image

    img = Image.open(io.BytesIO(png)).convert("RGB")
    out = io.BytesIO()
    img.quantize(colors=COLOURS, method=Image.Quantize.MEDIANCUT).save(out, "PNG", optimize=True)
    return out.getvalue()


def render_level_image(name: str, path: Path, tmp: Path) -> bytes:
    shot = SHOTS.get(name, Shot())
    out = tmp / image_name(name)
    args = ["render", str(path), "--out", str(out), "--ticks", str(shot.ticks),
            "--size", f"{SIZE[0]}x{SIZE[1]}"]
    if shot.inputs:
        args += ["--inputs", str(path.parent / shot.inputs)]
    _run(args, f"picture of {name}")
    return out.read_bytes()


def render_editor_image(tmp: Path) -> bytes:
    out = tmp / EDITOR
    _run(["edit", EDITOR_LEVEL, "--screenshot", str(out)], "picture of the editor")
    return out.read_bytes()


def contact_sheet(pictures: list[tuple[str, bytes]]) -> bytes:
    """One image with every picture as a labelled thumbnail, in order."""
    import os

    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")  # fonts and surfaces need no window
    import pygame

    pygame.font.init()
    font = pygame.font.Font(None, 26)
    rows = -(-len(pictures) // COLUMNS)
    cell_h = THUMB[1] + LABEL_HEIGHT
    sheet = pygame.Surface((COLUMNS * THUMB[0], rows * cell_h))
    sheet.fill((24, 24, 28))
    for i, (label, png) in enumerate(pictures):
        x, y = (i % COLUMNS) * THUMB[0], (i // COLUMNS) * cell_h
        img = pygame.image.load(io.BytesIO(png), "x.png")
        sheet.blit(pygame.transform.smoothscale(img, THUMB), (x, y))
        text = font.render(label, True, (235, 235, 235))
        sheet.blit(text, (x + (THUMB[0] - text.get_width()) // 2, y + THUMB[1] + 5))
    buf = io.BytesIO()
    pygame.image.save(sheet, buf, "sheet.png")
    return buf.getvalue()


def write_images(out_dir: Path, root: Path, log=print) -> list[Path]:
    """Render every picture into ``out_dir``; returns the files written."""
    out_dir.mkdir(parents=True, exist_ok=True)
    written, labelled = [], []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for name, path in all_levels(root):
            png = render_level_image(name, path, tmp)
            labelled.append((name, png))  # the sheet scales the full-colour original
            written.append(_save(out_dir / image_name(name), shrink(png), log))
        editor = render_editor_image(tmp)
        labelled.append((f"editor: {EDITOR_LEVEL}", editor))
        written.append(_save(out_dir / EDITOR, shrink(editor), log))
    written.append(_save(out_dir / SHEET, shrink(contact_sheet(labelled)), log))
    return written


def _save(path: Path, data: bytes, log) -> Path:
    try:
        atomic_write_bytes(path, data)
    except OSError as exc:
        raise UserError(f"{path}: cannot write the image ({exc.strerror})") from None
    log(f"wrote {path} ({len(data) // 1024} KiB)")
    return path
