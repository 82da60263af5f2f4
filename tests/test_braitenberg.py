"""The learning team in games: registry, memory, determinism, and that it learns."""

from __future__ import annotations

import numpy as np
import pytest

from antsoccer import match
from antsoccer.config import MatchConfig
from antsoccer.learning.config import LearnerConfig
from antsoccer.match import Game
from antsoccer.teams import braitenberg as B
from antsoccer.teams.registry import get_team
from antsoccer.training import play_game


def test_registered_with_aliases():
    spec = get_team("braitenberg")
    assert get_team("BraitenbergTeam") is spec and get_team("learner") is spec
    fmem, imem = spec.make_memory(MatchConfig(), 0, 3)
    assert fmem.dtype == np.float64 and imem.dtype == np.int64
    assert np.allclose(B.LearningTeam().probabilities, 0.2)


@pytest.mark.parametrize("west, east", [("braitenberg-fresh", "null"), ("gotoball", "learner")])
def test_plays_through_the_registry_with_a_fresh_table(west, east):
    result = match.play_game(west, east, seed=4, record=True)
    rec = result.recording
    side = slice(0, 5) if west.startswith("braitenberg") else slice(5, 10)
    moved = np.hypot(*(rec.robots[-1, side, :2] - rec.robots[0, side, :2]).T)
    assert (moved > 0.05).sum() >= 3
    actions = rec.aux[1:, side, 0]
    assert set(np.unique(actions[:, :4])) <= {0, 1, 2, 3, 4}
    assert (actions[:, 4] == 5).all()  # player 0 is the goalie
    states = rec.aux[1:, side, 1]
    assert states.min() >= 0 and states.max() < 81


def test_same_seed_same_game_and_same_table():
    runs = []
    for _ in range(2):
        team = B.LearningTeam()
        scores = [(r.west_goals, r.east_goals) for r in
                  (play_game(team, "null", seed=s) for s in range(3))]
        runs.append((scores, team.table.copy()))
    assert runs[0][0] == runs[1][0]
    assert np.array_equal(runs[0][1], runs[1][1])


def test_learning_changes_the_table_freeze_does_not():
    team = B.LearningTeam()
    play_game(team, "empty", seed=1)
    assert team.games_played == 1
    assert np.any(team.table != 0.0)
    q = team.table.copy()
    frozen = B.LearningTeam(table=q, freeze=True)
    play_game(frozen, "null", seed=2)
    assert np.array_equal(frozen.table, q)
    assert frozen.games_played == 0
    assert frozen.stats()["updates"] == 0


def test_forced_action_runs_that_action_and_does_not_learn():
    team = B.LearningTeam(LearnerConfig(forced_action=2))
    result = play_game(team, "empty", seed=0, record=True)
    assert (result.recording.aux[1:, :4, 0] == 2).all()
    assert not team.table.any()


def test_one_table_serves_either_side():
    team = B.LearningTeam()
    r = play_game(team, "null", seed=3, side="east")
    assert r.west == "null" and r.east == "braitenberg"
    assert team.games_played == 1 and team.table.any()


def test_save_and_load_round_trip(tmp_path):
    team = B.LearningTeam(LearnerConfig(history_size=7))
    play_game(team, "empty", seed=0)
    path = team.save(tmp_path / "t.json")
    back = B.LearningTeam.from_file(path)
    assert back.config == team.config and back.games_played == 1
    assert np.array_equal(back.table, team.table)
    other = B.LearningTeam(LearnerConfig(history_size=7))
    other.load(path)
    assert np.array_equal(other.table, team.table)


def test_the_kernel_allocates_nothing_per_tick():
    """The kernel runs inside a loop compiled without reference counting (``_nrt=False``),
    where any allocation fails to compile; and a stand-alone ``_nrt=False`` tick compiles."""
    from numba import njit

    from antsoccer.match import run_game
    from antsoccer.sim.physics import physics_step

    assert run_game.targetoptions.get("_nrt") is False
    team = B.LearningTeam()
    game = Game("braitenberg", "brian", 1, memories=(team.memory(seed=1), None))
    assert game.compiled

    @njit(_nrt=False)
    def ticks(st, ph, spots, fmem, imem, aux, mates, opps, n):
        for _ in range(n):
            B.decide(st, ph, 0, fmem, imem, aux, mates, opps)
            physics_step(st, ph, spots)

    fmem, imem = team.memory(seed=1)
    ticks(game.st, game.ph, game.spots, fmem, imem, game.aux, game.mates, game.opps, 200)
    assert team.stats()["decisions"] > 0


def test_memory_layout_is_self_describing():
    team = B.LearningTeam(LearnerConfig(grid_rows=2, grid_cols=4, history_size=4))
    im = team.imem
    assert im[B.IM_VERSION] == B.LAYOUT_VERSION
    assert (im[B.IM_NS], im[B.IM_ROWS], im[B.IM_COLS], im[B.IM_HS]) == (72, 2, 4, 4)
    assert team.table.shape == (72, 5)
    assert np.shares_memory(team.table, team.fmem)


def test_averaged_policy_follows_the_running_average_and_is_what_a_frozen_team_plays(tmp_path):
    """With policy_average_games = H a frozen team plays P, and after each learning game
    P += (Q - P) / min(games, H): the plain mean of the tables after games 1..H first."""
    cfg = LearnerConfig(policy_average_games=2.0)
    team = B.LearningTeam(cfg)
    assert team.averaging and not np.shares_memory(team.policy, team.table)
    after = []
    for s in range(3):
        play_game(team, "null", seed=s)
        after.append(team.table.copy())
    expected = after[0]
    for q in after[1:]:
        expected = expected + 0.5 * (q - expected)
    np.testing.assert_allclose(team.policy, expected, rtol=0, atol=1e-12)
    assert not np.array_equal(team.policy, team.table)
    # the file keeps both; loading it acts on the policy, a frozen copy on the same games
    back = B.LearningTeam.from_file(team.save(tmp_path / "p.json"))
    assert np.array_equal(back.policy, team.policy) and np.array_equal(back.table, team.table)
    plain = B.LearningTeam(LearnerConfig(), table=team.policy.copy(), freeze=True)
    frozen = B.LearningTeam(cfg, freeze=True)
    frozen.set_table(team.experience_table())
    a, b = play_game(plain, "brian", seed=9), play_game(frozen, "brian", seed=9)
    assert (a.west_goals, a.east_goals) == (b.west_goals, b.east_goals)
    # averaging off: a frozen team plays Q itself (the paper's)
    off = B.LearningTeam(LearnerConfig(policy_average_games=0.0))
    assert not off.averaging and np.shares_memory(off.policy, off.table)


# -- it learns (statistical, seeded) ------------------------------------------------------


def _mean_goals(q, opponent, freeze, n=20):
    team = B.LearningTeam(table=q, freeze=freeze)
    return float(np.mean([play_game(team, opponent, seed=10_000 + s).west_goals
                          for s in range(n)]))


def _empty_then_null(seed):
    """(empty learned, empty uniform, null learned, null uniform): goals a game."""
    team = B.LearningTeam()
    for s in range(100):
        play_game(team, "empty", seed=seed * 1000 + s)
    uniform = np.zeros_like(team.table)
    empty = (_mean_goals(team.table.copy(), "empty", freeze=True),
             _mean_goals(uniform, "empty", freeze=True))
    for s in range(100):
        play_game(team, "null", seed=seed * 1000 + 500 + s)
    null = (_mean_goals(team.table.copy(), "null", freeze=False),
            _mean_goals(uniform, "null", freeze=True))
    return (*empty, *null)


def test_learning_works_empty_field_then_null_team():
    """The curriculum's first two stages, 100 two-minute games each, one table carried,
    on four training seeds.

    Empty field: the frozen learned table (no updates; the defaults' decision rule with
    its exploration schedule) against the frozen uniform table, over 20 fixed evaluation
    seeds.  NullTeam: the trained team playing as the paper's team does (learning on,
    online) against the frozen uniform table.  One seed in four may fail a stage: on the
    empty field every action's value is carried up by the frequent goals, a few hundredths
    apart, and a table can settle on a poor one (docs/learning.md: the empty field goal is
    not resolved over seeds).
    """
    runs = [_empty_then_null(seed) for seed in range(4)]
    empty_ok = [e > 2.0 * u and e - u > 1.5 for e, u, _, _ in runs]
    null_ok = [n > 1.8 * u and n - u > 0.5 for _, _, n, u in runs]
    assert sum(empty_ok) >= 3 and sum(null_ok) >= 3, runs
