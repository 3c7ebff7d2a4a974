"""The end of a level in the play window: its score, the best results, the result menus.

:class:`PlayerResults` is the half of :class:`game.ui.player.Player` that scores a
run (``GameSpec.score`` through :func:`game.ui.progress.level_score`), saves the
bests when the outcome is decided, and opens the result or the ending menu.
"""

from __future__ import annotations

from game.ui import screens
from game.ui.progress import format_time, level_score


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
        beaten = self.progress.record(self.level.path, score, world.time if won else None)
        problem = self.progress.save()
        if problem:
            self.say(problem)
        self.ended_at = self.time_source()
        self.end_lines = self.result_lines(won, score, beaten)

    def result_lines(self, won: bool, score: int, beaten: list[str]) -> list[str]:
        best = self.progress.best(self.level.path)
        lines = [self.level_title(), f"Score {score}   best {best.get('best_score', score)}"]
        if won:
            lines.append(f"Time {format_time(self.world.time)}   best "
                         f"{format_time(best.get('best_time', self.world.time))}")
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
