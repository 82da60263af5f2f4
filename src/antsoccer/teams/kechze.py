"""Kechze (Kent, Chris and Zellyn, Georgia Tech 1998), decision-exact
(``spec/ladder/Kechze.md``).

BrianTeam-style rules on ego vectors in global axes (m, rad, ms): the robot with the ball
(within 0.1 m and "behind" it) shoots when the shot is clear and their goal within
0.35 m, clears when it is the closest to our goal, else goes behind the ball; the
robot(s) closest to the ball go behind it (a kick spot biased 0.12 m north, chosen by the
quadrant of the raw bearing difference ball - their goal); the one closest to the centre
eases to a spot 0.1 m on our side of it when the ball is deep; the others avoid the
nearest opponent (surface within 0.12 m) or teammate (0.24 m), or head for the ball
predicted 600 ms ahead.  Player 0 always keeps goal on a ball predicted 200 ms ahead and
eases (slows) in; player 4 becomes a goalie-blocker when, on a moving average, an
opponent seems to stay within 0.18 m of its goal line.  Goalie and blocker keep the
field logic's kick flag.

Memory per robot, never reset (``make_memory``): the previous tick's time and
reconstructed global ball (ego + me), for the ball prediction, and the goalie
detector's step count and ratio.  Quirks kept (page K.11): behindBall compares ego post
bearings with the global ball's bearing; clearShot's posts are "ego post minus global
position"; the pi/6 test on the raw bearing difference; a still ball (bit-identical
reconstruction) is predicted at the centre spot; the first call's 0/0 prediction
(NaN, caught by the goalie's guard); the avoid-opponent branch mutates the opponent
vector that the goalie detector then reads (``getOpponents`` returns the cached vectors).
"""

import math

import numpy as np
from numba import njit

from antsoccer.sim.sensing import (
    can_kick,
    ego_ball,
    ego_our_goal,
    ego_their_goal,
    heading,
    player_number,
    position,
    sense_robots,
    team_range,
    time_ms,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED
from antsoccer.sim.vec import (
    PI,
    TWO_PI,
    normalize_rad,
    setr,
    sett,
    setx,
    sety,
    vadd,
    vec,
    vlen,
    vsub,
    wrap_pi,
)
from antsoccer.teams.brian import between

R = 0.06  # ROBOT_RADIUS
BALL_RADIUS = 0.02
GOAL_HALF = 0.4 / 2  # GOAL_WIDTH / 2: the posts it aims between
CLOSE_TO_BALL = (R + 0.02) + 0.02  # 0.1
SHOOT_DISTANCE = 0.35
CLOSE_TO_SPOT = 0.01
CLOSE_TO_GOAL = 0.4
Y_SCALE = 0.8
GOALIE_LOOK_AHEAD = 200  # ms
DEFAULT_LOOK_AHEAD = 600  # ms
CENTER_OFFSET = 0.1
CENTER_RADIUS = 1.3
KICK_BIAS = 2 * R  # added to the goal -> ball vector's y
DETECT_BAND = 3 * R  # 0.18: an opponent this near its goal line "is a goalie"
WINDOW = 100  # steps of the goalie detector's running mean
RATIO = 0.7
SENTINEL = 99999.0
#: fmem columns per robot (robot i of the team at fmem[i * FM : (i + 1) * FM])
F_TIME, F_BX, F_BY, F_RATIO = range(4)
FM = 4


@njit(cache=True)
def quadrant(a):
    """1..4 by the quadrant of norm2pi(a); 0 counts as 4."""
    t = normalize_rad(a)
    if t > 0.0 and t < PI / 2:
        return 1
    if t >= PI / 2 and t < PI:
        return 2
    if t >= PI and t < 3 * PI / 2:
        return 3
    return 4


@njit(cache=True)
def closest_to(px, py, qx, qy, mates, n_m):
    """``closestTo(P)``: no teammate surface point (nearest to me) strictly nearer P."""
    mine = vlen(px - qx, py - qy)
    for i in range(n_m):  # noqa: SIM110 (numba: no generators)
        if vlen((mates[i, 0] + px) - qx, (mates[i, 1] + py) - qy) < mine:
            return False
    return True


@njit(cache=True)
def go_behind_ball(eb, tg):
    """``GoBehindBall()``: the bearing of a spot round the ball (kick spot 0.06 m behind it
    on the biased line from their goal, 0.09 m behind, or 0.12 m to either side)."""
    k = vsub(vec(eb[0], eb[1]), tg)
    k = sety(k, k[1] + KICK_BIAS)
    d = eb[3] - tg[3]  # raw, not wrapped
    q = quadrant(d)
    if q == 1 or q == 4:
        if abs(d) < PI / 6:
            return vadd(setr(k, R), eb)[3]
        return vadd(setr(vec(k[0], k[1]), 1.5 * R), eb)[3]
    b = setr(vec(k[0], k[1]), 2 * R)
    if q == 3:
        return vadd(sett(b, b[3] - PI / 2), eb)[3]
    return vadd(sett(b, b[3] + PI / 2), eb)[3]


@njit(cache=True)
def ease(steer, sx, sy, final):
    """``easeToRelativeSpot``: (heading, speed) to the ego spot, slowing when near it or
    facing away; (final, 0) within 0.01 m."""
    run = vec(sx, sy)
    a = normalize_rad(steer - run[3])
    if a > PI:
        a = normalize_rad(TWO_PI - a)
    factor = (PI - a) / PI
    if factor < 0.0:
        factor = 0.0
    r = run[2]
    if r < CLOSE_TO_SPOT:
        return final, 0.0
    return run[3], min(factor * r * 10 + 0.2, 1.0)


@njit(cache=True, error_model="numpy")  # the first call's 0/0 is NaN, as in Java
def predict_ball(ball, lbx, lby, dt, ahead):
    """``predictBall(time + ahead)``: the global ball extrapolated from the last tick's
    (lbx, lby) dt ms ago; the centre spot when the reconstruction did not move."""
    d = vsub(vec(ball[0], ball[1]), vec(lbx, lby))
    d = setr(d, (d[2] / dt) * ahead)
    if d[2] == 0.0:
        return (0.0, 0.0, 0.0, 0.0)
    return vadd(d, ball)


@njit(cache=True, error_model="numpy")
def goalie(steer, me, og, east, ball, lbx, lby, dt):
    """``goalie()``: ease to a spot on the goal line between goal and the ball predicted
    200 ms ahead, or next to that ball when it is near the goal."""
    p = vsub(predict_ball(ball, lbx, lby, dt, GOALIE_LOOK_AHEAD), me)
    bd = vsub(vec(og[0], og[1]), p)
    bd = sety(bd, bd[1] / Y_SCALE)
    tgt = vec(og[0], og[1])
    if bd[2] < CLOSE_TO_GOAL:
        tgt = setx(tgt, p[0] + (1.0 if east else -1.0) * (R + BALL_RADIUS))
        tgt = sety(tgt, p[1])
    else:
        tgt = setx(tgt, tgt[0] + (-0.9 if east else 0.9) * R)
        tgt = sety(tgt, (tgt[1] + p[1]) / 2)
        top = (og[1] + GOAL_HALF) + R
        bottom = (og[1] - GOAL_HALF) - R
        if tgt[1] > top:
            tgt = sety(tgt, top)
        elif tgt[1] < bottom:
            tgt = sety(tgt, bottom)
    if math.isnan(tgt[0]) or math.isnan(tgt[1]):
        tgt = vec(og[0], og[1])
    return ease(steer, tgt[0], tgt[1], PI if east else 0.0)


@njit(cache=True)
def decide_one(st, ph, k, i, mates, opps, fmem, imem):
    """(heading, speed, kick wanted) of robot k (the team's i-th); updates its memory."""
    px, py = position(st, k)
    me = vec(px, py)
    eb = ego_ball(st, k)
    ball = vadd(vec(eb[0], eb[1]), me)  # the global ball, reconstructed
    og = ego_our_goal(st, ph, k)
    tg = ego_their_goal(st, ph, k)
    n_m, n_o = sense_robots(st, ph, k, mates, opps)
    steer = heading(st, k)
    now = float(time_ms(st, ph))
    player = player_number(ph, k)
    east = og[0] > 0.0
    m0 = i * FM
    lbx = fmem[m0 + F_BX]
    lby = fmem[m0 + F_BY]
    dt = now - fmem[m0 + F_TIME]
    top = vec(tg[0], tg[1] + GOAL_HALF)
    bot = vec(tg[0], tg[1] - GOAL_HALF)

    close = not (vlen(px - ball[0], py - ball[1]) > CLOSE_TO_BALL)
    if (ball[0] >= px) if east else (ball[0] <= px):  # the ball is not ahead of me
        behind = False
    else:
        behind = between(0.0, wrap_pi(top[3] - ball[3]), wrap_pi(bot[3] - ball[3]))
    have_ball = close and behind

    kick = False
    speed = 1.0
    if have_ball:
        t_top = vsub(top, me)[3]
        t_bot = vsub(bot, me)[3]
        if east:
            clear = between(normalize_rad(eb[3]), normalize_rad(t_top), normalize_rad(t_bot))
        else:
            clear = between(wrap_pi(eb[3]), wrap_pi(t_top), wrap_pi(t_bot))
        # shoot, or clear when closest to our goal
        if (clear and tg[2] < SHOOT_DISTANCE) or closest_to(px, py, og[0] + px, og[1] + py,
                                                            mates, n_m):
            kick = True
            h = normalize_rad(eb[3])
        else:
            h = normalize_rad(go_behind_ball(eb, tg))
    elif closest_to(px, py, ball[0], ball[1], mates, n_m):
        h = normalize_rad(go_behind_ball(eb, tg))
    elif closest_to(px, py, 0.0, 0.0, mates, n_m) and ball[2] > CENTER_RADIUS:
        w = vsub(vec(CENTER_OFFSET if og[0] > 0.0 else -CENTER_OFFSET, 0.0), me)
        h, speed = ease(steer, w[0], w[1], PI if east else 0.0)
    else:
        best = -1
        br = SENTINEL
        for j in range(n_o):
            if opps[j, 2] < br:
                br = opps[j, 2]
                best = j
        if br < 2 * R:
            h = normalize_rad(opps[best, 3] + PI)
            # the original turns the cached opponent vector itself (sett, then setr(1))
            o = sett((opps[best, 0], opps[best, 1], opps[best, 2], opps[best, 3]), h)
            o = setr(o, 1.0)
            opps[best, 0], opps[best, 1], opps[best, 2], opps[best, 3] = o
        else:
            best = -1
            br = SENTINEL
            for j in range(n_m):
                if mates[j, 2] < br:
                    br = mates[j, 2]
                    best = j
            if br < 4 * R:
                h = normalize_rad(mates[best, 3] + PI)
            else:
                h = vsub(predict_ball(ball, lbx, lby, dt, DEFAULT_LOOK_AHEAD), me)[3]

    if player == 0:
        h, speed = goalie(steer, me, og, east, ball, lbx, lby, dt)

    steps = min(imem[i] + 1, WINDOW)
    imem[i] = steps
    seen = 0.0
    for j in range(n_o):
        if abs(opps[j, 0] - tg[0]) < DETECT_BAND:
            seen = 1.0
            break
    ratio = fmem[m0 + F_RATIO] * (1.0 - 1.0 / steps) + (1.0 / steps) * seen
    fmem[m0 + F_RATIO] = ratio
    if player == 4 and ratio > RATIO:
        ty = (tg[1] - GOAL_HALF) - DETECT_BAND
        if abs(tg[0]) < R + BALL_RADIUS:
            ty = tg[1] + GOAL_HALF
        h = vec(tg[0], ty)[3]
        speed = 1.0

    fmem[m0 + F_TIME] = now
    fmem[m0 + F_BX] = ball[0]
    fmem[m0 + F_BY] = ball[1]
    return h, speed, kick


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    for k in range(first, stop):
        h, s, kick = decide_one(st, ph, k, k - first, mates, opps, fmem, imem)
        st.commands[k, C_HEADING] = h
        st.commands[k, C_SPEED] = s
        st.commands[k, C_KICK] = 1.0 if (kick and can_kick(st, ph, k)) else 0.0


def make_memory(cfg, side: int, seed: int):
    """Per-robot memory for one game, all zero as Configure leaves it: fmem =
    (last time ms, last ball x, y, detector ratio) per robot, imem = detector steps."""
    n = 5 if cfg is None else (cfg.west_size if side == 0 else cfg.east_size)
    return np.zeros(max(n, 1) * FM), np.zeros(max(n, 1), np.int64)
