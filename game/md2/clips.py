"""Clips: runs of consecutive frames whose names share a stem.

The stem of a frame name is the name lowercased, with control characters dropped and
trailing digits, whitespace and underscores stripped ("Stand01" -> "stand", "run_ 3"
-> "run", "run\\t01" -> "run", "pain" -> "pain"). Consecutive frames with the same
stem form one clip; a stem that recurs after another clip gets ``_2``, ``_3``, ...
(so "attack1-4, run1-2, attack5-8" gives attack, run, attack_2). A name with nothing
left after stripping is stem "frame".

Quake 2 numbers the variants of one action in its frame names: ``pain101..pain104``,
``pain201..pain204``, ``death101..death106``, ``death201``... Within one stem a clip
also ends where the frame number starts again (it does not grow) or jumps to another
hundred, so those give ``pain``, ``pain_2``, ``pain_3`` rather than one clip playing
every variant in a row.
"""

from __future__ import annotations

import re

_TRAILING = re.compile(r"[0-9\s_]+$")
_NUMBER = re.compile(r"([0-9]+)[\s_]*$")


def _printable(name: str) -> str:
    return "".join(c for c in name if c.isprintable())


def frame_stem(name: str) -> str:
    """The clip stem of one frame name."""
    stem = _TRAILING.sub("", _printable(name).strip().lower())
    return stem or "frame"


def frame_number(name: str) -> int | None:
    """The number a frame name ends with ("pain103" -> 103), or None."""
    m = _NUMBER.search(_printable(name))
    return int(m.group(1)) if m else None


def _continues(prev: int | None, new: int | None) -> bool:
    """Does a frame numbered ``new`` continue the clip whose last frame was ``prev``?"""
    if prev is None or new is None or new == prev + 1:
        return True
    return new > prev and new // 100 == prev // 100


def clips_from_names(names: list[str]) -> dict[str, tuple[int, int]]:
    """Clip name -> (first frame, last frame), in file order."""
    clips: dict[str, tuple[int, int]] = {}
    seen: dict[str, int] = {}
    current, first, number = None, 0, None
    for i, name in enumerate([*names, None]):
        stem = frame_stem(name) if name is not None else None
        new = frame_number(name) if name is not None else None
        if stem == current and _continues(number, new):
            number = new
            continue
        if current is not None:
            seen[current] = seen.get(current, 0) + 1
            label = current if seen[current] == 1 else f"{current}_{seen[current]}"
            while label in clips:  # a real name like "attack_2" already taken
                seen[current] += 1
                label = f"{current}_{seen[current]}"
            clips[label] = (first, i - 1)
        current, first, number = stem, i, new
    return clips


# Names Quake 2 models give their actions, with the spellings id's own models use
# ("attak" in many monsters, "death1" for the first of several deaths), per action.
QUAKE2_NAMES: dict[str, tuple[str, ...]] = {
    "stand": ("stand", "idle", "crstnd"),
    "run": ("run", "walk", "crwalk"),
    "attack": ("attack", "attak", "atack", "attack1", "attak1", "melee", "crattak", "crattack"),
    "pain": ("pain", "pain1", "pain_1", "paina", "pain2", "pain3", "crpain"),
    "death": ("death", "death1", "death_1", "deatha", "die", "death2", "death3", "crdeath"),
    "jump": ("jump",),
}


def find_clip(clips, action: str) -> str | None:
    """The first clip of the model named like ``action`` in :data:`QUAKE2_NAMES`."""
    return next((c for c in QUAKE2_NAMES.get(action, (action,)) if c in clips), None)
