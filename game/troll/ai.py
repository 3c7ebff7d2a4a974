"""The troll's state machine as data: thresholds, states, transitions, and the step.

:mod:`game.troll.troll` describes what the states and measures mean; this module
holds the tables so they can be read (and tested) on their own.
"""

from __future__ import annotations

import math

from pydantic import Field, model_validator

from game.api import Model


class AIParams(Model):
    """Thresholds of the state machine (defaults are the seed's)."""

    notice_dist: float = Field(4.0, gt=0, le=1e4, description="Closer than this it reacts, m.")
    forget_dist: float = Field(6.0, gt=0, le=1e4, description="Farther than this it calms, m.")
    escape_angle: float = Field(40.0, ge=0, le=180, description="Looked at below this: flee.")
    chase_angle: float = Field(60.0, ge=0, le=180, description="Unseen above this: chase.")
    attack_dist: float = Field(1.0, gt=0, le=1e4, description="Closer than this: attack, m.")
    attack_angle: float = Field(20.0, ge=0, le=180, description="Facing within this: attack.")
    hit_dist: float = Field(1.8, gt=0, le=1e4, description="The swing reaches this far, m.")
    alert_time: float = Field(8.0, ge=0, le=600, description="After a hit it goes for the "
                              "avatar from any distance for this long, s.")
    flee_health: float = Field(0.34, ge=0, le=1, description="A hit that leaves it this "
                               "much of its health or less makes it flee, not chase.")
    windup: float = Field(0.6, ge=0, le=10, description="It squares up this long before the "
                          "first swing of an attack (the swing's hit frame comes after), s.")

    @model_validator(mode="after")
    def _forget_beyond_notice(self):
        if self.forget_dist < self.notice_dist:  # else it would flip states every tick
            raise ValueError(
                f"forget_dist ({self.forget_dist}) must be at least notice_dist "
                f"({self.notice_dist})"
            )
        return self


# state -> (move it plays, steering)
STATES = {
    "dont_care": ("stand", "idle"),
    "escape": ("run", "flee"),
    "chase": ("run", "seek"),
    "attack": ("attack", "face"),
    "dying": ("death", "none"),
}
# (from, to, conditions): every condition (measure, op, threshold name or number) holds.
# ``alerted`` is 1 for alert_time after a stone hit it (0 with no avatar left), and
# ``health_frac`` its health over its start health: a hit troll goes for the thrower from
# any distance, or flees once it is badly hurt, and calms only when the alert is over.
TRANSITIONS = (
    ("dont_care", "escape", (("alerted", ">", 0.5), ("health_frac", "<=", "flee_health"))),
    ("dont_care", "chase", (("alerted", ">", 0.5),)),
    ("dont_care", "escape", (("dist", "<", "notice_dist"), ("avatar_angle", "<", "escape_angle"))),
    ("dont_care", "chase", (("dist", "<", "notice_dist"), ("avatar_angle", ">", "chase_angle"))),
    ("escape", "dont_care", (("dist", ">", "forget_dist"), ("alerted", "<", 0.5))),
    ("chase", "escape", (("alerted", ">", 0.5), ("health_frac", "<=", "flee_health"))),
    ("chase", "dont_care", (("dist", ">", "forget_dist"), ("alerted", "<", 0.5))),
    ("chase", "attack", (("dist", "<", "attack_dist"), ("facing_angle", "<", "attack_angle"))),
    ("attack", "chase", (("swing_done", ">", 0.5), ("dist", ">=", "attack_dist"))),
)
OPS = {"<": lambda a, b: a < b, ">": lambda a, b: a > b, ">=": lambda a, b: a >= b,
       "<=": lambda a, b: a <= b}
CALM = {"alerted": 0.0, "health_frac": 1.0}  # the measures an unhurt troll has


def next_state(state: str, measures: dict, ai: AIParams) -> str:
    """The state after one decision: the first transition out of ``state`` that holds."""
    for dst, conditions in _OUT_OF.get(state, ()):
        for m, op, t in conditions:  # a loop, not all() of a generator: every troll, every step
            if not OPS[op](measures[m] if m in measures else CALM[m],
                           getattr(ai, t) if isinstance(t, str) else t):
                break
        else:
            return dst
    return state


_OUT_OF: dict[str, list] = {}  # state -> its transitions (dst, conditions), in table order
for _src, _dst, _conditions in TRANSITIONS:
    _OUT_OF.setdefault(_src, []).append((_dst, _conditions))


def angle_between(yaw: float, dx: float, dy: float) -> float:
    """Degrees between heading ``yaw`` and the direction (dx, dy); 0 for a zero vector."""
    if dx == 0.0 and dy == 0.0:
        return 0.0
    d = math.atan2(dy, dx) - yaw
    return abs(math.degrees(math.atan2(math.sin(d), math.cos(d))))


__all__ = ["OPS", "STATES", "TRANSITIONS", "AIParams", "angle_between", "next_state"]
