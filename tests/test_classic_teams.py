"""The classic SoccerBots teams against the original TeamBots, decision by decision.

Whole-game checks use the six games recorded in the original (``../shared/data/teambots``
beside the repository; skipped when absent); the special cases of each team are checked
on hand-built states.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import load_log

from antsoccer.config import MatchConfig
from antsoccer.sim.fdlibm import cos, sin
from antsoccer.sim.physics import init_world, reset_ball, set_heading
from antsoccer.sim.state import (
    BX,
    BY,
    C_HEADING,
    C_KICK,
    C_SPEED,
    I_TICK,
    RX,
    RY,
    empty_state,
    formation_table,
    physics_of,
)
from antsoccer.sim.vec import PI, clip_rad, vec
from antsoccer.teams import aik, basic, brian, schema_demo
from antsoccer.teams.dispatch import AIK, BASIC, BRIAN, SCHEMA
from antsoccer.teams.registry import get_team

#: (log stem, seed, West, East, logged final score W-E)
GAMES = [
    ("bs1", 1, "brian", "schema", (6, 7)),
    ("g_GoToBall_BasicTeam", 2, "gotoball", "basic", (11, 9)),
    ("g_AIKHomoG_SchemaDemo", 4, "aik", "schema", (4, 1)),
    ("g_BrianTeam_BasicTeam", 8, "brian", "basic", (9, 10)),
    ("g_SchemaDemo_BasicTeam", 9, "schema", "basic", (19, 7)),
    ("h_BrianTeam_BrianTeam", 13, "brian", "brian", (0, 0)),
]
GAME_IDS = [g[0] for g in GAMES]
N_TICKS = 12001

_decisions: dict = {}


def decisions(game):
    from antsoccer.verify import replay_decisions

    stem, seed, west, east, _ = game
    if stem not in _decisions:
        _decisions[stem] = replay_decisions(load_log(stem), seed, west, east)
    return _decisions[stem]


# -- whole games -------------------------------------------------------------------------------


@pytest.mark.parametrize("side", ["west", "east"])
@pytest.mark.parametrize("game", GAMES, ids=GAME_IDS)
def test_every_logged_decision_is_reproduced(game, side):
    """Zero heading/speed/kick mismatches over all 12,001 ticks, for each team of each log."""
    rep = decisions(game)
    assert rep.ticks_compared == N_TICKS
    assert rep.decisions_compared == N_TICKS * 10
    assert rep.first_divergent_tick is None  # the state stayed on the logged trajectory
    team = game[2] if side == "west" else game[3]
    assert rep.by_side[side] == {"heading": 0, "speed": 0, "kick": 0}, (
        f"{team} ({side}) in {game[0]}: first mismatches {rep.examples}")


#: Robot-ticks whose command differs from the log in the last bits while our physics
#: re-centres the ball at (+0.0, +0.0) (see SIGNED_ZERO_GAMES below): (log, side) -> count.
SIGNED_ZERO_BITS = {("g_AIKHomoG_SchemaDemo", "east"): 1, ("g_SchemaDemo_BasicTeam", "west"): 6}


@pytest.mark.parametrize("side", ["west", "east"])
@pytest.mark.parametrize("game", GAMES, ids=GAME_IDS)
def test_every_logged_command_is_reproduced_bit_for_bit(game, side):
    rep = decisions(game)
    expected = 0
    if not _reset_keeps_signed_zeros():
        expected = SIGNED_ZERO_BITS.get((game[0], side), 0)
    assert rep.exact_mismatches[side]["speed"] == 0
    assert rep.exact_mismatches[side]["heading"] == expected


def _reset_keeps_signed_zeros() -> bool:
    """Does our physics re-centre the ball as the original does, ``position.setr(0)``
    (so a ball reset from the second quadrant sits at (-0.0, +0.0))?"""
    cfg = MatchConfig()
    ph = physics_of(cfg)
    st = empty_state(10)
    init_world(st, ph, formation_table(cfg), 1)
    st.ball[BX], st.ball[BY] = -0.5, 0.25
    reset_ball(st, ph)
    return bool(np.signbit(st.ball[BX]) and not np.signbit(st.ball[BY]))


#: Logs whose closed-loop game feels the sign of a re-centred ball's zero coordinates:
#: SchemaDemo robots standing on y = 0 after a goal see ball.y = -0.0 - 0.0 = -0.0 in the
#: original, which flips the sign of a 1e-16 heading component (one heading bit).
SIGNED_ZERO_GAMES = {"g_AIKHomoG_SchemaDemo": 8056, "g_SchemaDemo_BasicTeam": 9898}


@pytest.mark.parametrize("game", GAMES, ids=GAME_IDS)
def test_closed_loop_game_follows_the_log(game):
    from antsoccer.verify import replay_closed_loop

    stem, seed, west, east, score = game
    rep = replay_closed_loop(load_log(stem), seed, west, east)
    assert rep.ticks_compared == N_TICKS
    assert rep.final_score == list(score) == rep.logged_final_score
    if stem in SIGNED_ZERO_GAMES and not _reset_keeps_signed_zeros():
        assert rep.max_position_error < 1e-12
        pytest.xfail(f"physics.reset_ball puts the ball at (+0.0, +0.0); the original keeps "
                     f"the signs of cos/sin of the ball's angle (setr(0)), so the game leaves "
                     f"the log by one bit at tick {rep.first_divergent_tick}")
    assert rep.first_divergent_tick is None
    assert rep.kick_mismatches == 0


def test_registry_names_and_aliases():
    for name, aliases, tid in [("basic", ["basicteam", "BasicTeam"], BASIC),
                               ("schema", ["schemademo", "SchemaDemo"], SCHEMA),
                               ("brian", ["brianteam", "BrianTeam"], BRIAN),
                               ("aik", ["aikhomog", "AIKHomoG"], AIK)]:
        for key in [name, *aliases]:
            spec = get_team(key)
            assert spec.name == name and spec.team_id == tid


# -- hand-built states ---------------------------------------------------------------------------

# Default spots, far from the action: West robots 0-4 then East robots 5-9.
FAR = [(-1.0, 0.6), (-1.0, -0.6), (-0.6, 0.65), (-0.6, -0.65), (-1.25, 0.0),
       (1.0, 0.6), (1.0, -0.6), (0.6, 0.65), (0.6, -0.65), (1.25, 0.0)]


def world(ball, robots=None, headings=None, tick=1):
    """A state with the ball at `ball` and robot k at robots.get(k, FAR[k])."""
    cfg = MatchConfig()
    ph = physics_of(cfg)
    st = empty_state(10)
    init_world(st, ph, formation_table(cfg), 1)
    robots = robots or {}
    headings = headings or {}
    for k in range(10):
        x, y = robots.get(k, FAR[k])
        h = headings.get(k, 0.0 if k < 5 else PI)
        st.robots[k, RX], st.robots[k, RY] = x, y
        set_heading(st.robots, k, (cos(h), sin(h), 1.0, h))
    st.ball[BX], st.ball[BY] = ball
    st.ints[I_TICK] = tick
    return st, ph


def run(module, st, ph, side):
    fmem, imem = aik.make_memory(None, side, 0)
    n = ph.n_west + ph.n_east
    module.decide(st, ph, side, fmem, imem, np.zeros((n, 2), np.int64), np.zeros((n, 4)),
                  np.zeros((n, 4)))
    return st.commands


def bearing(x, y):
    return clip_rad(math.atan2(y, x))


# BasicTeam


def test_basic_goalie_heads_for_the_goal_ball_midpoint_when_far():
    st, ph = world((0.2, 0.3))
    c = run(basic, st, ph, 0)
    # robot 4 is West player 0 at (-1.25, 0): midpoint of (-1.37, 0) and the ball
    assert c[4, C_HEADING] == pytest.approx(bearing((-1.37 + 0.2) / 2 + 1.25, 0.15), abs=1e-12)
    assert c[4, C_SPEED] == 1.0


def test_basic_repulsion_uses_the_surface_distance_and_spares_the_lead_forward():
    # robot 0 (player 1) with a teammate 0.35 m away (surface 0.29 < 0.3): heads away
    st, ph = world((0.9, 0.0), {0: (0.0, 0.0), 1: (0.35, 0.0)})
    assert run(basic, st, ph, 0)[0, C_HEADING] == pytest.approx(PI, abs=1e-12)
    # 0.37 m away (surface 0.31): no repulsion, heads for its back spot / the ball side
    st, ph = world((0.9, 0.0), {0: (0.0, 0.0), 1: (0.37, 0.0)})
    assert run(basic, st, ph, 0)[0, C_HEADING] == pytest.approx(0.0, abs=1e-12)
    # robot 2 is player 3, the lead forward: never repelled
    st, ph = world((0.9, 0.0), {2: (0.0, 0.0), 1: (0.35, 0.0)})
    assert run(basic, st, ph, 0)[2, C_HEADING] == pytest.approx(0.0, abs=1e-12)


def test_basic_sees_no_teammates_on_the_first_tick():
    st, ph = world((0.9, 0.0), {0: (0.0, 0.0), 1: (0.35, 0.0)}, tick=0)
    assert run(basic, st, ph, 0)[0, C_HEADING] == pytest.approx(0.0, abs=1e-12)


def test_basic_kicks_whenever_it_can_even_towards_its_own_goal():
    st, ph = world((-0.07, 0.0), {0: (0.0, 0.0)}, {0: PI})
    c = run(basic, st, ph, 0)
    assert c[0, C_KICK] == 1.0


# SchemaDemo


def test_schema_demo_first_tick_default_heads_east_at_full_speed_on_both_sides():
    st, ph = world((0.0, 0.0), tick=0)
    run(schema_demo, st, ph, 0)
    c = run(schema_demo, st, ph, 1)
    assert np.all(c[:, C_HEADING] == 0.0) and np.all(c[:, C_SPEED] == 1.0)
    st.ints[I_TICK] = 1
    c = run(schema_demo, st, ph, 1)
    assert np.all(c[5:, C_HEADING] != 0.0)


def test_schema_demo_goalie_hovers_between_ball_and_goal_pull():
    # West goalie (robot 4) behind the ball, 0.27 m from its goal centre:
    # unit(ball) + 1.2 * 0.7 * unit(goal) = 0.16 along +x
    st, ph = world((-0.6, 0.0), {4: (-1.1, 0.0)})
    c = run(schema_demo, st, ph, 0)
    assert c[4, C_SPEED] == pytest.approx(0.16, abs=1e-9)
    assert c[4, C_HEADING] == pytest.approx(0.0, abs=1e-12)
    # within 0.2 m of the goal centre the goal pull is zero: speed 1 towards the ball
    st, ph = world((-0.6, 0.0), {4: (-1.2, 0.0)})
    assert run(schema_demo, st, ph, 0)[4, C_SPEED] == pytest.approx(1.0)


def test_schema_demo_avoid_of_a_teammate_in_the_safety_zone_wins():
    # robot 0 behind the ball with a teammate 0.2 m to its North (surface 0.08 < 0.16)
    st, ph = world((0.5, 0.0), {0: (0.0, 0.0), 1: (0.0, 0.2)})
    c = run(schema_demo, st, ph, 0)
    assert c[0, C_SPEED] == 1.0
    assert clip_rad(c[0, C_HEADING]) == pytest.approx(3 * PI / 2, abs=1e-9)


# BrianTeam


def test_brian_shoots_only_from_the_buggy_disc_round_0_685():
    # West robot 0 with the ball 0.07 m ahead: kickable, close and behind it
    st, ph = world((0.685 + 0.07, 0.0), {0: (0.685, 0.0)})
    assert run(brian, st, ph, 0)[0, C_KICK] == 1.0
    st, ph = world((0.685 + 0.07, 0.1), {0: (0.685, 0.1)})  # still within 0.15 m
    assert run(brian, st, ph, 0)[0, C_KICK] == 1.0
    # right in front of their goal (the sensible place): no shot, it dribbles
    st, ph = world((1.17, 0.0), {0: (1.1, 0.0)})
    c = run(brian, st, ph, 0)
    assert c[0, C_KICK] == 0.0 and c[0, C_HEADING] == pytest.approx(0.0, abs=1e-12)
    # East mirror: the disc is round (-0.685, 0)
    st, ph = world((-0.685 - 0.07, 0.0), {5: (-0.685, 0.0)})
    assert run(brian, st, ph, 1)[5, C_KICK] == 1.0


def test_brian_clears_from_its_goal_box():
    st, ph = world((-1.03, 0.0), {0: (-1.1, 0.0)})
    assert run(brian, st, ph, 0)[0, C_KICK] == 1.0


@pytest.mark.parametrize("side, y, turn", [(0, 0.05, -PI / 3), (0, 0.15, PI / 3),
                                           (1, 0.05, PI / 3), (1, 0.15, -PI / 3)])
def test_brian_circling_side_switches_at_y_0_1(side, y, turn):
    # the closest robot, in front of the ball (not behind it) and within 0.12 m: it heads
    # 0.08 m behind the ball in x, turned by +-60 degrees
    k = 0 if side == 0 else 5
    bx = -0.05 if side == 0 else 0.05
    st, ph = world((bx, y), {k: (0.0, y)}, {k: PI if side == 0 else 0.0})
    c = run(brian, st, ph, side)
    target = PI if side == 0 else 0.0
    assert c[k, C_HEADING] == pytest.approx(clip_rad(target + turn), abs=1e-12)


def test_brian_closest_uses_teammate_surface_points_and_a_0_05_fudge():
    # robot 0 at the origin, 0.412 m from the ball; chasing means heading for the point
    # 0.08 m behind the ball in x, otherwise (nothing else applies here) for the ball itself
    ball = (0.4, 0.1)
    chase, go_to_ball = math.atan2(0.1, 0.32), math.atan2(0.1, 0.4)
    # teammate's surface point 0.035 m nearer the ball: within the fudge, robot 0 chases
    st, ph = world(ball, {0: (0.0, 0.0), 1: (0.15, 0.42)})
    assert run(brian, st, ph, 0)[0, C_HEADING] == pytest.approx(chase, abs=1e-12)
    # teammate centre only 0.035 m nearer, but its surface point (nearest to robot 0)
    # 0.064 m nearer: robot 0 is not closest
    st, ph = world(ball, {0: (0.0, 0.0), 1: (0.2, 0.42)})
    assert run(brian, st, ph, 0)[0, C_HEADING] == pytest.approx(go_to_ball, abs=1e-12)
    # on the first tick nobody is seen: everyone is closest
    st, ph = world(ball, {0: (0.0, 0.0), 1: (0.2, 0.42)}, tick=0)
    assert run(brian, st, ph, 0)[0, C_HEADING] == pytest.approx(chase, abs=1e-12)


# AIKHomoG


ACOS_JAVA = [  # (x, StrictMath.acos(x) bits) from OpenJDK 17
    (0.1, 0x3FF787B22CE3F590), (-0.3, 0x3FFE0200BBC96AD8), (0.5, 0x3FF0C152382D7366),
    (-0.5000000000000001, 0x4000C152382D7366), (0.7, 0x3FE973E83F5D5C9B),
    (0.9999999999999999, 0x3E50000000000000), (-0.9999999999999999, 0x400921FB52442D18),
    (1e-20, 0x3FF921FB54442D18), (0.9659258262890683, 0x3FD0C152382D7364),
    (-0.773588, 0x4003A469EC75913E), (-0.506854, 0x4000D1912B1D8C50),
    (0.147882, 0x3FF6C206FCC3FDE4), (-0.56654, 0x40016280CDD74FFC),
    (-0.569038, 0x400168B7CEA64C1C), (0.381284, 0x3FF2DFB0505EEAD8),
]


@pytest.mark.parametrize("x, bits", ACOS_JAVA)
def test_aik_acos_is_javas_bit_for_bit(x, bits):
    import struct

    assert struct.unpack("<Q", struct.pack("<d", aik.acos(x)))[0] == bits


def test_aik_acos_nan_semantics():
    assert aik.acos(1.0) == 0.0 and aik.acos(-1.0) == PI
    for x in (1.0000000000000002, -1.5, float("nan")):
        assert math.isnan(aik.acos(x))
    assert math.isnan(aik.ang_v((0.0, 0.0, 0.0, 0.0), vec(1.0, 0.0)))  # 0/0
    # a NaN angle fails every comparison: the kick position is not rotated
    b = (0.0, 0.0, 0.0, 0.0)
    out = aik.kick_position(b, vec(1.0, 0.0))
    assert out[0] == pytest.approx(-aik.KICK_OFFSET) and out[1] == pytest.approx(0.0)


def test_aik_obstacle_list_inserts_duplicates_and_removes_by_identity():
    lefts = np.array([0.2, 0.5, 0.8, 0.15])
    rights = np.array([0.1, 0.4, 0.7, 0.0])
    lst = np.zeros(16, np.int64)
    n = 0
    for o in (0, 1, 2):  # each one left of (CCW from) the previous ones
        n = aik.list_add(lefts, rights, lst, n, o)
    # shifting inserts a second reference instead of moving: [2, 1, 0, 0]
    assert lst[:n].tolist() == [2, 1, 0, 0]
    # obstacle 3 overlaps obstacle 0: merged into it, the first 0 removed, the merged 0
    # re-inserted twice more by the same bug; every copy shares the merged bounds
    n = aik.list_add(lefts, rights, lst, n, 3)
    assert lst[:n].tolist() == [2, 1, 0, 0, 0]
    assert rights[0] == 0.0 and lefts[0] == 0.2


def surface(r, t):
    """The surface vector of a robot whose centre is at distance r, bearing t."""
    return vec((r - 0.06) * cos(t), (r - 0.06) * sin(t))


def test_aik_free_direction_only_looks_at_the_first_obstacle():
    fmem, imem = aik.make_memory(None, 0, 0)
    mates = np.zeros((10, 4))
    opps = np.zeros((10, 4))
    goal = vec(1.0, 0.0)
    # B (centre 0.25 m at -0.05 rad) blocks the goal direction; A (1.2 rad) lies left of it
    opps[0] = surface(0.25, -0.05)
    opps[1] = surface(0.25, 1.2)
    d_b = aik.free_direction(goal, 0.3, mates, 0, opps, 1, fmem, imem)
    assert -0.2 < d_b < -0.05  # alone, B turns the direction to its nearer (right) bound
    # with A in the list, A is element 0: the span obscures 0 but A does not, so the
    # blocked direction comes back unchanged (the original's loop looks only at element 0)
    assert aik.free_direction(goal, 0.3, mates, 0, opps, 2, fmem, imem) == 0.0


# East robots well behind a West robot near the centre (never obstacles to the goal)
AWAY = {5: (-0.3, 0.6), 6: (-0.3, -0.6), 7: (-0.6, 0.0), 8: (-0.9, 0.4), 9: (-0.9, -0.4)}


def test_aik_attacker_heading_bug_negates_the_free_goal_angle():
    # West robot 0 at (0, 0.3) facing North with the ball 0.07 m ahead (kickable) but more
    # than 15 degrees off the goal direction: heading = -F.t (mirrored about the x-axis)
    g = vec(1.37, -0.3)
    st, ph = world((0.0, 0.37), {0: (0.0, 0.3), **AWAY}, {0: PI / 2})
    c = run(aik, st, ph, 0)
    assert c[0, C_KICK] == 0.0 and c[0, C_SPEED] == 1.0
    assert c[0, C_HEADING] == -clip_rad(g[3])
    # the ball straight on the way to the goal: it kicks
    ball = (0.07 * math.cos(g[3]), 0.3 + 0.07 * math.sin(g[3]))
    st, ph = world(ball, {0: (0.0, 0.3), **AWAY}, {0: clip_rad(g[3])})
    c = run(aik, st, ph, 0)
    assert c[0, C_KICK] == 1.0 and c[0, C_SPEED] == 1.0


def test_aik_everyone_attacks_on_the_first_tick_and_supporters_stop_below_force_1():
    cfg = MatchConfig()
    ph = physics_of(cfg)
    st = empty_state(10)
    init_world(st, ph, formation_table(cfg), 1)
    c = run(aik, st, ph, 0)
    assert np.all(c[:5, C_SPEED] == 1.0)  # tick 0: no teammates seen, all attack
    st.ints[I_TICK] = 1
    c = run(aik, st, ph, 0)
    assert set(c[:5, C_SPEED].tolist()) <= {0.0, 0.5, 1.0}
    assert 0.0 in c[:5, C_SPEED].tolist() or 0.5 in c[:5, C_SPEED].tolist()
