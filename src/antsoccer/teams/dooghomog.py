"""DoogHomoG ("Doog's fubar strategy"), decision-exact (``spec/ladder/DoogHomoG.md``).

Five identical robots, no Clay.  Every tick each robot takes a role from two "am I the
closest?" tests (teammates as *surface* points, ties to the teammate): the one closest
to the ball **attacks** (heads 0.06 m behind the ball on the line from an aim point
0.18 m off their goal centre on the side of its own y, and sets a sticky KickIt flag
while their goal is within 1 m), else the one closest to our goal is **goalie** (drives
to our goal, then up and down on its line within y = +-0.2), else **goon** (drives at the
nearest opponent surface no teammate surface is within 0.15 m of; heading 0 without
one).  Speed is always 1.  A robot whose position has been exactly unchanged for more
than STUCK_LIMIT ticks takes a ``Math.random()`` heading, ``(d * 2) * pi``, drawn from
the game's shared stream (:func:`~antsoccer.sim.jrandom.math_random`), on every tick
until its counter passes twice the limit (then it starts again from 0).

DoogHeteroG (:mod:`antsoccer.teams.doogheterog`) runs the same code with a stuck limit
of 100 and a fixed "Tocchet" player 4, through :func:`run_team`.

Memory (``make_memory``; per robot j of the team, listing order, kept across ticks and
goals): fmem[2j], fmem[2j+1] the previous position (m, initially (0, 0)); imem[2j] the
stuck counter (ticks), imem[2j+1] the KickIt flag (0/1, rewritten only in ATTACK).

Quirks kept (the page's D.8): sticky KickIt (goalies and goons kick too), KickIt from
|their goal| < 1.0, not the aim point; the aim side by the robot's own y (goal centre at
y == 0 exactly); stuck means bit-equal position doubles; at time 0 teammates and
opponents are empty, so every robot attacks.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from antsoccer.sim.fdlibm import atan2
from antsoccer.sim.jrandom import math_random
from antsoccer.sim.sensing import (
    SENSE_SLACK,
    approx_surface,
    can_kick,
    ego_ball,
    ego_ball_xy,
    ego_our_goal,
    ego_our_goal_xy,
    ego_their_goal,
    ego_their_goal_xy,
    player_number,
    position,
    sense_robots,
    sense_side_offsets,
    surface_from_offset,
    team_range,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED
from antsoccer.sim.vec import PI, setr, setx, sety, vadd, vec, vlen, vsub
from antsoccer.teams.basic import behind_ball_t

R = 0.06  # ROBOT_RADIUS (m): the attack spot's distance behind the ball
AIM = 0.9 * (0.4 / 2)  # = 0.18000000000000002 m: aim point offset in their goal
KICK_DISTANCE = 1.0  # m: KickIt while |their goal| < this
DEFENDED = 2 * 0.06 + 0.03  # = 0.15 m: an opponent this near a teammate is "defended"
GOALIE_X = 0.9  # the goalie is "out of goal" while |me.x| < |goal.x * 0.9|
BAND = 0.4 / 2  # m: the goalie shuttles within y = +-0.2
FAR = 99999.0  # the goon's sentinel target (heading 0)
STUCK_LIMIT = 50  # ticks
ATTACK, GOALIE, GOON, TOCCHET = 0, 1, 2, 3
#: m: how far a distance built from trig-free surface vectors (each component within
#: SENSE_SLACK of the exact one) may lie from the exact one; a test whose two sides are
#: nearer than this is decided on the exact surface vectors
MARGIN = 4.0 * SENSE_SLACK


def make_memory(cfg, side: int, seed: int):
    """(fmem, imem) of a team of the side's size: previous positions, stuck counters and
    KickIt flags, all starting at 0 (see the module docstring for the layout)."""
    n = cfg.west_size if side == 0 else cfg.east_size
    return np.zeros(max(2 * n, 1)), np.zeros(max(2 * n, 1), np.int64)


# -- the page's rules, literally (full TeamBots vectors; the reference for the tests) ------


@njit(cache=True)
def closest_to_plain(p, s, mates, n_m):
    """``ClosestTo(P, S)`` (D.4): P strictly nearer S than every teammate surface point
    t + P (ties go to the teammate)."""
    mine = vsub(vec(p[0], p[1]), s)[2]
    for i in range(n_m):
        theirs = vsub(vadd(vec(mates[i, 0], mates[i, 1]), p), s)[2]
        if theirs <= mine:
            return False
    return True


@njit(cache=True)
def plain_role_heading(st, ph, k, hetero, mates, opps):
    """(role, heading c.t, KickIt or -1 when unchanged) of robot k by D.5 steps 1-2 (and
    DoogHeteroG's Tocchet with ``hetero``), from full sensor vectors."""
    px, py = position(st, k)
    me = vec(px, py)
    b = ego_ball(st, k)
    go = ego_our_goal(st, ph, k)
    gt = ego_their_goal(st, ph, k)
    n_m, n_o = sense_robots(st, ph, k, mates, opps)
    ball_abs = vec(b[0] + px, b[1] + py)
    goal_abs = vec(go[0] + px, go[1] + py)
    if hetero and player_number(ph, k) == 4:
        gta = vec(gt[0] + px, gt[1] + py)
        c = vec(FAR, 0.0)
        for j in range(n_o):
            o = vec(opps[j, 0], opps[j, 1])
            if closest_to_plain(o, gta, mates, n_m):
                c = sety(setx(c, o[0]), o[1])
        return TOCCHET, c[3], -1
    if closest_to_plain(me, ball_abs, mates, n_m):
        aimy = gt[1]
        if py > 0.0:
            aimy = gt[1] + AIM
        elif py < 0.0:
            aimy = gt[1] - AIM
        c = vadd(setr(vsub(vec(b[0], b[1]), vec(gt[0], aimy)), R), b)
        return ATTACK, c[3], 1 if gt[2] < KICK_DISTANCE else 0
    if closest_to_plain(me, goal_abs, mates, n_m):
        if abs(px) < abs(goal_abs[0] * GOALIE_X):
            return GOALIE, go[3], -1
        c = setx(vec(go[0], go[1]), 0.0)
        up = py < ball_abs[1]
        down = py > ball_abs[1]
        if py > BAND:
            up = False
        if py < -BAND:
            down = False
        if down and up:
            c = sety(c, 0.0)
        elif down:
            c = sety(c, -1.0)
        elif up:
            c = sety(c, 1.0)
        else:
            c = sety(c, 0.0)
        return GOALIE, c[3], -1
    c = vec(FAR, 0.0)
    for j in range(n_o):
        o = (opps[j, 0], opps[j, 1], opps[j, 2], opps[j, 3])
        oa = vec(o[0] + px, o[1] + py)
        free = True
        for i in range(n_m):
            ta = vec(mates[i, 0] + px, mates[i, 1] + py)
            if vsub(oa, ta)[2] < DEFENDED:
                free = False
                break
        if free and o[2] < c[2]:
            c = o
    return GOON, c[3], -1


# -- the same, computing only what is read --------------------------------------------------


@njit(cache=True, inline="always")
def closest_sure(px, py, sx, sy, rows, n, rs):
    """ClosestTo(P, S) over teammates given as centre offsets (``sense_side_offsets``) from
    trig-free surface vectors, with P within SENSE_SLACK of its exact value: 1 (true),
    0 (false) or -1 when some distance is within MARGIN of the test (decide exactly)."""
    mine = vlen(px - sx, py - sy)
    for i in range(n):
        ax, ay = approx_surface(rows[i, 0], rows[i, 1], rows[i, 2], rs)
        theirs = vlen((ax + px) - sx, (ay + py) - sy)
        if theirs > mine + MARGIN:
            continue
        if theirs < mine - MARGIN:
            return 0
        return -1
    return 1


@njit(cache=True, inline="always")
def closest_exact(px, py, sx, sy, rows, n, rs):
    """ClosestTo(P, S) (D.4) with every teammate's exact surface vector."""
    mine = vlen(px - sx, py - sy)
    for i in range(n):
        tx, ty, _ = surface_from_offset(rows[i, 0], rows[i, 1], rs)
        if vlen((tx + px) - sx, (ty + py) - sy) <= mine:
            return False
    return True


@njit(cache=True, inline="always")
def closest_me(px, py, sx, sy, rows, n, rs):
    """ClosestTo(me, S): the cheap test, the exact one only where it cannot tell."""
    sure = closest_sure(px, py, sx, sy, rows, n, rs)
    if sure >= 0:
        return sure == 1
    return closest_exact(px, py, sx, sy, rows, n, rs)


@njit(cache=True, inline="always")
def attack(st, ph, k, px, py):
    """(heading, KickIt) of the ATTACK role."""
    bx, by = ego_ball_xy(st, k)
    tgx, tgy = ego_their_goal_xy(st, ph, k)
    aimy = tgy
    if py > 0.0:
        aimy = tgy + AIM
    elif py < 0.0:
        aimy = tgy - AIM
    return behind_ball_t(bx, by, tgx, aimy, R)[2], vlen(tgx, tgy) < KICK_DISTANCE


@njit(cache=True, inline="always")
def goalie(st, ph, k, px, py):
    """Heading of the GOALIE role (c.t of D.5)."""
    ogx, ogy = ego_our_goal_xy(st, ph, k)
    if abs(px) < abs((ogx + px) * GOALIE_X):
        return atan2(ogy, ogx)  # c = Go
    # setx(0) keeps Go's angle when Go.y == 0; sety(-1) / sety(1) point down / up; sety(0)
    # (the "neither" case) keeps setx's angle
    _, by = ego_ball_xy(st, k)
    bay = by + py
    up = py < bay and not py > BAND
    down = py > bay and not py < -BAND
    if down and not up:
        return atan2(-1.0, 0.0)
    if up and not down:
        return atan2(1.0, 0.0)
    return atan2(ogy, 0.0) if vlen(0.0, ogy) > 0.0 else atan2(ogy, ogx)


@njit(cache=True, inline="always")
def undefended(px, py, ox, oy, j, opps, mates, n_m, rs):
    """``Undefended(o)`` for opponent j, whose trig-free surface vector is (ox, oy): no
    teammate surface point within DEFENDED of o's (both as points of the field)."""
    oax = ox + px
    oay = oy + py
    for i in range(n_m):
        tx, ty = approx_surface(mates[i, 0], mates[i, 1], mates[i, 2], rs)
        d = vlen(oax - (tx + px), oay - (ty + py))
        if d >= DEFENDED + MARGIN:
            continue
        if d > DEFENDED - MARGIN:  # borderline: the exact surface vectors decide
            ex, ey, _ = surface_from_offset(opps[j, 0], opps[j, 1], rs)
            tx, ty, _ = surface_from_offset(mates[i, 0], mates[i, 1], rs)
            if not vlen((ex + px) - (tx + px), (ey + py) - (ty + py)) < DEFENDED:
                continue
        return False
    return True


@njit(cache=True, inline="always")
def goon(px, py, mates, n_m, opps, n_o, rs):
    """Heading of the GOON role: toward the nearest undefended opponent surface point
    (strict <, first of equals), 0 without one."""
    best = math.inf
    for j in range(n_o):
        ox, oy = approx_surface(opps[j, 0], opps[j, 1], opps[j, 2], rs)
        opps[j, 3] = -1.0  # column 3: the approximate length of an undefended one
        if undefended(px, py, ox, oy, j, opps, mates, n_m, rs):
            r = vlen(ox, oy)
            opps[j, 3] = r
            best = min(best, r)
    if best == math.inf:
        return 0.0  # Vec2(99999, 0).t
    # the exact lengths of those that may be the nearest decide
    br = math.inf
    bx = 0.0
    by = 0.0
    for j in range(n_o):
        if opps[j, 3] < 0.0 or opps[j, 3] > best + MARGIN:
            continue
        x, y, r = surface_from_offset(opps[j, 0], opps[j, 1], rs)
        if r < br:
            br = r
            bx = x
            by = y
    return atan2(by, bx)


@njit(cache=True, inline="always")
def tocchet(st, ph, k, px, py, mates, n_m, opps, n_o, rs):
    """Heading of DoogHeteroG's TOCCHET (its DH.2 item 3): the last opponent whose *ego*
    surface vector o, read as a field point, passes ClosestTo(o, their goal); 0 if none."""
    tgx, tgy = ego_their_goal_xy(st, ph, k)
    sx = tgx + px
    sy = tgy + py
    for jj in range(n_o):
        j = n_o - 1 - jj  # the last qualifying one wins: search from the end
        ox, oy = approx_surface(opps[j, 0], opps[j, 1], opps[j, 2], rs)
        sure = closest_sure(ox, oy, sx, sy, mates, n_m, rs)
        if sure == 0:
            continue
        x, y, _ = surface_from_offset(opps[j, 0], opps[j, 1], rs)
        if sure == 1 or closest_exact(x, y, sx, sy, mates, n_m, rs):
            return atan2(y, x)  # setx(o.x) then sety(o.y): o's angle (o is never 0)
    return 0.0


@njit(cache=True, inline="always")
def run_team(st, ph, side, fmem, imem, mates, opps, limit, hetero):
    """Every robot of the side in listing order (so their ``Math.random()`` draws come in
    control order): D.5 with stuck limit `limit`, and Tocchet player 4 with `hetero`."""
    first, stop = team_range(ph, side)
    rs = ph.robot_radius
    for k in range(first, stop):
        j = k - first
        px, py = position(st, k)
        if px == fmem[2 * j] and py == fmem[2 * j + 1]:
            imem[2 * j] += 1
        else:
            imem[2 * j] = 0
        fmem[2 * j] = px
        fmem[2 * j + 1] = py
        stuck = imem[2 * j] > limit
        if stuck and imem[2 * j] > 2 * limit:
            imem[2 * j] = 0
        heading = 0.0
        if hetero and player_number(ph, k) == 4:
            if not stuck:
                n_m = sense_side_offsets(st, ph, k, side, mates)
                n_o = sense_side_offsets(st, ph, k, 1 - side, opps)
                heading = tocchet(st, ph, k, px, py, mates, n_m, opps, n_o, rs)
        else:
            n_m = sense_side_offsets(st, ph, k, side, mates)
            bx, by = ego_ball_xy(st, k)
            if closest_me(px, py, bx + px, by + py, mates, n_m, rs):
                heading, kick_it = attack(st, ph, k, px, py)
                imem[2 * j + 1] = 1 if kick_it else 0
            elif not stuck:
                ogx, ogy = ego_our_goal_xy(st, ph, k)
                if closest_me(px, py, ogx + px, ogy + py, mates, n_m, rs):
                    heading = goalie(st, ph, k, px, py)
                else:
                    n_o = sense_side_offsets(st, ph, k, 1 - side, opps)
                    heading = goon(px, py, mates, n_m, opps, n_o, rs)
        if stuck:
            heading = (math_random(st) * 2.0) * PI
        st.commands[k, C_HEADING] = heading
        st.commands[k, C_SPEED] = 1.0
        st.commands[k, C_KICK] = 1.0 if (imem[2 * j + 1] != 0 and can_kick(st, ph, k)) else 0.0


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    run_team(st, ph, side, fmem, imem, mates, opps, STUCK_LIMIT, False)
