"""JunTeamHeteroG, decision-exact (``shared/spec/ladder/JunTeamHeteroG.md``).

Its active strategy ("dteam") is DTeam's way of moving (:func:`~antsoccer.teams.dteam.
get_behind`, :func:`~antsoccer.teams.dteam.push_away`) with other roles: player 0, the
"stopper", parks 0.06 m goal-side of the opponent nearest the goal it attacks (their
keeper); players 1 and 2, "centers", wait behind a point 0.24 m on the own side of the
centre spot (the one that is the team's closest to the ball dribbles instead); players 3
and 4 dribble round behind the ball and straight at their goal when lined up, unless one
is the closest to the centre spot but not to the ball (then it is a center).  Speed is
always 1.  Kicking is a one-way latch: a dribbler that passes the shooting test is armed
for the rest of the game and kicks whenever it can, whatever it faces.

Memory: imem[I_SIDE] = the static ``sideFlag`` (-1 West, +1 East), declared in
:data:`STATICS`: when the team plays itself both teams read East's +1 (its West team then
uses East's centre point and zones; :mod:`antsoccer.teams.statics`); imem[I_ARMED + j] =
the kick latch of the team's j-th listed robot (1 once armed, never cleared).

Quirks kept: raw atan2 angles in the dribbler's tests (so the East team never arms and
never kicks), the stored heading (raw after a reset) in the latch test; the center's point
by a polar flip (its angle in [0, 2pi)); the ball's global position and the keeper search
through polar rebuilds; ``closestTo`` with teammates' surface points, ties keeping me
closest; the stopper avoids unless its keeper is the very element nearest to it; East's
"near centre" zone equals its "near goal" zone.

As for DTeam, :func:`decide_one_exact` is the page's readable form on full TeamBots
vectors (the tests' oracle) and :func:`decide_one`, which the kernel runs, gives the same
bits with less work (centre offsets, trig-free estimates deciding all but near-ties, no
component computed that nothing reads).
"""

import math

import numpy as np
from numba import njit

from antsoccer.sim.fdlibm import atan2, sincos
from antsoccer.sim.sensing import (
    SENSE_SLACK,
    approx_surface,
    can_kick,
    ego_ball,
    ego_their_goal,
    heading,
    nearest_surface_within,
    player_number,
    position,
    sense_robots,
    sense_side_offsets,
    side_of,
    surface_from_offset,
    team_range,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED
from antsoccer.sim.vec import PI, normalize_rad, setr, sett, setx, vadd, vec, vlen, vsub
from antsoccer.teams.dteam import (
    MARGIN,
    ZERO,
    behind_t,
    get_behind,
    polar,
    push_away,
    push_away_t,
    side_sign,
    surface_row,
)
from antsoccer.teams.dteam import closest_to as closest_to_point
from antsoccer.teams.statics import Statics

R = 0.06  # robot radius (m)
AVOID = R * 1.4  # 0.08399999999999999 m: surface distance that triggers avoidance (strict <)
CF_OFF = 4 * R  # 0.24 m: the centre point's offset; also the dribbler's bearing bound (rad)
SHOT_R = R * 15  # 0.8999999999999999 m: their-goal distance of the shooting test
XH = 1.3096740 / 2  # 0.654837 m: zone boundary (half the declared XMAX)
SENTINEL = 99999.0  # initial "nearest" distance
WEST, EAST = -1.0, 1.0  # sideFlag values

I_SIDE = 0  # imem slot of the static sideFlag
I_ARMED = 1  # imem[I_ARMED + j]: robot j's kick latch
STATICS = Statics("JunTeamHeteroG", ints=(I_SIDE,))


def make_memory(cfg, side: int, seed: int):
    """imem = [sideFlag as configure() writes it (-1 West, +1 East), then one cleared kick
    latch per robot of the side]."""
    n = cfg.west_size if side == 0 else cfg.east_size
    imem = np.zeros(I_ARMED + n, np.int64)
    imem[I_SIDE] = -1 if side == 0 else 1
    return np.zeros(1), imem


@njit(cache=True, _nrt=False)
def _zones(px, side_f):
    """(nearGoalZone, nearCenterZone) of my global x under sideFlag side_f."""
    if side_f == WEST:
        return px < -XH, -XH < px < 0.0
    return px > XH, px > 0.0 and px > XH  # East's centre zone = its goal zone (the bug)


@njit(cache=True, _nrt=False)
def _shot_ok(b, g, h, px, side_f):
    """(straight at their goal, arm the latch): the ball's raw bearing within pi/10 of the
    goal's and below 0.24; then facing the goal (raw difference), near it, outside the
    zones."""
    if abs(b[3] - g[3]) < PI / 10 and b[3] < CF_OFF:
        near_goal, near_centre = _zones(px, side_f)
        return True, (abs(h - g[3]) < PI / 8 and g[2] < SHOT_R and not near_goal
                      and not near_centre)
    return False, False


# -- the page's form, on full sensed vectors ----------------------------------------------


@njit(cache=True, _nrt=False)
def _row(rows, i):
    if i < 0:
        return ZERO
    return (rows[i, 0], rows[i, 1], rows[i, 2], rows[i, 3])


@njit(cache=True, _nrt=False)
def _nearest_exact(rows, n):
    """Index of the shortest of rows[:n] (strict < from SENTINEL), -1 if none."""
    best = -1
    dist = SENTINEL
    for i in range(n):
        if rows[i, 2] < dist:
            best = i
            dist = rows[i, 2]
    return best


@njit(cache=True, _nrt=False)
def _closest_to_exact(px, py, qx, qy, mates, n_m):
    """``closestTo(q)``: no teammate's surface point nearest me (me + its vector) is
    strictly nearer the global point q than I am (true with no teammates)."""
    mine = vlen(px - qx, py - qy)
    for i in range(n_m):
        theirs = vlen((mates[i, 0] + px) - qx, (mates[i, 1] + py) - qy)
        if theirs < mine:
            return False
    return True


@njit(cache=True, _nrt=False)
def _avoid_exact(move, mates, i_m, opps, i_o):
    if i_m >= 0 and mates[i_m, 2] < AVOID:
        return push_away(move, mates[i_m, 0], mates[i_m, 1])
    if i_o >= 0 and opps[i_o, 2] < AVOID:
        return push_away(move, opps[i_o, 0], opps[i_o, 1])
    return move


@njit(cache=True, _nrt=False)
def decide_one_exact(st, ph, k, side_f, mates, opps):
    """(heading, arm the latch) of robot k with the static sideFlag = side_f (+-1.0), as
    the page computes it; :func:`decide_one` gives the same bits."""
    px, py = position(st, k)
    b = ego_ball(st, k)
    g = ego_their_goal(st, ph, k)
    n_m, n_o = sense_robots(st, ph, k, mates, opps)
    i_m = _nearest_exact(mates, n_m)
    i_o = _nearest_exact(opps, n_o)
    num = player_number(ph, k)
    if num == 0:  # stopper: goal-side of the opponent nearest their goal
        i_k = -1
        dist = SENTINEL
        for j in range(n_o):
            d = vsub(polar(_row(opps, j)), g)[2]
            if d < dist:
                i_k = j
                dist = d
        K = _row(opps, i_k)
        T = vadd(setr(vsub(g, K), R), K)
        move = setr(sett(ZERO, T[3]), 1.0)
        if not (i_k >= 0 and i_k == i_o):  # identity: two fresh zeros differ
            move = _avoid_exact(move, mates, i_m, opps, i_o)
        return move[3], False
    gball = vadd(polar(b), vec(px, py))
    if num == 1 or num == 2:
        center = True
    else:  # players 3, 4 (and any higher): center when nearest the centre spot only
        center = _closest_to_exact(px, py, 0.0, 0.0, mates, n_m) and not _closest_to_exact(
            px, py, gball[0], gball[1], mates, n_m)
    if center and not _closest_to_exact(px, py, gball[0], gball[1], mates, n_m):
        C = vec(px, py)
        C = setx(C, px + CF_OFF if side_f == WEST else px - CF_OFF)
        C = setr(C, -C[2])  # the ego vector to (-+0.24, 0), angle in [0, 2pi)
        move = _avoid_exact(get_behind(C, g), mates, i_m, opps, i_o)
        return move[3], False
    straight, arm = _shot_ok(b, g, heading(st, k), px, side_f)
    if straight:
        return setr(sett(ZERO, g[3]), 1.0)[3], arm
    return _avoid_exact(get_behind(b, g), mates, i_m, opps, i_o)[3], False


# -- the same decisions with only the work whose result is read --------------------------


@njit(cache=True, _nrt=False)
def nearest(rows, n, R):
    """Index of the shortest sensed vector of rows[:n] (centre offsets of robots of radius
    R; strict < from SENTINEL: the first of equals), -1 if none.  Only robots within
    MARGIN of the shortest by the trig-free estimate max(d - R, 0) get their exact length."""
    bound = math.inf
    for i in range(n):
        bound = min(bound, max(rows[i, 2] - R, 0.0) + MARGIN)
    best = -1
    dist = SENTINEL
    for i in range(n):
        if max(rows[i, 2] - R, 0.0) <= bound:
            r = surface_from_offset(rows[i, 0], rows[i, 1], R)[2]
            if r < dist:
                best = i
                dist = r
    return best


@njit(cache=True, _nrt=False)
def closest_to(px, py, qx, qy, rows, n, R):
    """:func:`_closest_to_exact` with teammates as centre offsets (robots of radius R): a
    trig-free surface vector decides unless it is within SENSE_SLACK of the bound; then
    the exact one does."""
    mine = vlen(px - qx, py - qy)
    closest = True
    for i in range(n):
        sx, sy = approx_surface(rows[i, 0], rows[i, 1], rows[i, 2], R)
        theirs = vlen((sx + px) - qx, (sy + py) - qy)
        if theirs < mine + SENSE_SLACK:  # else the exact one is >= mine too
            if theirs >= mine - SENSE_SLACK:  # borderline: the exact surface vector decides
                sx, sy, _ = surface_from_offset(rows[i, 0], rows[i, 1], R)
                theirs = vlen((sx + px) - qx, (sy + py) - qy)
            closest = closest and not theirs < mine
    return closest


@njit(cache=True, _nrt=False)
def _avoid_target(mates, n_m, opps, n_o, R):
    """(fires, e.x, e.y): the nearest teammate if shorter than AVOID, else the nearest
    opponent if shorter than AVOID (empty lists never fire: their sentinel is long)."""
    near, x, y = nearest_surface_within(mates, n_m, R, AVOID)
    if not near:
        near, x, y = nearest_surface_within(opps, n_o, R, AVOID)
    return near, x, y


@njit(cache=True, _nrt=False)
def _avoid_t(t, mates, n_m, opps, n_o, R):
    near, ex, ey = _avoid_target(mates, n_m, opps, n_o, R)
    return push_away_t(t, ex, ey) if near else t


@njit(cache=True, _nrt=False)
def decide_one(st, ph, k, side_f, mates, opps):
    """(heading, arm the latch) of robot k with the static sideFlag = side_f (+-1.0):
    :func:`decide_one_exact`'s values (mates / opps: scratch rows for centre offsets)."""
    rr = ph.robot_radius  # the sensed robots' radius
    side = side_of(ph, k)
    px, py = position(st, k)
    b = ego_ball(st, k)
    g = ego_their_goal(st, ph, k)
    n_m = sense_side_offsets(st, ph, k, side, mates)
    n_o = sense_side_offsets(st, ph, k, 1 - side, opps)
    num = player_number(ph, k)
    t = 0.0
    arm = False
    if num == 0:  # stopper: 0.06 m goal-side of the opponent nearest their goal
        i_k = closest_to_point(g[0], g[1], opps, n_o, rr, SENTINEL)[0]
        kx, ky, _ = surface_row(opps, i_k, rr)
        T = vsub(g, (kx, ky, 0.0, 0.0))
        T = setr(T, R)
        T = vadd(T, (kx, ky, 0.0, 0.0))
        t = normalize_rad(T[3])  # sett(T.t); setr(1)
        near, ex, ey = _avoid_target(mates, n_m, opps, n_o, rr)
        # avoid() unless K is the very element nearest me (two fresh zeros differ)
        if near and not (i_k >= 0 and i_k == nearest(opps, n_o, rr)):
            t = push_away_t(t, ex, ey)
    else:
        s, c = sincos(normalize_rad(b[3]))  # gball = polar(b) + p
        gx = b[2] * c + px
        gy = b[2] * s + py
        mine = closest_to(px, py, gx, gy, mates, n_m, rr)
        if not mine and (num == 1 or num == 2 or closest_to(px, py, 0.0, 0.0, mates, n_m, rr)):
            # CENTER: behind the point (-+0.24, 0) as seen from their goal
            x = px + CF_OFF if side_f == WEST else px - CF_OFF
            r = vlen(x, py)
            C = (x, py, r, atan2(py, x) if r > 0.0 else atan2(py, px))  # vec(p).setx(x)
            C = setr(C, -C[2])  # the ego vector to the point, angle in [0, 2pi)
            t = _avoid_t(behind_t(C, g), mates, n_m, opps, n_o, rr)
        else:  # DRIBBLER
            straight, arm = _shot_ok(b, g, heading(st, k), px, side_f)
            if straight:
                t = normalize_rad(g[3])  # sett(G.t); setr(1)
            else:
                t = _avoid_t(behind_t(b, g), mates, n_m, opps, n_o, rr)
    return t, arm


@njit(cache=True, _nrt=False)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    side_f = side_sign(imem, side)
    latch = imem.size >= I_ARMED + (stop - first)  # memory from make_memory
    for k in range(first, stop):
        h, arm = decide_one(st, ph, k, side_f, mates, opps)
        armed = arm
        if latch:
            j = I_ARMED + k - first
            if arm:
                imem[j] = 1
            armed = imem[j] != 0
        st.commands[k, C_HEADING] = h
        st.commands[k, C_SPEED] = 1.0
        st.commands[k, C_KICK] = 1.0 if (armed and can_kick(st, ph, k)) else 0.0
