"""DTeam and JunTeamHeteroG: the lean decisions the kernels run are the pages' exact ones.

``decide_one_exact`` of each team follows its page (``shared/spec/ladder/DTeam.md``,
``JunTeamHeteroG.md``) operation by operation on full TeamBots vectors; ``decide_one``
skips the work whose result nothing reads and ranks robots by trig-free estimates.  They
must agree bit for bit on every state: here on seeded random states chosen to hit the
close calls (robots touching or overlapping, equidistant robots on a grid, the ball on
the line to a goal, the first tick's empty lists, raw headings after a reset), with either
value of the static side.  The logged games themselves are in test_ladder_replay.py.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from numba import njit

from antsoccer.sim.fdlibm import sincos
from antsoccer.sim.state import BX, BY, HT, I_TICK, RX, RY
from antsoccer.sim.world import World
from antsoccer.teams import dteam, junteamheterog


@njit(_nrt=False)
def _mismatches(team, st, ph, side, side_s, pos, hd, ball, ticks, bad_state, m1, o1, m2, o2):
    """Robot decisions (heading, speed, kick wanted) where decide_one and decide_one_exact
    of `team` (0 DTeam, 1 JunTeamHeteroG) differ over the states; bad_state[0] = the first
    such state (-1 none); m1, o1, m2, o2: scratch rows float64[n, 4]."""
    n = pos.shape[1]
    lo = 0 if side == 0 else ph.n_west
    hi = ph.n_west if side == 0 else n
    bad = 0
    bad_state[0] = -1
    for i in range(pos.shape[0]):
        for j in range(n):
            st.robots[j, RX] = pos[i, j, 0]
            st.robots[j, RY] = pos[i, j, 1]
            st.robots[j, HT] = hd[i, j]
        st.ball[BX] = ball[i, 0]
        st.ball[BY] = ball[i, 1]
        st.ints[I_TICK] = ticks[i]
        for k in range(lo, hi):
            if team == 0:
                a = dteam.decide_one(st, ph, k, side_s, m1, o1)
                b = dteam.decide_one_exact(st, ph, k, side_s, m2, o2)
                same = a[0] == b[0] and a[1] == b[1] and a[2] == b[2]
            else:
                c = junteamheterog.decide_one(st, ph, k, side_s, m1, o1)
                e = junteamheterog.decide_one_exact(st, ph, k, side_s, m2, o2)
                same = c[0] == e[0] and c[1] == e[1]
            if not same:
                if bad_state[0] < 0:
                    bad_state[0] = i
                bad += 1
    return bad


def _scratch(n=10):
    return tuple(np.zeros((n, 4)) for _ in range(4))


def _states(seed, n_states=6000, n=10):
    """Seeded states: (positions float64[S, n, 2], headings float64[S, n], ball
    float64[S, 2], ticks int64[S]), in four kinds that take turns."""
    rng = np.random.default_rng(seed)
    pos = np.empty((n_states, n, 2))
    hd = rng.uniform(0.0, 2 * math.pi, (n_states, n))
    ball = np.empty((n_states, 2))
    kind = np.arange(n_states) % 4
    # 0: anywhere on the field
    pos[kind == 0] = rng.uniform((-1.3, -0.7), (1.3, 0.7), ((kind == 0).sum(), n, 2))
    # 1: a scrum round the ball (contacts within 0.084 m, some overlaps)
    pos[kind == 1] = rng.normal(0.0, 0.12, ((kind == 1).sum(), n, 2)) + rng.uniform(
        (-1.2, -0.6), (1.2, 0.6), ((kind == 1).sum(), 1, 2))
    # 2: a 3 cm grid (equal distances, exact ties between robots)
    pos[kind == 2] = rng.integers(-8, 9, ((kind == 2).sum(), n, 2)) * 0.03
    # 3: near the goals (the keepers, the offside / stopper targets, the shot tests)
    g = rng.choice((-1.0, 1.0), ((kind == 3).sum(), 1, 1))
    pos[kind == 3] = rng.uniform((0.6, -0.5), (1.35, 0.5), ((kind == 3).sum(), n, 2))
    pos[kind == 3, :, 0] *= g[:, :, 0]
    ball[:] = pos[:, 0, :] + rng.normal(0.0, 0.15, (n_states, 2))
    on_grid = kind == 2
    ball[on_grid] = rng.integers(-8, 9, (on_grid.sum(), 2)) * 0.03
    line = rng.random(n_states) < 0.1  # ball on a robot's line to the East goal centre
    k = rng.integers(0, n, n_states)
    f = rng.uniform(0.05, 0.9, n_states)
    px, py = pos[np.arange(n_states), k, 0], pos[np.arange(n_states), k, 1]
    ball[line, 0] = px[line] + f[line] * (1.37 - px[line])
    ball[line, 1] = py[line] * (1 - f[line])
    raw = rng.random((n_states, n)) < 0.2  # raw atan2 headings, as after a reset
    hd[raw] -= math.pi
    ticks = np.where(rng.random(n_states) < 0.05, 0, 1 + rng.integers(0, 10000, n_states))
    return pos, hd, ball, ticks.astype(np.int64)


@pytest.mark.parametrize("team", [0, 1], ids=["dteam", "junteamheterog"])
@pytest.mark.parametrize("side", [0, 1], ids=["west", "east"])
def test_lean_decisions_are_the_exact_ones(team, side):
    w = World(seed=0)
    pos, hd, ball, ticks = _states(100 + 10 * team + side)
    bad_state = np.zeros(1, np.int64)
    for side_s in (-1.0, 1.0):  # its own static side, and the other's (mirror games)
        bad = _mismatches(team, w.st, w.ph, side, side_s, pos, hd, ball, ticks, bad_state,
                          *_scratch())
        assert bad == 0, f"side_s {side_s}: {bad} decisions differ, first in state {bad_state[0]}"


def test_the_comparison_sees_a_wrong_side():
    # the harness is sensitive: the exact form with the other static side is not the same
    w = World(seed=0)
    pos, hd, ball, ticks = _states(7, n_states=400)
    bad_state = np.zeros(1, np.int64)

    @njit(_nrt=False)
    def cross(st, ph, pos, hd, ball, ticks, m, o):
        n = pos.shape[1]
        bad = 0
        for i in range(pos.shape[0]):
            for j in range(n):
                st.robots[j, RX] = pos[i, j, 0]
                st.robots[j, RY] = pos[i, j, 1]
                st.robots[j, HT] = hd[i, j]
            st.ball[BX] = ball[i, 0]
            st.ball[BY] = ball[i, 1]
            st.ints[I_TICK] = ticks[i]
            for k in range(5):
                a = dteam.decide_one(st, ph, k, -1.0, m, o)
                b = dteam.decide_one_exact(st, ph, k, 1.0, m, o)
                bad += a[0] != b[0]
        return bad

    assert cross(w.st, w.ph, pos, hd, ball, ticks, *_scratch()[:2]) > 0
    assert _mismatches(0, w.st, w.ph, 0, -1.0, pos, hd, ball, ticks, bad_state, *_scratch()) == 0


def _ulps_around(x, n):
    out = [x]
    lo = hi = x
    for _ in range(n):
        lo, hi = np.nextafter(lo, -np.inf), np.nextafter(hi, np.inf)
        out += [lo, hi]
    return out


def test_turn_signs_are_those_of_fdlibm():
    # get_behind reads only the signs of sin and cos of |P.t - B.t| (in [0, 3 pi)); the
    # quadrant rule must give fdlibm's signs, also next to every multiple of pi/2
    ds = [0.0, 5e-324, 1e-300, 1e-12]
    for m in range(7):
        ds += _ulps_around(m * math.pi / 2, 40)
        ds += [m * math.pi / 2 + e for e in (-2e-9, -1e-9, -5e-10, 5e-10, 1e-9, 2e-9)]
    ds += list(np.random.default_rng(3).uniform(0.0, 3 * math.pi, 20000))
    for d in ds:
        if d < 0.0:
            continue
        s, c = sincos(d)
        assert dteam.signs_of_sincos(d) == (s > 0.0, c > 0.0), repr(d)
