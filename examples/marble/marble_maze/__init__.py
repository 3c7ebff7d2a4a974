"""Marble maze: tilt the board to roll a marble past holes, collect every gem, reach the goal.

A game for retro3d that lives outside it: this package registers :data:`SPEC` under
the entry-point group ``retro3d.games`` (see ``pyproject.toml``), so once it is
installed ``python -m game`` validates, simulates, renders and plays levels that say
``[level] game = "marble"``. It uses only the public API, ``game.api``.

Rules: the level is won when the marble rolls into an open goal (a goal opens once
every gem is collected) and lost when the marble has no lives left or, with a
``time_limit``, when time runs out.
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
    """Gems left, score, lives, time left, and what the goal needs."""
    rules = world.rules if isinstance(world.rules, MarbleRules) else None
    if rules is None:
        return
    marble = rules.marble
    gems = len(world.objects_of("gem"))
    renderer.hud_text(16, 12, f"GEMS LEFT {gems}   SCORE {marble.score}", HUD, 22)
    renderer.hud_text(16, 40, f"LIVES {max(marble.lives, 0)}", WARN if marble.lives == 1
                      else HUD, 22)
    y = 68  # pixels from the top: the next free line
    left = rules.time_left(world)
    if left is not None:
        renderer.hud_text(16, y, f"TIME {left:5.1f}", WARN if left < 10 else HUD, 22)
        y += 28
    if gems and world.outcome == "running":
        renderer.hud_text(16, y, "collect every gem to open the goal", HUD, 16)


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
    controls=Controls(actions=(Action("tilt_up", "Tilt up", ("up", "w")),
                               Action("tilt_down", "Tilt down", ("down", "s")),
                               Action("tilt_left", "Tilt left", ("left", "a")),
                               Action("tilt_right", "Tilt right", ("right", "d"))),
                      axes=("move_x", "move_y")),
    bots={"pilot": pilot}, observation=OBSERVATION,
)
