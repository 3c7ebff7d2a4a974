"""The retro3d pytest plugin: fixtures for headless tests of your own levels and games.

Installed with retro3d (entry point ``pytest11``), so any project that has retro3d
installed gets it; ``docs/testing.md`` is the guide. In short::

    def test_thrust_moves_the_lander(retro3d):
        run = retro3d.load("../levels/field.toml")   # relative to this test file
        run.hold("up", ticks=60)
        assert run.find("lander").position.z > 10
        retro3d.check_golden(run)                    # vs. golden_hashes.json here

    @pytest.mark.level("../levels/field.toml", ticks=120, inputs="thrust.jsonl")
    def test_field_after_two_seconds(level_run):
        assert level_run.events("landed")

Fixtures: ``retro3d`` (load levels, check golden hashes) and ``level_run`` (the run
a ``level`` mark describes, already stepped). Golden hashes live in
``golden_hashes.json`` beside the test module (the ini option ``retro3d_golden``
names one file for the whole project instead); ``pytest --update-golden`` records
new and changed ones and the test passes.

Importing this module costs nothing at pytest start: the engine is imported by the
first fixture that needs it. It never imports OpenGL.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from game.testing import GOLDEN_FILE, UPDATE_FLAG

_GOLDEN_KEY = pytest.StashKey[dict]()  # path -> GoldenFile, shared by the session


def pytest_addoption(parser) -> None:
    group = parser.getgroup("retro3d")
    group.addoption(UPDATE_FLAG, action="store_true", default=False,
                    help="record new and changed golden state hashes instead of failing")
    parser.addini("retro3d_golden", default="",
                  help="golden hash file for every test, relative to the rootdir "
                  f"(default: {GOLDEN_FILE} beside each test module)")


def pytest_configure(config) -> None:
    config.addinivalue_line(
        "markers", "level(path, ticks=0, seed=None, inputs=None): the level run that the "
        "level_run fixture gives (retro3d)")
    config.stash[_GOLDEN_KEY] = {}


def pytest_sessionfinish(session) -> None:
    """Write the golden files that ``--update-golden`` changed, once per session."""
    for golden in session.config.stash.get(_GOLDEN_KEY, {}).values():
        golden.save()


def pytest_terminal_summary(terminalreporter, config) -> None:
    changed = [(g.path, len(g.changed)) for g in config.stash.get(_GOLDEN_KEY, {}).values()
               if g.changed]
    for path, n in changed:
        terminalreporter.write_line(f"retro3d: recorded {n} golden hash(es) in {path}")


class Retro3D:
    """The ``retro3d`` fixture: load levels relative to the test file, check golden hashes."""

    def __init__(self, request):
        self.request = request
        self.base = Path(request.path).parent  # where relative paths start

    def load(self, level, seed: int | None = None, inputs=None):
        """A :class:`game.testing.LevelRun` of ``level`` at tick 0.

        ``level``: a ``.toml`` path (relative to the test file) or a packaged name
        like ``"space/level1"``. ``inputs``: an input file (relative to the test
        file), a list of change dicts (``[{"tick": 0, "down": ["up"]}]``) or None.
        A bad level or input file fails the test with the one-line message.
        """
        from game.core.errors import UserError
        from game.testing import LevelRun

        try:
            return LevelRun.load(level, seed, inputs, base=self.base)
        except UserError as exc:
            problem = str(exc)  # failed outside the except: no "during handling" chain
        pytest.fail(problem, pytrace=False)

    def run(self, level, ticks: int, seed: int | None = None, inputs=None):
        """:meth:`load`, then step ``ticks`` times."""
        return self.load(level, seed, inputs).step(ticks)

    def golden_file(self):
        """The :class:`game.testing.GoldenFile` this test checks against."""
        from game.core.errors import UserError
        from game.testing import GoldenFile

        config = self.request.config
        ini = config.getini("retro3d_golden")
        path = (Path(config.rootpath) / ini) if ini else self.base / GOLDEN_FILE
        files = config.stash[_GOLDEN_KEY]
        key = str(path.resolve())
        if key not in files:
            try:
                files[key] = GoldenFile(path)
            except UserError as exc:
                problem = str(exc)
            else:
                return files[key]
            pytest.fail(problem, pytrace=False)
        return files[key]

    def check_golden(self, run, name: str | None = None) -> None:
        """Fail unless ``run``'s state hash is the golden one called ``name``.

        ``name`` defaults to the test's name (with its parameter ids), so each
        parametrized case has its own entry. With ``--update-golden`` the hash is
        recorded instead, and the test passes.
        """
        name = name or self.request.node.name
        update = self.request.config.getoption(UPDATE_FLAG)
        problem = self.golden_file().check(name, run, update=update)
        if problem:
            pytest.fail(problem, pytrace=False)


@pytest.fixture
def retro3d(request) -> Retro3D:
    """Load levels and check golden hashes (see :class:`Retro3D`)."""
    return Retro3D(request)


@pytest.fixture
def level_run(request, retro3d):
    """The run that the test's ``@pytest.mark.level(path, ticks=..., ...)`` describes.

    The level is loaded with the mark's ``seed`` and ``inputs`` and stepped ``ticks``
    times before the test starts.
    """
    mark = request.node.get_closest_marker("level")
    if mark is None or not mark.args:
        pytest.fail("level_run needs @pytest.mark.level('path/to/level.toml', ticks=N)",
                    pytrace=False)
    unknown = set(mark.kwargs) - {"ticks", "seed", "inputs"}
    if unknown:
        pytest.fail(f"pytest.mark.level: unknown argument {sorted(unknown)[0]!r} "
                    "(expected ticks, seed, inputs)", pytrace=False)
    run = retro3d.load(mark.args[0], mark.kwargs.get("seed"), mark.kwargs.get("inputs"))
    return run.step(int(mark.kwargs.get("ticks", 0)))
