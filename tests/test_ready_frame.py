"""READY is the first frame (issue 22): what the ready moment shows is what play starts
from: every object a level places set up and drawn, the camera where play starts."""

from __future__ import annotations

import pytest
from pyglm import glm

from game.api.tools import HeadlessPlay, RecordingRenderer
from game.core.paths import packaged_levels

DRAWING = {"mesh", "sphere", "box", "cylinder", "md2", "terrain", "billboard", "particles",
           "lines", "triangles", "quads", "skybox"}
LEVELS = [name for name, _ in packaged_levels()]


def drawn(world, alpha: float) -> dict:
    """Object id -> (the first place it moves the model space to, its draw calls) for
    every object that draws something in a frame at ``alpha``."""
    out = {}
    for obj in world.objects:
        rec = RecordingRenderer(alpha=alpha)
        obj.draw(rec)
        calls = [name for name, _ in rec.calls if name in DRAWING]
        if calls:
            moves = [args[0] for name, args in rec.calls if name == "translate"]
            out[obj.id] = (moves[0] if moves else None, sorted(set(calls)))
    return out


def newborn(obj, seconds: float) -> bool:
    """Whether ``obj`` is a particle system all of whose particles are younger than
    ``seconds``: born in the steps since READY, not an object that popped in."""
    ages = getattr(obj, "age", None)
    return ages is not None and len(ages) > 0 and float(ages.max()) <= seconds + 1e-9


def camera(world, alpha: float):
    view = world.viewer.view(alpha) if world.viewer is not None else None
    return (glm.vec3(view.eye), glm.vec3(view.target)) if view is not None else None


@pytest.mark.parametrize("level", LEVELS)
def test_the_ready_frame_draws_what_the_first_frame_of_play_draws(level, tmp_path):
    with HeadlessPlay(level, ready=0.5, user_dir=tmp_path) as play:
        p = play.player
        play.frames(10)
        assert p.time_source() < p.ready_until  # READY still shows
        ready_tick, ready_alpha = play.world.tick, p.alpha
        at_ready, eye_ready = drawn(play.world, ready_alpha), camera(play.world, ready_alpha)
        while play.world.tick == ready_tick:
            play.frames(1)
        first, eye_first = drawn(play.world, p.alpha), camera(play.world, p.alpha)
        assert at_ready, level
        born = {oid for oid in set(first) - set(at_ready)
                if newborn(next(o for o in play.world.objects if o.id == oid),
                           (play.world.tick - ready_tick) * play.world.dt)}
        # no object pops in as play starts; only particles born since READY are new
        assert set(at_ready) == set(first) - born, level
        assert set(at_ready) <= set(first), level
        for oid, (place, calls) in first.items():
            if oid in born:
                continue
            assert at_ready[oid][1] == calls, (level, oid)
            if place is not None:  # drawn where play starts it: no jump in the first frame
                assert glm.distance(at_ready[oid][0], place) < 1.0, (level, oid)
        if eye_first is not None:
            assert glm.distance(eye_ready[0], eye_first[0]) < 0.5, level
            assert glm.distance(eye_ready[1], eye_first[1]) < 1.0, level


def test_a_level_built_for_drawing_shows_its_set_up_pose_at_any_alpha():
    """Before any step a frame at alpha 0 is the frame at alpha 1: the start pose is
    the one the game's setup left (trolls on the ground, the ship on its heading)."""
    from game.api.tools import load_level
    from game.core.paths import level_path

    for name in ("space/level2", "troll/level1", "troll/level3"):
        world = load_level(level_path(name)).build(None)
        assert drawn(world, 0.0) == drawn(world, 1.0), name
        assert camera(world, 0.0) == camera(world, 1.0), name


def test_a_prewarmed_fire_burns_in_the_ready_frame(tmp_path):
    with HeadlessPlay("troll/level1", ready=0.5, user_dir=tmp_path) as play:
        play.frames(3)
        at_ready = drawn(play.world, play.player.alpha)
        for name, seconds in (("fire", 1.0), ("smoke", 5.0)):
            em = play.world.find(name)
            assert em.id in at_ready and em.count > 10, name
            assert 0.5 * seconds < float(em.age.max()) <= seconds + 0.05, name
