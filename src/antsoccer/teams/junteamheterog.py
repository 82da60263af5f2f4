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
"""

import math

import numpy as np
from numba import njit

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
    sense_side_offsets,
    side_of,
    surface_from_offset,
    team_range,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED
from antsoccer.sim.vec import PI, setr, sett, setx, vadd, vec, vlen, vsub
from antsoccer.teams.dteam import (
    MARGIN,
    ZERO,
    exact_row,
    get_behind,
    polar,
    push_away,
    side_sign,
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


@njit(cache=True)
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
        if max(rows[i, 2] - R, 0.0) > bound:
            continue
        r = surface_from_offset(rows[i, 0], rows[i, 1], R)[2]
        if r < dist:
            best = i
            dist = r
    return best


@njit(cache=True)
def closest_to(px, py, qx, qy, rows, n, R):
    """``closestTo(q)``: no teammate's surface point nearest me (me + its sensed vector)
    is strictly nearer the global point q than I am (true with no teammates).  Teammates
    as centre offsets (robots of radius R): a trig-free surface vector decides unless it
    is within SENSE_SLACK of the bound; then the exact one does."""
    mine = vlen(px - qx, py - qy)
    for i in range(n):
        sx, sy = approx_surface(rows[i, 0], rows[i, 1], rows[i, 2], R)
        theirs = vlen((sx + px) - qx, (sy + py) - qy)
        if theirs >= mine + SENSE_SLACK:  # the exact one is >= mine too
            continue
        if theirs >= mine - SENSE_SLACK:  # borderline: the exact surface vector decides
            sx, sy, _ = surface_from_offset(rows[i, 0], rows[i, 1], R)
            if not vlen((sx + px) - qx, (sy + py) - qy) < mine:
                continue
        return False
    return True


@njit(cache=True)
def _avoid(move, mates, n_m, opps, n_o, R):
    """Straight away from the nearest teammate if its vector is shorter than AVOID, else
    from the nearest opponent if shorter than AVOID, else move unchanged."""
    near, x, y = nearest_surface_within(mates, n_m, R, AVOID)
    if not near:
        near, x, y = nearest_surface_within(opps, n_o, R, AVOID)
    return push_away(move, x, y) if near else move


@njit(cache=True)
def _would_avoid(mates, n_m, opps, n_o, R):
    return (nearest_surface_within(mates, n_m, R, AVOID)[0]
            or nearest_surface_within(opps, n_o, R, AVOID)[0])


@njit(cache=True)
def _dribble(b, g, h, px, side_f, mates, n_m, opps, n_o, R):
    """(move, arm): straight at their goal when the ball's raw bearing is within pi/10 of
    the goal's and below 0.24 (arming the latch when facing it, raw difference, near it
    and outside the zones), else round behind the ball."""
    if abs(b[3] - g[3]) < PI / 10 and b[3] < CF_OFF:
        move = setr(sett(ZERO, g[3]), 1.0)
        if side_f == WEST:
            near_goal = px < -XH
            near_centre = -XH < px < 0.0
        else:
            near_goal = px > XH
            near_centre = px > 0.0 and px > XH  # = near_goal (the original's bug)
        arm = (abs(h - g[3]) < PI / 8 and g[2] < SHOT_R and not near_goal
               and not near_centre)
        return move, arm
    return _avoid(get_behind(b, g), mates, n_m, opps, n_o, R), False


@njit(cache=True)
def decide_one(st, ph, k, side_f, mates, opps):
    """(heading, arm the latch) of robot k with the static sideFlag = side_f (+-1.0)."""
    rr = ph.robot_radius  # the sensed robots' radius
    side = side_of(ph, k)
    px, py = position(st, k)
    b = ego_ball(st, k)
    g = ego_their_goal(st, ph, k)
    n_m = sense_side_offsets(st, ph, k, side, mates)
    n_o = sense_side_offsets(st, ph, k, 1 - side, opps)
    num = player_number(ph, k)
    if num == 0:  # stopper: goal-side of the opponent nearest their goal
        i_k = closest_to_point(g[0], g[1], opps, n_o, rr)[0]
        K = exact_row(opps, i_k, rr)
        T = vadd(setr(vsub(g, K), R), K)
        move = setr(sett(ZERO, T[3]), 1.0)
        # avoid() unless K is the very element nearest me (two fresh zeros differ)
        if _would_avoid(mates, n_m, opps, n_o, rr) and not (
                i_k >= 0 and i_k == nearest(opps, n_o, rr)):
            move = _avoid(move, mates, n_m, opps, n_o, rr)
        return move[3], False
    gball = vadd(polar(b), vec(px, py))
    mine = closest_to(px, py, gball[0], gball[1], mates, n_m, rr)
    if num == 1 or num == 2:
        center = True
    else:  # players 3, 4 (and any higher): center when nearest the centre spot only
        center = closest_to(px, py, 0.0, 0.0, mates, n_m, rr) and not mine
    if center and not mine:
        C = vec(px, py)
        C = setx(C, px + CF_OFF if side_f == WEST else px - CF_OFF)
        C = setr(C, -C[2])  # the ego vector to (-+0.24, 0), angle in [0, 2pi)
        move = _avoid(get_behind(C, g), mates, n_m, opps, n_o, rr)
        return move[3], False
    move, arm = _dribble(b, g, heading(st, k), px, side_f, mates, n_m, opps, n_o, rr)
    return move[3], arm


@njit(cache=True)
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
