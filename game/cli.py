"""The command line: ``python -m game [COMMAND] ...``; no command means ``play``."""

from __future__ import annotations

import argparse
import importlib
import sys

HELP = ("-h", "--help")

# The explicit list of subcommand modules under game.commands, in help order.
COMMANDS = ["simulate", "play", "render", "bench", "assets", "inspect"]
COMMANDS += ["sweep"]  # bots over seeds, at scale
COMMANDS += ["levels", "validate", "new_level", "docs", "edit"]  # levels and the editor
COMMANDS += ["games"]  # the installed games (plugins)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m game",
        description="retro3d: a retro 3D game framework and its two games.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMANDS:
        importlib.import_module(f"game.commands.{name}").add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Parse, dispatch, and turn a UserError into one line on stderr and exit 2."""
    from game.core.errors import UserError
    from game.core.paths import packaged_level

    argv = sys.argv[1:] if argv is None else list(argv)
    parser = build_parser()
    # No command means play: ``python -m game``, ``python -m game LEVEL --record F``.
    # A mistyped command still gets argparse's "invalid choice" message.
    first = argv[0] if argv else ""
    if "play" in COMMANDS and (
        not argv or first.endswith(".toml") or (first.startswith("-") and first not in HELP)
        or (first not in COMMANDS and packaged_level(first) is not None)  # `space/level2`
    ):
        argv = ["play", *argv]
    args = parser.parse_args(argv)
    if not getattr(args, "run", None):
        parser.print_help()
        return 2
    try:
        return int(args.run(args) or 0)
    except UserError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:  # `... | head` closed the pipe: stop quietly, as Unix tools do
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # no error at exit
        return 141
