"""The Gymnasium and PettingZoo environments (antsoccer.envs).

Upstream conformance checkers on every registered id and variant; the vector env against
Gymnasium's SyncVectorEnv of the single env (one reference for every variant); the
macro-action env driven by the learning team's decisions against the built-in learning
team (the same games, bit for bit, learning included); seeding; rendering; errors.
Games are short (a few seconds of game time) except where whole games are compared.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

gym = pytest.importorskip(
    "gymnasium", reason='the environments need gymnasium: pip install "antsoccer[envs]"')
pytest.importorskip(
    "pettingzoo", reason='the environments need pettingzoo: pip install "antsoccer[envs]"')

from gymnasium.utils.env_checker import check_env  # noqa: E402
from pettingzoo.test import api_test, parallel_api_test, parallel_seed_test  # noqa: E402

import antsoccer.envs as E  # noqa: E402
from antsoccer.envs import _deps  # noqa: E402
from antsoccer.envs.gym_env import SoccerEnv, SoccerVectorEnv  # noqa: E402
from antsoccer.envs.tabular import TabularAgent  # noqa: E402
from antsoccer.errors import ConfigError, UnknownTeamError  # noqa: E402
from antsoccer.learning.config import LearnerConfig  # noqa: E402
from antsoccer.learning.score import score_rate  # noqa: E402
from antsoccer.match import Game  # noqa: E402
from antsoccer.teams.braitenberg import LearningTeam  # noqa: E402
from antsoccer.training import play_game  # noqa: E402

SHORT = {"length_s": 4.0}

#: every registered id and the option variants each is checked with
VARIANTS = {
    "antsoccer/Soccer5v5-v0": [
        {},
        {"decision": "learner", "state_encoding": "multidiscrete"},
        {"observation": "vector", "reward": "goals", "side": "east"},
        {"opponent": "empty", "team_size": 3},
        {"opponent": "market", "decision_ticks": 7},
    ],
    "antsoccer/SoccerRaw5v5-v0": [
        {},
        {"observation": "state", "reward": "paper", "side": "east", "decision_ticks": 3},
    ],
}
CASES = [(i, v) for i, vs in VARIANTS.items() for v in vs]
CASE_IDS = [f"{i.split('/')[1]}-{k}" for i, vs in VARIANTS.items() for k in range(len(vs))]


def test_every_registered_id_is_tested():
    registered = {k for k in gym.registry if k.startswith("antsoccer/")}
    assert registered == set(VARIANTS), (
        f"registered ids {sorted(registered)} but the tests check {sorted(VARIANTS)}")
    assert set(E.ENV_IDS) == registered


@pytest.mark.parametrize(("env_id", "options"), CASES, ids=CASE_IDS)
def test_gymnasium_check_env(env_id, options):
    env = gym.make(env_id, render_mode="rgb_array", **SHORT, **options)
    check_env(env.unwrapped)
    env.close()


@pytest.mark.parametrize(("env_id", "options"), CASES, ids=CASE_IDS)
def test_pettingzoo_parallel_api_and_seed(env_id, options):
    kwargs = {**E.ENV_IDS[env_id][0], **SHORT, **options}
    parallel_api_test(E.soccer_parallel_env(**kwargs), num_cycles=1000)
    parallel_seed_test(lambda: E.soccer_parallel_env(**kwargs), num_cycles=100)


@pytest.mark.filterwarnings("ignore:Observation is not a NumPy array")  # Discrete: np.int64
def test_pettingzoo_aec_api():
    api_test(E.soccer_aec_env(length_s=2.0), num_cycles=200)


@pytest.mark.parametrize(("env_id", "options"), CASES[:3] + CASES[-1:],
                         ids=CASE_IDS[:3] + CASE_IDS[-1:])
def test_vector_env_equals_sync_vector_env(env_id, options):
    """The compiled batch gives what SyncVectorEnv over the single env gives, autoreset and
    its seeds included (two games and more per slot)."""
    kwargs = {**E.ENV_IDS[env_id][0], "length_s": 2.0, **options}
    n = 3
    vec = gym.make_vec(env_id, num_envs=n, length_s=2.0, **options)
    assert isinstance(vec.unwrapped, SoccerVectorEnv)
    assert vec.metadata["autoreset_mode"] == gym.vector.AutoresetMode.NEXT_STEP
    ref = gym.vector.SyncVectorEnv([lambda: SoccerEnv(**kwargs) for _ in range(n)])
    o1, _ = vec.reset(seed=11)
    o2, _ = ref.reset(seed=11)
    np.testing.assert_array_equal(o1, o2)
    vec.action_space.seed(5)
    n_done = 0
    steps = 2 * (int(kwargs["length_s"] * 20) + 2) + 3
    for _ in range(steps):
        a = vec.action_space.sample()
        r1 = vec.step(a)
        r2 = ref.step(a)
        for x, y in zip(r1[:4], r2[:4]):
            np.testing.assert_array_equal(x, y)
        n_done += int(r1[3].sum())
    assert n_done >= 2 * n


def test_same_seed_same_episode_and_np_random():
    env = SoccerEnv(**SHORT)
    trajectories = []
    for _ in range(2):
        obs, info = env.reset(seed=7)
        env.action_space.seed(3)
        traj = [obs.copy()]
        done = False
        while not done:
            obs, r, term, trunc, info = env.step(env.action_space.sample())
            traj.append((obs.copy(), r))
            done = term or trunc
        trajectories.append((traj, info["score"]))
    assert repr(trajectories[0]) == repr(trajectories[1])
    assert info["seed"] == 7
    # resets without a seed draw game seeds from np_random: the same after the same seed
    a, b = SoccerEnv(**SHORT), SoccerEnv(**SHORT)
    a.reset(seed=1)
    b.reset(seed=1)
    seeds_a = [a.reset()[1]["seed"] for _ in range(3)]
    seeds_b = [b.reset()[1]["seed"] for _ in range(3)]
    assert seeds_a == seeds_b and len(set(seeds_a)) == 3


def _frozen_builtin(q, opponent, side, seed):
    s = 0 if side == "west" else 1
    team = LearningTeam(table=q, freeze=True)
    mems = [None, None]
    mems[s] = team.memory(None, s, seed)
    teams = ("braitenberg", opponent) if s == 0 else (opponent, "braitenberg")
    game = Game(*teams, seed, None, memories=tuple(mems))
    r = game.run()
    own, opp = (r.west_goals, r.east_goals) if s == 0 else (r.east_goals, r.west_goals)
    return game, own, opp


@pytest.mark.parametrize(("opponent", "side"), [("brian", "west"), ("gotoball", "east")])
def test_env_with_frozen_table_replays_the_builtin_team(opponent, side):
    """The macro-action env, driven by a frozen table deciding as the built-in learner
    does, plays the built-in team's games: same decisions, same world, same score-rate."""
    q = np.random.default_rng(1).normal(size=(LearnerConfig().n_states, 5))
    env = E.soccer_parallel_env(opponent=opponent, side=side, decision="learner")
    agent = TabularAgent(table=q, freeze=True)
    ours, builtin = [], []
    for seed in range(3):
        game, own, opp = _frozen_builtin(q, opponent, side, seed)
        builtin.append(score_rate(own, opp))
        ours.append(score_rate(*agent.play(env, seed)))
        np.testing.assert_array_equal(env.batch.W.robots[0], game.st.robots)
        np.testing.assert_array_equal(env.batch.W.ball[0], game.st.ball)
    assert ours == builtin


@pytest.mark.parametrize("side", ["west", "east"])
def test_env_with_tabular_learner_replays_learning(side):
    """Q(lambda) outside the simulator, on the env's states and rewards, learns exactly
    what the built-in learning team learns: the same goals and the same table."""
    env = E.soccer_parallel_env(opponent="brian", side=side, decision="learner")
    team, agent = LearningTeam(), TabularAgent()
    for seed in range(3):
        r = play_game(team, "brian", seed=seed, side=side)
        own, opp = (r.west_goals, r.east_goals) if side == "west" else (r.east_goals,
                                                                        r.west_goals)
        assert agent.play(env, seed) == (own, opp)
        np.testing.assert_array_equal(agent.table, team.table)
    assert np.abs(agent.table).sum() > 0  # it did learn something


def test_env_with_tabular_learner_replays_learning_with_an_averaged_policy():
    """The same with the robots acting on the running average of Q (policy_average_games)."""
    cfg = LearnerConfig(policy_average_games=2.0)
    env = E.soccer_parallel_env(opponent="brian", side="west", decision="learner")
    team, agent = LearningTeam(cfg), TabularAgent(cfg)
    for seed in range(3):
        r = play_game(team, "brian", seed=seed)
        assert agent.play(env, seed) == (r.west_goals, r.east_goals)
        np.testing.assert_array_equal(agent.table, team.table)
        np.testing.assert_array_equal(agent.policy.reshape(team.policy.shape), team.policy)


def test_goal_rewards_add_up_to_the_goal_difference():
    env = SoccerEnv(opponent="null", reward="goals", length_s=30.0)
    env.reset(seed=1)
    total, done = 0.0, False
    while not done:  # everyone attacks: goals against the robots that never move
        _, r, term, trunc, info = env.step(np.zeros(4, np.int64))
        total += r
        done = term or trunc
    own, opp = info["score"]
    assert own + opp > 0
    assert total == own - opp


def test_paper_rewards_per_agent_and_team():
    par = E.soccer_parallel_env(opponent="null", length_s=30.0)
    env = SoccerEnv(opponent="null", length_s=30.0)
    par.reset(seed=1)
    env.reset(seed=1)
    rng = np.random.default_rng(0)
    d = par.config.learner_config.delayed_reward
    goals = 0
    while par.agents:
        a = np.where(rng.random(4) < 0.8, 0, rng.integers(0, 5, size=4))
        _, rew, _, _, infos = par.step({ag: a[i] for i, ag in enumerate(par.agents)})
        _, team_r, _, _, info = env.step(a)
        g = infos[par.possible_agents[0]]["goal"]
        goals += abs(g)
        per = np.array(list(rew.values()))
        immediate = per - d * g
        assert set(np.unique(immediate)) <= {-1.0, 0.0, 1.0}
        assert team_r == pytest.approx(immediate.sum() + d * g)
    assert goals > 0


@pytest.mark.parametrize("side", ["west", "east"])
def test_raw_control_is_in_the_team_frame(side):
    """Heading 0 drives towards the opponent goal whichever end the side plays."""
    par = E.soccer_parallel_env(opponent="empty", control="raw", observation="vector",
                                side=side, **SHORT)
    obs, _ = par.reset(seed=0)
    x0 = {a: o[2] for a, o in obs.items()}  # distance to their goal along x
    for _ in range(40):
        obs, *_ = par.step({a: np.array([0.0, 1.0, 0.0], np.float32) for a in par.agents})
    gained = [x0[a] - o[2] for a, o in obs.items()]  # 40 ticks at 0.3 m/s: up to 0.6 m
    assert min(gained) > 0.1 and np.mean(gained) > 0.4, gained
    for o in obs.values():
        assert o[6] == pytest.approx(1.0, abs=1e-6)  # cos(heading) in the team frame


def test_rendering_rgb_array_and_human(tmp_path, monkeypatch):
    env = SoccerEnv(render_mode="rgb_array", **SHORT)
    env.reset(seed=0)
    env.step(env.action_space.sample())
    img = env.render()
    assert img.dtype == np.uint8 and img.ndim == 3 and img.shape[2] == 3
    assert img.std() > 0
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    path = tmp_path / "frame.png"
    monkeypatch.setenv("ANTSOCCER_HUMAN_PNG", str(path))
    par = E.soccer_parallel_env(render_mode="human", **SHORT)
    par.reset(seed=0)
    assert par.render() is None
    assert path.is_file() and path.stat().st_size > 0


def test_bad_input_is_refused_with_clear_messages():
    with pytest.raises(ConfigError, match="unknown environment option.*'oponent'"):
        SoccerEnv(oponent="brian")
    with pytest.raises(UnknownTeamError, match="known teams"):
        SoccerEnv(opponent="nobody")
    with pytest.raises(ConfigError, match="control must be one of"):
        SoccerEnv(control="joystick")
    with pytest.raises(ConfigError, match="decision='learner' needs macro"):
        SoccerEnv(control="raw", decision="learner")
    with pytest.raises(ConfigError, match="team_size"):
        SoccerEnv(team_size=1)
    env = SoccerEnv(**SHORT)
    env.reset(seed=0)
    with pytest.raises(ValueError, match="expected shape"):
        env.step(np.zeros(3, np.int64))
    with pytest.raises(ValueError, match="0..4"):
        env.step(np.full(4, 7))


def test_missing_dependency_names_the_pip_command():
    with pytest.raises(_deps.MissingDependency, match='pip install "antsoccer\\[envs\\]"'):
        _deps.require("antsoccer_no_such_module_xyz")


def test_docs_envs_md_is_generated_from_the_docstrings():
    from antsoccer.envs.docs import render

    page = Path(__file__).resolve().parents[1] / "docs" / "envs.md"
    assert page.read_text() == render(), "docs/envs.md is stale: python -m antsoccer.envs.docs"


def test_bench_runs():
    from antsoccer.envs.bench import bench_parallel, bench_vector

    for row in (bench_parallel(seconds=0.05, length_s=4.0),
                bench_vector(n_games=4, seconds=0.05, length_s=4.0)):
        assert row["agent_steps_per_s"] > 0 and row["ticks_per_step"] == 20


@pytest.mark.skipif(importlib.util.find_spec("stable_baselines3") is None,
                    reason='the baseline needs stable-baselines3: pip install "antsoccer[rl]"')
def test_baseline_smoke(tmp_path):
    from antsoccer.envs.baseline import main

    assert main(["--games", "2", "--envs", "2", "--n-steps", "32", "--batch-size", "32",
                 "--n-epochs", "1", "--eval-games", "2", "--out", str(tmp_path)]) == 0
    assert (tmp_path / "scorerate.png").is_file() and (tmp_path / "table.md").is_file()
