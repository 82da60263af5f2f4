"""The learner on its own: state encoding, Q(lambda), rewards, config, table files, score-rate."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from antsoccer.config import MatchConfig, RulesConfig
from antsoccer.errors import ConfigError, FileFormatError
from antsoccer.learning import qlambda as QL
from antsoccer.learning import rewards as RW
from antsoccer.learning import state as S
from antsoccer.learning.config import LearnerConfig
from antsoccer.learning.score import running_means, score_rate
from antsoccer.learning.table import ACTIONS, ExperienceTable
from antsoccer.match import Game
from antsoccer.sim.state import RX, RY
from antsoccer.teams.braitenberg import LearningTeam
from antsoccer.training import play_game

PAPER_GRID = LearnerConfig(grid_rows=3, grid_cols=3)  #: the paper's state: 81 states

L, W = 1.37, 0.7625


def _visits(q):
    return np.zeros(q.shape[0])


# -- state encoding --------------------------------------------------------------------


@pytest.mark.parametrize("x, y, cell", [
    (-1.3, -0.7, 0), (0.0, -0.7, 1), (1.3, -0.7, 2),
    (-1.3, 0.0, 3), (0.0, 0.0, 4), (1.3, 0.0, 5),
    (-1.3, 0.7, 6), (0.0, 0.7, 7), (1.3, 0.7, 8),
    (-1.39, 0.0, 3),  # past the West end wall (the bounce quirk): clamped
    (L, W, 8), (-L, -W, 0),
    (-0.4570, 0.0, 3), (-0.4563, 0.0, 4), (0.4563, 0.0, 4), (0.4570, 0.0, 5),
])
def test_ball_cell_3x3(x, y, cell):
    assert S.cell_of(x, y, L, W, 3, 3) == cell


def test_ball_cell_other_grids():
    assert S.cell_of(1.3, 0.7, L, W, 2, 4) == 7
    assert S.cell_of(-1.3, -0.7, L, W, 2, 4) == 0
    assert S.cell_of(0.1, -0.1, L, W, 2, 4) == 2
    assert S.cell_of(0.0, 0.0, L, W, 1, 1) == 0


def test_closest_and_dominance_codes():
    assert S.closest_code(0.1, 0.2, 0.3) == S.ME
    assert S.closest_code(0.2, 0.2, 0.3) == S.ME  # ties go to me
    assert S.closest_code(0.3, 0.2, 0.25) == S.TEAMMATE
    assert S.closest_code(0.3, 0.2, 0.2) == S.TEAMMATE
    assert S.closest_code(0.3, 0.2, 0.1) == S.OPPONENT
    assert S.closest_code(0.3, math.inf, math.inf) == S.ME
    assert S.dominance_code(2, 1) == S.OURS == 2
    assert S.dominance_code(1, 3) == S.THEIRS == 1
    assert S.dominance_code(1, 1) == S.EQUAL == 0
    assert S.dominance_code(0, 0) == S.EQUAL


def test_encode_decode_and_names():
    for s in range(81):
        assert S.encode(*S.decode(s)) == s
    assert S.encode(4, S.ME, S.OURS) == 4 * 9 + 2
    names = S.state_names(3, 3)
    assert len(names) == 81 and names[38] == "cell4(r1,c1)/me/ours"


def test_field_rank_orders_the_field_players_by_distance_to_the_ball():
    team = np.zeros((5, 4))
    team[:, 2] = [0.5, 0.1, 0.5, 0.9, 0.0]  # squared distances; row 4 the goalie (not ranked)
    assert [S.field_rank(team, 4, i, True) for i in range(4)] == [1, 0, 2, 3]  # tie: row order
    assert S.field_rank(team, 4, 3, False) == 0  # robots see nobody on the first tick


def test_state_ranks_extend_the_paper_index_and_names():
    for s in range(81):
        assert S.with_rank(s, 3, 1) == s  # R = 1: the paper's index
        assert [S.with_rank(s, k, 3) for k in range(4)] == [3 * s, 3 * s + 1, 3 * s + 2,
                                                             3 * s + 2]  # ranks >= R-1 merge
    names = S.state_names(3, 3, 4)
    assert len(names) == 324 == PAPER_GRID.with_(state_ranks=4).n_states
    assert names[38 * 4 + 3] == "cell4(r1,c1)/me/ours/rank3"
    with pytest.raises(ConfigError, match="state_ranks must be 1"):
        LearnerConfig(state_ranks=5)


def test_a_ranked_team_learns_in_ranked_states_and_its_table_is_its_own(tmp_path):
    team = LearningTeam(PAPER_GRID.with_(state_ranks=4))
    for seed in range(3):
        play_game(team, "brian", seed=seed)
    visits = team.visits.sum(axis=1).reshape(81, 4)  # [paper state, rank]
    closest = (np.arange(81) // 3) % 3
    assert visits[closest == S.ME, 1:].sum() == 0  # nearest to the ball: rank 0
    assert visits[closest == S.TEAMMATE, 1:].sum() > 0
    assert visits[closest == S.OPPONENT].sum(axis=0).min() > 0  # every rank meets one
    path = team.save(tmp_path / "ranked.json")
    with pytest.raises(FileFormatError, match="state_ranks 4, the config 1"):
        ExperienceTable.load(path, expect=PAPER_GRID)


def test_state_of_counts_the_robot_itself_only_in_the_cell():
    team = np.array([[0.1, 0.1], [0.3, -0.1], [-1.2, 0.0]])
    opps = np.array([[0.2, 0.0], [1.0, 0.5]])
    # ball at (0, 0): cell 4 holds two of ours and one of theirs; robot 0 is nearest
    s = S.state_of(0.0, 0.0, team, 3, 0, True, opps, 2, L, W, 3, 3)
    assert S.decode(s) == (4, S.ME, S.OURS)
    # robot 1: the opponent at (0.2, 0) is nearer than it, but robot 0 nearer still
    assert S.decode(S.state_of(0.0, 0.0, team, 3, 1, True, opps, 2, L, W, 3, 3)) == \
        (4, S.TEAMMATE, S.OURS)
    # two opponents in the cell against one of ours: theirs
    opps2 = np.array([[0.2, 0.0], [-0.2, 0.0]])
    team2 = np.array([[0.15, 0.15], [1.0, 0.6], [-1.2, 0.0]])
    assert S.decode(S.state_of(0.0, 0.0, team2, 3, 1, True, opps2, 2, L, W, 3, 3)) == \
        (4, S.OPPONENT, S.THEIRS)
    assert S.decode(S.state_of(0.0, 0.0, team2, 3, 0, True, opps2, 2, L, W, 3, 3)) == \
        (4, S.OPPONENT, S.THEIRS)
    # the robot sees nobody on the first tick: only itself counts
    assert S.decode(S.state_of(0.0, 0.0, team2, 3, 1, False, opps2, 2, L, W, 3, 3)) == \
        (4, S.ME, S.EQUAL)


_coord = st.floats(-1.6, 1.6, allow_nan=False)


@settings(max_examples=200, deadline=None)
@example(team_xy=[(0.1, 0.2), (0.3, 0.0)], opps_xy=[(-0.1, 0.2)], bx=0.0, by=0.2, see=True,
         grid=(3, 3))  # me and an opponent at the same distance: the tie rule decides
@given(st.lists(st.tuples(_coord, _coord), min_size=1, max_size=5),
       st.lists(st.tuples(_coord, _coord), max_size=5), _coord, _coord, st.booleans(),
       st.sampled_from([(2, 2), (3, 3), (4, 4), (2, 5)]))
def test_state_from_picture_is_state_of(team_xy, opps_xy, bx, by, see, grid):
    """The learner's per-tick picture (distances and cells once a tick) gives every robot
    exactly the state state_of computes from positions, ties and borders included."""
    rows, cols = grid
    team = np.zeros((len(team_xy), 4))
    team[:, :2] = team_xy
    opps = np.zeros((max(len(opps_xy), 1), 4))
    opps[:len(opps_xy), :2] = np.reshape(opps_xy, (-1, 2))
    S.fill_picture(team, len(team_xy), bx, by, L, W, rows, cols)
    S.fill_picture(opps, len(opps_xy), bx, by, L, W, rows, cols)
    ball_cell = S.cell_of(bx, by, L, W, rows, cols)
    for me in range(len(team_xy)):
        assert S.state_from_picture(ball_cell, team, len(team_xy), me, see, opps,
                                    len(opps_xy), bx, by, L, W, rows, cols) == S.state_of(
            bx, by, team, len(team_xy), me, see, opps, len(opps_xy), L, W, rows, cols)


def _states_after_one_tick(side, robots_own, opps_own):
    """aux state labels of the learner after its second control call (robots seen)."""
    n = len(robots_own)
    cfg = MatchConfig(rules=RulesConfig(length_s=0.1), west_size=n, east_size=len(opps_own))
    team = LearningTeam(PAPER_GRID.with_(forced_action=2))
    if side == 0:
        game = Game("braitenberg", "null", 0, cfg, memories=(team.memory(cfg, 0, 0), None))
        mine, theirs, sgn = range(n), range(n, 2 * n), 1.0
    else:
        cfg = cfg.with_(west_size=len(opps_own), east_size=n)
        game = Game("null", "braitenberg", 0, cfg, memories=(None, team.memory(cfg, 1, 0)))
        mine, theirs, sgn = range(len(opps_own), len(opps_own) + n), range(len(opps_own)), -1.0
    for k, (x, y) in zip(mine, robots_own):
        game.st.robots[k, RX], game.st.robots[k, RY] = sgn * x, sgn * y
    for k, (x, y) in zip(theirs, opps_own):
        game.st.robots[k, RX], game.st.robots[k, RY] = sgn * x, sgn * y
    rec = game.run(record=True).recording
    return [int(rec.aux[2, k, 1]) for k in mine]


def test_east_sees_the_same_states_as_west_in_its_own_frame():
    robots = [(0.1, 0.12), (0.6, 0.5), (-0.5, -0.5), (0.9, -0.2), (-1.2, 0.0)]
    opps = [(0.25, -0.1), (-0.2, 0.05), (1.0, 0.3), (0.5, -0.6), (1.25, 0.0)]
    west = _states_after_one_tick(0, robots, opps)
    east = _states_after_one_tick(1, robots, opps)
    assert west == east
    assert S.decode(west[0])[0] == 4


# -- Q(lambda) -------------------------------------------------------------------------


def test_rng_is_deterministic_and_uniform():
    a = np.zeros(1, np.int64)
    b = np.zeros(1, np.int64)
    QL.seed_rng(a, 0, 42)
    QL.seed_rng(b, 0, 42)
    xs = [QL.uniform(a, 0) for _ in range(20000)]
    assert xs[:50] == [QL.uniform(b, 0) for _ in range(50)]
    assert min(xs) >= 0.0 and max(xs) < 1.0
    assert abs(np.mean(xs) - 0.5) < 0.01
    counts = np.bincount([QL.randint(a, 0, 5) for _ in range(10000)], minlength=5)
    assert counts.min() > 1800


def test_exploration_schedule():
    assert QL.epsilon_at(0.7, 0.0, 10.0) == 1.0
    assert QL.epsilon_at(0.7, 10.0, 10.0) == pytest.approx(0.7)
    assert QL.epsilon_at(0.7, 25.0, 10.0) == pytest.approx(0.7 ** 2.5)
    assert QL.epsilon_at(0.7, 120.0, 10.0) == pytest.approx(0.7 ** 12)


def test_exploration_restarts_each_game():
    """Each game's first decisions are random again: the schedule restarts at kick-off."""
    team = LearningTeam(LearnerConfig(exploration_k=0.5, exploration_tau_s=10.0,
                                      shared_choice=False))  # every robot draws
    explored = []
    for seed in range(3):
        play_game(team, "empty", seed=seed)
        explored.append(team.stats()["explored"])
    assert min(explored) >= 10
    assert explored[2] > 0.3 * explored[0]


def test_greedy_breaks_ties_at_random_and_choose_reports_exploration():
    rng = np.zeros(1, np.int64)
    QL.seed_rng(rng, 0, 1)
    q = np.zeros(10)
    picks = {QL.greedy(q, 0, 5, rng, 0) for _ in range(200)}
    assert picks == {0, 1, 2, 3, 4}
    q[5 + 3] = 1.0
    assert {QL.greedy(q, 1, 5, rng, 0) for _ in range(50)} == {3}
    a, explored = QL.choose(q, 1, 5, 0.0, rng, 0)
    assert (a, explored) == (3, False)
    flags = [QL.choose(q, 1, 5, 1.0, rng, 0) for _ in range(500)]
    assert all(e == (a != 3) for a, e in flags)
    assert any(e for _, e in flags)


def _chain_values(gamma, n=4):
    """Q* of the chain: action 0 moves right (from the last state: reward 1, back to 0),
    action 1 stays (reward 0); the other three actions also stay."""
    v_last = 1.0 / (1.0 - gamma ** n)
    v = np.array([gamma ** (n - 1 - s) * v_last for s in range(n)])
    q = np.empty((n, 5))
    q[:, 0] = [gamma * v[s + 1] if s < n - 1 else 1.0 + gamma * v[0] for s in range(n)]
    q[:, 1:] = (gamma * v)[:, None]
    return q


@pytest.mark.parametrize("lam", [0.0, 0.8])
def test_watkins_q_lambda_learns_the_chain(lam):
    n, gamma = 4, 0.9
    q = np.zeros(n * 5)
    e = np.zeros(n * 5)
    rng = np.zeros(1, np.int64)
    QL.seed_rng(rng, 0, 7)
    s = 0
    a, _ = QL.choose(q, s, 5, 0.5, rng, 0)
    for _ in range(60000):
        if a == 0:
            r, s2 = (1.0, 0) if s == n - 1 else (0.0, s + 1)
        else:
            r, s2 = 0.0, s
        a2, _ = QL.choose(q, s2, 5, 0.5, rng, 0)
        QL.watkins_update(q, e, s, a, r, s2, a2, 0.05, gamma, lam, True, 5, _visits(q),
                          False, 0.0)
        s, a = s2, a2
    assert q.reshape(n, 5) == pytest.approx(_chain_values(gamma, n), rel=0.08)


def test_traces_replacing_decay_and_cut_on_exploration():
    q = np.zeros(2 * 5)
    q[5 + 2] = 1.0  # the greedy action of state 1 is 2
    e = np.zeros(2 * 5)
    e[3] = 0.5  # an old trace on state 0, action 3
    # greedy next action: traces decay by gamma * lambda, e(s, a) replaced by 1
    QL.watkins_update(q, e, 0, 1, 0.0, 1, 2, 0.1, 0.9, 0.8, True, 5, _visits(q), False, 0.0)
    assert e[1] == pytest.approx(0.72)
    assert e[3] == 0.0  # replacing: the other actions of the state are cleared
    e[6] = 0.5
    # exploratory next action (not the greedy 2): every trace is cut
    QL.watkins_update(q, e, 0, 1, 0.0, 1, 4, 0.1, 0.9, 0.8, True, 5, _visits(q), False, 0.0)
    assert not e.any()
    # accumulating traces add up
    e2 = np.zeros(10)
    e2[1] = 0.5
    QL.watkins_update(q, e2, 0, 1, 0.0, 1, 2, 0.1, 0.9, 0.8, False, 5, _visits(q), False, 0.0)
    assert e2[1] == pytest.approx(1.5 * 0.72)


def test_exploration_floor_keeps_a_learning_game_exploring_and_k_zero_greedy():
    assert QL.epsilon_at(0.6, 60.0, 3.0, 0.05) == 0.05
    assert QL.epsilon_at(0.6, 0.0, 3.0, 0.05) == 1.0
    assert QL.epsilon_at(0.0, 60.0, 3.0, 0.05) == 0.0  # frozen teams stay greedy
    with pytest.raises(ConfigError, match="exploration_floor"):
        LearnerConfig(exploration_floor=1.5)


def test_negative_step_damps_only_negative_td_errors():
    """Hysteretic Q-learning: a negative delta moves Q by beta times the step."""
    for r, beta, expected in ((1.0, 0.5, 0.1), (-1.0, 0.5, -0.05), (-1.0, 1.0, -0.1)):
        q = np.zeros(10)
        e = np.zeros(10)
        QL.watkins_update(q, e, 0, 1, r, 1, 2, 0.1, 0.9, 0.8, True, 5, _visits(q), False, 0.0,
                          beta)
        assert q[1] == pytest.approx(expected)
    with pytest.raises(ConfigError, match="negative_step"):
        LearnerConfig(negative_step=0.0)


def test_sarsa_bootstraps_on_the_next_action_and_keeps_traces_on_exploration():
    q = np.zeros(2 * 5)
    q[5 + 2] = 1.0  # greedy action of state 1 is 2 ...
    q[5 + 4] = 0.5  # ... and the next action taken is 4 (exploratory)
    e = np.zeros(10)
    delta = QL.watkins_update(q, e, 0, 1, 0.0, 1, 4, 0.1, 0.9, 0.8, True, 5, _visits(q),
                              False, 0.0, 1.0, True)
    assert delta == pytest.approx(0.9 * 0.5)
    assert e[1] == pytest.approx(0.72)  # not cut
    with pytest.raises(ConfigError, match="td_rule must be one of watkins, sarsa"):
        LearnerConfig(td_rule="expected")


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**31), st.booleans(), st.booleans(), st.sampled_from([0.0, 0.3]),
       st.sampled_from([1.0, 0.4]), st.booleans())
def test_listed_traces_are_the_dense_update(seed, replacing, counted, gap, beta, sarsa):
    """The learning team's Q(lambda) over its list of live traces changes the table, the
    traces and the visits exactly as the dense update over every entry does, across
    greedy steps, cuts on exploration, terminal steps and clears at goals."""
    n, A = 7, 5
    rng = np.random.default_rng(seed)
    q = rng.normal(size=n * A)
    q2 = q.copy()
    e, e2 = np.zeros(n * A), np.zeros(n * A)
    v, v2 = np.zeros(n * A), np.zeros(n * A)
    active = np.zeros(1 + n * A, np.int64)
    for _ in range(300):
        s, a, s2 = rng.integers(n), rng.integers(A), rng.integers(n)
        a2 = int(np.argmax(q[s2 * A:(s2 + 1) * A])) if rng.random() < 0.8 else \
            int(rng.integers(A))
        r = float(rng.normal())
        kind = rng.random()
        if kind < 0.05:
            d1 = QL.watkins_terminal(q, e, s, a, r, 0.1, replacing, A, v, counted)
            d2 = QL.watkins_terminal_listed(q2, e2, active, s, a, r, 0.1, replacing, A, v2,
                                            counted)
        elif kind < 0.1:
            e[:] = 0.0
            QL.clear_listed(e2, active)
            d1 = d2 = 0.0
        else:
            d1 = QL.watkins_update(q, e, s, a, r, s2, a2, 0.1, 0.9, 0.95, replacing, A, v,
                                   counted, gap, beta, sarsa)
            d2 = QL.watkins_update_listed(q2, e2, active, s, a, r, s2, a2, 0.1, 0.9, 0.95,
                                          replacing, A, v2, counted, gap, beta, sarsa)
        assert d1 == d2
        np.testing.assert_array_equal(q, q2)
        np.testing.assert_array_equal(e, e2)
        np.testing.assert_array_equal(v, v2)
        live = sorted(active[1:1 + active[0]])
        assert live == list(np.flatnonzero(e2))  # every live trace listed, once


def test_watkins_update_delta():
    q = np.zeros(10)
    q[5:] = [0.0, 2.0, 0.0, 0.0, 0.0]
    e = np.zeros(10)
    delta = QL.watkins_update(q, e, 0, 0, 1.0, 1, 1, 0.5, 0.9, 0.8, True, 5, _visits(q),
                              False, 0.0)
    assert delta == pytest.approx(1.0 + 0.9 * 2.0)
    assert q[0] == pytest.approx(0.5 * 2.8)


def test_normalisation_initial_probabilities_are_point_two():
    assert np.allclose(QL.probabilities(np.zeros((81, 5))), 0.2)
    assert np.allclose(ExperienceTable.uniform().probabilities, 0.2)
    assert np.allclose(LearningTeam().probabilities, 0.2)
    p = QL.probabilities(np.array([[0.0, 1.0, 2.0, 3.0, 4.0]]), eps=0.0)
    assert p.sum() == pytest.approx(1.0) and p[0, 0] == 0.0 and p[0, 4] == pytest.approx(0.4)
    out = np.zeros(5)
    q = np.array([1.0, 3.0, 1.0, 1.0, 2.0])
    QL.normalise_row(q, 0, 5, 0.01, out)
    assert out == pytest.approx(QL.probabilities(q[None], 0.01)[0])


# -- rewards ---------------------------------------------------------------------------


def test_immediate_reward_cases():
    f = RW.immediate_reward
    assert f(0.2, 0.05, False, False, 1.0) == 1.0  # ball forward
    assert f(-0.2, 0.05, False, False, 1.0) == -1.0  # ball back
    assert f(0.01, 0.05, False, False, 1.0) == 0.0
    assert f(0.0, 0.05, True, False, 2.0) == 2.0  # we touched it
    assert f(0.0, 0.05, False, True, 1.0) == -1.0  # an opponent got it
    assert f(0.3, 0.05, False, True, 1.0) == 0.0  # forward but lost
    g = RW.action_reward
    own, team = RW.OWN_TOUCH, RW.TEAM_TOUCH
    assert g(0.3, 0.05, False, True, False, 1.0, own) == 0.0  # not my touch
    assert g(0.3, 0.05, True, False, False, 1.0, own) == 1.0
    assert g(0.0, 0.05, True, False, False, 1.0, own) == 0.0  # touched, nothing gained
    assert g(0.0, 0.05, True, True, False, 1.0, own) == 1.0  # and a teammate got it
    assert g(0.0, 0.05, True, False, True, 1.0, own) == -1.0
    assert g(0.0, 0.05, False, True, False, 1.0, team) == 1.0  # team events
    # progress: the ball's progress alone, whoever touched it
    assert g(0.3, 0.05, False, False, True, 2.0, RW.PROGRESS) == 2.0
    assert g(0.0, 0.05, True, True, False, 2.0, RW.PROGRESS) == 0.0
    assert g(-0.3, 0.05, True, False, False, 2.0, RW.PROGRESS) == -2.0
    assert g(-0.3, 0.05, True, False, False, 2.0, RW.PROGRESS_LINEAR) == pytest.approx(-0.6)


def test_delayed_reward_once_per_shared_entry():
    """Mode "once": an entry in several robots' histories gets D/k once, with its
    smallest k; per robot it would get one D/k per history."""
    hs = 4
    hists = np.zeros((3, hs), np.int64)
    heads = np.zeros(3, np.int64)
    counts = np.zeros(3, np.int64)
    for i, entries in enumerate([(5, 8, 3), (3, 5), (9, 3, 9)]):
        for e in entries:
            heads[i], counts[i] = RW.history_push(hists[i], hs, heads[i], counts[i], e)
    q = np.zeros(12)
    RW.apply_delayed_once(q, hists, hs, heads, counts, 3, 1.0, 10.0, 0.1, False)
    # 3 is latest (k=1) in robot 0; 5 latest in robot 1; 9 latest in robot 2; 8 is k=2
    assert q[3] == pytest.approx(1.0)
    assert q[5] == pytest.approx(1.0)
    assert q[9] == pytest.approx(1.0)
    assert q[8] == pytest.approx(0.5)
    per_robot = np.zeros(12)
    for i in range(3):
        RW.apply_delayed(per_robot, hists[i], hs, heads[i], counts[i], 1.0, 10.0, 0.1)
    assert per_robot[3] == pytest.approx(1.0 + 0.5 + 0.5)  # robot 0 k=1, robot 1 k=2, robot 2 k=2
    assert q.sum() < per_robot.sum()


def test_k_zero_never_explores():
    """K = 0 is purely greedy from kick-off on (0 ** 0 would be 1 at t = 0)."""
    assert QL.epsilon_at(0.0, 0.0, 10.0) == 0.0
    team = LearningTeam(LearnerConfig(exploration_k=0.0))
    for seed in range(3):
        play_game(team, "brian", seed=seed)
        st = team.stats()
        assert st["decisions"] > 100
        assert st["explored"] == 0


def test_delayed_weights_d_over_k():
    assert RW.delayed_weights(4, 10.0) == pytest.approx([10.0, 5.0, 10 / 3, 2.5])


def test_history_ring_and_delayed_reward():
    hs = 3
    hist = np.zeros(hs, np.int64)
    head, count = 0, 0
    for entry in (7, 7, 9, 4, 4, 12):  # repeated entries are not added
        head, count = RW.history_push(hist, hs, head, count, entry)
    assert count == 3
    q = np.zeros(20)
    RW.apply_delayed(q, hist, hs, head, count, 1.0, 10.0, 0.1)
    # most recent first: 12 gets D/1, 4 gets D/2, 9 gets D/3; 7 fell out
    assert q[12] == pytest.approx(1.0)
    assert q[4] == pytest.approx(0.5)
    assert q[9] == pytest.approx(1 / 3)
    assert q[7] == 0.0
    RW.apply_delayed(q, hist, hs, head, count, -1.0, 10.0, 0.1)
    assert not q.any()


# -- config ----------------------------------------------------------------------------


def test_config_defaults_and_aliases():
    c = LearnerConfig()
    assert (c.exploration_k, c.grid_rows, c.grid_cols, c.history_size) == (0.6, 1, 1, 10)
    assert (c.immediate_reward, c.delayed_reward, c.n_states) == (1.0, 10.0, 9)
    assert c.shared_choice and not c.with_params(["preset=paper"]).shared_choice
    assert c.with_params(["preset=paper"]).gd == "3x3"
    assert (c.alpha, c.exploration_tau_s, c.step_size) == (0.01, 3.0, "counted")
    assert (c.immediate_reward_mode, c.delayed_reward_mode) == ("progress", "per_robot")
    assert c.redecide_on_state_change is False
    c2 = c.with_params(["K=0.6", "GD=4x2", "HS=5", "I=2", "D=20", "lambda=0.5",
                        "replacing_traces=false"])
    assert (c2.exploration_k, c2.grid_rows, c2.grid_cols, c2.history_size) == (0.6, 4, 2, 5)
    assert (c2.immediate_reward, c2.delayed_reward, c2.lam) == (2.0, 20.0, 0.5)
    assert c2.replacing_traces is False
    assert c.with_params(["GD=4"]).n_cells == 16
    assert LearnerConfig.from_dict(c2.to_dict()) == c2
    assert LearnerConfig.from_dict({"K": 0.8}).exploration_k == 0.8


@pytest.mark.parametrize("params, words", [
    (["K=1.5"], "K (exploration_k)"), (["GD=0x3"], "GD"), (["GD=three"], "GD"),
    (["alpha=0"], "alpha"), (["HS=0"], "HS"), (["bogus=1"], "unknown learner parameter"),
    (["K"], "NAME=VALUE"), (["HS=2.5"], "history_size must be an integer"),
    (["robot_safety=0.5"], "robot_safety"), (["forced_action=7"], "forced_action"),
    (["alpha=nan"], "alpha"),
])
def test_config_errors_are_clear(params, words):
    with pytest.raises(ConfigError, match=words.replace("(", r"\(").replace(")", r"\)")):
        LearnerConfig().with_params(params)


def test_config_json_file(tmp_path):
    c = LearnerConfig(exploration_k=0.55, history_size=7)
    p = tmp_path / "c.json"
    c.to_json_file(p)
    assert LearnerConfig.from_json_file(p) == c
    p.write_text("{not json")
    with pytest.raises(ConfigError, match="not valid JSON"):
        LearnerConfig.from_json_file(p)
    with pytest.raises(ConfigError, match="does not exist"):
        LearnerConfig.from_json_file(tmp_path / "missing.json")
    p.write_text(json.dumps({"exploration_k": "high"}))
    with pytest.raises(ConfigError, match="exploration_k"):
        LearnerConfig.from_json_file(p)


# -- table files -----------------------------------------------------------------------


def _table():
    rng = np.random.default_rng(3)
    return ExperienceTable(PAPER_GRID, rng.normal(size=(81, 5)), games_played=12)


def test_table_round_trip_and_self_description(tmp_path):
    t = _table()
    p = t.save(tmp_path / "t.json")
    assert [x.name for x in tmp_path.iterdir()] == ["t.json"]  # no temp file left
    data = json.loads(p.read_text())
    assert data["format"] == "antsoccer-experience-table" and data["version"] == 1
    assert data["shape"] == [81, 5] and data["actions"] == list(ACTIONS)
    assert data["state_variables"] == ["ballCell", "closest", "dominance"]
    assert len(data["states"]) == 81 and data["games_played"] == 12
    assert np.allclose(np.array(data["probabilities"]).sum(axis=1), 1.0)
    back = ExperienceTable.load(p)
    assert np.array_equal(back.q, t.q)  # exact: JSON keeps doubles by repr
    assert back.config == t.config and back.games_played == 12


def _write(path, mutate):
    data = _table().to_dict()
    mutate(data)
    path.write_text(json.dumps(data))
    return path


@pytest.mark.parametrize("mutate, words", [
    (lambda d: d.update(format="something-else"), "not an experience table"),
    (lambda d: d.update(version=2), "version 2 is not supported"),
    (lambda d: d.update(shape=[80, 5]), "does not fit its grid"),
    (lambda d: d.update(q=d["q"][:-1]), "q has shape"),
    (lambda d: d.update(actions=["a", "b", "c", "d", "e"]), "actions"),
    (lambda d: d.pop("q"), "missing field 'q'"),
    (lambda d: d["config"].update(grid_rows=4), "does not fit its grid"),
    (lambda d: d["config"].update(alpha=-1), "bad config"),
    (lambda d: d.update(games_played=-3), "games_played"),
    (lambda d: d["q"][3].__setitem__(2, "x"), "not a table of numbers"),
])
def test_incompatible_tables_are_refused(tmp_path, mutate, words):
    p = _write(tmp_path / "t.json", mutate)
    with pytest.raises(FileFormatError, match=words):
        ExperienceTable.load(p)


def test_corrupt_and_nan_tables_are_refused(tmp_path):
    p = _table().save(tmp_path / "t.json")
    text = p.read_text()
    p.write_text(text[: len(text) // 2])
    with pytest.raises(FileFormatError, match="corrupt JSON"):
        ExperienceTable.load(p)
    data = json.loads(text)
    data["q"][0][0] = float("nan")
    p.write_text(json.dumps(data))  # Python writes NaN
    with pytest.raises(FileFormatError, match="NaN"):
        ExperienceTable.load(p)
    p.write_text("[1, 2]")
    with pytest.raises(FileFormatError, match="JSON object"):
        ExperienceTable.load(p)
    with pytest.raises(FileFormatError, match="does not exist"):
        ExperienceTable.load(tmp_path / "none.json")
    bad = _table()
    bad.q[0, 0] = np.inf
    with pytest.raises(FileFormatError, match="non-finite"):
        bad.save(tmp_path / "inf.json")


def test_table_with_another_grid_is_refused_for_a_config(tmp_path):
    c = LearnerConfig(grid_rows=4, grid_cols=4)
    p = ExperienceTable(c, np.zeros((c.n_states, 5))).save(tmp_path / "t.json")
    assert ExperienceTable.load(p).config.gd == "4x4"
    with pytest.raises(FileFormatError, match="GD 4x4 differs from the config's GD 3x3"):
        ExperienceTable.load(p, expect=PAPER_GRID)
    with pytest.raises(FileFormatError, match="GD 4x4"):
        LearningTeam().load(p)


# -- score-rate ------------------------------------------------------------------------


@pytest.mark.parametrize("own, opp, rate", [(3, 1, 3 * 2 / 4), (1, 3, 3 * -2 / 4), (0, 0, 0.0),
                                            (2, 2, 0.0), (5, 0, 5.0), (0, 4, -4.0)])
def test_score_rate(own, opp, rate):
    assert score_rate(own, opp) == pytest.approx(rate)


def test_score_rate_is_vectorised():
    own = np.array([3, 1, 0, 5])
    opp = np.array([1, 3, 0, 0])
    assert score_rate(own, opp) == pytest.approx([1.5, -1.5, 0.0, 5.0])
    assert running_means([1.0] * 10 + [3.0] * 10 + [5.0] * 5) == [1.0, 3.0]


def test_counted_step_size_is_a_sample_average_then_alpha():
    """step_size "counted": an entry's first 1/alpha updates average its targets exactly;
    after that it moves by alpha like the constant rule."""
    q = np.zeros(10)
    e = np.zeros(10)
    vis = np.zeros(10)
    rewards = [1.0, 3.0, -1.0, 5.0]
    for r in rewards:  # gamma 0: the target is the reward; s2 = 1 (another state)
        QL.watkins_update(q, e, 0, 0, r, 1, 0, 0.1, 0.0, 0.0, True, 5, vis, True, 0.0)
    assert vis[0] == 4
    assert q[0] == pytest.approx(np.mean(rewards))
    for _ in range(20):
        QL.watkins_update(q, e, 0, 0, 0.0, 1, 0, 0.1, 0.0, 0.0, True, 5, vis, True, 0.0)
    before = q[0]
    QL.watkins_update(q, e, 0, 0, 1.0, 1, 0, 0.1, 0.0, 0.0, True, 5, vis, True, 0.0)
    assert q[0] == pytest.approx(before + 0.1 * (1.0 - before))  # 25 visits > 1/alpha
    q2 = np.zeros(10)
    QL.watkins_update(q2, np.zeros(10), 0, 0, 1.0, 1, 0, 0.1, 0.0, 0.0, True, 5,
                      np.zeros(10), False, 0.0)
    assert q2[0] == pytest.approx(0.1)  # constant: alpha from the first update
