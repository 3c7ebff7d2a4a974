"""Hostile user files and text: settings and progress files never stop the game, and text
that reaches pygame (drawn, a window title) is bounded and escaped (issue 23, failures 1
and 2).

Each failure of issue 23 (the second hardening round) has a test that runs it as
the user did and checks the end with :func:`tests.hostile_util.game`: exit 0 or 2, at
most one stderr line, no traceback, in bounded memory.
"""

from __future__ import annotations

import json

from tests.hostile_util import game

# -- 1. user files never stop the game ----------------------------------------------------
SETTINGS_CASES = [
    "master_volume = " + "9" * 400 + "\n",
    "master_volume = inf\nmusic_volume = nan\n",
    'master_volume = "' + "x" * 200_000 + '"\n',
    "[keys.space]\nfire = ['\\u0000', 'a']\n",
    "keys = 3\nshow_fps = 1\n",
]
PROGRESS_CASES = [
    '{"levels": {"space/level1.toml": {"best_time": Infinity, "best_score": 700}}}',
    '{"levels": {"space/level1.toml": {"best_time": NaN}}}',
    '{"levels": {"space/level1.toml": {"best_time": 1e400}}}',
    '{"levels": {"space/level1.toml": {"best_score": ' + "9" * 4000 + "}}}",
    '{"levels": {"space/level1.toml": {"best_score": -5, "best_time": "fast"}}}',
    '{"levels": {"' + "k" * 100_000 + '": {"best_score": 1}}}',
]


def fuzzed(rng, text: str) -> str:
    """``text`` with a few random cuts, copies and swaps of its characters."""
    chars = list(text)
    for _ in range(rng.randint(1, 4)):
        i = rng.randrange(len(chars) + 1)
        op = rng.choice(("cut", "dup", "put"))
        if op == "cut":
            del chars[i:i + rng.randint(1, 8)]
        elif op == "dup":
            chars[i:i] = chars[max(0, i - 8):i] * rng.randint(1, 50)
        else:
            chars[i:i] = rng.choice(["9" * 500, "nan", "inf", "-", "[", "]", '"', "\x00",
                                     "Infinity", "1e999", "{", "}", ",", "true"])
    return "".join(chars)


def test_any_settings_and_progress_files_give_one_warning_each_and_the_title_draws(title,
                                                                                  tmp_path):
    import random

    from game.ui.progress import Progress
    from game.ui.settings import Settings, Store
    from tests.render_util import frames

    good_settings = Settings().to_toml()
    good_progress = json.dumps({"levels": {"space/level1.toml": {"best_score": 7,
                                                                 "best_time": 65.0}}})
    rng = random.Random(23)
    cases = [(s, good_progress) for s in SETTINGS_CASES]
    cases += [(good_settings, p) for p in PROGRESS_CASES]
    cases += [(fuzzed(rng, good_settings), fuzzed(rng, good_progress)) for _ in range(40)]
    for settings_text, progress_text in cases:
        (tmp_path / "settings.toml").write_text(settings_text, encoding="utf-8")
        (tmp_path / "progress.json").write_text(progress_text, encoding="utf-8")
        said: list[str] = []
        store = Store.load(tmp_path / "settings.toml", warn=said.append)
        progress = Progress.load(tmp_path / "progress.json", warn=said.append)
        assert len(said) <= 2 and all(s.startswith("warning: ") and s.isprintable()
                                      for s in said), said
        title.store, title.progress = store, progress
        title.cycle_game(0)  # the title's level list, with the best results, again
        frames(title, 2)
        for item in title.menu.items:
            assert len(item.text()) < 120, item.text()
        assert (tmp_path / "settings.toml").read_text(encoding="utf-8") == settings_text
        assert (tmp_path / "progress.json").read_text(encoding="utf-8") == progress_text


def test_a_bad_option_keeps_its_default_and_the_others_are_read(tmp_path):
    from game.ui.settings import Store

    path = tmp_path / "settings.toml"
    path.write_text("master_volume = " + "9" * 400 + "\nmusic_volume = 0.25\n")
    said: list[str] = []
    store = Store.load(path, warn=said.append)
    assert store.settings.master_volume == 0.8 and store.settings.music_volume == 0.25
    assert len(said) == 1 and "master_volume" in said[0] and len(said[0]) < 400


def test_a_best_time_that_is_no_number_is_left_out_and_the_score_kept(tmp_path):
    from game.ui.progress import Progress, format_time

    path = tmp_path / "progress.json"
    path.write_text(PROGRESS_CASES[0])
    said: list[str] = []
    progress = Progress.load(path, warn=said.append)
    assert progress.levels == {"space/level1.toml": {"best_score": 700}}
    assert len(said) == 1 and "best_time" in said[0]
    assert format_time(float("inf")) == format_time(float("nan")) == "-:--.-"


def test_drawn_text_is_bounded_in_characters_and_pixels():
    from game.render import text

    huge = text.render("9" * 4000, 24)
    assert huge.get_width() <= text.MAX_WIDTH
    assert text.shown("a\x00b", 16) == "a\\x00b"  # SDL_ttf stops at a NUL; shown escaped
    assert text.render("a\x00b", 16).get_width() > 0


# -- 2. text that reaches pygame ------------------------------------------------------
def test_a_control_character_in_a_level_title_is_refused_with_its_line(tmp_path):
    level = tmp_path / "nul.toml"
    level.write_text('[level]\ngame = "space"\nname = "a\\u0000b"\n')
    proc, _ = game("validate", level)
    assert proc.returncode == 2 and "level.name" in proc.line and "(line 3)" in proc.line
    header = tmp_path / "rec.jsonl"
    header.write_text('{"format": "retro3d-inputs", "version": 1}\n')
    proc, _ = game("play", level, "--replay", header, "--exit-at-end")
    assert proc.returncode == 2 and "level.name" in proc.line


def test_the_window_title_takes_any_text(tmp_path):
    from tests.render_util import close_player
    from tests.ui_util import open_title

    p = open_title(tmp_path)
    try:
        p.set_caption("a\x00b" + "x" * 5000)  # SDL: "embedded null character"
        import pygame

        assert pygame.display.get_caption()[0].startswith("a\\x00b")
    finally:
        close_player(p)
