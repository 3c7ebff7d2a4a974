"""game.gym: check_env on every shipped level, the spaces, rewards and episode ends,
determinism across processes (a vector of environments), a plugin game's level."""

from __future__ import annotations

import warnings
from functools import partial

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import game.gym
from game.core.paths import packaged_levels
from game.gym import DiscreteActions, RetroEnv
from tests.test_sweep import marble_level

SHIPPED = [name for name, _ in packaged_levels()]


@pytest.fixture(scope="module", autouse=True)
def gl_context_closed_after():
    """The module's environments share one GL context; close it for the next module's."""
    yield
    from game.gym import frames

    frames.close()


def test_every_shipped_level_is_registered():
    ids = set(game.gym.ENV_IDS)
    assert {f"retro3d/{n.replace('/', '-')}" for n in SHIPPED} <= ids


@pytest.mark.parametrize("name", SHIPPED)
def test_check_env_passes_on_every_shipped_level(name):
    env = gym.make(f"retro3d/{name.replace('/', '-')}", obs="both", render_mode="rgb_array")
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", ".*A Box observation space")  # unbounded fields
        check_env(env.unwrapped)
    obs, info = env.reset(seed=2)
    assert obs["rgb"].shape == (60, 80, 3) and obs["rgb"].dtype == np.uint8
    assert len(info["state_hash"]) == 64 and info["tick"] == 0
    env.close()


def test_the_rgb_observation_is_the_level_right_side_up():
    env = RetroEnv("troll/level1", obs="rgb", size=(80, 60), render_mode="rgb_array")
    frame, _ = env.reset(seed=0)
    sky, ground = frame[:15].reshape(-1, 3).mean(0), frame[-15:].reshape(-1, 3).mean(0)
    assert sky[2] > ground[2] + 20  # blue sky on top, grass below
    assert len({tuple(p) for p in frame.reshape(-1, 3)}) > 100  # a picture, not a fill
    assert np.array_equal(env.render(), frame)
    big = RetroEnv("troll/level1", obs="rgb", size=(160, 120))  # the context made anew
    assert big.reset(seed=0)[0].shape == (120, 160, 3)
    assert np.array_equal(env.reset(seed=0)[0], frame)  # and again: the same picture
    big.close()
    env.close()
    from game.gym import frames

    assert frames._HOST is None  # the last one to close let the context go


def test_rgb_frames_draw_small_spheres_coarser_unless_asked_not_to():
    from game.gym import frames

    coarse = RetroEnv("space/level1", obs="rgb")  # the default sphere_error_px
    frame, _ = coarse.reset(seed=0)
    lists = frames.host((80, 60)).renderer.lists.names
    slices = {k[1] for k in lists if k[0] == "sphere" and not k[3]}
    exact = RetroEnv("space/level1", obs="rgb", sphere_error_px=None)
    authored, _ = exact.reset(seed=0)
    lists = frames.host((80, 60)).renderer.lists.names
    assert min(slices) < min(k[1] for k in lists if k[0] == "sphere" and not k[3])
    diff = np.abs(frame.astype(int) - authored.astype(int)).max(axis=-1)
    assert 0 < np.count_nonzero(diff) < 0.05 * diff.size  # the rims of the small planets
    assert np.count_nonzero(diff > 8) < 0.01 * diff.size
    exact.close()
    coarse.close()


def test_actions_rewards_and_the_ends_of_an_episode():
    env = RetroEnv("space/level1", obs="state", frame_skip=4, max_ticks=40, win_bonus=7.0)
    assert env.action_space == gym.spaces.MultiBinary(8)
    assert env.action_names[:2] == ["thrust", "brake"]
    obs, info = env.reset(seed=1)
    assert set(obs) >= {"position", "enemy", "health"} and obs["position"].dtype == np.float32
    fire = np.zeros(8, np.int8)
    fire[env.action_names.index("fire")] = 1
    steps = 0
    while True:
        obs, reward, terminated, truncated, info = env.step(fire)
        steps += 1
        if terminated or truncated:
            break
    assert truncated and not terminated and steps == 10 and info["tick"] == 40
    assert "state_hash" in info and env.world.event_counts["fired"] > 0
    # the pilot wins: the reward is the score's change and the bonus
    env = RetroEnv("space/level1", obs="state", win_bonus=7.0)
    env.reset(seed=0)
    pilot = env.spec_game.bots["pilot"](0)
    total, terminated = 0.0, False
    while not terminated:
        held = pilot(env.world).held
        action = np.array([k in held for k in env._keys], np.int8)
        _, reward, terminated, truncated, info = env.step(action)
        total += reward
        assert not truncated
    assert info["outcome"] == "won" and total == info["score"] + 7.0


def test_axes_and_the_discrete_wrapper():
    env = RetroEnv("troll/level1", obs="state", axes=True)
    assert set(env.action_space) == {"keys", "axes"}
    assert env.action_space["axes"].shape == (6,)
    env.reset(seed=0)
    look = np.zeros(6, np.float32)
    look[env.axis_names.index("look_x")] = -1.0  # the stick right turns left... as a pad does
    before = env.world.objects_of("avatar")[0].yaw
    env.step({"keys": np.zeros(9, np.int8), "axes": look})
    assert env.world.objects_of("avatar")[0].yaw > before
    wrapped = DiscreteActions(RetroEnv("space/level1", obs="state"),
                              [(), ("thrust", "fire")])
    assert wrapped.action_space == gym.spaces.Discrete(2)
    wrapped.reset(seed=0)
    wrapped.step(1)
    assert wrapped.unwrapped.world.input.held == {"up", "space"}
    with pytest.raises(ValueError, match="not an action"):
        DiscreteActions(RetroEnv("space/level1", obs="state"), [("warp",)])


def test_bad_options_are_refused():
    for kwargs, message in (({"obs": "pixels"}, "obs"), ({"size": (0, 5)}, "size"),
                            ({"frame_skip": 0}, "frame_skip"), ({"axes": ("tilt",)}, "tilt"),
                            ({"sphere_error_px": 0.0}, "sphere_error_px")):
        with pytest.raises(ValueError, match=message):
            RetroEnv("space/level1", **kwargs)


def _episode(env, seed: int, actions) -> tuple[list, str]:
    obs, info = env.reset(seed=seed)
    seen = [obs]
    for a in actions:
        obs, *_ = env.step(a)
        seen.append(obs)
    return seen, info["state_hash"]


def test_the_same_seed_and_actions_give_the_same_episode_in_other_processes():
    make = partial(RetroEnv, "space/level1", obs="both", frame_skip=2)
    rng = np.random.default_rng(0)
    actions = rng.integers(0, 2, (30, 8)).astype(np.int8)
    here, hash_here = _episode(make(), 11, actions)
    vec = gym.vector.AsyncVectorEnv([make, make], context="forkserver")
    try:
        obs, info = vec.reset(seed=[11, 11])
        assert list(info["state_hash"]) == [hash_here, hash_here]
        for t, a in enumerate(actions, 1):
            obs, *_ = vec.step(np.stack([a, a]))
            for i in (0, 1):
                assert np.array_equal(obs["rgb"][i], here[t]["rgb"]), (t, i)
                assert np.array_equal(obs["position"][i], here[t]["position"]), (t, i)
    finally:
        vec.close()
    again, hash_again = _episode(make(), 11, actions)
    assert hash_again == hash_here
    assert all(np.array_equal(a["rgb"], b["rgb"]) for a, b in zip(here, again, strict=True))
    other, hash_other = _episode(make(), 12, actions[:1])
    assert hash_other != hash_here


def test_a_plugin_games_level_is_an_environment_through_its_spec_alone(marble_game):
    env = RetroEnv(marble_level(marble_game, "level2"), obs="both", axes=True,
                   render_mode="rgb_array")
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", ".*A Box observation space")
        check_env(env)
    obs, _ = env.reset(seed=0)
    assert set(obs) >= {"rgb", "position", "gem", "lives"} and obs["lives"][0] == 5
    assert env.action_names == [a.name for a in marble_game.controls.actions]
    assert env.action_names == ["up", "down", "left", "right"]


def test_state_needs_no_gl(tmp_path):
    import subprocess
    import sys

    code = ("import sys, game.gym\n"
            "env = game.gym.RetroEnv('troll/level1', obs='state')\n"
            "env.reset(seed=0)\n"
            "for _ in range(20): env.step(env.action_space.sample())\n"
            "pg = sys.modules.get('pygame')  # imported to decode images, never initialised\n"
            "up = bool(pg and (pg.get_init() or pg.display.get_init()))\n"
            "print('OpenGL' in sys.modules, up)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=120, check=True).stdout
    assert out.split() == ["False", "False"]


def test_the_training_loop_of_the_docs_runs():
    import re
    import subprocess
    import sys
    from pathlib import Path

    text = (Path(__file__).resolve().parents[1] / "docs" / "headless.md").read_text()
    section = text.split("### A training loop", 1)[1]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    assert len(code.strip().splitlines()) <= 22  # "twenty lines"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=300, check=True).stdout
    last = out.strip().splitlines()[-1]
    assert re.fullmatch(r"\d+ episodes, mean return -?\d+\.\d", last), out


def test_bench_gym_prints_steps_per_second_of_every_case_and_miniworlds_or_why_not():
    import json
    import subprocess
    import sys

    proc = subprocess.run([sys.executable, "-m", "game", "bench", "gym", "--level",
                           "space/level1", "--steps", "4", "--json"],
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    rows = [json.loads(line) for line in proc.stdout.splitlines()]
    minis = [r for r in rows if r["env"] == "MiniWorld-Hallway-v0"]
    ours = [r for r in rows if r not in minis]
    assert rows[:len(minis)] == minis and minis  # measured first, or said why not
    mini = minis[0]
    assert "missing" in mini or [(r["envs"], r.get("raster")) for r in minis] == [
        (1, None), (2, None), (1, "calling thread"), (2, "calling thread")]
    cases = {(r["obs"], r["frame_skip"], r["envs"]) for r in ours}
    assert cases == {(o, f, n) for o in ("rgb", "state") for f in (1, 4) for n in (1, 2)}
    assert all(r["env"] == "space/level1" and r["steps_per_s"] > 0 for r in ours)
    # the best of the rounds, the median round beside it
    assert all(0 < r["median_steps_per_s"] <= r["steps_per_s"] for r in ours)
    # ms a step is the best round's, rounded to 3 decimals, the rate to 1 (whose
    # rounding moves 1000 / rate by up to 50 / rate^2)
    assert all(abs(r["ms_per_step"] - 1000 / r["steps_per_s"])
               <= 5e-4 + 50 / (r["steps_per_s"] - 0.05) ** 2 + 1e-9 for r in ours)
    assert all(("vs" in r) == ("missing" not in mini and r["obs"] == "rgb"
                               and r["frame_skip"] == 1) for r in ours)
    assert all("its calling-thread figure" in r["vs"] for r in ours if "vs" in r)


def test_the_headless_modules_name_no_game():
    from tests.test_layers import game_packages, offenders, within

    games = game_packages()
    for package in ("sweep", "gym"):
        assert offenders(package, lambda m: not within(m, games)) == []
    assert offenders("sweep", lambda m: not m.startswith("game.render")) == []


@pytest.mark.parametrize("stem, expected", [
    ("level1", "retro3d/moon-level1"),
    ("v2", "retro3d/moon-v2-v0"),  # else Gymnasium reads "moon", version 2
    ("boss-v10", "retro3d/moon-boss-v10-v0"),
    ("my level!", "retro3d/moon-my_level_"),
    ("a.b", "retro3d/moon-a.b"),
])
def test_every_level_file_name_gives_an_id_gymnasium_reads_back_whole(stem, expected):
    from gymnasium.envs.registration import parse_env_id

    assert game.gym.env_id("moon", stem) == expected
    namespace, name, version = parse_env_id(expected)
    assert namespace == "retro3d" and version in (None, 0)
    assert name.startswith("moon-")


def test_level_files_whose_ids_collide_give_one_environment_and_a_warning(
        tmp_path, monkeypatch, capsys):
    from types import SimpleNamespace

    import game.core.registry as registry

    for stem in ("a b", "a_b", "v1"):
        (tmp_path / f"{stem}.toml").write_text("")
    spec = SimpleNamespace(name="moon", levels=str(tmp_path))
    monkeypatch.setattr(registry, "games", lambda: {"moon": spec})
    found = game.gym.shipped_levels()
    assert found == [("retro3d/moon-a_b", tmp_path / "a b.toml"),
                     ("retro3d/moon-v1-v0", tmp_path / "v1.toml")]
    assert "a_b.toml: no Gymnasium environment (its id retro3d/moon-a_b is a b.toml's)" \
        in capsys.readouterr().err


@pytest.mark.parametrize("level", ["space/level1", "troll/level1"])
def test_state_fields_made_at_once_are_the_numbers_made_one_by_one(level):
    """_fields converts floats and tuples in one array; the numbers are those of
    converting each field on its own, and any other value takes that path."""
    env = RetroEnv(level, obs="state")
    env.reset(seed=2)
    for _ in range(30):
        env.step(env.action_space.sample())
    values = env._observation.read(env.world)
    fast = env._flat_fields(values)
    assert fast is not None
    for name, arr in fast.items():
        one = np.asarray(values[name], np.float32).reshape(-1)
        assert arr.dtype == np.float32 and arr.tobytes() == one.tobytes()
    first = next(iter(values))
    assert env._flat_fields({**values, first: list(values[first])}) is None
    assert env._flat_fields({**values, first: (1.0,) * 99}) is None
    env.close()
