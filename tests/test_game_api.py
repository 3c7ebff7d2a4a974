"""The built-in games are third-party code: they import only the public API, and the API's
contract holds: one damage path, instance attributes a kind may not shadow, old names
that warn and still work, a drawing table that names every Renderer method."""

from __future__ import annotations

import ast
import os
import subprocess
import sys
import warnings
from pathlib import Path

import pytest
from pyglm import glm

import game.api as api
import game.api.tools as tools
from game.api import GameObject, GameSpec, Model, ObjectParams, World
from game.core.gameobject import ENGINE_OWNED, instance_attributes
from game.core.spec import spec_problems

ROOT = Path(__file__).resolve().parents[1]
GAME = ROOT / "game"
# What a game package may import besides itself: the API, the standard library and
# the third-party packages a game needs (the example's test allows the same).
PUBLIC = {"game.api", "game.api.tools"}
THIRD_PARTY = {"pydantic", "pyglm", "numpy"}


def imports(path: Path) -> list[tuple[int, str]]:
    """(line, module) of every absolute import of a Python file, lazy ones included;
    ``from game import api`` counts as ``game.api`` (a relative import is the file's own
    package and not listed)."""
    out = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            if node.module == "game":
                out += [(node.lineno, f"game.{a.name}") for a in node.names]
            else:
                out.append((node.lineno, node.module))
    return out


def foreign_imports(package: str) -> list[str]:
    """``file:line: module`` for each import of game/<package> a third party could not make."""
    own = f"game.{package}"
    bad = []
    for path in sorted((GAME / package).rglob("*.py")):
        for line, module in sorted(imports(path)):
            top = module.split(".")[0]
            if (module in PUBLIC or module == own or module.startswith(own + ".")
                    or top in THIRD_PARTY or (top in sys.stdlib_module_names and top != "game")):
                continue
            bad.append(f"{path.relative_to(ROOT)}:{line}: {module}")
    return bad


@pytest.mark.parametrize("package", ["space", "troll"])
def test_a_built_in_game_imports_only_the_public_api(package):
    files = list((GAME / package).glob("*.py"))
    assert len(files) >= 8
    assert foreign_imports(package) == []
    used = {m for f in files for _, m in imports(f)}
    assert "game.api" in used  # the check sees the imports where they are


def test_the_import_check_catches_an_internal_or_foreign_import(tmp_path, monkeypatch):
    pkg = tmp_path / "game" / "sneaky"
    pkg.mkdir(parents=True)
    (pkg / "__init__.py").write_text(
        "import math\nimport numpy\nfrom game.api import World\nfrom game.sneaky import x\n"
        "from . import y\ndef f():\n    from game.core.world import World\n"
        "from game import render\nimport pygame\n")
    monkeypatch.setattr(sys.modules[__name__], "GAME", tmp_path / "game")
    monkeypatch.setattr(sys.modules[__name__], "ROOT", tmp_path)
    assert foreign_imports("sneaky") == ["game/sneaky/__init__.py:7: game.core.world",
                                         "game/sneaky/__init__.py:8: game.render",
                                         "game/sneaky/__init__.py:9: pygame"]


def test_game_common_is_engine_below_the_api():
    """The stock kinds (camera, emitter, figure) are the engine's: they use the core and
    MD2 code, never the API above them nor a game."""
    bad = []
    for path in sorted((GAME / "common").rglob("*.py")):
        for line, module in imports(path):
            if module.split(".")[0] == "game" and not module.startswith(
                    ("game.core", "game.common", "game.md2")):
                bad.append(f"{path.name}:{line}: {module}")
    assert bad == []


def test_the_drawing_table_of_the_architecture_doc_names_every_renderer_method():
    doc = (ROOT / "docs" / "architecture.md").read_text(encoding="utf-8")
    table = doc[doc.index("## The drawing interface"):doc.index("A frame (")]
    methods = [n for n, v in vars(api.Renderer).items()
               if callable(v) and not n.startswith("_")]
    assert len(methods) >= 25
    assert [m for m in methods if f"`{m}(" not in table] == []
    assert "a game imports only `game.api`" in doc.replace("\n", " ")


# -- old names ------------------------------------------------------------------------

@pytest.mark.parametrize("old", sorted(api.DEPRECATED))
def test_an_old_name_still_works_and_warns_naming_the_new_one(old):
    module, new = api.DEPRECATED[old]
    with pytest.warns(DeprecationWarning, match=f"game.api.{old} is deprecated; use "
                      f"{module}.{new}"):
        value = getattr(api, old)
    target = api if module == "game.api" else tools
    assert value is getattr(target, new)
    assert old not in api.__all__ and new in target.__all__


def test_the_old_names_behave_as_before():
    with pytest.warns(DeprecationWarning):
        from game.api import PathTracker, Rand, Unit, rand, run
    import random

    assert rand(random.Random(3), 2.0, 1.0) == api.uniform_about(random.Random(3), 2.0, 1.0)
    assert Rand(mean=1.0, variance=0.5).draw(__import__("numpy").random.default_rng(0), 2)[0]
    assert Unit is api.Fraction
    path = api.PathParams(keys=[api.PathKey(time=0.0, position=(0, 0, 0)),
                                api.PathKey(time=1.0, position=(10, 0, 0))])
    tracker = PathTracker(path)
    assert tracker.follower is tracker.timed  # the attribute's old name too
    world = run(World(), 5)
    assert world.tick == 5


def test_an_unknown_name_is_still_an_attribute_error():
    with pytest.raises(AttributeError, match="no attribute 'Nope'"):
        api.Nope  # noqa: B018


# -- one damage path ------------------------------------------------------------------

class Soldier(GameObject):
    kind = "soldier"
    hittable = True

    def __init__(self, team=None, health=10.0, **kw):
        super().__init__(**kw)
        self.team = team
        self.health = health
        self.pains, self.deaths = [], []

    def pain(self, amount, source, cause):
        self.pains.append((amount, source, cause))

    def die(self, source, cause):
        self.deaths.append((source, cause))
        super().die(source, cause)


def test_world_damage_lowers_health_records_the_hurt_and_calls_pain():
    w = World()
    a = w.join(Soldier(team="red", position=(1, 2, 3)))
    b = w.join(Soldier(team="blue"))
    w.tick = 7
    assert w.damage(b, 4.0, a, cause="shot")
    assert b.health == 6.0 and b.pains == [(4.0, a, "shot")] and b.deaths == []
    assert b.hurt_tick == 7 and b.hurt_from == glm.vec3(1, 2, 3)
    assert w.event_counts == {}  # the caller emits its "hit"; a pain is no event
    assert w.damage(b, 1.0)  # no source: no direction
    assert b.hurt_from is None and b.health == 5.0


def test_world_damage_kills_once_with_one_event_and_the_die_hook():
    w = World()
    a, b = w.join(Soldier(team="red")), w.join(Soldier(team="blue", health=3.0, name="bo"))
    assert w.damage(b, 5.0, a, cause="ram")
    assert b.health == -2.0 and b.deaths == [(a, "ram")] and not b.alive
    (event,) = w.events
    assert (event.kind, event.data) == ("killed", {"what": "soldier", "id": b.id,
                                                    "name": "bo", "cause": "ram"})
    assert not w.damage(b, 5.0, a)  # dead: nothing more lands
    assert b.deaths == [(a, "ram")] and w.event_counts["killed"] == 1


def test_world_damage_spares_the_sources_team_unless_friendly_fire_and_the_invulnerable():
    w = World()
    a, mate = w.join(Soldier(team="red")), w.join(Soldier(team="red"))
    assert not w.damage(mate, 4.0, a) and mate.health == 10.0 and mate.hurt_tick == -1
    assert w.damage(mate, 4.0, a, cause="collision", friendly_fire=True)
    assert mate.health == 6.0
    assert not w.damage(a, 1.0, a)  # nothing hurts itself through its own shots
    mate.vulnerable = lambda: False
    assert not w.damage(mate, 4.0) and mate.health == 6.0
    assert w.damage(w.join(GameObject()), 1e9)  # endless health: it lands, nothing dies
    assert w.objects[-1].alive and w.event_counts["killed"] == 0


def test_the_old_take_damage_still_works_both_ways_and_warns():
    class Legacy(GameObject):  # a kind written against the old API
        hittable = True

        def __init__(self):
            super().__init__()
            self.taken = []

        def take_damage(self, amount, source=None):
            self.taken.append((amount, source))
            super().take_damage(amount, source)  # the old default did nothing

    w = World()
    old, new = w.join(Legacy()), w.join(Soldier())
    with pytest.warns(DeprecationWarning, match="Legacy.take_damage is deprecated"):
        assert w.damage(old, 2.0, new)
    assert old.taken == [(2.0, new)] and old.health == float("inf")
    with pytest.warns(DeprecationWarning, match="call world.damage"):
        new.take_damage(3.0, old)
    assert new.health == 7.0 and new.pains == [(3.0, old, "hit")]


def test_the_games_kinds_take_damage_only_through_the_world():
    from game.space import KINDS as SPACE
    from game.troll import KINDS as TROLL

    for cls in {*SPACE.values(), *TROLL.values()}:
        assert cls.take_damage is GameObject.take_damage, cls
    for path in [*(GAME / "space").glob("*.py"), *(GAME / "troll").glob("*.py")]:
        assert "take_damage" not in path.read_text(encoding="utf-8"), path.name


def test_a_ship_keeps_hull_as_the_name_of_its_health():
    from game.space.ship import Ship

    ship = Ship(hull=4.0)
    assert ship.hull == ship.health == 4.0
    ship.hull = 2.5
    assert ship.health == 2.5 and ship.state()["hull"] == 2.5


# -- instance attributes --------------------------------------------------------------

def test_the_engine_attributes_are_the_annotated_ones_and_docs_list_each_with_its_unit():
    names = instance_attributes(GameObject)
    assert {"position", "alive", "id", "world", "prev_position", "orientation", "health",
            "hurt_tick"} <= set(names)
    assert ENGINE_OWNED <= set(names)
    obj = World().join(GameObject())
    assert [n for n in names if not hasattr(obj, n)] == []  # every instance has each
    doc = (ROOT / "docs" / "api.md").read_text(encoding="utf-8")
    for name in names:
        assert f"| `{name}` |" in doc, name
    assert "| `alive` | `bool` | **Read only**" in doc
    assert "| `position` | `glm.vec3` | units" in doc
    world = World()
    for name in ("outcome", "input", "tick", "rng", "objects", "np_rng", "rules"):
        assert name in instance_attributes(World) and hasattr(world, name)
        assert f"| `{name}` |" in doc


class CraftParams(ObjectParams):
    """Level keys of a craft."""

    kind: str = "craft"


def craft_spec(**members) -> GameSpec:
    craft = type("Craft", (GameObject,), {"kind": "craft", "Params": CraftParams, **members})

    class Settings(Model):
        """Nothing."""

    return GameSpec(name="crafty", kinds={"craft": craft}, settings=Settings,
                    setup=lambda w, s, b: None)


@pytest.mark.parametrize("attr", ["alive", "id", "world", "prev_position", "orientation"])
def test_a_kind_shadowing_an_engine_attribute_is_one_problem_naming_class_and_attribute(attr):
    problems = spec_problems(craft_spec(**{attr: property(lambda self: None)}))
    assert problems == [f"kind 'craft': Craft.{attr} shadows the engine's instance attribute "
                        f"GameObject.{attr} (docs/api.md lists them); rename it"]


def test_a_kind_may_give_health_a_number_but_not_a_property():
    assert spec_problems(craft_spec(health=5.0)) == []
    assert "Craft.health shadows" in spec_problems(craft_spec(health=property(lambda s: 1)))[0]
    assert spec_problems(craft_spec(score=3, hull=property(lambda s: 1))) == []


CRAFT_GAME = '''
from game.api import GameObject, GameSpec, Model, ObjectParams

class CraftParams(ObjectParams):
    """Level keys of a craft."""
    kind: str = "craft"

class Craft(GameObject):
    kind = "craft"
    Params = CraftParams

    @property
    def alive(self):
        return True

    @classmethod
    def from_params(cls, p, world):
        return cls()

class Settings(Model):
    """Nothing."""

SPEC = GameSpec(name="crafty", kinds={"craft": Craft}, settings=Settings,
                setup=lambda w, s, b: None)
'''


def test_validate_of_a_level_whose_kind_shadows_alive_is_one_line_and_exit_2(tmp_path):
    site = tmp_path / "site"
    info = site / "craftgame-0.1.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: craftgame\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text("[retro3d.games]\ncrafty = craftgame:SPEC\n")
    (site / "craftgame.py").write_text(CRAFT_GAME)
    level = tmp_path / "c.toml"
    level.write_text('[level]\ngame = "crafty"\n[[objects]]\nkind = "craft"\n')
    env = {**os.environ, "PYTHONPATH": f"{site}{os.pathsep}{ROOT}"}
    proc = subprocess.run([sys.executable, "-m", "game", "validate", str(level)],
                          capture_output=True, text=True, cwd=ROOT, env=env, timeout=120)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in proc.stderr, proc.stderr
    assert "crafty" in lines[0] and "Craft.alive shadows the engine's instance attribute" \
        in lines[0]


# -- what the games get from the API ----------------------------------------------------

def test_builtin_levels_is_the_folder_the_specs_name():
    from game.space import SPEC as SPACE
    from game.troll import SPEC as TROLL

    assert SPACE.levels == api.builtin_levels("space") and (SPACE.levels / "level1.toml").is_file()
    assert TROLL.levels == api.builtin_levels("troll") and (TROLL.levels / "level1.toml").is_file()


def test_load_model_loads_a_model_once_and_forgets_it_when_asked(tmp_path):
    import shutil

    from game.core.paths import ASSETS_DIR
    from game.md2 import cache

    shutil.copy(ASSETS_DIR / "models" / "troll.md2", tmp_path / "mine.md2")
    assets = api.Assets(tmp_path)
    first = api.load_model(assets, "mine", scale=0.5)
    assert api.load_model(assets, "mine", scale=0.5) is first
    assert api.load_model(assets, "mine", scale=1.0) is not first  # another scale: another
    cache.forget_models([tmp_path / "mine.md2"])
    assert api.load_model(assets, "mine", scale=0.5) is not first
    with pytest.raises(api.UserError, match=r"^lvl: troll x: model: .*nope"):
        api.load_model(assets, "nope", where="lvl: troll x")


def test_hurt_flash_fades_over_its_steps_after_world_damage():
    w = World()
    target = w.join(Soldier(position=(0, 0, 0)))
    source = w.join(Soldier(team="other", position=(5, 0, 0)))
    rec = tools.RecordingRenderer()
    assert not api.hurt_flash(w, rec, target)  # never hurt
    w.damage(target, 1.0, source)
    for _ in range(10):
        w.step()
    assert api.hurt_flash(w, rec, target, ticks=20)
    ((name, (where, strength)),) = rec.calls
    assert name == "hud_hurt" and where == glm.vec3(5, 0, 0) and strength == pytest.approx(0.5)
    assert not api.hurt_flash(w, rec, target, ticks=10)


def test_importing_the_games_warns_of_no_deprecated_name():
    code = ("import warnings; warnings.simplefilter('error', DeprecationWarning)\n"
            "import game.space, game.troll, game.space.pilot, game.troll.pilot\n"
            "from game.api.tools import load_level, run_ticks\n"
            "for lv in ('space/level1', 'troll/level1'):\n"
            "    run_ticks(load_level('levels/' + lv + '.toml').build(0), 30)\n")
    with warnings.catch_warnings():
        proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                              cwd=ROOT, timeout=300)
    assert proc.returncode == 0, proc.stderr
