"""The end of a level in the play window: its score, the best results, the result menus.

:class:`PlayerResults` is the half of :class:`game.ui.player.Player` that scores a
run (``GameSpec.score`` through :func:`game.ui.progress.level_score`), saves the
bests when the outcome is decided, and opens the result or the ending menu.
"""

from __future__ import annotations

from game.ui import screens
from game.ui.progress import format_time, kept, level_score


class PlayerResults:
    """Results methods of the Player (``self.world``, ``self.level``, ``self.progress``)."""

    def score(self) -> int:
        """This level's score so far."""
        return level_score(self.world)

    def total_score(self) -> int:
        return self.carried + self.score()

    def end_of_level(self) -> None:
        """The outcome was just decided: save the bests, then (later) the result menu."""
        world = self.world
        won = world.outcome == "won"
        score = self.score()
        beaten = []
        if self.keeps_scores():
            beaten = self.progress.record(self.level.path, score, world.time if won else None)
            problem = self.progress.save()
            if problem:
                self.say(problem)
        self.ended_at = self.time_source()
        self.end_lines = self.result_lines(won, score, beaten)

    def keeps_scores(self) -> bool:
        """Whether this run goes into the best scores: not a play-test (``--playtest``,
        the editor's temporary copies of a level)."""
        return not self.playtest and kept(self.level.path)

    def result_lines(self, won: bool, score: int, beaten: list[str]) -> list[str]:
        best = self.progress.best(self.level.path) if self.keeps_scores() else {}
        score_line = f"Score {score}"
        if "best_score" in best:
            score_line += f"   best {best['best_score']}"
        lines = [self.level_title(), score_line]
        if won:
            lines.append(f"Time {format_time(self.world.time)}" + (
                f"   best {format_time(best['best_time'])}" if "best_time" in best else ""))
        if not self.keeps_scores():
            lines.append("A play-test: best scores are not kept")
        if self.carried:
            lines.append(f"Total score {self.carried + score}")
        if beaten:
            lines.append("New best " + " and ".join(beaten) + "!")
        return lines

    def open_result(self) -> None:
        won = self.world.outcome == "won"
        if won and not self.level.header.next:
            lines = [f"{screens.game_title(self.world.game)} complete",
                     f"Total score {self.total_score()}"]
            for name, s in [*self.chain_scores, (self.level_title(), self.score())]:
                lines.append(f"{name}: {s}")
            self.push(screens.ending(self, lines))
        else:
            self.push(screens.result(self, won, self.end_lines))
