"""``edit``: the top-down level editor (pygame 2D, no OpenGL)."""

from __future__ import annotations

import argparse


def add_parser(sub) -> None:
    p = sub.add_parser(
        "edit",
        help="edit a level in a top-down 2D editor",
        description="Open LEVEL in the level editor: pan and zoom, pick, drag, add and delete "
        "objects, edit numbers and spline paths, undo and redo, save (atomic, comments kept). "
        "An invalid level is refused with the same message as validate.",
    )
    p.add_argument("level", help="level file (TOML); make one with new-level")
    p.add_argument("--screenshot", metavar="PNG", default=None,
                   help="draw one frame into PNG and exit (no window)")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    import os

    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")  # no banner on stdout
    from game.editor.model import EditorModel

    # UserError (exit 2) before any window opens; a window offers what an editor that
    # stopped on an error kept (.LEVEL.toml.recover)
    model = EditorModel(args.level, recover=not args.screenshot)
    from game.editor.app import main

    return main(model, args.screenshot)
