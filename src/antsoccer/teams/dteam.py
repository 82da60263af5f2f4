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

import numpy as np
from numba import njit

from antsoccer.sim.fdlibm import sincos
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
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED
from antsoccer.sim.vec import PI, normalize_rad, setr, sett, setx, sety, vadd, vec, vsub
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
def row(rows, i):
    """Row i of a sensed list as a vector, or a fresh zero vector for i < 0."""
    if i < 0:
        return ZERO
    return (rows[i, 0], rows[i, 1], rows[i, 2], rows[i, 3])


@njit(cache=True)
def closest_to(point, rows, n):
    """Index of the element of rows[:n] whose polar rebuild is nearest ``point`` (strict <
    from SENTINEL: the first of equals), or -1 (the fresh zero vector) if the list is empty."""
    dist = SENTINEL
    best = -1
    for i in range(n):
        q = vsub(polar(row(rows, i)), point)
        if q[2] < dist:
            best = i
            dist = q[2]
    return best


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
def _avoid(move, ct, co):
    if ct[2] < AVOID:
        return push_away(move, ct[0], ct[1])
    if co[2] < AVOID:
        return push_away(move, co[0], co[1])
    return move


@njit(cache=True)
def _drive(b, gt, h, ct, co):
    """(move, kick) of the driver: charge at their goal when the ball's raw bearing is
    within pi/10 of the goal's and below 0.24 (kick when facing it, raw difference, and
    near), else get behind the ball."""
    if abs(b[3] - gt[3]) < PI / 10 and b[3] < CHARGE:
        move = setr(sett(ZERO, gt[3]), 1.0)
        return move, abs(h - gt[3]) < PI / 8 and gt[2] < SHOT
    return _avoid(get_behind(b, gt), ct, co), False


@njit(cache=True)
def decide_one(st, ph, k, side_s, mates, opps):
    """(heading, speed, kick wanted) of robot k with the static SIDE = side_s (+-1.0)."""
    b = ego_ball(st, k)
    go = ego_our_goal(st, ph, k)
    gt = ego_their_goal(st, ph, k)
    n_m, n_o = sense_robots(st, ph, k, mates, opps)
    ct = row(mates, closest_to(ZERO, mates, n_m))  # ME is a static (0, 0)
    i_co = closest_to(ZERO, opps, n_o)
    co = row(opps, i_co)
    c = row(mates, closest_to(b, mates, n_m))
    closest = vsub(polar(c), b)[2] > b[2]  # false at tick 0 (c is (0, 0))
    num = player_number(ph, k)
    move = ZERO
    kick = False
    if num == 0:  # goalie
        if b[0] * side_s > 0.0:  # "behind me", per SIDE
            move = setr(sett(move, b[3]), 1.0)
            kick = True
        elif abs(go[0]) > AVOID or abs(go[1]) > GOALIE_Y:
            move = setr(sett(move, go[3]), 1.0)
        else:
            move = setx(sety(move, 7.0 if b[1] > 0.0 else -7.0), side_s)
            move = setr(move, 0.0 if abs(b[1]) < STOP_BAND else 1.0)
    elif num == 1:  # backup
        if closest:
            move, kick = _drive(b, gt, heading(st, k), ct, co)
        else:
            P = polar(b)
            P = setx(P, P[0] + BACKUP * side_s)
            move = _avoid(get_behind(P, gt), ct, co)
    elif num == 2:  # "offside": goal-side of their goalie
        i_g = closest_to(gt, opps, n_o)
        g = row(opps, i_g)
        S = vadd(setr(vsub(gt, g), R), g)
        move = setr(sett(move, S[3]), 1.0)
        if not (i_g >= 0 and i_g == i_co):  # identity: two fresh zeros differ
            move = _avoid(move, ct, co)
    elif num == 3:  # driver
        move, kick = _drive(b, gt, heading(st, k), ct, co)
    elif num == 4:  # centre
        if closest:
            move, kick = _drive(b, gt, heading(st, k), ct, co)
        else:
            px, py = position(st, k)
            p = vec(px, py)
            move = _avoid(get_behind(setr(p, -p[2]), gt), ct, co)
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
