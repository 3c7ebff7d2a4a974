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
    p.add_argument("level", metavar="LEVEL",
                   help="level file (TOML) or level name; make one with new-level")
    p.add_argument("--screenshot", metavar="PNG", default=None,
                   help="draw one frame into PNG and exit (no window)")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    import os

    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")  # no banner on stdout
    from game.core.errors import UserError
    from game.core.paths import in_installed_package, level_path
    from game.editor.model import EditorModel

    path = level_path(args.level)
    if not args.screenshot and in_installed_package(path):  # saves and F5 write beside it
        raise UserError(f"{args.level}: a level of the installed package ({path}); edit a "
                        f"copy instead: copy it to {path.name} here and run edit {path.name}")

    # UserError (exit 2) before any window opens; a window offers what an editor that
    # stopped on an error kept (.LEVEL.toml.recover)
    model = EditorModel(args.level, recover=not args.screenshot)
    from game.editor.app import main

    return main(model, args.screenshot)
