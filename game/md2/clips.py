"""Clips: runs of consecutive frames whose names share a stem.

The stem of a frame name is the name lowercased with trailing digits, spaces and
underscores stripped ("Stand01" -> "stand", "run_ 3" -> "run", "pain" -> "pain").
Consecutive frames with the same stem form one clip; a stem that recurs after
another clip gets ``_2``, ``_3``, ... (so "attack1-4, run1-2, attack5-8" gives
attack, run, attack_2). A name with nothing left after stripping is stem "frame".
"""

from __future__ import annotations

import re

_TRAILING = re.compile(r"[0-9 _]+$")


def frame_stem(name: str) -> str:
    """The clip stem of one frame name."""
    stem = _TRAILING.sub("", name.strip().lower())
    return stem or "frame"


def clips_from_names(names: list[str]) -> dict[str, tuple[int, int]]:
    """Clip name -> (first frame, last frame), in file order."""
    clips: dict[str, tuple[int, int]] = {}
    seen: dict[str, int] = {}
    current, first = None, 0
    for i, name in enumerate([*names, None]):
        stem = frame_stem(name) if name is not None else None
        if stem == current:
            continue
        if current is not None:
            seen[current] = seen.get(current, 0) + 1
            label = current if seen[current] == 1 else f"{current}_{seen[current]}"
            while label in clips:  # a real name like "attack_2" already taken
                seen[current] += 1
                label = f"{current}_{seen[current]}"
            clips[label] = (first, i - 1)
        current, first = stem, i
    return clips
