"""The game loop compiled per team pair: the same games as the dispatcher's own call."""

from __future__ import annotations

import numpy as np

from antsoccer import match
from antsoccer.config import MatchConfig, RulesConfig
from antsoccer.match import Game


def _args(g: Game):
    (wf, wi), (ef, ei) = g.mems
    empty3 = np.zeros((0, g.ph.n_west + g.ph.n_east, 3), np.float32)
    return (g.st, g.ph, g.spots, g._team_id(0), g._team_id(1), wf, wi, ef, ei, g.aux,
            g.mates, g.opps, g.goals, empty3, np.zeros((0, 2), np.float32),
            np.zeros((0, 2), np.int16), np.zeros((0, empty3.shape[1], 2), np.int16),
            np.zeros((0, empty3.shape[1], 2), np.float32))


def test_specialised_loop_plays_the_dispatchers_game():
    cfg = MatchConfig(rules=RulesConfig(length_s=30.0))
    for west, east in (("brian", "schema"), ("gotoball", "market")):
        a, b = Game(west, east, 7, cfg), Game(west, east, 7, cfg)
        goals_a = match.run_game(*_args(a))  # numba's own dispatch of the literal ids
        goals_b = match.game_loop(*_args(b))  # the cached specialisation
        assert goals_a == goals_b
        np.testing.assert_array_equal(a.st.robots, b.st.robots)
        np.testing.assert_array_equal(a.st.ball, b.st.ball)
        np.testing.assert_array_equal(a.st.ints, b.st.ints)


def test_one_entry_per_pair_and_argument_types():
    cfg = MatchConfig(rules=RulesConfig(length_s=5.0))
    for _ in range(3):
        Game("null", "gotoball", 1, cfg).run()
    g = Game("null", "gotoball", 1, cfg)
    pairs = [key[3:5] for key in match.game_loop.entries]
    assert pairs.count((g._team_id(0), g._team_id(1))) == 1
