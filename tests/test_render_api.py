"""The drawing interface: the Renderer protocol is the reference; both renderers follow it."""

import inspect

from game.core.draw import RecordingRenderer, Renderer


def public_methods(cls):
    return {
        name: inspect.signature(fn)
        for name, fn in inspect.getmembers(cls, inspect.isfunction)
        if not name.startswith("_")
    }


def same_parameters(a, b) -> bool:
    return ([(p.name, p.kind, p.default) for p in a.parameters.values()]
            == [(p.name, p.kind, p.default) for p in b.parameters.values()])


def test_both_renderers_have_every_method_of_the_protocol_with_its_signature():
    from game.render.renderer import GLRenderer

    reference = public_methods(Renderer)
    assert len(reference) >= 18
    for cls in (RecordingRenderer, GLRenderer):
        mine = public_methods(cls)
        missing = sorted(set(reference) - set(mine))
        assert not missing, f"{cls.__name__} lacks {missing}"
        for name, sig in reference.items():
            assert same_parameters(mine[name], sig), f"{cls.__name__}.{name}: {mine[name]} != {sig}"


def test_the_recording_renderer_records_nothing_the_protocol_lacks():
    extra = sorted(set(public_methods(RecordingRenderer)) - set(public_methods(Renderer))
                   - {"names"})
    assert not extra, f"add {extra} to game.core.draw.Renderer, the reference interface"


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


def test_a_frame_rasterised_in_the_calling_thread_is_the_same_picture():
    import os
    import subprocess
    import sys

    code = (
        "import sys, hashlib\n"
        "from game.render import use_offscreen\n"
        "use_offscreen(raster_threads=int(sys.argv[1]) if sys.argv[1] != '-' else None)\n"
        "import os\n"
        "from game.core.level import load_level\n"
        "from game.core.paths import packaged_level\n"
        "from game.render.context import Context\n"
        "from game.render.renderer import GLRenderer\n"
        "world = load_level(packaged_level('troll/level1')).build()\n"
        "[world.step() for _ in range(30)]\n"
        "ctx = Context((96, 72), resizable=False)\n"
        "r = GLRenderer(ctx.size)\n"
        "r.draw_frame(world, 1.0, hud=False)\n"
        "print(os.environ.get('LP_NUM_THREADS'), hashlib.sha256(r.read_pixels()).hexdigest())\n"
    )
    env = {k: v for k, v in os.environ.items() if k != "LP_NUM_THREADS"}
    outs = [subprocess.run([sys.executable, "-c", code, arg], capture_output=True, text=True,
                           env=env, timeout=120).stdout.split() for arg in ("0", "-")]
    assert outs[0][0] == "0" and outs[1][0] == "None"
    assert outs[0][1] == outs[1][1]
