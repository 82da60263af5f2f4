"""DTeam (D. H. Johnson, 1998), decision-exact (``shared/spec/ladder/DTeam.md``).

Fixed roles by player number: 0 goalie (north/south on its goal mouth, chasing balls behind
it), 1 backup (behind a point 0.18 m behind the ball), 2 "offside" (parked 0.06 m goal-side
of the opponent nearest their goal), 3 driver (always at the ball, charging the goal when
aligned), 4 centre (round the field centre); 1 and 4 drive when they are closer to the ball
than every teammate.  Approaches use a "get behind" vector sum (:func:`get_behind`);
avoidance turns straight away from the nearest teammate (else opponent) within 0.084 m.
Speed is 1 (the goalie stops in a 0.009 m band); kicks only when its test passed.

Memory: imem[I_SIDE] = the static ``SIDE`` (-1 West, +1 East), declared in
:data:`STATICS`: when DTeam plays itself both teams read East's +1 (the match set-up
gives it them, :mod:`antsoccer.teams.statics`).  Nothing else persists.

Quirks kept: raw-angle charge and kick tests (``b.t < 0.24`` compares an angle with a
length; no wrapping); at tick 0 teammates are empty, so the nearest teammate is a fresh
zero vector and avoid() fires (the tick-0 heading is atan2(move.y, -0.0)); the offside
robot skips avoid() only when its target is the very element nearest to it; nearest
searches rebuild each vector from its polar form; the goalie never avoids.

:func:`polar`, :func:`get_behind` and :func:`push_away` are shared with JunTeamHeteroG,
whose active strategy is this team's.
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
    ego_our_goal,
    ego_their_goal,
    heading,
    player_number,
    position,
    sense_side_offsets,
    side_of,
    surface_from_offset,
    team_range,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED
from antsoccer.sim.vec import PI, normalize_rad, setr, sett, setx, sety, vadd, vec, vlen, vsub
from antsoccer.teams.statics import Statics

R = 0.06  # robot radius (m), read through an instance field: products as the original's
AVOID = R * 1.4  # 0.08399999999999999 m: avoidance radius (strict <); also the goalie box x
BEHIND = R * 1.8  # 0.108 m: get-behind distance
GOALIE_Y = R * 4.25  # 0.255 m: goalie box half-height
STOP_BAND = R * 0.15  # 0.009 m: goalie stops when |ball y| is below it
BACKUP = R * 3  # 0.18 m: backup's x offset (times SIDE)
CHARGE = R * 4  # 0.24: the charge test's bound on the ball's bearing (rad vs a length!)
SHOT = R * 15  # 0.8999999999999999 m: kick only this near their goal
SENTINEL = 9999.0  # closest_to's initial distance
ZERO = (0.0, 0.0, 0.0, 0.0)  # a fresh Vec2(0, 0)
#: m: trig-free estimates of sensed lengths lie within SENSE_SLACK (plus rounding) of the
#: exact ones, so two estimates this far apart are in the exact values' order
MARGIN = 4 * SENSE_SLACK

I_SIDE = 0  # imem slot of the static SIDE
STATICS = Statics("DTeam", ints=(I_SIDE,))


def make_memory(cfg, side: int, seed: int):
    """imem[I_SIDE] = the sign configure() writes: -1 West, +1 East."""
    return np.zeros(1), np.array([-1 if side == 0 else 1], np.int64)


@njit(cache=True)
def side_sign(imem, side):
    """The static side sign in imem[0] (-1 / +1); a memory without it (0) gives the team's
    own sign."""
    s = imem[0] if imem.size > 0 else 0
    if s == 0:
        return -1.0 if side == 0 else 1.0
    return -1.0 if s < 0 else 1.0


@njit(cache=True)
def polar(v):
    """v rebuilt from its polar form (``z = Vec2(0, 0); z.sett(v.t); z.setr(v.r)``):
    (r cos t', r sin t', r, t') with t' = v.t normalised to [0, 2pi]; not bit-identical to
    v.  (sett on a zero vector changes only its angle.)"""
    return setr((0.0, 0.0, 0.0, normalize_rad(v[3])), v[2])


@njit(cache=True)
def exact_row(rows, i, R):
    """The sensed surface vector (x, y, r, t) of row i of centre offsets (rows from
    :func:`~antsoccer.sim.sensing.sense_side_offsets`, robots of radius R), bit for bit
    as :func:`~antsoccer.sim.sensing.surface_vector` makes it; a fresh zero for i < 0."""
    if i < 0:
        return ZERO
    x, y, r = surface_from_offset(rows[i, 0], rows[i, 1], R)
    return (x, y, r, atan2(y, x))


@njit(cache=True)
def _approx_distance(px, py, rows, i, R):
    """|surface vector of row i - (px, py)| within MARGIN / 2 of the exact polar one."""
    ax, ay = approx_surface(rows[i, 0], rows[i, 1], rows[i, 2], R)
    return vlen(ax - px, ay - py)


@njit(cache=True)
def approx_min_distance(px, py, rows, n, R):
    """The least :func:`_approx_distance` over rows[:n] (inf for none)."""
    best = math.inf
    for i in range(n):
        best = min(best, _approx_distance(px, py, rows, i, R))
    return best


@njit(cache=True)
def closest_to(px, py, rows, n, R):
    """``closest_to(point, list)`` over the sensed vectors of rows[:n] (centre offsets):
    (index, distance) of the element whose polar rebuild is nearest the point (px, py)
    (strict < from SENTINEL: the first of equals), or (-1, SENTINEL) for an empty list
    (the original's fresh zero vector).  Only elements within MARGIN of the nearest by
    a trig-free estimate get their exact vector and rebuild; the others cannot win."""
    bound = approx_min_distance(px, py, rows, n, R) + MARGIN
    point = (px, py, 0.0, 0.0)
    best = -1
    dist = SENTINEL
    for i in range(n):
        if _approx_distance(px, py, rows, i, R) > bound:
            continue
        q = vsub(polar(exact_row(rows, i, R)), point)
        if q[2] < dist:
            best = i
            dist = q[2]
    return best, dist


@njit(cache=True)
def avoid_target(mates, n_m, opps, n_o, R):
    """(fires, e.x, e.y) of avoid(): the nearest teammate to me (closest_to(ME, T)) if its
    length is below AVOID, else the nearest opponent if below AVOID.  An empty list's
    fresh zero vector (tick 0) has length 0, so it fires with e = (0, 0)."""
    if n_m == 0:
        return True, 0.0, 0.0
    if approx_min_distance(0.0, 0.0, mates, n_m, R) < AVOID + MARGIN:
        e = exact_row(mates, closest_to(0.0, 0.0, mates, n_m, R)[0], R)
        if e[2] < AVOID:
            return True, e[0], e[1]
    if n_o == 0:
        return True, 0.0, 0.0
    if approx_min_distance(0.0, 0.0, opps, n_o, R) < AVOID + MARGIN:
        e = exact_row(opps, closest_to(0.0, 0.0, opps, n_o, R)[0], R)
        if e[2] < AVOID:
            return True, e[0], e[1]
    return False, 0.0, 0.0


@njit(cache=True)
def get_behind(P, orient):
    """The unit move toward the point BEHIND m beyond P on the line from ``orient``
    through P, turned by +-pi/2 (round P) when I am in front of it (cos of the raw
    difference of P's angle and the offset's > 0; the sign of its sine picks the side)."""
    B = vsub(polar(orient), P)
    B = setr(B, -BEHIND)  # flips: t = clip(t + pi)
    s, c = sincos(abs(P[3] - B[3]))
    if c > 0.0:
        B = sett(B, B[3] + PI / 2) if s > 0.0 else sett(B, B[3] - PI / 2)
    return setr(vadd(polar(P), B), 1.0)


@njit(cache=True)
def push_away(move, ex, ey):
    """``move.setx(-e.x); move.sety(-e.y); move.setr(1)``: straight away from e (a zero e
    keeps move's angle, through TeamBots' zero-length rule)."""
    return setr(sety(setx(move, -ex), -ey), 1.0)


@njit(cache=True)
def _avoid(move, mates, n_m, opps, n_o, R):
    fires, ex, ey = avoid_target(mates, n_m, opps, n_o, R)
    return push_away(move, ex, ey) if fires else move


@njit(cache=True)
def _i_am_closest(b, mates, n_m, R):
    """``|rebuilt closest_to(b, T) - b| > |b|`` (false with no teammates: the fresh zero
    is exactly |b| away); decided by the trig-free estimate unless it is within MARGIN."""
    if n_m == 0:
        return False
    est = approx_min_distance(b[0], b[1], mates, n_m, R)
    if est > b[2] + MARGIN:
        return True
    if est < b[2] - MARGIN:
        return False
    return closest_to(b[0], b[1], mates, n_m, R)[1] > b[2]


@njit(cache=True)
def _drive(b, gt, h, mates, n_m, opps, n_o, R):
    """(move, kick) of the driver: charge at their goal when the ball's raw bearing is
    within pi/10 of the goal's and below 0.24 (kick when facing it, raw difference, and
    near), else get behind the ball."""
    if abs(b[3] - gt[3]) < PI / 10 and b[3] < CHARGE:
        move = setr(sett(ZERO, gt[3]), 1.0)
        return move, abs(h - gt[3]) < PI / 8 and gt[2] < SHOT
    return _avoid(get_behind(b, gt), mates, n_m, opps, n_o, R), False


@njit(cache=True)
def decide_one(st, ph, k, side_s, mates, opps):
    """(heading, speed, kick wanted) of robot k with the static SIDE = side_s (+-1.0)."""
    rr = ph.robot_radius  # the sensed robots' radius
    side = side_of(ph, k)
    b = ego_ball(st, k)
    gt = ego_their_goal(st, ph, k)
    n_m = sense_side_offsets(st, ph, k, side, mates)
    n_o = sense_side_offsets(st, ph, k, 1 - side, opps)
    num = player_number(ph, k)
    move = ZERO
    kick = False
    if num == 0:  # goalie
        go = ego_our_goal(st, ph, k)
        if b[0] * side_s > 0.0:  # "behind me", per SIDE
            move = setr(sett(move, b[3]), 1.0)
            kick = True
        elif abs(go[0]) > AVOID or abs(go[1]) > GOALIE_Y:
            move = setr(sett(move, go[3]), 1.0)
        else:
            move = setx(sety(move, 7.0 if b[1] > 0.0 else -7.0), side_s)
            move = setr(move, 0.0 if abs(b[1]) < STOP_BAND else 1.0)
    elif num == 1:  # backup
        if _i_am_closest(b, mates, n_m, rr):
            move, kick = _drive(b, gt, heading(st, k), mates, n_m, opps, n_o, rr)
        else:
            P = polar(b)
            P = setx(P, P[0] + BACKUP * side_s)
            move = _avoid(get_behind(P, gt), mates, n_m, opps, n_o, rr)
    elif num == 2:  # "offside": goal-side of their goalie
        i_g = closest_to(gt[0], gt[1], opps, n_o, rr)[0]
        g = exact_row(opps, i_g, rr)
        S = vadd(setr(vsub(gt, g), R), g)
        move = setr(sett(move, S[3]), 1.0)
        fires, ex, ey = avoid_target(mates, n_m, opps, n_o, rr)
        # avoid() unless g is the very element nearest me (two fresh zeros differ)
        if fires and not (i_g >= 0 and i_g == closest_to(0.0, 0.0, opps, n_o, rr)[0]):
            move = push_away(move, ex, ey)
    elif num == 3:  # driver
        move, kick = _drive(b, gt, heading(st, k), mates, n_m, opps, n_o, rr)
    elif num == 4:  # centre
        if _i_am_closest(b, mates, n_m, rr):
            move, kick = _drive(b, gt, heading(st, k), mates, n_m, opps, n_o, rr)
        else:
            px, py = position(st, k)
            p = vec(px, py)
            move = _avoid(get_behind(setr(p, -p[2]), gt), mates, n_m, opps, n_o, rr)
    return move[3], move[2], kick


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    side_s = side_sign(imem, side)
    for k in range(first, stop):
        h, s, kick = decide_one(st, ph, k, side_s, mates, opps)
        st.commands[k, C_HEADING] = h
        st.commands[k, C_SPEED] = s
        st.commands[k, C_KICK] = 1.0 if (kick and can_kick(st, ph, k)) else 0.0
