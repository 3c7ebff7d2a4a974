"""Best scores mean something (issue 22): no "New best" for 0 points or a loss, the title
tells a level lost from one never played, play-tests never reach progress.json."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

from game.api.tools import HeadlessPlay

ROOT = Path(__file__).resolve().parents[1]
SPACE1 = ROOT / "levels" / "space" / "level1.toml"


def end(play: HeadlessPlay, outcome: str):
    """End the level: a space win by its own rules (every raider gone), else the rules
    replaced."""
    if outcome == "won" and play.world.game == "space":
        for ship in play.world.objects_of("ship"):
            ship.kill()
    else:
        play.world.rules = lambda world: outcome
    play.frames(100)
    return play.menu


def title_labels(user_dir, game: str = "space") -> list[str]:
    """The title screen's lines with ``game`` chosen."""
    from game.core.registry import games

    with HeadlessPlay(None, user_dir=user_dir, size=(640, 360)) as title:
        for _ in range(len(games())):
            if title.player.title_game == game:
                break
            title.tap("right")
        assert title.player.title_game == game
        return [item.text() for item in title.menu.items]


def test_a_lost_run_with_no_points_is_no_new_best(tmp_path):
    with HeadlessPlay("space/level1", user_dir=tmp_path) as play:
        play.frames(5)
        menu = end(play, "lost")
        assert menu.title == "Game over"
        lines = menu.text_lines()
        assert "Score 0" in lines and not any("best" in line.lower() for line in lines)
    saved = json.loads((tmp_path / "progress.json").read_text())["levels"]
    assert saved == {"space/level1.toml": {"played": 1}}


def test_a_win_with_points_is_a_new_best_and_the_title_shows_it(tmp_path):
    with HeadlessPlay("space/level1", user_dir=tmp_path) as play:
        play.frames(5)
        play.world.objects_of("avatar")[0].score = 250
        menu = end(play, "won")
        assert "New best score and time!" in menu.text_lines()
        play.world.objects_of("avatar")[0].score = 0
    labels = title_labels(tmp_path)
    first = next(label for label in labels if label.startswith("First light"))
    assert first.startswith("First light   best 250  0:0")


def test_the_title_tells_lost_from_not_played_and_lists_the_demo(tmp_path):
    (tmp_path / "progress.json").write_text(json.dumps(
        {"levels": {"space/level1.toml": {"played": 2}}}))
    labels = title_labels(tmp_path)
    assert "First light   not won yet" in labels
    assert "Crossfire   not played" in labels
    assert "Fly-by   demo" in labels


def test_play_tests_never_reach_the_best_scores(tmp_path):
    from game.ui.player import Player
    from game.ui.progress import Progress
    from game.ui.settings import Store
    from tests.render_util import FakeTime, close_player, frames

    copy = tmp_path / ".playtest-42_vatnj.toml"  # the editor's temporary copy
    shutil.copy(SPACE1, copy)
    with HeadlessPlay(copy, user_dir=tmp_path) as play:
        play.frames(3)
        play.world.objects_of("avatar")[0].score = 300
        menu = end(play, "won")
        assert "A play-test: best scores are not kept" in menu.text_lines()
    saved = tmp_path / "level.toml"
    shutil.copy(SPACE1, saved)
    clock = FakeTime()
    p = Player(saved, size=(96, 64), time_source=clock, max_fps=0, ready_seconds=0.0,
               store=Store.load(tmp_path / "settings.toml"), screenshots=tmp_path,
               progress=Progress.load(tmp_path / "progress.json"), playtest=True)
    p.fake_time = clock
    try:
        frames(p, 3)
        p.world.objects_of("avatar")[0].score = 300
        p.world.rules = lambda world: "won"
        frames(p, 100)
        assert p.menu.title == "You won"
    finally:
        close_player(p)
    assert not (tmp_path / "progress.json").exists()
