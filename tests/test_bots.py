"""Bots: the protocol (spec registration, the driver's checks, determinism, recordings),
and each shipped level won by its game's pilot and not by idle."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest

from game.core.bots import BotDriver, bot_names, make_bot
from game.core.inputs import InputScript, InputState
from game.core.level import load_level
from game.core.paths import packaged_levels
from game.core.registry import registered
from game.core.spec import Observation, spec_problems
from game.core.statehash import state_hash
from game.sim import run, simulate
from game.sweep import make_tasks, run_local
from tests.fakegame import SPEC as FAKE

SEEDS = range(8)
LIMIT = 3600  # ticks (60 s of game time): the pilots win every level inside it
LEVELS = [name for name, _ in packaged_levels()]
NO_PLAYER = {"space/flyby"}  # an attract mode: no avatar, nothing any input can change
IDLE_DEMO = 1200  # ticks idle runs a level with no player


@pytest.fixture(scope="session")
def shipped_sweeps():
    """pilot and idle over every shipped level x 8 seeds (two workers), by (bot, level).

    idle gets, on each level, a quarter more ticks than the pilot took at most to win
    it: it must not win in the time a competent player does (the whole LIMIT where
    the pilot won nothing). The pilot does not fly the demo without a player.
    """
    pilot = list(run_local(make_tasks([lv for lv in LEVELS if lv not in NO_PLAYER], SEEDS,
                                      "pilot", LIMIT), workers=2))
    out = {}
    for row in pilot:
        out.setdefault(("pilot", row["level"]), []).append(row)
    tasks = []
    for level in LEVELS:
        won = [r["ticks"] for r in out.get(("pilot", level), []) if r["outcome"] == "won"]
        limit = -(-max(won) * 5 // 4) if won else IDLE_DEMO
        tasks += make_tasks([level], SEEDS, "idle", limit)
    for row in run_local(tasks, workers=2):
        out.setdefault(("idle", row["level"]), []).append(row)
    return out


@pytest.mark.parametrize("level", LEVELS)
def test_the_pilot_wins_each_winnable_level_on_most_seeds(shipped_sweeps, level):
    if level in NO_PLAYER:  # nobody to fly: no input changes the demo, which runs on
        objects = load_level(dict(packaged_levels())[level]).objects
        assert not any(o.kind == "avatar" for o in objects)
        assert {r["outcome"] for r in shipped_sweeps[("idle", level)]} == {"running"}
        return
    rows = shipped_sweeps[("pilot", level)]
    assert [r["seed"] for r in rows] == list(SEEDS)
    outcomes = [r["outcome"] for r in rows]
    assert outcomes.count("won") >= 6, outcomes  # the level 3s are won on 7 in 8 (64 seeds)
    assert "error" not in outcomes
    assert len({r["ticks"] for r in rows}) > 1  # the seed changes the pilot's play


@pytest.mark.parametrize("level", LEVELS)
def test_idle_loses_or_never_finishes_each_level(shipped_sweeps, level):
    outcomes = [r["outcome"] for r in shipped_sweeps[("idle", level)]]
    assert set(outcomes) <= {"lost", "running"} and len(outcomes) == 8, outcomes


def test_every_game_has_the_engines_bots_and_the_built_in_ones_a_pilot():
    space, troll = (load_level(dict(packaged_levels())[n]).spec for n in
                    ("space/level1", "troll/level1"))
    assert bot_names(space) == ["idle", "random", "pilot"] == bot_names(troll)
    assert bot_names(FAKE) == ["idle", "random"]


def test_registration_checks_bots_and_observation():
    def fake(**changes):
        return replace(FAKE, **changes)

    assert spec_problems(fake(bots={"pilot": lambda seed: None})) == []
    assert "the engine's bot" in spec_problems(fake(bots={"idle": lambda s: None}))[0]
    assert "factory" in spec_problems(fake(bots={"pilot": 3}))[0]
    assert "lower-case" in spec_problems(fake(bots={"Pilot": lambda s: None}))[0]
    good = Observation({"x": (2, -1.0, 1.0)}, lambda w: {"x": (0, 0)})
    assert spec_problems(fake(observation=good)) == []
    for fields in ({"x": (0, -1.0, 1.0)}, {"x": (2, 1.0, -1.0)}, {"rgb": (1, 0.0, 1.0)},
                   {"x": (2, -1.0)}, {}):
        assert spec_problems(fake(observation=Observation(fields, good.read))), fields
    assert "read(world)" in spec_problems(fake(observation=Observation({"x": (1, 0, 1)}, 3)))[0]


def _space_world(seed=0):
    return load_level(dict(packaged_levels())["space/level1"]).build(seed)


def test_the_driver_holds_a_bot_to_the_games_controls():
    world = _space_world()
    for answer, message in ((InputState(held=frozenset({"x"})), "not a key"),
                            (InputState(held=frozenset({"w"})), "not a key"),  # keys[1]
                            (InputState(axes={"look_x": 0.5}), "not an axis"),
                            (InputState(axes={"move_x": 1.5}), "[-1, 1]"),
                            (InputState(axes={"move_x": float("nan")}), "[-1, 1]"),
                            ("up", "expected an InputState")):
        driver = BotDriver(world, lambda w, a=answer: a, name="bad")
        with pytest.raises((ValueError, TypeError), match=message.replace("[", r"\[")):
            driver.step()


def test_held_keys_become_presses_and_releases_and_left_out_axes_zero():
    world = _space_world()
    answers = iter([InputState(held=frozenset({"up"}), axes={"move_x": 0.5}),
                    InputState(held=frozenset({"up", "space"})), InputState()])
    driver = BotDriver(world, lambda w: next(answers))
    a, b, c = (driver.snapshot() for _ in range(3))
    assert a.pressed == {"up"} and a.axes == {"move_x": 0.5}
    assert b.pressed == {"space"} and b.held == {"up", "space"} and b.axes == {"move_x": 0.0}
    assert c.released == {"up", "space"} and not c.held


@pytest.mark.parametrize("bot", ["random", "pilot"])
def test_a_bot_is_deterministic_in_its_seed(bot):
    def hash_of(seed):
        world = _space_world(seed)
        BotDriver(world, make_bot(world.spec, bot, seed)).run(300, stop_at_end=False)
        return state_hash(world)

    assert hash_of(3) == hash_of(3)
    assert hash_of(3) != hash_of(4)


@pytest.mark.parametrize("level", ["space/level2", "troll/level2"])
def test_what_a_bot_pressed_replays_to_the_same_state(tmp_path, level):
    rec = tmp_path / "bot.jsonl"
    played = simulate(level, 600, 5, bot="pilot", record=str(rec))
    script = InputScript.load(rec)
    assert script.seed == 5 and played["bot"] == "pilot"
    replayed = simulate(level, 600, inputs=str(rec))
    assert replayed["state_hash"] == played["state_hash"]
    assert played["events"]["fired"] > 0  # it did something


def test_the_engines_random_bot_presses_only_the_games_action_keys():
    world = _space_world(7)
    policy = make_bot(world.spec, "random", 7)
    keys = {a.keys[0] for a in world.spec.controls.actions}
    seen = set()
    for _ in range(400):
        answer = policy(world)
        seen |= answer.held
        assert set(answer.axes) == set(world.spec.controls.axes)
        world.step(answer)
    assert seen == keys  # over 400 ticks every action was tried


def test_a_plugin_declares_its_own_bot_through_the_public_api(tmp_path):
    from game.api import InputState as PublicInputState
    from game.api.tools import make_bot as public_make_bot

    def spinner(seed):
        return lambda world: PublicInputState(held=frozenset({"spin"}))

    spec = replace(FAKE, bots={"spinner": spinner}, controls=_spin_controls())
    level = tmp_path / "fake.toml"
    level.write_text('[level]\ngame = "fake"\n\n[[objects]]\nkind = "marker"\n')
    with registered(spec):
        world = load_level(level).build(1)
        policy = public_make_bot(spec, "spinner", 1)
        BotDriver(world, policy).run(3)
        assert world.input.held == {"spin"}
        summary = simulate(str(level), 5, bot="spinner")
        assert summary["bot"] == "spinner"
        with pytest.raises(Exception, match="its bots: idle, random, spinner"):
            simulate(str(level), 5, bot="spin")


def _spin_controls():
    from game.api import Action, Controls

    return Controls(actions=(Action("spin", "Spin", ("spin",)),))


def test_simulate_refuses_bot_with_inputs_and_record_without_bot(tmp_path):
    from game.cli import main

    assert main(["simulate", "space/level1", "--ticks", "5", "--bot", "idle",
                 "--inputs", "x.jsonl"]) == 2
    assert main(["simulate", "space/level1", "--ticks", "5", "--record", "x.jsonl"]) == 2
    out = tmp_path / "idle.jsonl"
    assert main(["simulate", "space/level1", "--ticks", "5", "--bot", "idle",
                 "--record", str(out)]) == 0
    lines = [json.loads(line) for line in out.read_text().splitlines()]
    assert lines[0]["format"] == "retro3d-inputs" and lines[-1] == {"tick": 5}
    script = InputScript.load(out)
    world = run(load_level(dict(packaged_levels())["space/level1"]).build(script.seed), 5, script)
    assert world.tick == 5
