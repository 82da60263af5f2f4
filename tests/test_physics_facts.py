"""The measured facts of the original simulator (soccerbots.md), one test each,
and one test per rule of the physics."""

from __future__ import annotations

import math

import numpy as np
import pytest

from antsoccer.config import MatchConfig
from antsoccer.sim.formation import spots
from antsoccer.sim.jrandom import JavaRandom
from antsoccer.sim.world import World

SOLO = MatchConfig(west_size=1, east_size=0)
PAIR = MatchConfig(west_size=2, east_size=0)


def solo(x=-0.5, y=0.0, heading=0.0, ball=(0.9, 0.6), seed=0, cfg=SOLO) -> World:
    w = World(cfg, seed=seed)
    w.place_robot(0, x, y, heading)
    w.place_ball(*ball)
    return w


# -- measured facts -------------------------------------------------------------------------


def test_full_speed_straight_covers_exactly_0_3_m_in_one_second():
    w = solo()
    for _ in range(20):
        w.step([0.0], [1.0])
    assert w.robot_positions[0, 0] - (-0.5) == pytest.approx(0.300, abs=1e-12)
    assert w.robot_positions[0, 1] == 0.0


def test_half_turn_at_speed_zero_takes_ten_ticks():
    w = solo()
    ticks = 0
    while abs(w.robot_headings[0] - math.pi) > 1e-9:
        w.step([math.pi], [0.0])
        ticks += 1
        assert ticks < 50
    assert ticks == 10


def test_can_kick_first_true_at_0_08_m():
    w = solo(ball=(0.0, 0.0))
    for x, expected in [(-0.0801, False), (-0.08 + 1e-12, True), (-0.06, True), (-0.04, True),
                        (-0.0399, False)]:
        w.place_robot(0, x, 0.0, 0.0)
        assert w.can_kick(0) is expected, x


def test_kick_speed_roll_distance_stop_and_stagnation_reset():
    w = solo(x=-0.67, ball=(-0.6, 0.0))
    assert w.can_kick(0)
    kicked = w.step([0.0], [0.0], [1])
    assert kicked[0] == 1
    assert w.ball_speed == pytest.approx(0.495, abs=1e-12)
    start = w.ball_position
    ticks = 1
    while w.ball_speed > 0:
        w.step([0.0], [0.0])
        ticks += 1
    assert ticks == 100  # stops 5.0 s after the kick
    rolled = np.hypot(*(w.ball_position - start))
    assert rolled + 0.5 * 0.05 == pytest.approx(1.2625, abs=1e-9)  # + the kick tick's step
    stopped_at = ticks
    while np.any(w.ball_position != 0.0):
        w.step([0.0], [0.0])
        ticks += 1
    # the first motionless tick is stopped_at + 1; the stagnation rule fires 8 ticks later
    assert ticks - (stopped_at + 1) == 8


def test_push_without_kick_rolls_0_4575_m_in_3_s():
    w = solo(x=-0.67, ball=(-0.6, 0.0))
    w.step([0.0], [1.0])  # one step into the ball: a push
    assert w.ball_speed == pytest.approx(0.30, abs=1e-12)
    start = w.ball_position
    ticks = 0
    while w.ball_speed > 0:
        w.step([math.pi], [0.0])
        ticks += 1
    assert ticks == 60
    assert np.hypot(*(w.ball_position - start)) == pytest.approx(0.4575, abs=1e-9)


def test_noise_is_one_sided_in_teambots_and_centred_in_symmetric():
    rng = JavaRandom(5)
    draws = np.array([rng.next_double() for _ in range(20000)])
    assert 0.1 * draws.mean() == pytest.approx(0.05, abs=0.001)  # teambots: +0.05 rad mean
    assert 0.1 * (draws - 0.5).mean() == pytest.approx(0.0, abs=0.001)  # symmetric


def test_dribbling_east_drifts_counter_clockwise_to_the_top_wall_in_about_6_s():
    w = solo(x=-0.07, ball=(0.0, 0.0), seed=11)
    while w.tick < 400:
        b = w.ball_position - w.robot_positions[0]
        w.step([math.atan2(b[1], b[0])], [1.0])
        if w.ball_position[1] + 0.02 >= 0.7625 - 1e-9 or w.robot_positions[0, 1] > 0.6:
            break
    assert 4.0 <= w.time_s <= 8.0
    assert w.ball_position[1] > 0  # counter-clockwise: north


def test_goal_then_formation_on_the_next_tick():
    w = World(MatchConfig(), seed=3)
    w.place_ball(1.35, 0.0, 0.5, 0.0)
    w.step(speeds=np.zeros(10))
    assert w.score == (1, 0)
    assert np.all(w.ball_position == 0.0)
    east_kicks = np.vstack([spots(5, False, False, 1.37, 0.7625), spots(5, True, True, 1.37,
                                                                        0.7625)])
    assert np.array_equal(w.robot_positions, east_kicks)  # East conceded, so East kicks off
    w.step(speeds=np.zeros(10))
    assert w.score == (1, 0)  # counted exactly once


# -- rules ----------------------------------------------------------------------------------


def test_turn_is_shortest_and_clamped():
    w = solo(heading=0.1)
    w.step([2 * math.pi - 0.1], [0.0])  # shortest way is clockwise, by 0.2 < 0.314
    assert w.robot_headings[0] == pytest.approx(2 * math.pi - 0.1, abs=1e-12)
    w.step([math.pi], [0.0])
    assert w.robot_headings[0] == pytest.approx(2 * math.pi - 0.1 - 0.1 * math.pi, abs=1e-12)


def test_moves_along_the_new_heading_after_turning():
    w = solo(heading=0.0)
    w.step([math.pi / 2], [1.0])
    h = w.robot_headings[0]
    assert h == pytest.approx(0.1 * math.pi)
    assert w.robot_positions[0, 1] == pytest.approx(0.015 * math.sin(h), abs=1e-12)


def test_wall_zeroes_the_component_into_it_and_slides_along():
    w = solo(x=1.30, y=0.3, heading=math.pi / 4)
    w.step([math.pi / 4], [1.0])
    x, y = w.robot_positions[0]
    assert x == 1.30  # x + 0.06 + step would pass 1.37: that component is removed
    assert y == pytest.approx(0.3 + 0.015 * math.sin(math.pi / 4), abs=1e-12)


def test_robots_never_enter_the_goal():
    w = solo(x=1.2, y=0.0)
    for _ in range(100):
        w.step([0.0], [1.0])
    assert w.robot_positions[0, 0] + 0.06 <= 1.37


def test_collision_cancels_the_whole_move():
    w = World(PAIR, seed=0)
    w.place_robot(0, 0.0, 0.0, math.pi / 4)
    w.place_robot(1, 0.125, 0.0, 0.0)
    w.place_ball(0.9, 0.6)
    w.step([math.pi / 4, 0.0], [1.0, 0.0])
    assert np.array_equal(w.robot_positions[0], [0.0, 0.0])  # no sliding


def test_push_happens_from_the_tentative_position_even_when_blocked():
    w = World(PAIR, seed=0)
    w.place_robot(0, 0.0, 0.0, 0.0)
    w.place_robot(1, 0.12, -0.04, 0.0)  # clear of robot 0 now, not of its tentative spot
    w.place_ball(0.04, 0.0433)
    w.step([0.0, 0.0], [1.0, 0.0])
    assert np.array_equal(w.robot_positions[0], [0.0, 0.0])  # blocked
    assert w.ball_speed > 0.29  # but pushed at full speed


def test_kick_does_nothing_unless_can_kick():
    w = solo(x=-0.3, ball=(0.0, 0.0))
    assert not w.can_kick(0)
    kicked = w.step([0.0], [0.0], [1])
    assert kicked[0] == 0 and w.ball_speed == 0.0


def test_ball_decelerates_by_0_005_per_tick():
    w = solo(ball=(0.0, 0.0))
    w.place_ball(0.0, 0.0, 0.2, 0.0)
    w.step()
    assert w.ball_speed == pytest.approx(0.195, abs=1e-15)
    assert w.ball_position[0] == pytest.approx(0.01, abs=1e-15)


def test_side_wall_bounce_is_elastic():
    w = solo(ball=(0.0, 0.73))
    w.place_ball(0.0, 0.73, 0.1, 0.3)
    w.step()
    vx, vy = w.ball_velocity
    assert vy < 0 and vx > 0
    assert math.hypot(vx, vy) == pytest.approx(math.hypot(0.1, 0.3) - 0.005, abs=1e-12)


@pytest.mark.parametrize(("profile", "bounce_x"), [("teambots", -1.39), ("symmetric", -1.35)])
def test_west_end_wall_quirk(profile, bounce_x):
    cfg = SOLO.with_(profile=profile)
    w = World(cfg, seed=0)
    w.place_robot(0, 0.5, 0.0, 0.0)
    w.place_ball(-1.30, 0.5, -0.4, 0.0)
    xs = []
    for _ in range(40):
        w.step()
        xs.append(w.ball_position[0])
        if w.ball_velocity[0] > 0:
            break
    assert min(xs) == pytest.approx(bounce_x, abs=0.021)
    assert w.ball_velocity[0] > 0


def test_east_end_wall_bounces_at_1_35():
    w = solo(x=-0.5)
    w.place_ball(1.30, 0.5, 0.4, 0.0)
    xs = []
    for _ in range(40):
        w.step()
        xs.append(w.ball_position[0])
        if w.ball_velocity[0] < 0:
            break
    assert max(xs) <= 1.35 + 1e-9 and max(xs) > 1.32


def test_reflection_off_a_robot_reverses_the_normal_component():
    w = solo(x=0.0, y=0.0, heading=math.pi / 2)
    w.place_ball(-0.1, 0.0, 0.5, 0.0)  # head-on: reverses
    for _ in range(10):
        w.step()
        if w.ball_velocity[0] < 0:
            break
    assert w.ball_velocity[0] < 0 and abs(w.ball_velocity[1]) < 1e-9
    w = solo(x=0.0, y=0.0, heading=math.pi / 2)
    w.place_ball(-0.08, 0.03, 0.5, 0.0)  # glancing: tangential part kept
    before = None
    for _ in range(10):
        before = w.ball_velocity
        w.step()
        if w.ball_velocity[1] != 0 and w.ball_velocity[0] * before[0] < 0 or abs(
                w.ball_velocity[1]) > 0.01:
            break
    assert w.ball_velocity[1] > 0  # deflected away from the robot, north


def test_corner_pieces_block_robots_and_reflect_the_ball():
    w = solo(x=1.2, y=0.6, heading=math.atan2(1, 1))
    for _ in range(20):
        w.step([math.atan2(1, 1)], [1.0])
    x, y = w.robot_positions[0]
    assert math.hypot(x - 2.047, y - 1.4396) >= 1.06
    w = solo(x=-0.5)
    w.place_ball(1.2, 0.55, 0.3, 0.3)
    for _ in range(30):
        w.step()
    bx, by = w.ball_position
    assert math.hypot(bx - 2.047, by - 1.4396) > 0.99


def test_shot_clock_recentres_the_ball_on_the_1201st_step():
    w = World(MatchConfig(west_size=1, east_size=0), seed=0)
    w.place_robot(0, -1.0, -0.6, 0.0)
    # a ball kept rolling around the centre circle by nobody: give it a slow orbit by bounces
    w.place_ball(0.0, 0.7, 0.0, 0.0)
    # keep the stagnation rule quiet with a ball bouncing between the side walls
    resets = []
    for t in range(1300):
        if w.ball_speed < 0.1:
            x, y = w.ball_position
            w.st.ball[2], w.st.ball[3] = 0.0, 0.4 if y < 0 else -0.4
            w.st.ball[4], w.st.ball[5] = 0.4, math.atan2(w.st.ball[3], 0.0)
        before = w.ball_position
        w.step()
        if np.all(w.ball_position == 0.0) and np.any(before != 0.0):
            resets.append(t + 1)
    assert resets and resets[0] == 1201


def test_stagnation_recentres_a_slow_ball():
    w = solo()
    w.place_ball(0.4, 0.3, 0.015, 0.0)
    for _ in range(60):
        w.step()
        if np.all(w.ball_position == 0.0):
            break
    assert np.all(w.ball_position == 0.0)


def test_noise_stream_is_java_random_seed_plus_5_one_draw_per_push():
    w = solo(x=-0.67, ball=(-0.6, 0.0), seed=41)
    w.step([0.0], [1.0])  # one push
    rng = JavaRandom(41 + 5)
    u = rng.next_double()
    angle = math.atan2(w.ball_velocity[1], w.ball_velocity[0])
    assert angle == pytest.approx(0.1 * u, abs=1e-12)
    assert w.st.rng[0] == rng.seed


def test_kick_off_alternates_to_the_team_that_conceded():
    w = World(MatchConfig(), seed=3)
    w.place_ball(-1.35, 0.0, -0.5, 0.0)  # East scores
    w.step(speeds=np.zeros(10))
    assert w.score == (0, 1)
    west_kicks = np.vstack([spots(5, False, True, 1.37, 0.7625), spots(5, True, False, 1.37,
                                                                       0.7625)])
    assert np.array_equal(w.robot_positions, west_kicks)
    heads = w.robot_headings
    assert heads[1] == pytest.approx(math.atan2(-0.5, 1.37 + 0.15))  # raw atan2 after a reset


def test_java_random_matches_known_values():
    assert JavaRandom(42).next_double() == 0.7275636800328681
    r = JavaRandom(0)
    assert [r.next_double() for _ in range(2)] == [0.730967787376657, 0.24053641567148587]
