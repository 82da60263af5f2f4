"""Each action on its own, on the empty field, from several start positions.

The learner's debug value ``forced_action`` makes every field player run one action.
A ball at rest jumps to the centre spot at once (the stagnation rule), so the positional
actions are checked against a ball at (0, 0).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from antsoccer.behaviors import actions as A
from antsoccer.config import MatchConfig, RulesConfig
from antsoccer.learning.config import LearnerConfig
from antsoccer.match import Game
from antsoccer.sim.state import BX, BY, HT, HX, HY, RX, RY, physics_of
from antsoccer.teams.braitenberg import LearningTeam
from antsoccer.training import play_game


def run_forced(action, robots, ball=(0.0, 0.0), length=20.0, side=0, headings=None):
    """Play `length` s with the learner's field players forced to `action`.

    robots: own-frame (x, y) of each robot in scene order (the last one is the goalie).
    Returns the GameResult with its recording (positions in the global frame).
    """
    n = len(robots)
    cfg = MatchConfig(rules=RulesConfig(length_s=length),
                      west_size=n if side == 0 else 0, east_size=n if side == 1 else 0)
    team = LearningTeam(LearnerConfig(forced_action=action))
    mems = (team.memory(cfg, side, 0), None) if side == 0 else (None, team.memory(cfg, side, 0))
    game = Game(*(("braitenberg", "null") if side == 0 else ("null", "braitenberg")), 0, cfg,
                memories=mems)
    s = 1.0 if side == 0 else -1.0
    for k, (x, y) in enumerate(robots):
        game.st.robots[k, RX] = s * x
        game.st.robots[k, RY] = s * y
        if headings is not None:
            h = headings[k] if side == 0 else (headings[k] + math.pi) % (2 * math.pi)
            r = math.hypot(game.st.robots[k, HX], game.st.robots[k, HY])
            game.st.robots[k, HX] = r * math.cos(h)
            game.st.robots[k, HY] = r * math.sin(h)
            game.st.robots[k, HT] = h
    game.st.ball[BX] = s * ball[0]
    game.st.ball[BY] = s * ball[1]
    return game.run(record=True)


def own(rec, side):
    """Recording positions in the team's own frame: robots [T, N, 2], ball [T, 2]."""
    s = 1.0 if side == 0 else -1.0
    return s * rec.robots[:, :, :2].astype(float), s * rec.ball.astype(float)


# -- attack ----------------------------------------------------------------------------


@pytest.mark.parametrize("start", [(-0.9, 0.5), (0.6, 0.4), (0.9, -0.5), (-0.3, -0.6),
                                   (0.3, 0.0)])
def test_attack_alone_scores_within_40_s(start):
    """One attacker (and its goalie) from various places: the ball goes in within 40 s."""
    result = run_forced(A.ATTACK, [start, (-1.2, 0.0)], length=40.0)
    assert result.west_goals >= 1
    first_goal_s = result.goals[0][0] * 0.05
    assert first_goal_s < 40.0


def test_attack_as_a_team_scores_often_on_the_empty_field():
    team = LearningTeam(LearnerConfig(forced_action=A.ATTACK))
    goals = [play_game(team, "empty", seed=s).west_goals for s in range(3)]
    assert min(goals) >= 8  # about 17 goals in 120 s


@pytest.mark.parametrize("side", [0, 1])
def test_attack_from_the_east_side_too(side):
    result = run_forced(A.ATTACK, [(-0.5, 0.3), (-1.2, 0.0)], length=40.0, side=side)
    own_goals = result.west_goals if side == 0 else result.east_goals
    assert own_goals >= 1


# -- defend ----------------------------------------------------------------------------


@pytest.mark.parametrize("side", [0, 1])
@pytest.mark.parametrize("start", [(0.8, 0.5), (-0.6, -0.6), (0.2, -0.3), (-1.0, 0.6)])
def test_defend_settles_between_ball_and_home_goal(start, side):
    result = run_forced(A.DEFEND, [start, (-1.2, 0.0)], length=15.0, side=side)
    robots, ball = own(result.recording, side)
    x, y = robots[-1, 0]
    bx, by = ball[-1]
    assert (bx, by) == pytest.approx((0.0, 0.0), abs=1e-6)
    # on the segment (-1.37, 0) .. (0, 0), a little way from either end
    assert abs(y) < 0.05
    assert -1.30 < x < -0.05
    # and it has settled: hardly moved in the last 2 s
    assert np.hypot(*(robots[-1, 0] - robots[-41, 0])) < 0.05


# -- support ---------------------------------------------------------------------------


@pytest.mark.parametrize("side", [0, 1])
@pytest.mark.parametrize("start", [(-0.8, 0.4), (0.9, -0.5), (0.1, 0.05), (-0.3, -0.6)])
def test_support_settles_ahead_of_and_beside_the_ball(start, side):
    result = run_forced(A.SUPPORT, [start, (-1.2, 0.0)], length=20.0, side=side)
    robots, ball = own(result.recording, side)
    x, y = robots[-1, 0]
    bx, by = ball[-1]
    assert x > bx + 0.2  # ahead, towards the opponent goal
    assert abs(y - by) > 0.12  # beside: out of the ball-goal lane
    assert 0.3 < math.hypot(x - bx, y - by) < 0.9
    assert np.hypot(*(robots[-1, 0] - robots[-41, 0])) < 0.05


def test_two_supporters_take_both_sides():
    result = run_forced(A.SUPPORT, [(-0.5, 0.3), (-0.5, -0.3), (-1.2, 0.0)], length=20.0)
    robots, _ = own(result.recording, 0)
    ys = robots[-1, :2, 1]
    assert ys.max() > 0.1 and ys.min() < -0.1


# -- passes ----------------------------------------------------------------------------


def first_kick(ball):
    """Tick of the first kick: the ball's step jumps to ~0.025 m (kicks give 0.5 m/s)."""
    step = np.hypot(*np.diff(ball, axis=0).T)
    ticks = np.nonzero((step > 0.02) & (step < 0.05))[0]
    return int(ticks[0]) if len(ticks) else None


@pytest.mark.parametrize("action", [A.PASS_CLOSEST, A.PASS_FORWARD])
@pytest.mark.parametrize("side", [0, 1])
@pytest.mark.parametrize("passer, receiver", [((-0.25, 0.05), (0.45, 0.35)),
                                              ((-0.2, -0.1), (0.35, -0.45)),
                                              ((-0.2, 0.25), (-0.1, -0.55))])
def test_pass_reaches_the_teammate(action, side, passer, receiver):
    """The passer gets behind the ball and kicks it to its only field teammate."""
    result = run_forced(action, [passer, receiver, (-1.2, 0.0)], length=12.0, side=side)
    robots, ball = own(result.recording, side)
    t = first_kick(ball)
    assert t is not None, "no kick"
    # the ball comes within 0.2 m of the receiver in the 3 s after the kick
    window = slice(t, t + 60)
    d = np.hypot(*(ball[window] - robots[window, 1]).T)
    assert d.min() < 0.2


def test_pass_forward_picks_the_teammate_closest_to_their_goal():
    team = np.array([[0.0, 0.0], [0.5, 0.2], [-0.3, 0.4], [0.9, -0.5], [-1.2, 0.0]])
    prm = A.params_from(LearnerConfig())
    assert A.pass_receiver(A.PASS_FORWARD, 0, team, 5, 4, True, prm, 1.37) == 3
    assert A.pass_receiver(A.PASS_CLOSEST, 0, team, 5, 4, True, prm, 1.37) == 2 or \
        A.pass_receiver(A.PASS_CLOSEST, 0, team, 5, 4, True, prm, 1.37) == 1
    assert A.pass_receiver(A.PASS_CLOSEST, 0, team, 5, 4, False, prm, 1.37) == -1
    # the goalie is never chosen by default
    team2 = np.array([[-1.0, 0.0], [0.9, 0.0], [-1.2, 0.0]])
    assert A.pass_receiver(A.PASS_CLOSEST, 0, team2, 3, 2, True, prm, 1.37) == 1


# -- goalie ----------------------------------------------------------------------------


@pytest.mark.parametrize("ball, expected_y", [((0.0, 0.0), 0.0), ((-1.2, 0.6), 0.25),
                                              ((-1.0, -0.1), -0.1 * 0.12 / 0.37)])
def test_goalie_spot(ball, expected_y):
    prm = A.params_from(LearnerConfig())
    x, y = A.goalie_spot(ball[0], ball[1], prm, physics_of(MatchConfig()))
    assert x == pytest.approx(-1.25)
    assert y == pytest.approx(expected_y)


@pytest.mark.parametrize("side", [0, 1])
def test_goalie_stays_on_its_line(side):
    result = run_forced(A.DEFEND, [(0.5, 0.5), (-1.0, 0.5)], length=10.0, side=side)
    robots, _ = own(result.recording, side)
    gx, gy = robots[-1, 1]
    assert gx == pytest.approx(-1.25, abs=0.03)
    assert abs(gy) < 0.05  # ball at the centre: the goalie in the middle of its goal


def _receiver_by_hypot(action, me, team, n, goalie, pass_goalie):
    """pass_receiver as specified: the least hypot distance, the first of equals."""
    best, best_d = -1, math.inf
    for j in range(n):
        if j == me or (j == goalie and not pass_goalie):
            continue
        if action == A.PASS_CLOSEST:
            d = math.hypot(team[j, 0] - team[me, 0], team[j, 1] - team[me, 1])
        else:
            d = math.hypot(1.37 - team[j, 0], team[j, 1])
        if d < best_d:
            best, best_d = j, d
    return best


_xy = st.tuples(st.floats(-1.4, 1.4), st.floats(-0.8, 0.8))


@settings(max_examples=300, deadline=None)
@given(st.lists(_xy, min_size=1, max_size=5), st.sampled_from([A.PASS_CLOSEST,
       A.PASS_FORWARD]), st.booleans(), st.data())
def test_pass_receiver_is_the_least_hypot_distance(points, action, pass_goalie, data):
    """Choosing by squared distances (hypot only at near ties) picks hypot's receiver,
    also among robots at equal distances (mirrored points)."""
    if data.draw(st.booleans()):  # mirrored copies: exact ties of the squared distance
        points = points + [(x, -y) for x, y in points]
    team = np.array(points[:5], dtype=float)
    n = len(team)
    prm = A.params_from(LearnerConfig(pass_to_goalie=pass_goalie))
    me = data.draw(st.integers(0, n - 1))
    assert A.pass_receiver(action, me, team, n, n - 1, True, prm, 1.37) == \
        _receiver_by_hypot(action, me, team, n, n - 1, pass_goalie)
