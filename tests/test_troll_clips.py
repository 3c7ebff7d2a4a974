"""Real Quake 2 models as trolls: clip names and spellings, explicit clip maps, skins.

Issue 12: tris.md2 files whose attack clip is ``attak`` were refused with "no clip
'attack'", as was a model without ``run``; a frame named ``run\\t01`` made the clip
``'run\\t'``; a model with no ``skin`` key failed at render on its stored skin name.
"""

import numpy as np
import pytest

from game.core import errors
from game.core.errors import UserError
from game.core.level import parse_level
from game.md2 import build_md2, clips_from_names, frame_stem, write_md2
from game.md2 import cache as md2_cache
from game.md2.clips import QUAKE2_NAMES, find_clip
from game.troll import troll as troll_module

TETRA = np.array([[0, 0, 0], [30, 0, 0], [0, 30, 0], [0, 0, 30]], np.float64)
TRIS = np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]])


def quake2_names(attack="attak", run="run") -> list[str]:
    """Frame names as id's models have them: three pains and three deaths by number."""
    return ([f"stand{i:02}" for i in range(1, 9)] + [f"{run}{i}" for i in range(1, 7)]
            + [f"{attack}1{i:02}" for i in range(1, 9)]
            + [f"pain{v}{i:02}" for v in (1, 2, 3) for i in range(1, 5)]
            + [f"death{v}{i:02}" for v in (1, 2, 3) for i in range(1, 7)])


def write_model(folder, name: str, frame_names, skins=("models/monsters/x/skin.pcx",)):
    frames = [(n, TETRA * (1 + 0.01 * k)) for k, n in enumerate(frame_names)]
    st = np.zeros((4, 2)) + 2
    write_md2(build_md2(frames, TRIS, st, TRIS, (16, 16), list(skins)),
              folder / "models" / f"{name}.md2")


@pytest.fixture
def assets(tmp_path, monkeypatch):
    """The level's folder, where the resolver finds models/ and textures/ first."""
    (tmp_path / "models").mkdir()
    (tmp_path / "textures").mkdir()
    monkeypatch.setattr(md2_cache, "_MODELS", {})
    monkeypatch.setattr(errors, "_WARNED", set())
    return tmp_path


def build(folder, troll_keys: str):
    text = ('[level]\ngame = "troll"\n[[objects]]\nkind = "avatar"\n'
            f'[[objects]]\nkind = "troll"\nname = "t"\n{troll_keys}\n')
    return parse_level(text, folder / "level.toml").build().find("t")


def test_stems_drop_control_characters_and_any_trailing_space():
    assert frame_stem("run\t01") == "run" and frame_stem("ru\x1bn02") == "run"
    assert clips_from_names(["run\t01", "run\t02"]) == {"run": (0, 1)}


def test_numbered_variants_of_one_action_are_separate_clips():
    clips = clips_from_names(quake2_names())
    assert clips["pain"] == (22, 25) and clips["pain_2"] == (26, 29) and clips["pain_3"] == (30, 33)
    assert clips["death"] == (34, 39) and clips["death_3"] == (46, 51)
    assert clips["attak"] == (14, 21) and clips["run"] == (8, 13)
    assert find_clip(clips, "attack") == "attak" and find_clip(clips, "jump") is None
    assert all(names[0] == move for move, names in QUAKE2_NAMES.items())


def test_a_quake2_model_with_attak_and_a_foreign_skin_plays_as_a_troll(assets, capsys):
    write_model(assets, "q2", quake2_names())
    troll = build(assets, 'model = "q2"')
    assert troll.moves["attack"].first == 14 and troll.moves["death"].last == 39
    assert troll.skin == troll_module.DEFAULT_SKIN  # skin.pcx is not in assets/textures
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and err[0].startswith("warning: ") and "'skin'" in err[0]
    (assets / "textures" / "skin.png").write_bytes(b"")  # now the model's own skin is found
    assert build(assets, 'model = "q2"').skin == "skin"


def test_a_model_without_run_falls_back_to_stand_with_one_warning(assets, capsys):
    write_model(assets, "walker", quake2_names(run="walk"))
    assert build(assets, 'model = "walker"').moves["run"].first == 8  # walk: a spelling of run
    capsys.readouterr()
    write_model(assets, "still", [f"stand{i}" for i in range(1, 5)] + ["death1", "death2"])
    troll = build(assets, 'model = "still"')
    stand = troll.moves["stand"]
    assert (troll.moves["run"].first, troll.moves["attack"].first) == (stand.first, stand.first)
    assert troll.moves["attack"].events == {3: "hit_frame"}  # default hit frame: the last
    err = [ln for ln in capsys.readouterr().err.splitlines() if "no clip for" in ln]
    assert len(err) == 1 and "run, attack, pain" in err[0] and "clips = {run" in err[0]


def test_a_level_maps_moves_to_clips_explicitly(assets):
    write_model(assets, "q2", quake2_names(attack="swing"))
    troll = build(assets, 'model = "q2"\nclips = {attack = "swing", death = "death_3"}')
    assert troll.moves["attack"].first == 14 and troll.moves["death"].first == 46
    with pytest.raises(UserError, match=r"clips.attack: model 'q2' has no clip 'swung' "
                                        r"\(its clips: stand, run, swing, pain"):
        build(assets, 'model = "q2"\nclips = {attack = "swung"}')


def test_a_clip_map_key_must_be_a_move():
    text = ('[level]\ngame = "troll"\n[[objects]]\nkind = "avatar"\n[[objects]]\n'
            'kind = "troll"\nclips = {atack = "attak"}\n')
    with pytest.raises(UserError, match=r"objects\[1\]\.clips\.atack: expected .stand., "):
        parse_level(text, "l.toml")


def test_an_explicit_hit_frame_beyond_the_attack_clip_is_still_an_error(assets):
    write_model(assets, "short", [f"stand{i}" for i in range(1, 5)] + ["attack1", "attack2"])
    with pytest.raises(UserError, match="hit_frame: beyond the attack clip"):
        build(assets, 'model = "short"\nhit_frame = 4')
