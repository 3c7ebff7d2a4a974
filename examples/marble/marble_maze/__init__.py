"""Marble maze: tilt the board to roll a marble past holes, collect every gem, reach the goal.

A game for retro3d that lives outside it: this package registers :data:`SPEC` under
the entry-point group ``retro3d.games`` (see ``pyproject.toml``), so once it is
installed ``python -m game`` validates, simulates, renders and plays levels that say
``[level] game = "marble"``. It uses only the public API, ``game.api``.

Rules: the level is won when the marble rolls into an open goal (a goal opens once
every gem is collected) and lost when the marble has no lives left or, with a
``time_limit``, when time runs out.

The spec declares everything the player side asks of a game: a title, the levels
that ship in the package (``marble/level1``, ``marble/level2`` once installed), the
score, the controls the options menu rebinds, the music and the editor's palette.
"""

from __future__ import annotations

from pathlib import Path

from pydantic import Field
from pyglm import glm

from game.api import (
    Action,
    Color,
    Controls,
    Direction,
    GameSpec,
    Light,
    Model,
    RenderSettings,
    Seconds,
)
from marble_maze.bumper import Bumper
from marble_maze.floor import Floor
from marble_maze.gem import Gem
from marble_maze.goal import Goal
from marble_maze.hole import Hole
from marble_maze.marble import Marble
from marble_maze.pilot import OBSERVATION, pilot
from marble_maze.wall import Wall

ASSETS = Path(__file__).resolve().parent / "assets"  # textures/, meshes/, sounds/
LEVELS = Path(__file__).resolve().parent / "levels"  # the shipped levels, in the wheel too


class MarbleSettings(Model):
    """The ``[settings]`` table of a marble level."""

    gravity: float = Field(9.81, gt=0, le=100, description="Pull of gravity, m/s^2.")
    time_limit: Seconds = Field(0.0, description="Seconds to finish in; 0: no limit.")
    background: Color = Field((0.07, 0.09, 0.15), description="Colour behind the board.")
    ambient: Color = Field((0.35, 0.35, 0.4), description="Ambient light colour.")
    sun: Direction = Field((0.4, -0.5, 1.0), description="Direction toward the light.")


class MarbleRules:
    """``world.rules``: won in an open goal, lost out of lives or out of time."""

    def __init__(self, marble, time_limit: float):
        self.marble = marble
        self.time_limit = time_limit  # s; 0: none

    def time_left(self, world) -> float | None:
        """Seconds left, or None without a limit."""
        return max(0.0, self.time_limit - world.time) if self.time_limit else None

    def __call__(self, world) -> str:
        if any(goal.reached for goal in world.objects_of("goal")):
            return "won"
        if self.marble.lives <= 0 or self.time_left(world) == 0.0:
            return "lost"
        return "running"


def setup(world, settings: MarbleSettings, by_name: dict) -> None:
    """Give the marble the level's gravity and the view; light the board."""
    marbles = world.objects_of("marble")
    if len(marbles) != 1:  # check() reports it with its line; this guards a direct build
        raise ValueError(f"expected exactly one marble, found {len(marbles)}")
    marble = marbles[0]
    marble.gravity = settings.gravity
    world.viewer = marble
    world.rules = MarbleRules(marble, settings.time_limit)
    world.settings = RenderSettings(
        clear_color=settings.background,
        ambient=settings.ambient,
        lights=[Light(glm.vec3(settings.sun), (0.9, 0.88, 0.8), directional=True)],
    )


def check(params: list, report) -> None:
    """Rules a level must follow beyond its keys: one marble on a floor, a goal.

    ``params`` are the level's validated object tables in file order; ``report(loc,
    message)`` records a problem that ``validate`` prints with its line.
    """
    objects = list(enumerate(params))
    marbles = [(i, p) for i, p in objects if p.kind == "marble"]
    floors = [Floor(p) for _, p in objects if p.kind == "floor"]
    if len(marbles) != 1:
        report(("objects",), f"expected exactly one marble, found {len(marbles)}")
    if not any(p.kind == "goal" for _, p in objects):
        report(("objects",), "expected a goal (a level without one cannot be won)")
    for i, p in objects:
        if p.kind in ("marble", "goal", "gem") and not any(f.under(*p.position) for f in floors):
            report(("objects", i, "position"), f"the {p.kind} is not over any floor")


SOUNDS = {"collected": "pickup", "bumped": "bump", "fell": "fall", "reached": "win"}
HUD = (0.95, 0.95, 0.85, 1.0)  # colour of the HUD text
WARN = (1.0, 0.45, 0.3, 1.0)  # colour of the HUD text that needs attention


def hud(world, renderer) -> None:
    """Gems left and score on the left, lives on the right, time left, what the goal needs.

    ``renderer.size`` is the window in pixels, so the lives sit at its right edge and
    the hint at the bottom whatever the window's size.
    """
    rules = world.rules if isinstance(world.rules, MarbleRules) else None
    if rules is None:
        return
    width, height = renderer.size
    marble = rules.marble
    gems = len(world.objects_of("gem"))
    renderer.hud_text(16, 12, f"GEMS LEFT {gems}   SCORE {marble.score}", HUD, 22)
    lives = f"LIVES {max(marble.lives, 0)}"
    renderer.hud_text(width - 16 - renderer.hud_text_size(lives, 22)[0], 12, lives,
                      WARN if marble.lives == 1 else HUD, 22)
    left = rules.time_left(world)
    if left is not None:
        renderer.hud_text(16, 40, f"TIME {left:5.1f}", WARN if left < 10 else HUD, 22)
    if gems and world.outcome == "running":
        hint = "collect every gem to open the goal"
        renderer.hud_text((width - renderer.hud_text_size(hint, 16)[0]) // 2, height - 28,
                          hint, HUD, 16)


def score(world) -> int:
    """The level's score: the gems' values the marble has collected."""
    rules = world.rules if isinstance(world.rules, MarbleRules) else None
    return rules.marble.score if rules is not None else 0


# The marble reads each action's first key (and the left stick as move_x, move_y);
# the options menu rebinds them, and the play loop maps the player's keys onto these.
CONTROLS = Controls(
    actions=(Action("up", "Tilt forward", ("up", "w")),
             Action("down", "Tilt back", ("down", "s")),
             Action("left", "Tilt left", ("left", "a")),
             Action("right", "Tilt right", ("right", "d"))),
    axes=("move_x", "move_y"),
)


SPEC = GameSpec(
    name="marble",
    kinds={cls.kind: cls for cls in (Marble, Floor, Wall, Hole, Gem, Goal, Bumper)},
    settings=MarbleSettings,
    setup=setup,
    hud=hud,
    sounds=SOUNDS,
    assets=ASSETS,
    check=check,
    description="Tilt the board to roll a marble past holes to the goal.",
    title="Marble maze",
    levels=LEVELS,
    score=score,
    controls=CONTROLS,
    music="theme",  # marble_maze/assets/sounds/theme.wav, made by assetgen.py
    palette=("marble", "floor", "wall", "hole", "gem", "goal", "bumper"),
    bots={"pilot": pilot},
    observation=OBSERVATION,
)
