"""Build hook: the wheel carries the top-level assets/ and levels/ as package data.

The repository keeps them at its top level (the layout players and level authors
see); a wheel has no top level, so the build copies both into ``game/_data``, where
``game.core.paths`` finds them through importlib.resources. An editable install
needs no copy: it uses the top-level folders in place.
"""

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

DATA = ("assets", "levels")  # top-level folders the wheel carries


class BuildWithData(build_py):
    def run(self):
        super().run()
        if self.editable_mode:
            return
        here = Path(__file__).resolve().parent
        for name in DATA:
            target = Path(self.build_lib) / "game" / "_data" / name
            shutil.rmtree(target, ignore_errors=True)
            shutil.copytree(here / name, target, ignore=shutil.ignore_patterns("*.tmp", ".*"))


setup(cmdclass={"build_py": BuildWithData})
