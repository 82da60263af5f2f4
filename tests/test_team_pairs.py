"""Team-wide sensing (every ordered pair of a team at once, trig in vector lanes) gives
exactly the per-robot sensing it replaces, on arbitrary placements (hypothesis)."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from numba import njit

from antsoccer.config import MatchConfig
from antsoccer.sim.sensing import (
    PAIR_ROWS,
    PAIRS,
    SR,
    ST,
    SX,
    SY,
    pair_index,
    surface_vector,
    team_range,
    team_surfaces,
)
from antsoccer.sim.state import I_TICK
from antsoccer.sim.world import World
from antsoccer.teams import aik

coords = st.floats(-1.5, 1.5, allow_nan=False)
# inside the walls less a robot radius (AIKHomoG's wall forces divide by the distance)
xs = st.floats(-1.3, 1.3, allow_nan=False)
ys = st.floats(-0.7, 0.7, allow_nan=False)


@st.composite
def teams(draw, xs=coords, ys=coords):
    n_west = draw(st.integers(1, 11))
    n_east = draw(st.integers(0, 11))
    pts = draw(st.lists(st.tuples(xs, ys), min_size=n_west + n_east,
                        max_size=n_west + n_east))
    if draw(st.booleans()) and len(pts) > 1:  # two robots on one spot, one a hair off
        pts[1] = pts[0]
        if len(pts) > 2:
            pts[2] = (np.nextafter(pts[0][0], 9.0), pts[0][1])
    return n_west, n_east, pts


def world(n_west, n_east, pts):
    w = World(MatchConfig(west_size=n_west, east_size=n_east), 0)
    for k, (x, y) in enumerate(pts):
        w.place_robot(k, x, y, 0.0)
    w.st.ints[I_TICK] = 1
    return w


@njit
def _check_surfaces(st_, ph, side, pairs):
    """Pairs whose team_surfaces row differs from surface_vector (by bits)."""
    n = team_surfaces(st_, ph, side, pairs)
    first, stop = team_range(ph, side)
    bad = 0
    for a in range(first, stop):
        for b in range(first, stop):
            if a == b:
                continue
            v = surface_vector(st_, ph, a, b)
            p = pair_index(stop - first, a - first, b - first)
            got = (pairs[SX, p], pairs[SY, p], pairs[SR, p], pairs[ST, p])
            for i in range(4):
                if got[i] != v[i] or np.signbit(got[i]) != np.signbit(v[i]):
                    bad += 1
    return n, bad


@settings(max_examples=150, deadline=None)
@given(teams())
def test_team_surfaces_are_every_pairs_surface_vector(t):
    w = world(*t)
    for side in (0, 1):
        pairs = np.full((PAIR_ROWS, PAIRS), np.nan)
        n, bad = _check_surfaces(w.st, w.ph, side, pairs)
        size = t[0] if side == 0 else t[1]
        assert n == size * (size - 1) and bad == 0


@njit
def _centres_both_ways(st_, ph, side, fmem, a_rows, b_rows):
    aik.team_centres(st_, ph, side, fmem)
    first, stop = team_range(ph, side)
    bad = 0
    for k in range(first, stop):
        na = aik.centres(st_, ph, k, a_rows, False)
        nb = aik.mate_centres(st_, ph, k, b_rows, fmem)
        if na != nb:
            return -1
        for i in range(na):
            for c in range(4):
                if a_rows[i, c] != b_rows[i, c]:
                    bad += 1
    return bad


@settings(max_examples=150, deadline=None)
@given(teams())
def test_aik_team_centres_are_each_robots_centres(t):
    w = world(*t)
    for side in (0, 1):
        fmem, _ = aik.make_memory(None, side, 0)
        assert _centres_both_ways(w.st, w.ph, side, fmem, np.zeros((11, 4)),
                                  np.zeros((11, 4))) == 0


@settings(max_examples=60, deadline=None)
@given(teams(xs, ys), xs, ys)
def test_aik_decides_alike_with_or_without_its_pair_memory(t, bx, by):
    """With memory of its own make_memory AIKHomoG reads the team's pair arrays; with any
    other (only an obstacle pool) it senses robot by robot: the same commands."""
    w = world(*t)
    w.place_ball(bx, by, 0.0, 0.0)
    n = t[0] + t[1]
    out = []
    for fmem in (aik.make_memory(None, 0, 0)[0], np.zeros(2 * aik.POOL)):
        w.st.commands[:] = 0.0
        for side in (0, 1):
            aik.decide(w.st, w.ph, side, fmem, np.zeros(aik.LIST_CAP, np.int64),
                       np.zeros((n, 2), np.int64), np.zeros((22, 4)), np.zeros((22, 4)))
        out.append(w.st.commands.copy())
    assert out[0].tobytes() == out[1].tobytes()
