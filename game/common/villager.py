"""The built-in figure: a villager (the seed's Pman), its parts and its three clips.

Plain data in the level-file form of ``game.common.figure`` (a figure without
``parts`` is this one). Lengths in metres, at scale 1 a person 1.8 m tall standing
with the ankles ``ANKLE`` above the ground; the figure faces +X, +Y is its left.

Angles follow the figure's convention: about y (pitch) a positive angle swings a
hanging limb backward, a negative one forward; about x (roll) a negative angle lifts
the right arm out to the side. The walk is a sum of sines sampled at ``WALK_KEYS``
keys per cycle: thighs swing +-``THIGH_SWING`` degrees in opposite phase, each knee
bends while its leg swings through, the arms swing against the legs.
"""

from __future__ import annotations

import math

ANKLE = 0.07  # m, the ankle joint above the sole
HIP = 0.95  # m, the hip joint above the ground at rest
SKIN = (0.93, 0.76, 0.62)
SHIRT = (0.72, 0.28, 0.2)
TROUSERS = (0.3, 0.32, 0.45)
BOOTS = (0.3, 0.2, 0.12)
HAT = (0.55, 0.45, 0.22)

LEG = 0.42  # m, thigh and shin each
UPPER_ARM = 0.29  # m
FOREARM = 0.25  # m


def _limb(name, parent, joint, length, width, color, tip=None):
    return {"name": name, "parent": parent, "joint": joint, "shape": "cylinder",
            "size": (width, width, length), "center": (0.0, 0.0, -length / 2),
            "tip": tip or (0.0, 0.0, -length), "color": color}


PARTS = [
    {"name": "pelvis", "joint": (0.0, 0.0, HIP), "shape": "box", "size": (0.2, 0.32, 0.16),
     "center": (0.0, 0.0, 0.0), "tip": (0.0, 0.0, 0.08), "color": TROUSERS},
    {"name": "chest", "parent": "pelvis", "joint": (0.0, 0.0, 0.08), "shape": "box",
     "size": (0.22, 0.4, 0.5), "center": (0.0, 0.0, 0.26), "tip": (0.0, 0.0, 0.52),
     "color": SHIRT},
    {"name": "head", "parent": "chest", "joint": (0.0, 0.0, 0.55), "shape": "sphere",
     "size": (0.21, 0.19, 0.25), "center": (0.0, 0.0, 0.12), "tip": (0.0, 0.0, 0.25),
     "color": SKIN},
    {"name": "hat", "parent": "head", "joint": (0.0, 0.0, 0.2), "shape": "cylinder",
     "size": (0.34, 0.34, 0.04), "center": (0.0, 0.0, 0.0), "tip": (0.0, 0.0, 0.02),
     "color": HAT},
    {"name": "crown", "parent": "hat", "joint": (0.0, 0.0, 0.02), "shape": "cylinder",
     "size": (0.2, 0.2, 0.12), "center": (0.0, 0.0, 0.06), "tip": (0.0, 0.0, 0.12),
     "color": HAT},
    _limb("r_upper_arm", "chest", (0.0, -0.25, 0.46), UPPER_ARM, 0.09, SHIRT),
    _limb("r_forearm", "r_upper_arm", (0.0, 0.0, -UPPER_ARM), FOREARM, 0.075, SKIN),
    {"name": "r_hand", "parent": "r_forearm", "joint": (0.0, 0.0, -FOREARM),
     "shape": "sphere", "size": (0.1, 0.06, 0.12), "center": (0.0, 0.0, -0.05),
     "tip": (0.0, 0.0, -0.1), "color": SKIN},
    _limb("l_upper_arm", "chest", (0.0, 0.25, 0.46), UPPER_ARM, 0.09, SHIRT),
    _limb("l_forearm", "l_upper_arm", (0.0, 0.0, -UPPER_ARM), FOREARM, 0.075, SKIN),
    {"name": "l_hand", "parent": "l_forearm", "joint": (0.0, 0.0, -FOREARM),
     "shape": "sphere", "size": (0.1, 0.06, 0.12), "center": (0.0, 0.0, -0.05),
     "tip": (0.0, 0.0, -0.1), "color": SKIN},
    _limb("r_thigh", "pelvis", (0.0, -0.1, -0.04), LEG, 0.13, TROUSERS),
    _limb("r_shin", "r_thigh", (0.0, 0.0, -LEG), LEG, 0.1, TROUSERS),
    {"name": "r_foot", "parent": "r_shin", "joint": (0.0, 0.0, -LEG), "shape": "box",
     "size": (0.24, 0.1, 0.07), "center": (0.06, 0.0, -ANKLE / 2),
     "tip": (0.15, 0.0, -ANKLE), "color": BOOTS},
    _limb("l_thigh", "pelvis", (0.0, 0.1, -0.04), LEG, 0.13, TROUSERS),
    _limb("l_shin", "l_thigh", (0.0, 0.0, -LEG), LEG, 0.1, TROUSERS),
    {"name": "l_foot", "parent": "l_shin", "joint": (0.0, 0.0, -LEG), "shape": "box",
     "size": (0.24, 0.1, 0.07), "center": (0.06, 0.0, -ANKLE / 2),
     "tip": (0.15, 0.0, -ANKLE), "color": BOOTS},
]
LEGS = [("l_thigh", "l_shin"), ("r_thigh", "r_shin")]  # (thigh, shin) chains planted by IK
ARM = ["chest", "r_upper_arm", "r_forearm"]  # the reaching chain: spine, shoulder, elbow
ARM_LIMITS_DEG = {"chest": 25.0}  # the spine only leans into a reach

WALK_SECONDS = 1.1  # s per cycle (two steps)
WALK_SPEED = 1.3  # m/s the stride is made for
WALK_KEYS = 8  # keys per cycle
THIGH_SWING = 24.0  # degrees either way


def _walk_track(fn):
    keys = []
    for k in range(WALK_KEYS):
        phase = 2.0 * math.pi * k / WALK_KEYS
        keys.append({"time": round(WALK_SECONDS * k / WALK_KEYS, 6),
                     "angles_deg": tuple(round(a, 3) for a in fn(phase))})
    return keys


def _knee(phase: float) -> float:
    """Bent most while the leg swings forward (the second half of its cycle)."""
    return 6.0 + 50.0 * max(0.0, math.sin(phase - math.pi)) ** 1.5


WALK = {
    "name": "walk", "duration": WALK_SECONDS, "loop": True, "speed": WALK_SPEED,
    "tracks": [
        # the right thigh is forward at phase 0 and back at pi; the left the other way
        {"part": "r_thigh", "keys": _walk_track(lambda p: (0, -THIGH_SWING * math.cos(p), 0))},
        {"part": "l_thigh", "keys": _walk_track(lambda p: (0, THIGH_SWING * math.cos(p), 0))},
        {"part": "r_shin", "keys": _walk_track(lambda p: (0, _knee(p), 0))},
        {"part": "l_shin", "keys": _walk_track(lambda p: (0, _knee(p + math.pi), 0))},
        {"part": "r_upper_arm", "keys": _walk_track(lambda p: (-4, 18 * math.cos(p), 0))},
        {"part": "l_upper_arm", "keys": _walk_track(lambda p: (4, -18 * math.cos(p), 0))},
        {"part": "r_forearm", "keys": _walk_track(lambda p: (0, -18 - 8 * math.cos(p), 0))},
        {"part": "l_forearm", "keys": _walk_track(lambda p: (0, -18 + 8 * math.cos(p), 0))},
        {"part": "chest", "keys": _walk_track(lambda p: (0, -4, 5 * math.cos(p)))},
        {"part": "head", "keys": _walk_track(lambda p: (0, 2, -4 * math.cos(p)))},
    ],
}

WAVE = {
    "name": "wave", "duration": 1.0, "loop": True,
    "tracks": [
        # the right arm up and out, the forearm swinging side to side over the head
        {"part": "r_upper_arm", "keys": [{"time": 0.0, "angles_deg": (-150, -10, 0)}]},
        {"part": "r_forearm", "keys": [{"time": 0.0, "angles_deg": (35, -10, 0)},
                                       {"time": 0.5, "angles_deg": (-25, -10, 0)}]},
        {"part": "r_hand", "keys": [{"time": 0.0, "angles_deg": (10, 0, 0)},
                                    {"time": 0.5, "angles_deg": (-10, 0, 0)}]},
        {"part": "l_upper_arm", "keys": [{"time": 0.0, "angles_deg": (6, 0, 0)}]},
        {"part": "l_forearm", "keys": [{"time": 0.0, "angles_deg": (0, -12, 0)}]},
        {"part": "head", "keys": [{"time": 0.0, "angles_deg": (-6, -4, 0)},
                                  {"time": 0.5, "angles_deg": (-2, -4, 0)}]},
        {"part": "chest", "keys": [{"time": 0.0, "angles_deg": (-3, 0, 0)}]},
    ],
}

IDLE = {
    "name": "idle", "duration": 4.0, "loop": True,
    "tracks": [
        {"part": "chest", "keys": [{"time": 0.0, "angles_deg": (0, 0, 0)},
                                   {"time": 2.0, "angles_deg": (0, 2.5, 0)}]},
        {"part": "head", "keys": [{"time": 0.0, "angles_deg": (0, 0, -12)},
                                  {"time": 1.5, "angles_deg": (0, -3, 0)},
                                  {"time": 2.5, "angles_deg": (0, 0, 12)}]},
        {"part": "r_upper_arm", "keys": [{"time": 0.0, "angles_deg": (-5, 0, 0)}]},
        {"part": "l_upper_arm", "keys": [{"time": 0.0, "angles_deg": (5, 0, 0)}]},
        {"part": "r_forearm", "keys": [{"time": 0.0, "angles_deg": (0, -12, 0)},
                                       {"time": 2.0, "angles_deg": (0, -16, 0)}]},
        {"part": "l_forearm", "keys": [{"time": 0.0, "angles_deg": (0, -12, 0)},
                                       {"time": 2.0, "angles_deg": (0, -16, 0)}]},
        {"part": "r_shin", "keys": [{"time": 0.0, "angles_deg": (0, 4, 0)}]},
        {"part": "l_shin", "keys": [{"time": 0.0, "angles_deg": (0, 4, 0)}]},
    ],
}

CLIPS = [IDLE, WALK, WAVE]
