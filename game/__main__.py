"""``python -m game``: the command-line entry point."""

from game.cli import main

raise SystemExit(main())
