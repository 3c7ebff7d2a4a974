"""The figure of a sweep: outcome shares and time to the outcome, per level (matplotlib).

matplotlib is an optional extra (``sweep``); it draws off screen (the Agg backend),
and the PNG is written atomically.
"""

from __future__ import annotations

import os
from pathlib import Path

from game.core.errors import UserError

COLORS = {"won": "#3a9a4a", "lost": "#c8433a", "running": "#9a9aa6", "error": "#e0a030"}
LABELS = {"won": "won", "lost": "lost", "running": "unfinished", "error": "error"}
TICK_RATE = 60  # ticks per second of game time


def plot(rows: list[dict], out: str | os.PathLike, title: str = "") -> Path:
    """Draw the rows' levels into the PNG ``out``: bars of outcome shares, and the time
    to each won or lost run's outcome (a dot a run, a box of the quartiles)."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise UserError("--plot: needs matplotlib (python -m pip install "
                        "'retro3d[sweep]')") from None
    from game.sweep import level_table

    table = level_table(rows)
    levels = [e["level"] for e in table]
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 1.2 + 0.55 * len(levels)),
                                      sharey=True, gridspec_kw={"width_ratios": [1, 1.4]})
    ys = list(range(len(levels)))[::-1]  # the first level on top
    start = [0.0] * len(levels)
    for outcome in ("won", "lost", "running", "error"):
        share = [100.0 * e[outcome] / e["runs"] for e in table]
        if any(share):
            left.barh(ys, share, left=start, color=COLORS[outcome], label=LABELS[outcome])
        start = [a + b for a, b in zip(start, share, strict=True)]
    left.set_xlim(0, 100)
    left.set_xlabel("runs, %")
    left.set_yticks(ys, levels)
    left.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=4, frameon=False,
                fontsize="small")
    for y, level in zip(ys, levels, strict=True):
        for outcome in ("won", "lost"):
            secs = [r["ticks"] / TICK_RATE for r in rows
                    if r["level"] == level and r["outcome"] == outcome]
            if not secs:
                continue
            at = y + (0.15 if outcome == "won" else -0.15)
            right.boxplot([secs], positions=[at], orientation="horizontal", widths=0.22,
                          showfliers=False, manage_ticks=False, medianprops={"color": "black"})
            jitter = [at + 0.08 * (((i * 7919) % 11) / 10 - 0.5) for i in range(len(secs))]
            right.scatter(secs, jitter, s=9, color=COLORS[outcome], alpha=0.7, zorder=3)
    left.set_ylim(-0.6, len(levels) - 0.4)
    right.set_xlabel("game time to the outcome, s (upper row won, lower lost)")
    right.set_xlim(left=0)
    right.grid(axis="x", alpha=0.3)
    n = sum(e["runs"] for e in table)
    fig.suptitle(title or f"sweep: {n} runs", fontsize="medium")
    fig.tight_layout()
    import io

    from game.core.files import atomic_write_bytes

    out = Path(out)
    buf = io.BytesIO()
    try:
        fig.savefig(buf, format="png", dpi=110)
    finally:
        plt.close(fig)
    try:
        atomic_write_bytes(out, buf.getvalue())
    except OSError as exc:
        raise UserError(f"{out}: cannot write the plot ({exc.strerror})") from None
    return out
