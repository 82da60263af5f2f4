"""Invariants of the world over random start states and random commands (hypothesis)."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from antsoccer.config import MatchConfig
from antsoccer.match import play_game
from antsoccer.sim.world import World

L, W, R = 1.37, 0.7625, 0.06
CORNERS = [(sx * 2.047, sy * 1.4396) for sx in (1, -1) for sy in (1, -1)]


def legal(points):
    for i, (x, y) in enumerate(points):
        if abs(x) + R > L or abs(y) + R > W:
            return False
        if any(math.hypot(x - cx, y - cy) - 1.0 < R for cx, cy in CORNERS):
            return False
        for x2, y2 in points[:i]:
            if math.hypot(x - x2, y - y2) - R < R:
                return False
    return True


@st.composite
def situations(draw):
    n_west = draw(st.integers(1, 5))
    n_east = draw(st.integers(0, 5))
    n = n_west + n_east
    xs = st.floats(-L + R, L - R, allow_nan=False)
    ys = st.floats(-W + R, W - R, allow_nan=False)
    pts = draw(st.lists(st.tuples(xs, ys), min_size=n, max_size=n).filter(legal))
    heads = draw(st.lists(st.floats(0, 2 * math.pi), min_size=n, max_size=n))
    ball = draw(st.tuples(st.floats(-1.3, 1.3), st.floats(-0.7, 0.7)))
    speed = draw(st.floats(0, 0.5))
    angle = draw(st.floats(0, 2 * math.pi))
    seed = draw(st.integers(0, 2**31 - 1))
    profile = draw(st.sampled_from(["teambots", "symmetric"]))
    cmd_seed = draw(st.integers(0, 2**31 - 1))
    return n_west, n_east, pts, heads, ball, (speed * math.cos(angle), speed * math.sin(angle)), \
        seed, profile, cmd_seed


def build(sit) -> tuple[World, np.random.Generator]:
    n_west, n_east, pts, heads, ball, vel, seed, profile, cmd_seed = sit
    w = World(MatchConfig(west_size=n_west, east_size=n_east, profile=profile), seed)
    for k, ((x, y), h) in enumerate(zip(pts, heads)):
        w.place_robot(k, x, y, h)
    w.place_ball(ball[0], ball[1], vel[0], vel[1])
    return w, np.random.default_rng(cmd_seed)


def random_step(w: World, rng) -> None:
    n = w.n
    b = w.ball_position
    pos = w.robot_positions
    chase = np.arctan2(b[1] - pos[:, 1], b[0] - pos[:, 0])
    heading = np.where(rng.random(n) < 0.7, chase, rng.uniform(-10, 10, n))
    w.step(heading, rng.uniform(-0.2, 1.2, n), rng.random(n) < 0.5)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.filter_too_much,
                                                                    HealthCheck.too_slow])
@given(situations())
def test_invariants_hold_every_tick(sit):
    w, rng = build(sit)
    spots_by_kickoff = w.spots
    last_score = w.score
    for _ in range(150):
        random_step(w, rng)
        s = w.st
        assert np.all(np.isfinite(s.robots)) and np.all(np.isfinite(s.ball))
        pos = w.robot_positions
        assert np.all(np.abs(pos[:, 0]) + R <= L) and np.all(np.abs(pos[:, 1]) + R <= W)
        for i in range(w.n):
            for j in range(i):
                d = math.sqrt((pos[i, 0] - pos[j, 0]) ** 2 + (pos[i, 1] - pos[j, 1]) ** 2)
                assert d - R >= R - 1e-12
        score = w.score
        assert score[0] >= last_score[0] and score[1] >= last_score[1]
        goals = sum(score) - sum(last_score)
        assert goals in (0, 1)  # a goal is counted exactly once
        if goals:
            kickoff = int(s.ints[3])
            assert kickoff == (1 if score[0] > last_score[0] else 0)  # conceding team kicks off
            assert np.array_equal(pos, spots_by_kickoff[kickoff])  # formation reset
        last_score = score


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.filter_too_much,
                                                                    HealthCheck.too_slow])
@given(situations())
def test_same_seed_same_trajectory(sit):
    runs = []
    for _ in range(2):
        w, rng = build(sit)
        for _ in range(100):
            random_step(w, rng)
        runs.append((w.st.robots.copy(), w.st.ball.copy(), w.score))
    assert np.array_equal(runs[0][0], runs[1][0]) and np.array_equal(runs[0][1], runs[1][1])
    assert runs[0][2] == runs[1][2]


@settings(max_examples=10, deadline=None)
@given(st.integers(0, 10**6))
def test_same_seed_same_game(seed):
    a = play_game("gotoball", "gotoball", seed)
    b = play_game("gotoball", "gotoball", seed)
    assert (a.west_goals, a.east_goals, a.goals) == (b.west_goals, b.east_goals, b.goals)
