"""``python -m game``: the command-line entry point."""

from game.cli import console

console()
