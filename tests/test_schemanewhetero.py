"""SchemaNewHetero away from its two ladder logs: the state table's rare rows (state 7, the
goalie that is closest), the kick rule, tick 0, and its two ways of sensing teammates.

The logs (test_ladder_replay.py) check every decision of two games; state 7 occurs there
for one forward only, and the kernel's fallback without scratch memory is never used."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given
from test_fast_paths import SETTINGS, full_field

from antsoccer.config import MatchConfig
from antsoccer.sim.sensing import (
    PAIR_ROWS,
    PAIRS,
    ego_ball_xy,
    sense_robots,
    team_surfaces,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED, I_TICK
from antsoccer.sim.world import World
from antsoccer.teams import schema_demo, schemanewhetero
from antsoccer.teams.registry import get_team

# West robots 0-4 are players 1, 2, 3, 4, 0; West attacks +x (their goal at (1.37, 0))
FAR = [(-1.0, 0.6), (-1.0, -0.6), (-0.6, 0.65), (-0.6, -0.65), (-1.25, 0.0),
       (1.0, 0.6), (1.0, -0.6), (0.6, 0.65), (0.6, -0.65), (1.25, 0.0)]
GOALIE = 4


def world(ball, at=None, heading=0.0, tick=1):
    """Robot k at `at` = (k, x, y) facing `heading`, the others at FAR, the ball at `ball`."""
    w = World(MatchConfig(), 0)
    for j, (x, y) in enumerate(FAR):
        w.place_robot(j, x, y, math.pi if j >= 5 else 0.0)
    if at is not None:
        w.place_robot(at[0], at[1], at[2], heading)
    w.place_ball(*ball)
    w.st.ints[I_TICK] = tick
    return w


def decide(module, w, side=0, memory=True):
    """The team's commands for `side`, with its scratch memory or with none (fallback)."""
    fmem, imem = module.make_memory(None, side, 0) if memory else (np.zeros(0),
                                                                   np.zeros(1, np.int64))
    n = 10
    module.decide(w.st, w.ph, side, fmem, imem, np.zeros((n, 2), np.int64), np.zeros((n, 4)),
                  np.zeros((n, 4)))
    return w.st.commands.copy()


def same_direction(heading, x, y):
    return (math.isclose(math.cos(heading), x / math.hypot(x, y), abs_tol=1e-12)
            and math.isclose(math.sin(heading), y / math.hypot(x, y), abs_tol=1e-12))


def test_registered_under_its_class_name():
    spec = get_team("SchemaNewHetero")
    assert spec.name == "schemanewhetero" and spec.team_id == 22


def test_state_7_forward_dribbles_towards_their_goal():
    # player 1 at (0, 0.1), the ball centre 0.040 m away (inside it: K), ahead (B), nobody
    # nearer (C); no opponent within 0.2 m, so only the attraction to their goal counts
    w = world((0.035, 0.12), at=(0, 0.0, 0.1))
    for memory in (True, False):
        c = decide(schemanewhetero, w, memory=memory)
        assert same_direction(c[0, C_HEADING], 1.37, -0.1), memory
        assert c[0, C_SPEED] == 1.0
    # SchemaDemo (and this team without K) goes for the sweet spot behind the ball instead
    assert math.cos(decide(schema_demo, w)[0, C_HEADING]) < 0.0


def test_state_7_goalie_goes_for_the_sweet_spot_not_downfield():
    w = world((0.035, 0.12), at=(GOALIE, 0.0, 0.1))
    c = decide(schemanewhetero, w)
    assert math.cos(c[GOALIE, C_HEADING]) < 0.0  # MOVE_TO_BALL: back round the ball
    # SchemaDemo's goalie, behind the ball, drives for its backfield spot instead
    assert not np.isclose(decide(schema_demo, w)[GOALIE, C_HEADING], c[GOALIE, C_HEADING])


def test_goalie_not_closest_hangs_back_like_schemademo():
    # the ball ahead of the goalie, player 1 nearer to it: state 1, MOVE_TO_BACKFIELD
    w = world((-0.5, 0.0), at=(GOALIE, -0.9, 0.0))
    w.place_robot(0, -0.4, 0.05, 0.0)
    c = decide(schemanewhetero, w)
    assert c[GOALIE, C_HEADING] == decide(schema_demo, w)[GOALIE, C_HEADING]


def test_closest_goalie_drives_to_the_ball_like_a_forward():
    # the same with player 1 far away: state 5, MOVE_TO_BALL
    w = world((-0.5, 0.0), at=(GOALIE, -0.9, 0.0))
    c = decide(schemanewhetero, w)
    assert c[GOALIE, C_HEADING] != decide(schema_demo, w)[GOALIE, C_HEADING]
    assert math.cos(c[GOALIE, C_HEADING]) > 0.9


def test_no_kick_when_not_behind_the_ball():
    # facing its own goal with the ball on its kick spot: kickable, but not behind it
    w = world((-0.06, 0.0), at=(0, 0.0, 0.0), heading=math.pi)
    assert decide(schema_demo, w)[0, C_KICK] == 1.0
    assert decide(schemanewhetero, w)[0, C_KICK] == 0.0
    w = world((0.06, 0.0), at=(0, 0.0, 0.0), heading=0.0)  # behind it
    assert decide(schemanewhetero, w)[0, C_KICK] == 1.0


def test_tick_0_heading_0_speed_1_no_kick():
    w = world((0.06, 0.0), at=(0, 0.0, 0.0), heading=0.0, tick=0)
    assert decide(schema_demo, w)[0, C_KICK] == 1.0
    c = decide(schemanewhetero, w)
    assert (c[:5, C_HEADING] == 0.0).all() and (c[:5, C_SPEED] == 1.0).all()
    assert (c[:5, C_KICK] == 0.0).all()


def closest_readable(w, k, mates):
    """C as the original computes it: teammate surface vectors minus the ball, the shortest
    of them (strict <, zero vector if none) against |ball|."""
    n_m, _ = sense_robots(w.st, w.ph, k, mates, np.zeros((10, 4)))
    bx, by = ego_ball_xy(w.st, k)
    best = (0.0, 0.0)
    d_min = 99999999.0
    for i in range(n_m):
        d = (mates[i, 0] - bx, mates[i, 1] - by)
        r = math.sqrt(d[0] * d[0] + d[1] * d[1])
        if r < d_min:
            best, d_min = d, r
    return math.sqrt(bx * bx + by * by) < math.sqrt(best[0] ** 2 + best[1] ** 2)


@SETTINGS
@given(full_field())
def test_closest_bit_and_steering_same_with_or_without_shared_surfaces(w):
    mates, opps = np.zeros((10, 4)), np.zeros((10, 4))
    pairs = [np.zeros((PAIR_ROWS, PAIRS)), np.zeros((PAIR_ROWS, PAIRS))]
    assert [team_surfaces(w.st, w.ph, side, pairs[side]) for side in (0, 1)] == [20, 20]
    for k in range(10):
        bx, by = ego_ball_xy(w.st, k)
        c = closest_readable(w, k, np.zeros((10, 4)))
        assert schemanewhetero.closest_bit(w.st, w.ph, k, bx, by, pairs[k // 5], 20, mates) == c
        assert schemanewhetero.closest_bit(w.st, w.ph, k, bx, by, pairs[0], 0, mates) == c
        shared = schemanewhetero.steer(w.st, w.ph, k, pairs[k // 5], 20, mates, opps)
        alone = schemanewhetero.steer(w.st, w.ph, k, pairs[0], 0, mates, opps)
        assert np.array(shared[0]).tobytes() == np.array(alone[0]).tobytes(), k
        assert shared[1] == alone[1]
