"""Choose the offscreen SDL driver and PyOpenGL's EGL platform before anything imports OpenGL."""

import os
import tempfile

# the options and best scores of test runs go into a throwaway folder, never the home
_USER = tempfile.mkdtemp(prefix="retro3d-test-user-")
os.environ.setdefault("RETRO3D_CONFIG_DIR", os.path.join(_USER, "config"))
os.environ.setdefault("RETRO3D_DATA_DIR", os.path.join(_USER, "data"))

os.environ.update(
    SDL_VIDEODRIVER="offscreen",
    PYOPENGL_PLATFORM="egl",
    SDL_AUDIODRIVER="dummy",
    PYGAME_HIDE_SUPPORT_PROMPT="1",
)


import pytest  # noqa: E402  (after the environment above, as everything else here)


@pytest.fixture(scope="session")
def marble_game(tmp_path_factory):
    """The example game (examples/marble) as an installed plugin: the installed one when
    it is (CI installs it), else made to look installed for this session, with a
    distribution folder whose entry point names it and the example on the path (the
    environment's PYTHONPATH too, so pool workers and subprocesses find it), so the
    README's test command needs nothing but the engine."""
    import sys
    from pathlib import Path

    from game.core import registry

    if "marble" in registry.games():
        yield registry.games()["marble"]
        return
    example = Path(__file__).resolve().parents[1] / "examples" / "marble"
    site = tmp_path_factory.mktemp("marble-site")
    info = site / "retro3d_marble-0.1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: retro3d-marble\n"
                                   "Version: 0.1.0\n")
    (info / "entry_points.txt").write_text("[retro3d.games]\nmarble = marble_maze:SPEC\n")
    paths = [str(site), str(example)]
    saved_path, saved_env = list(sys.path), os.environ.get("PYTHONPATH")
    sys.path[:0] = paths
    os.environ["PYTHONPATH"] = os.pathsep.join(paths + ([saved_env] if saved_env else []))
    registry.reload()
    try:
        yield registry.games()["marble"]
    finally:
        sys.path[:] = saved_path
        if saved_env is None:
            os.environ.pop("PYTHONPATH", None)
        else:
            os.environ["PYTHONPATH"] = saved_env
        registry.reload()


@pytest.fixture
def title(tmp_path):
    """The play window on its title screen (``tests.ui_util.open_title``), closed after."""
    from tests.render_util import close_player
    from tests.ui_util import open_title

    p = open_title(tmp_path)
    yield p
    close_player(p)
