"""Subcommands of ``python -m game``; each module has ``add_parser`` and ``run``.

Command modules import OpenGL and pygame only inside ``run``, so ``--help`` and the
headless commands stay light.
"""

from __future__ import annotations

import argparse


def integer(text: str) -> int:
    """An argparse type: an integer, else the one-line error "expected an integer, got 'x'"."""
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None
