"""Subcommands of ``python -m game``; each module has ``add_parser`` and ``run``.

Command modules import OpenGL and pygame only inside ``run``, so ``--help`` and the
headless commands stay light.
"""
