"""Issue 23, the second hardening round: each failure a hostile user found, reproduced.

Each numbered failure of the issue has a test here that runs it as the user did and
checks the end: exit 0 or 2, at most one stderr line, no traceback, in bounded memory
(peak RSS measured in the process itself). Timeouts are hang guards only; how long
the worst inputs take is what ``python -m game bench hostile`` prints.
"""

from __future__ import annotations

import json
import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from game.commands.bench.hostile import RSS_WRAPPER, crowd_level, heightmap_png, recording
from game.core import registry
from game.core.level import check_file, check_text
from game.core.levelcheck import MAX_LEVEL_BYTES

ROOT = Path(__file__).resolve().parents[1]
MAX_MB = 500  # every within-limit input runs in under this
GUARD = 180  # s; a hang guard, not a speed target
LEVEL1 = str(ROOT / "levels" / "space" / "level1.toml")


def game(*args, cwd=ROOT, env=None, timeout=GUARD, most_lines=1):
    """``python -m game ARGS``: (process, peak MB), with every check of the issue's end
    (``validate`` prints a line per problem: ``most_lines``)."""
    proc = subprocess.run([sys.executable, "-c", RSS_WRAPPER, *map(str, args)],
                          capture_output=True, text=True, cwd=cwd, timeout=timeout,
                          env={**os.environ, **(env or {})})
    lines = proc.stderr.splitlines()
    ends = [dict(p.split("=") for p in x.split()) for x in lines if x.startswith("rss_kb=")]
    lines = [x for x in lines if not x.startswith("rss_kb=")]
    mb = int(ends[-1]["rss_kb"]) / 1024
    assert proc.returncode in (0, 2), proc.stderr
    assert "Traceback" not in proc.stderr, proc.stderr
    assert len(lines) <= most_lines, lines
    if proc.returncode == 2:
        assert lines and lines[0].startswith("error: ") and lines[0].isprintable(), lines
    assert mb < MAX_MB, mb
    proc.line = lines[0] if lines else ""
    return proc, mb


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


@pytest.fixture
def title(tmp_path):
    from tests.render_util import close_player
    from tests.test_ui_play import open_title

    p = open_title(tmp_path)
    yield p
    close_player(p)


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
    from tests.test_ui_play import open_title

    p = open_title(tmp_path)
    try:
        p.set_caption("a\x00b" + "x" * 5000)  # SDL: "embedded null character"
        import pygame

        assert pygame.display.get_caption()[0].startswith("a\\x00b")
    finally:
        close_player(p)


# -- 3. recordings ---------------------------------------------------------------------
def test_many_lines_on_one_tick_merge_in_linear_time(tmp_path):
    from game.core.inputs import InputScript

    script = InputScript.parse(recording(50_000, 1))
    down, up, _ = script.changes[0]
    assert len(down) == 200 and up == ["j"]  # each key once: pressed once in that tick
    path = tmp_path / "r.jsonl"
    path.write_text(recording(20_000, 1))
    proc, _ = game("simulate", LEVEL1, "--ticks", 5, "--inputs", path)
    assert proc.returncode == 0 and json.loads(proc.stdout)["ticks"] == 5


def test_a_recording_at_every_limit_reads_and_runs(tmp_path):
    from game.core import inputs

    names = [f"key{i:03d}" for i in range(inputs.MAX_NAMES)]
    head = '{"format": "retro3d-inputs", "version": 1}\n'
    line = json.dumps({"tick": 0, "down": names[:4]}) + "\n"
    lines = []
    for i in range(inputs.MAX_LINES - 1):
        lines.append(line.replace('"tick": 0', f'"tick": {i // 4}').replace(
            "key000", names[i % inputs.MAX_NAMES]))
    text = head + "".join(lines)
    assert len(text.encode()) <= inputs.MAX_FILE_BYTES
    path = tmp_path / "big.jsonl"
    path.write_text(text)
    proc, _ = game("simulate", LEVEL1, "--ticks", 60, "--inputs", path)
    assert proc.returncode == 0


def test_replay_reads_the_file_once_and_exit_at_end_ends_on_a_header_alone(tmp_path,
                                                                         monkeypatch):
    import io

    from game.cli import main
    from game.core.inputs import InputScript

    header = tmp_path / "h.jsonl"
    header.write_text('{"format": "retro3d-inputs", "version": 1}\n')
    reads = []
    real = InputScript.load.__func__
    monkeypatch.setattr(InputScript, "load",
                        classmethod(lambda cls, p: reads.append(p) or real(cls, p)))
    out = io.StringIO()
    monkeypatch.setattr("sys.stdout", out)
    assert main(["play", LEVEL1, "--replay", str(header), "--exit-at-end",
                 "--size", "64x48"]) == 0
    summary = json.loads(out.getvalue().strip().splitlines()[-1])
    assert summary["ticks"] == 0 and reads == [str(header)]


def test_a_huge_tick_is_refused_like_simulate_refuses_it(tmp_path):
    rec = tmp_path / "far.jsonl"
    rec.write_text('{"format": "retro3d-inputs", "version": 1}\n'
                   '{"tick": 1000000000000000000, "down": ["up"]}\n')
    for args in (["play", LEVEL1, "--replay", rec, "--exit-at-end"],
                 ["simulate", LEVEL1, "--ticks", 1, "--inputs", rec]):
        proc, _ = game(*args)
        assert proc.returncode == 2
        assert "far.jsonl:2: tick: expected a whole number from 0 to 10000000" in proc.line


def test_record_refuses_a_fifo_or_a_device_up_front(tmp_path):
    fifo = tmp_path / "pipe.jsonl"
    os.mkfifo(fifo)
    for target in (fifo, Path("/dev/full")):
        proc, _ = game("play", LEVEL1, "--record", target, "--size", "64x48")
        assert proc.returncode == 2 and "--record" in proc.line and "regular file" in proc.line
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)  # left as it was


# -- 4. plugins ------------------------------------------------------------------------
@pytest.mark.parametrize("raised", ["SystemExit(3)", "KeyboardInterrupt()"])
def test_a_plugin_that_exits_on_import_breaks_only_itself(tmp_path, raised):
    from tests.test_plugins import fake_site

    site = fake_site(tmp_path, {"quitter-1.0": "quitter = quitter_plugin:SPEC"})
    (site / "quitter_plugin.py").write_text(f"raise {raised}\n")
    env = {"PYTHONPATH": f"{site}{os.pathsep}{ROOT}"}
    proc, _ = game("games", env=env)
    kind = raised.split("(")[0]
    assert proc.returncode == 0 and "quitter  (quitter 1.0, quitter_plugin:SPEC)" in proc.stdout
    assert f"  broken: cannot import it ({kind}" in proc.stdout
    assert "space  (retro3d-engine " in proc.stdout
    proc, _ = game("simulate", LEVEL1, "--ticks", 3, env=env)
    assert proc.returncode == 0
    level = tmp_path / "q.toml"
    level.write_text('[level]\ngame = "quitter"\n')
    proc, _ = game("validate", level, env=env)
    assert proc.returncode == 2 and "game plugin 'quitter'" in proc.line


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


# -- 8. one check path ---------------------------------------------------------------------
def test_height_map_errors_name_the_field_and_line_in_every_command(tmp_path):
    from game.core.errors import UserError
    from game.editor.model import EditorModel

    (tmp_path / "bad.png").write_bytes(heightmap_png(2000)[:40])  # 2000 a side: too big
    level = tmp_path / "h.toml"
    level.write_text('[level]\ngame = "troll"\n[[objects]]\nkind = "avatar"\n'
                     '[[objects]]\nkind = "terrain"\nheightmap = "bad.png"\n')
    _, issues = check_file(level)
    assert issues[0].loc == "objects[1].heightmap" and issues[0].line == 7
    for command in ("validate", "simulate"):
        proc, _ = game(command, level, *(["--ticks", 1] if command == "simulate" else []))
        assert proc.line == f"error: {issues[0]}"
    with pytest.raises(UserError) as exc:
        EditorModel(level)
    assert str(exc.value) == str(issues[0])


def test_the_editor_refuses_a_bad_model_as_validate_does(tmp_path):
    from game.core.errors import UserError
    from game.editor.model import EditorModel

    data = (ROOT / "assets" / "models" / "troll.md2").read_bytes()
    (tmp_path / "cut.md2").write_bytes(data[: len(data) // 2])
    level = tmp_path / "m.toml"
    level.write_text('[level]\ngame = "troll"\n[[objects]]\nkind = "avatar"\n'
                     '[[objects]]\nkind = "troll"\nmodel = "cut.md2"\n')
    _, issues = check_file(level)
    assert issues and issues[0].loc == "objects[1].model"
    with pytest.raises(UserError, match="objects\\[1\\].model"):
        EditorModel(level)


def test_lines_are_counted_at_newlines_only(tmp_path):
    text = ('[level]\ngame = "space"\n# a comment with \u2028 and \u0085 in it\n'
            '[[objects]]\nkind = "planet"\nradius = -3\n')
    _, issues = check_text(text, tmp_path / "l.toml")
    assert issues[0].line == 6


# -- 7. the editor never loses work ---------------------------------------------------------
NESTED = "[" * 330 + "]" * 330  # under the 1000 characters a typed value may have


def test_a_deeply_nested_typed_value_is_a_message_and_the_edits_stay(tmp_path):
    import pygame

    from game.editor.app import EditorApp

    level = tmp_path / "l.toml"
    level.write_text((ROOT / "levels" / "space" / "level1.toml").read_text())
    from game.editor.model import EditorModel

    model = EditorModel(level)
    pygame.font.init()
    app = EditorApp(model, pygame.Surface((900, 600)))
    ship = [p.kind for p in model.level.objects].index("ship")
    model.move_to(ship, 12.0, 34.0)  # an unsaved edit
    edited = model.text()
    for value in (NESTED, "[" * 900, "9" * 999, "{a = " * 150 + "1" + "}" * 150):
        assert not app.attempt(model.set_param_text, ship, "speed", value)
        assert app.message_is_error and app.message.isprintable()
        assert model.text() == edited and model.dirty
    app.draw()

    def broken(*_):
        raise KeyError("radius")  # any bug met by one edit

    assert not app.attempt(broken)
    assert "KeyError" in app.message and model.text() == edited


def test_an_unexpected_error_keeps_a_recovery_copy_that_the_next_edit_opens(tmp_path,
                                                                          monkeypatch,
                                                                          capsys):
    from game.editor import app as editor_app
    from game.editor.model import EditorModel, recovery_path

    level = tmp_path / "l.toml"
    saved = (ROOT / "levels" / "space" / "level1.toml").read_text()
    level.write_text(saved)
    model = EditorModel(level, recover=True)

    def crash(self, clock_fps=60, stop=None):
        self.model.move_to([p.kind for p in model.level.objects].index("ship"), 5.0, 6.0)
        raise RuntimeError("a bug")

    monkeypatch.setattr(editor_app.EditorApp, "run", crash)
    with pytest.raises(RuntimeError):
        editor_app.main(model)
    edited = model.text()
    copy = recovery_path(level)
    assert copy.name == ".l.toml.recover" and copy.read_text() == edited
    assert level.read_text() == saved
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and ".l.toml.recover" in err[0]
    again = EditorModel(level, recover=True)  # what `edit` opens next
    assert again.text() == edited and again.dirty and again.recovered == copy
    again.undo()  # back to the file as saved
    assert again.text() == saved
    again.redo()
    again.save()
    assert level.read_text() == edited and not copy.exists()


def test_undo_keeps_differences_not_copies_of_the_level(tmp_path):
    from game.editor import model as editor
    from game.editor.model import EditorModel, Step

    level = tmp_path / "big.toml"
    level.write_text(crowd_level("space", "planet", 2000))
    model = EditorModel(level)
    text = model.text()
    for i in range(20):
        model.move_to(100 + i, float(i), 1.0)
    held = sum(step.size for step in model.undo_stack)
    assert held < 20 * 200 < len(text)  # each step holds what it changed
    while model.undo():
        pass
    assert model.text() == text
    steps = [Step(0, "x" * (30 * 1024 * 1024), "", None) for _ in range(5)]
    editor._trim(steps)
    assert sum(s.size for s in steps) <= editor.MAX_UNDO_BYTES and len(steps) == 3


def test_one_object_edits_give_what_checking_the_whole_level_gives(tmp_path):
    import random

    from game.core.level import parse_level
    from game.editor.model import EditorModel

    level = tmp_path / "l.toml"
    level.write_text((ROOT / "levels" / "space" / "level3.toml").read_text()
                     + "".join(f'[[objects]]\nkind = "planet"\nname = "extra{i}"\n'
                               f"position = [{i * 9.0}, 40.0, 0.0]\n" for i in range(30)))
    model = EditorModel(level)
    rng = random.Random(5)
    for _ in range(40):
        movable = [i for i in range(len(model.level.objects)) if model.movable(i)]
        i = rng.choice(movable)
        action = rng.choice(("move", "radius", "name", "undo", "redo", "add", "delete"))
        if action == "move":
            try:
                model.move_to(i, rng.uniform(-50, 50), rng.uniform(-50, 50))
            except Exception:
                pass
        elif action == "radius" and "radius" in type(model.params(i)).model_fields:
            model.set_param_text(i, "radius", str(round(rng.uniform(0.5, 5), 2)))
        elif action == "name":
            try:
                model.set_param_text(i, "name", rng.choice(['"extra3"', '"fresh"', "none"]))
            except Exception:
                pass
        elif action == "add":
            model.add(rng.choice(("planet", "ship", "emitter")), rng.uniform(-50, 50), 3.0)
        elif action == "delete":
            try:
                model.delete(rng.randrange(len(model.level.objects)))
            except Exception:  # one another object names: refused
                pass
        else:
            getattr(model, action)()
        whole = parse_level(model.text(), level, rules=False)
        assert model.level == whole
        full = whole.build(setup=not whole.unmet).level_objects
        assert [(o.position.x, o.position.y, o.radius) for o in model.world_objects()] == \
            [(o.position.x, o.position.y, o.radius) for o in full]
