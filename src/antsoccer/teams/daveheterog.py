"""DaveHeteroG, decision-exact (``spec/ladder/DaveHeteroG.md``): fixed roles by player.

- **Player 3, offender**: heads for a spot 0.054 m behind the ball on the line from
  their goal (sidestepping 0.06 m in y when the spot lies on its own-goal side); within
  0.01 m of it, kicks if it can (a kicking tick commands nothing: the robot keeps its
  previous heading and speed) or else turns to ``ball->goal + 3.141/4`` at speed 0.
- **Player 0, goalie**: heads for x = goal line -+ 0.06 at the ball's y clamped to
  +-0.27, always at speed 1.
- **Players 1, 2, 4, markers**: each runs the same greedy allocation of its team to the
  opponents, opponents in order of nearness to the ball, with the teammate closest to
  the ball and the one closest to our goal assumed busy (counted twice when they are the
  same robot: the original's bug); the one that is the closest free robot to its
  opponent marks it (0.114 m from the opponent toward the ball, plus a repulsion from
  everyone); a robot left without an opponent ("unemployed", always at time 0) drives
  at speed 1 toward ``Math.random() * 2 * 3.141``, one draw from the game's shared
  stream (:func:`~antsoccer.sim.jrandom.math_random`).

Every distance is to the teammates' and opponents' *surface points nearest to me*.
Memory (``make_memory``; per robot j of the team, listing order, kept across ticks and
goals): fmem[2j], fmem[2j+1] the robot's last commanded heading (rad) and speed, both 0
at the start, which a kicking tick of the offender commands again.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from antsoccer.sim.jrandom import math_random
from antsoccer.sim.sensing import (
    can_kick,
    ego_ball_xy,
    ego_our_goal,
    ego_their_goal_xy,
    player_number,
    position,
    sense_robots,
    team_range,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED
from antsoccer.sim.vec import setr, setx, sety, vadd, vec, vlen, vsub

R = 0.06  # SocSmall.RADIUS (m)
BEHIND = R * 0.9  # = 0.054 m: the offender's spot behind the ball
SIDESTEP = R  # m: the spot's y shift when it lies on the own-goal side
KICK_ZONE = 0.02 / 2  # = 0.01 m: KICKER_SPOT_RADIUS / 2
KICK_OFFSET = 3.141 / 4  # = 0.78525 rad (not pi/4): the "turn to kick" heading offset
SLOW_LINE = 0.12  # m from the own goal line: the offender slows down within it
GOALIE_Y = 0.27  # m: the goalie's y clamp
MARK = R * 1.9  # = 0.11399999999999999 m: the marking point's offset toward the ball
FAR = 100000.0  # the opponent search's sentinel
RANDOM_SCALE = 3.141  # the random heading is (d * 2) * 3.141, in [0, 6.282)
OFFENDER, GOALIE, MARKER, UNEMPLOYED = 0, 1, 2, 3


def make_memory(cfg, side: int, seed: int):
    """(fmem, imem): each robot's last commanded heading and speed, 0 at the start."""
    n = cfg.west_size if side == 0 else cfg.east_size
    return np.zeros(max(2 * n, 1)), np.zeros(1, np.int64)


@njit(cache=True)
def diff(ax, ay, cx, cy):
    """``new Vec2(a.x - c.x, a.y - c.y)``."""
    return vec(ax - cx, ay - cy)


@njit(cache=True)
def offender(st, ph, k, px, py, last_h, last_s):
    """(heading, speed, kick) of the offender (DV.5); a kick keeps the last command."""
    bx, by = ego_ball_xy(st, k)
    bax = bx + px
    bay = by + py
    tgx, tgy = ego_their_goal_xy(st, ph, k)
    goal_dir = 1.0 if tgx > 0.0 else -1.0
    dest = diff(tgx + px, tgy + py, bax, bay)
    kick_angle = dest[3] + KICK_OFFSET
    dest = vadd(setr(dest, -BEHIND), (bax, bay, 0.0, 0.0))
    dest = diff(dest[0], dest[1], px, py)
    if dest[0] * goal_dir < 0.0:
        if dest[1] < 0.0:
            dest = sety(dest, dest[1] + SIDESTEP)
        else:
            dest = sety(dest, dest[1] - SIDESTEP)
    if dest[2] < KICK_ZONE:
        if can_kick(st, ph, k):
            return last_h, last_s, True
        return kick_angle, 0.0, False
    og = ego_our_goal(st, ph, k)
    if dest[2] < R and (px - (og[0] + px)) * goal_dir < SLOW_LINE:
        return dest[3], dest[2] / R, False
    return dest[3], 1.0, False


@njit(cache=True)
def goalie(st, ph, k, px, py):
    """Heading of the goalie (DV.6)."""
    og = ego_our_goal(st, ph, k)
    gax = og[0] + px
    _, by = ego_ball_xy(st, k)
    tp = vec(0.0, 0.0)
    tp = setx(tp, gax + R if gax < 0.0 else gax - R)
    tp = sety(tp, min(max(by + py, -GOALIE_Y), GOALIE_Y))
    tp = vsub(tp, (px, py, 0.0, 0.0))
    return tp[3]


@njit(cache=True)
def mark(px, py, co, m, mates, n_m, opps, n_o):
    """Heading of a marker marking opponent co (DV.7); m = ballAbs - Oa[co]."""
    gp = diff(opps[co, 0] + px, opps[co, 1] + py, px, py)
    gp = vadd(gp, setr(m, MARK))
    fs = vec(0.0, 0.0)
    for i in range(n_m):
        f = (mates[i, 0], mates[i, 1], mates[i, 2], mates[i, 3])
        fs = vadd(fs, setr(f, (-R * 3) / f[2]))
    for j in range(n_o):
        f = (opps[j, 0], opps[j, 1], opps[j, 2], opps[j, 3])
        fs = vadd(fs, setr(f, (-R) / f[2]))
    fs = setr(fs, (fs[2] * R) * 2)
    return vadd(gp, fs)[3]


@njit(cache=True)
def marker(st, ph, k, px, py, bax, bay, cb, mates, n_m, opps, n_o):
    """(role, heading) of a marker (DV.4 B-D; `cb` the teammate closest to the ball)."""
    og = ego_our_goal(st, ph, k)
    gax = og[0] + px
    gay = og[1] + py
    taken = 0  # bit i: teammate i is busy
    ntaken = 0
    if cb >= 0:
        taken |= 1 << cb
        ntaken += 1
    best = og[2]
    cg = -1
    for i in range(n_m):
        r = vlen(gax - (mates[i, 0] + px), gay - (mates[i, 1] + py))
        if r < best:
            best = r
            cg = i
    if cg >= 0:  # counted a second time when cg == cb (the original's bug)
        taken |= 1 << cg
        ntaken += 1
    handled = 0
    nh = 0
    while nh < n_o and ntaken < n_m + 1:
        mr = FAR
        co = -1
        for j in range(n_o):
            if handled & (1 << j):
                continue
            r = vlen(bax - (opps[j, 0] + px), bay - (opps[j, 1] + py))
            if r < mr:
                mr = r
                co = j
        handled |= 1 << co
        nh += 1
        oax = opps[co, 0] + px
        oay = opps[co, 1] + py
        bu = vlen(oax - px, oay - py)
        cu = -1
        for i in range(n_m):
            if taken & (1 << i):
                continue
            r = vlen(oax - (mates[i, 0] + px), oay - (mates[i, 1] + py))
            if r < bu:
                bu = r
                cu = i
        if cu < 0:
            m = diff(bax, bay, oax, oay)
            return MARKER, mark(px, py, co, m, mates, n_m, opps, n_o)
        taken |= 1 << cu
        ntaken += 1
    return UNEMPLOYED, 0.0


@njit(cache=True, inline="always")
def robot(st, ph, k, last_h, last_s, mates, opps):
    """(heading, speed, kick) of robot k (DV.4), drawing from ``Math.random()`` when it
    is an unemployed marker."""
    px, py = position(st, k)
    bx, by = ego_ball_xy(st, k)
    bax = bx + px
    bay = by + py
    n_m, n_o = sense_robots(st, ph, k, mates, opps)
    best = vlen(bax - px, bay - py)
    cb = -1
    for i in range(n_m):
        r = vlen(bax - (mates[i, 0] + px), bay - (mates[i, 1] + py))
        if r < best:
            best = r
            cb = i
    num = player_number(ph, k)
    if num == 3:
        return offender(st, ph, k, px, py, last_h, last_s)
    if num == 0:
        return goalie(st, ph, k, px, py), 1.0, False
    role, h = marker(st, ph, k, px, py, bax, bay, cb, mates, n_m, opps, n_o)
    if role == UNEMPLOYED:
        h = (math_random(st) * 2.0) * RANDOM_SCALE
    return h, 1.0, False


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    for k in range(first, stop):
        j = k - first
        h, s, kick = robot(st, ph, k, fmem[2 * j], fmem[2 * j + 1], mates, opps)
        fmem[2 * j] = h
        fmem[2 * j + 1] = s
        st.commands[k, C_HEADING] = h
        st.commands[k, C_SPEED] = s
        st.commands[k, C_KICK] = 1.0 if kick else 0.0
