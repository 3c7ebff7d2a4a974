"""The GL renderer offers every method of the drawing interface, with the same signature."""

import inspect

from game.core.draw import RecordingRenderer


def public_methods(cls):
    return {
        name: inspect.signature(fn)
        for name, fn in inspect.getmembers(cls, inspect.isfunction)
        if not name.startswith("_")
    }


def test_glrenderer_has_every_recording_renderer_method_with_the_same_signature():
    from game.render.renderer import GLRenderer

    reference = public_methods(RecordingRenderer)
    mine = public_methods(GLRenderer)
    assert len(reference) >= 18
    missing = sorted(set(reference) - set(mine))
    assert not missing, f"GLRenderer lacks {missing}"
    for name, sig in reference.items():
        ours = mine[name]
        ref_params = [(p.name, p.kind, p.default) for p in sig.parameters.values()]
        our_params = [(p.name, p.kind, p.default) for p in ours.parameters.values()]
        assert our_params == ref_params, f"{name}: {ours} != {sig}"


def test_only_game_render_imports_opengl():
    import re
    from pathlib import Path

    pattern = re.compile(r"^\s*(import OpenGL|from OpenGL)", re.M)

    root = Path(__file__).resolve().parents[1] / "game"
    offenders = [
        str(p.relative_to(root))
        for p in root.rglob("*.py")
        if pattern.search(p.read_text()) and p.relative_to(root).parts[0] != "render"
    ]
    assert offenders == []


def test_use_offscreen_refuses_when_opengl_was_imported_on_another_platform():
    import os
    import subprocess
    import sys

    code = (
        "import os; os.environ['PYOPENGL_PLATFORM'] = 'osmesa'\n"
        "import OpenGL.platform\n"
        "from game.render import use_offscreen\n"
        "try:\n    use_offscreen()\nexcept RuntimeError as e:\n    print('refused', e)\n"
    )
    env = {k: v for k, v in os.environ.items() if k != "PYOPENGL_PLATFORM"}
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env=env, timeout=60)
    assert "refused" in proc.stdout, proc.stdout + proc.stderr
