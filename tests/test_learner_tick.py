"""The learner's tick shared by the learning team and the environments."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as hst

from antsoccer.config import MatchConfig
from antsoccer.envs.batch import EnvConfig, GameBatch
from antsoccer.learning.config import LearnerConfig
from antsoccer.sim.state import I_TICK
from antsoccer.sim.world import World
from antsoccer.teams import learner_tick as LT
from antsoccer.teams.braitenberg import LearningTeam


def _robot(action=2, state=7, last=0, kicked=0):
    ri = np.zeros((1, LT.RI), np.int64)
    rf = np.zeros((1, LT.RF))
    ri[0, LT.RI_ACTION] = action
    ri[0, LT.RI_STATE] = state
    ri[0, LT.RI_LAST] = last
    ri[0, LT.RI_KICKED] = kicked
    return ri, rf


@pytest.mark.parametrize("on_change", [False, True])
@pytest.mark.parametrize("on_kick", [False, True])
def test_decision_due_fires_on_each_trigger_it_is_given(on_change, on_kick):
    lp = LT.learner_params(LearnerConfig(), interval=20, on_kick=on_kick, on_change=on_change)
    ri, _ = _robot()
    assert not LT.decision_due(lp, ri, 0, 7, 19, 0)  # nothing happened
    assert LT.decision_due(lp, ri, 0, 7, 20, 0)  # the interval passed
    assert LT.decision_due(lp, ri, 0, 7, 5, 1) and LT.decision_due(lp, ri, 0, 7, 5, -1)
    assert LT.decision_due(lp, ri, 0, 8, 5, 0) == on_change  # the state changed
    ri_kicked, _ = _robot(kicked=1)
    assert LT.decision_due(lp, ri_kicked, 0, 7, 5, 0) == on_kick
    ri_new, _ = _robot(action=-1)
    assert LT.decision_due(lp, ri_new, 0, 7, 0, 0)  # no action yet


@pytest.mark.parametrize(("touch", "progress", "expected"), [
    (False, 1.0, 0.0),  # own_touch: no own touch, no reward
    (True, 1.0, 1.0),  # pushed the ball forwards
    (True, -1.0, -1.0),  # the ball went back
    (True, 0.0, 0.0),
])
def test_finished_reward_pays_own_ball_progress(touch, progress, expected):
    cfg = LearnerConfig(immediate_reward_mode="own_touch")
    lp = LT.learner_params(cfg)
    ri, rf = _robot()
    tf = np.zeros(LT.TF)
    ri[0, LT.RI_SELF_TOUCH] = touch
    rf[0, LT.RF_START] = 5.0
    tf[LT.TF_DIST] = 5.0 - progress
    r = LT.finished_reward(lp, ri, rf, 0, tf)
    assert r == expected * cfg.immediate_reward
    assert rf[0, LT.RF_IMMEDIATE] == r


def test_start_action_restarts_touches_and_progress():
    ri, rf = _robot()
    ri[0, [LT.RI_SELF_TOUCH, LT.RI_MATE_TOUCH, LT.RI_OPP_TOUCH]] = 1
    tf = np.zeros(LT.TF)
    tf[LT.TF_DIST] = 3.25
    LT.start_action(ri, rf, 0, 11, 40, tf)
    assert list(ri[0, [LT.RI_STATE, LT.RI_PENDING, LT.RI_LAST]]) == [11, 1, 40]
    assert not ri[0, [LT.RI_SELF_TOUCH, LT.RI_MATE_TOUCH, LT.RI_OPP_TOUCH]].any()
    assert rf[0, LT.RF_START] == 3.25


def test_env_learner_rule_uses_the_teams_parameters():
    """With decision='learner' the env's parameter block is the team's, slot for slot,
    except the decision interval (the env counts ticks, the team ms)."""
    cfg = LearnerConfig(exploration_k=0.4, immediate_reward=2.5, progress_threshold=0.2,
                        touch_margin=0.03, immediate_reward_mode="team_touch")
    team = LearningTeam(cfg)
    b = GameBatch(EnvConfig(opponent="brian", decision="learner", learner_config=cfg))
    same = np.arange(LT.LP) != LT.L_INTERVAL
    np.testing.assert_array_equal(b.prm[same], team.fmem[:LT.LP][same])
    assert b.prm[LT.L_INTERVAL] * b.ph.dt * 1000.0 == team.fmem[LT.L_INTERVAL]


@settings(max_examples=60, deadline=None)
@given(n=hst.integers(1, 11), data=hst.data())
def test_act_all_commands_every_robot_as_act_does(n, data):
    """The team's act_all (every robot's force first, then their headings' atan2 in one
    vector pass) gives act's commands, kick flags and labels, robot by robot, bit for bit."""
    w = World(MatchConfig(west_size=n, east_size=5), 0)
    xs = hst.floats(-1.3, 1.3, allow_nan=False)
    ys = hst.floats(-0.7, 0.7, allow_nan=False)
    for k in range(n + 5):
        w.place_robot(k, data.draw(xs), data.draw(ys), data.draw(hst.floats(0.0, 6.28)))
    w.place_ball(data.draw(xs), data.draw(ys), 0.0, 0.0)
    w.st.ints[I_TICK] = 1
    lp = LT.learner_params(LearnerConfig())
    mates, opps = np.zeros((22, 4)), np.zeros((22, 4))
    tf, ti = np.zeros(LT.TF), np.zeros(LT.TI, np.int64)
    ri, rf = np.zeros((11, LT.RI), np.int64), np.zeros((11, LT.RF))
    LT.new_game(ri, rf)
    LT.sense(w.st, w.ph, 0, 0, n, lp, mates, opps, tf, ti, ri, rf, 3, 3)
    ri[:n, LT.RI_ACTION] = data.draw(hst.lists(hst.integers(0, 4), min_size=n, max_size=n))
    out = []
    for team_wide in (False, True):
        w.st.commands[:] = 0.0
        r = ri.copy()
        aux = np.zeros((n + 5, 2), np.int64)
        if team_wide:
            LT.act_all(w.st, w.ph, 0, n, lp, mates, opps, tf, ti, r, aux, np.zeros(LT.LANES))
        else:
            for i in range(n):
                LT.act(w.st, w.ph, 0, n, i, lp, mates, opps, tf, ti, r, aux)
        out.append((w.st.commands.tobytes(), r.tobytes(), aux.tobytes()))
    assert out[0] == out[1]


def test_shared_choice_takes_the_action_a_teammate_started_in_the_same_state():
    lp = LT.learner_params(LearnerConfig(shared_choice=True))  # interval: 1000 ms
    ri = np.zeros((3, LT.RI), np.int64)
    ri[:, LT.RI_ACTION] = (1, 3, -1)
    ri[:, LT.RI_STATE] = (7, 9, -1)
    ri[:, LT.RI_LAST] = (500, 900, 0)
    assert LT.shared_action(lp, ri, 2, 3, 9, 1000) == 3
    assert LT.shared_action(lp, ri, 2, 3, 7, 1400) == 1  # started 900 ms ago
    assert LT.shared_action(lp, ri, 2, 3, 7, 1500) == -1  # a whole interval ago: draw anew
    assert LT.shared_action(lp, ri, 1, 3, 9, 1000) == -1  # not its own action
    assert LT.shared_action(lp, ri, 2, 3, 4, 1000) == -1  # nobody in state 4
    off = LT.learner_params(LearnerConfig(shared_choice=False))
    assert LT.shared_action(off, ri, 2, 3, 9, 1000) == -1
