"""The ``explosion`` case: the camera in the middle of the biggest explosion the games make.

A ship's (or the player's) death is an ``explosion`` of the default size (160
particles, the seed's parameters scaled to a ship), and the worst frame a player sees
of it is from inside: the chase camera is 11 units behind the ship it follows, and the
cloud grows to about 6 units per particle. Here space level 1 is the scene (its sky,
sun and planets), the explosion is set off beside the player's ship, and at each of a
few ages of the cloud the eye is put at the cloud's centre, looking toward the sun.

At each age three frames are timed in alternating blocks (so load elsewhere slows all
three alike): the frame as drawn (near particles capped, ``game.render.billboards``),
the same frame with the cap off (what it cost before), and the frame with no explosion.
``median_ms`` is the drawn frame at the worst age, each frame ``draw_frame`` plus
``glFinish`` at 960x540 unless ``--size`` says otherwise.
"""

from __future__ import annotations

from pyglm import glm

from game.core.paths import level_path

LEVEL = "space/level1"
AVATAR, EXPLOSION, SUN = "avatar", "explosion", "sun"  # that level's kinds and its sun
AGES = (10, 30, 60, 100)  # ticks after the blast at which the frame is timed
DEFAULT_SIZE = "960x540"  # pixels, the window play opens
WARMUP = 3  # frames before timing, per variant


def blast(level_name: str = LEVEL, age: int = 30):
    """The world ``age`` steps after an explosion beside the player's ship, with the eye
    in the middle of the cloud; (world, explosion)."""
    from game.core.draw import View
    from game.core.level import load_level

    world = load_level(level_path(level_name)).build()
    ship = world.objects_of(AVATAR)[0]
    kind = world.spec.kinds[EXPLOSION]  # the level's game's kind: the bench imports no game
    where = ship.position + glm.vec3(0.0, 4.0, 0.0)
    drift = ship.velocity * 0.3  # as a dying ship makes it
    params = kind.Params(position=tuple(where), velocity=tuple(drift))  # its defaults
    boom = kind.from_params(params, world)
    world.join(boom)
    for _ in range(age):
        world.step()
    sun = world.find(SUN)
    eye = glm.vec3(boom.position)
    target = sun.position if sun is not None else eye + glm.vec3(1.0, 0.0, 0.0)
    world.viewer = View(eye, glm.vec3(target), fov_deg=60.0, near=0.5, far=3000.0)
    return world, boom


def run_explosion(size, frames: int, profile=None, shots: str | None = None) -> dict:
    """Figures of the three frames at every age; the headline is the worst drawn one."""
    from game.commands.bench.timing import interleaved, summary
    from game.render.context import Context
    from game.render.renderer import GLRenderer

    ctx = Context(size, resizable=False)
    ages = []
    try:
        r = GLRenderer(ctx.size)
        for age in AGES:
            world, boom = blast(LEVEL, age)

            def frame(world=world):
                r.draw_frame(world, 1.0, hud=False)
                r.finish()

            def capped(boom=boom):
                r.batch.near_cap = True
                boom.__dict__.pop("draw", None)

            def uncapped(boom=boom):
                r.batch.near_cap = False
                boom.__dict__.pop("draw", None)

            def without(boom=boom):
                r.batch.near_cap = True
                boom.draw = lambda renderer: None  # the same frame, no explosion drawn

            times = interleaved([frame, frame, frame], frames, block=5, warmup=WARMUP,
                                profiles=[profile, None, None],
                                before=[capped, uncapped, without])
            if shots:
                for name, setup in (("capped", capped), ("uncapped", uncapped),
                                    ("none", without)):
                    setup()
                    frame()
                    r.screenshot(f"{shots}-age{age}-{name}.png")
            ages.append({"age_ticks": age, "particles": boom.count,
                         "capped": summary(times[0]), "uncapped": summary(times[1]),
                         "none": summary(times[2])})
            boom.__dict__.pop("draw", None)
        r.batch.near_cap = True
        r.close()
    finally:
        ctx.close()
    worst = max(ages, key=lambda a: a["capped"]["median_ms"])
    result = {"case": "explosion", "level": LEVEL, "size": f"{ctx.size[0]}x{ctx.size[1]}",
              "worst_age_ticks": worst["age_ticks"], **worst["capped"],
              "uncapped_ms": worst["uncapped"]["median_ms"],
              "no_explosion_ms": worst["none"]["median_ms"], "ages": ages}
    return result


def describe_explosion(r: dict) -> list[str]:
    """The lines ``bench explosion`` prints."""
    lines = [f"explosion  the eye inside a ship's explosion on {r['level']} at {r['size']}: "
             f"{r['median_ms']:.3f} ms per frame at its worst (age {r['worst_age_ticks']} "
             f"steps; p10 {r['p10_ms']:.3f}, p90 {r['p90_ms']:.3f}, n={r['samples']})",
             f"           without the near-particle cap {r['uncapped_ms']:.3f} ms; no "
             f"explosion {r['no_explosion_ms']:.3f} ms"]
    for a in r["ages"]:
        c, u, n = a["capped"], a["uncapped"], a["none"]
        lines.append(f"           age {a['age_ticks']:3d} ({a['particles']:3d} particles): "
                     f"capped {c['median_ms']:7.3f} ({c['p10_ms']:.2f}-{c['p90_ms']:.2f}), "
                     f"uncapped {u['median_ms']:7.3f} ({u['p10_ms']:.2f}-{u['p90_ms']:.2f}), "
                     f"none {n['median_ms']:7.3f} ms")
    return lines
