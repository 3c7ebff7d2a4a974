"""HUD text: glyphs where the font's advances put them (the 'HE ALTH' gaps), menus drawn."""

from __future__ import annotations

import numpy as np
import pygame
import pytest

from game.render import text

REFERENCE = 16  # the reference layout is rendered this many times larger


def centroids(render, line: str) -> np.ndarray:
    """The x of each glyph's ink centre, from the ink each prefix of ``line`` adds."""
    out, mass, moment = [], 0.0, 0.0
    for i in range(1, len(line) + 1):
        surf = render(line[:i])
        alpha = pygame.surfarray.array_alpha(surf).astype(float)  # (w, h)
        column = alpha.sum(axis=1)
        x = np.arange(len(column)) + 0.5
        m, mo = column.sum(), (column * x).sum()
        out.append((mo - moment) / (m - mass))
        mass, moment = m, mo
    return np.array(out)


def reference(line: str, size: int) -> np.ndarray:
    """Where the font puts each glyph, and the pairs of text.KERN closer by their amount."""
    big = pygame.font.Font(None, size * REFERENCE)
    pairs = zip(line, line[1:], strict=False)
    kern = np.cumsum([0.0] + [text.KERN.get(pair, 0.0) * size for pair in pairs])
    return centroids(lambda t: big.render(t, True, (255, 255, 255)), line) / REFERENCE + kern


def test_a_gaping_pair_is_drawn_closer(monkeypatch):
    pygame.font.init()
    kerned = text.render("RETRO3D", 88).get_width()
    monkeypatch.setattr(text, "KERN", {})
    assert kerned <= text.render("RETRO3D", 88).get_width() - 4  # no T R gap


@pytest.mark.parametrize("line", ["HEALTH", "DESTROYED", "restart", "ENEMIES"])
@pytest.mark.parametrize("size", [16, 22, 36])
def test_glyph_spacing_follows_the_font_not_rounded_pixels(line, size):
    pygame.font.init()
    got = centroids(lambda t: text.render(t, size), line)
    error = got - reference(line, size)
    # each glyph sits within a third of a pixel of where its neighbour says it should;
    # pygame's own render at these sizes is off by 0.4-1.4 px ("HE ALTH", "resta rt")
    assert np.abs(np.diff(error)).max() < 0.33, (line, size, np.round(error, 2))


def test_text_size_is_what_render_makes():
    for line in ("SCORE 1200", "", "Game over"):
        assert text.render(line, 22).get_size() == text.text_size(line, 22)
    assert text.text_size("WWWW", 22)[0] > text.text_size("iiii", 22)[0]


def test_the_pause_menu_draws_a_dark_panel_with_lit_text_over_the_game(tmp_path):
    from pathlib import Path

    from game.ui import screens
    from tests.render_util import close_player, open_player

    level = Path(__file__).resolve().parents[1] / "levels" / "troll" / "level1.toml"
    p = open_player(level, tmp_path, "level1.toml", size=(320, 240))
    try:
        p.ctx.swap = lambda: None  # read the frame that was drawn, not the next buffer
        p.frame()
        before = p.renderer.read_pixels().astype(float)
        p.push(screens.pause(p))
        p.frame()
        after = p.renderer.read_pixels().astype(float)
        x, y, w, h = (int(v) for v in p.menu.rects[0])
        centre_before = before[y:y + 3 * h, 110:210].mean()
        panel = after[:, 110:210].mean(axis=2)
        assert after[y:y + 3 * h, 110:210].mean() < 0.75 * centre_before  # darkened
        yellow = (after[..., 0] > 200) & (after[..., 1] > 170) & (after[..., 2] < 140)
        assert yellow[: y, 100:220].sum() > 40  # the lit title "Paused" above the items
        assert (panel > 200).sum() > 100  # and the white item text
    finally:
        close_player(p)
