"""game.api (and game.api.tools) is the public surface: every name exists and is
documented; kinds declare roles."""

from __future__ import annotations

import re
from pathlib import Path

from pyglm import glm

import game.api as api
import game.api.tools as tools
from game.api import HITTABLE, GameObject, World

ROOT = Path(__file__).resolve().parents[1]


def test_every_public_name_exists_and_docs_api_md_documents_each():
    doc = (ROOT / "docs" / "api.md").read_text()
    documented = re.findall(r"^#+ `(\w+)`", doc, re.M)
    public = api.__all__ + tools.__all__
    assert len(public) == len(set(public))  # no name in both
    missing = [n for n in api.__all__ if not hasattr(api, n)]
    missing += [n for n in tools.__all__ if not hasattr(tools, n)]
    assert missing == []
    assert len(documented) == len(set(documented))  # each name once
    assert sorted(set(public) - set(documented)) == []
    assert sorted(set(documented) - set(public)) == []  # docs name nothing that is not public


class Target(GameObject):
    kind = "target"
    hittable = True

    def __init__(self, team=None, **kw):
        super().__init__(**kw)
        self.team = team
        self.taken = []

    def pain(self, amount, source, cause):
        self.taken.append((amount, source))


class Wall(GameObject):
    kind = "wall"
    hittable = True


class Scenery(GameObject):
    kind = "scenery"


class Seeker(GameObject):
    kind = "seeker"
    interacts_with = ("scenery", HITTABLE)

    def __init__(self):
        super().__init__()
        self.met = []

    def interact(self, other):
        self.met.append(other.kind)


def test_hittable_expands_to_every_hittable_kind_in_order_of_first_join():
    w = World()
    s = w.join(Seeker())
    w.join(Wall())
    w.join(Scenery())
    w.join(Target())
    assert w.partners(s) == ("scenery", "wall", "target")
    w.step()
    assert s.met == ["scenery", "wall", "target"]
    w.join(Target())
    assert w.partners(s) == ("scenery", "wall", "target")  # a known kind changes nothing


def test_a_space_bullet_hits_any_hittable_kind_through_world_damage_and_respects_teams():
    from game.space.bullet import Bullet

    w = World()
    friend = w.join(Target(team="raiders", position=(10, 0, 0)))
    shooter = w.join(Target(team="raiders", position=(-10, 0, 0)))
    rock = w.join(Target(position=(20, 0, 0)))  # no team: everyone's shots hit it
    w.join(Bullet((0, 0, 0), (600, 0, 0), owner=shooter, damage=2.5))
    for _ in range(3):
        w.step()
    assert friend.taken == [] and rock.taken == [(2.5, shooter)]


def test_damage_has_one_path_for_every_kind_and_endless_health_ignores_it():
    from game.space.avatar import Avatar as Pilot
    from game.space.planet import Planet

    w = World()
    pilot = w.join(Pilot(health=10))
    assert w.damage(pilot, 4.0, None)
    assert pilot.health == 6.0
    planet = w.join(Planet())
    assert w.damage(planet, 100.0, pilot)  # it lands, but a planet's health is endless
    assert planet.alive and planet.vulnerable() and planet.health == float("inf")
    assert not pilot.hostile_to(pilot) and pilot.hostile_to(planet)
    assert glm.distance(planet.hit_center(), planet.position) == 0.0


def test_game_api_imports_no_opengl_and_no_pygame():
    import json
    import subprocess
    import sys

    code = ("import sys, json, game.api\n"
            "print(json.dumps(sorted(m for m in sys.modules "
            "if m.split('.')[0] in ('OpenGL', 'pygame'))))\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout) == []


def test_docs_api_md_is_current():
    from game.apidoc import generate_api_docs

    committed = (ROOT / "docs" / "api.md").read_text(encoding="utf-8")
    assert committed == generate_api_docs(), "docs/api.md is stale: run python -m game docs"
