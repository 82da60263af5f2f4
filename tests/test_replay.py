"""Replays of the six original TeamBots games through our physics: zero error, every tick."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import LOGS

from antsoccer.config import MatchConfig, RulesConfig
from antsoccer.sim.reference import ReferenceWorld
from antsoccer.sim.replay import replay_physics


@pytest.mark.parametrize(("stem", "seed", "west", "east", "score"), LOGS,
                         ids=[g[0] for g in LOGS])
def test_compiled_physics_replays_the_whole_game_exactly(teambots_logs, stem, seed, west, east,
                                                         score):
    log = teambots_logs(stem)
    assert log.n_ticks == 12001
    report = replay_physics(log, seed)
    assert report.first_divergent_tick is None
    assert report.max_position_error == 0.0
    assert report.kick_mismatches == 0
    assert tuple(report.final_score) == score == log.final_score


def test_scores_change_at_the_logged_ticks(teambots_logs):
    """Goal ticks, not only final scores: replay bs1 and compare the score every tick."""
    from antsoccer.sim.physics import init_world, physics_step
    from antsoccer.sim.replay import teambots_config
    from antsoccer.sim.state import empty_state, formation_table, physics_of

    log = teambots_logs("bs1")
    cfg = teambots_config(log)
    ph, spots, st = physics_of(cfg), formation_table(cfg), empty_state(10)
    init_world(st, ph, spots, 1)
    scores = np.zeros((log.n_ticks, 2), np.int64)
    for t in range(log.n_ticks):
        scores[t] = st.ints[1], st.ints[2]
        st.commands[:] = log.commands[t]
        physics_step(st, ph, spots)
    assert np.array_equal(scores, log.score)


@pytest.mark.parametrize("stem,seed", [(g[0], g[1]) for g in LOGS[:2]])
def test_reference_world_replays_exactly(teambots_logs, stem, seed):
    """The slow, readable oracle replays too (first 2,500 ticks, to keep the suite quick)."""
    log = teambots_logs(stem)
    w = ReferenceWorld(MatchConfig(rules=RulesConfig(length_s=600)), seed)
    for t in range(2500):
        b = w.ball
        state = [b.pos.x, b.pos.y, b.vel.x, b.vel.y]
        assert state == log.ball[t].tolist(), t
        robots = [[r.pos.x, r.pos.y, r.steer.t] for r in w.robots]
        assert robots == log.robots[t].tolist(), t
        assert w.score == log.score[t].tolist()
        c = log.commands[t]
        w.step(c[:, 0], c[:, 1], c[:, 2] > 0)
