"""The classic teams' fast paths against their readable forms, on random situations.

The six shared logs check every decision of the teams (test_classic_teams.py); these
property tests check, away from those games, that the angle-free forms give bit for bit
what the readable TeamBots-style forms kept beside them give.
"""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from test_properties import legal

from antsoccer.config import MatchConfig
from antsoccer.sim.sensing import (
    PAIR_ROWS,
    PAIRS,
    position,
    sense_robots,
    sense_side_offsets,
    side_of,
    team_surfaces,
)
from antsoccer.sim.state import I_TICK
from antsoccer.sim.vec import vec
from antsoccer.sim.world import World
from antsoccer.teams import basic, brian, schema_demo

L, W, R = 1.37, 0.7625, 0.06
SETTINGS = settings(max_examples=150, deadline=None,
                    suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])


@st.composite
def full_field(draw):
    """A 5-a-side situation after the first tick (the sensors see robots)."""
    xs = st.floats(-L + R, L - R, allow_nan=False)
    ys = st.floats(-W + R, W - R, allow_nan=False)
    pts = draw(st.lists(st.tuples(xs, ys), min_size=10, max_size=10).filter(legal))
    ball = draw(st.tuples(st.floats(-1.3, 1.3), st.floats(-0.7, 0.7)))
    w = World(MatchConfig(), 0)
    for k, (x, y) in enumerate(pts):
        w.place_robot(k, x, y, 0.0)
    w.place_ball(*ball)
    w.st.ints[I_TICK] = 1
    return w


@SETTINGS
@given(full_field())
def test_basic_heading_is_the_readable_one(w):
    mates, opps = np.zeros((10, 4)), np.zeros((10, 4))
    for k in range(10):
        fast = basic.heading_of(w.st, w.ph, k, mates)
        slow = basic._decide_one(w.st, w.ph, k, mates, opps)
        assert fast == slow or (np.isnan(fast) and np.isnan(slow)), k


@SETTINGS
@given(full_field(), st.tuples(st.floats(-1.4, 1.4), st.floats(-0.8, 0.8)))
def test_brian_closest_is_the_readable_one(w, p):
    mates, opps, rows = np.zeros((10, 4)), np.zeros((10, 4)), np.zeros((10, 4))
    for k in range(10):
        n_m, _ = sense_robots(w.st, w.ph, k, mates, opps)
        n = sense_side_offsets(w.st, w.ph, k, side_of(w.ph, k), rows)
        px, py = position(w.st, k)
        slow = brian.closest_to(vec(px, py), vec(p[0], p[1]), mates, n_m)
        fast = brian.closest_to_offsets(px, py, p[0], p[1], rows, n, w.ph.robot_radius)
        assert fast == slow, k


@SETTINGS
@given(full_field())
def test_schema_steering_is_the_readable_one(w):
    mates, opps = np.zeros((10, 4)), np.zeros((10, 4))
    pairs = [np.zeros((PAIR_ROWS, PAIRS)), np.zeros((PAIR_ROWS, PAIRS))]
    n = [team_surfaces(w.st, w.ph, side, pairs[side]) for side in (0, 1)]
    assert n == [20, 20]
    for k in range(10):
        slow = np.array(schema_demo.steer(w.st, w.ph, k, mates, opps)).tobytes()
        shared = schema_demo.steer_sc(w.st, w.ph, k, pairs[k // 5], 20)
        alone = schema_demo.steer_sc(w.st, w.ph, k, pairs[0], 0)
        assert np.array(shared).tobytes() == slow, k  # bit for bit
        assert np.array(alone).tobytes() == slow, k
