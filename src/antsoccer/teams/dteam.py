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

Two forms of one decision: :func:`decide_one_exact` follows the page operation by
operation on full TeamBots vectors (the readable form, and the tests' oracle);
:func:`decide_one`, which the kernel runs, gives the same bits with less work: robots
sensed as centre offsets, nearest searches ranked by a trig-free estimate (the exact
polar rebuild only for near-ties), and no vector component computed that nothing reads.
:func:`polar`, :func:`get_behind` / :func:`behind_t` and :func:`push_away` /
:func:`push_away_t` are shared with JunTeamHeteroG, whose active strategy moves as DTeam.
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
    sense_robots,
    sense_side_offsets,
    side_of,
    surface_from_offset,
    team_range,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED
from antsoccer.sim.vec import (
    PI,
    clip_rad,
    normalize_rad,
    setr,
    sett,
    setx,
    sety,
    vadd,
    vec,
    vlen,
    vsub,
)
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
HALF_PI = PI / 2
#: rad: fdlibm's sin and cos are faithful, so their signs are those of the exact values
#: except within far less than this of a multiple of pi/2 (where the call decides)
SIGN_SLACK = 1e-9

I_SIDE = 0  # imem slot of the static SIDE
STATICS = Statics("DTeam", ints=(I_SIDE,))


def make_memory(cfg, side: int, seed: int):
    """imem[I_SIDE] = the sign configure() writes: -1 West, +1 East."""
    return np.zeros(1), np.array([-1 if side == 0 else 1], np.int64)


@njit(cache=True, _nrt=False)
def side_sign(imem, side):
    """The static side sign in imem[0] (-1 / +1); a memory without it (0) gives the team's
    own sign."""
    s = imem[0] if imem.size > 0 else 0
    if s == 0:
        return -1.0 if side == 0 else 1.0
    return -1.0 if s < 0 else 1.0


# -- TeamBots vector steps, as the page writes them ---------------------------------------


@njit(cache=True, _nrt=False)
def polar(v):
    """v rebuilt from its polar form (``z = Vec2(0, 0); z.sett(v.t); z.setr(v.r)``):
    (r cos t', r sin t', r, t') with t' = v.t normalised to [0, 2pi]; not bit-identical to
    v.  (sett on a zero vector changes only its angle.)"""
    return setr((0.0, 0.0, 0.0, normalize_rad(v[3])), v[2])


@njit(cache=True, _nrt=False)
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


@njit(cache=True, _nrt=False)
def push_away(move, ex, ey):
    """``move.setx(-e.x); move.sety(-e.y); move.setr(1)``: straight away from e (a zero e
    keeps move's angle, through TeamBots' zero-length rule)."""
    return setr(sety(setx(move, -ex), -ey), 1.0)


@njit(cache=True, _nrt=False)
def _row(rows, i):
    """Row i of a sensed list (x, y, r, t) as a vector, or a fresh zero vector for i < 0."""
    if i < 0:
        return ZERO
    return (rows[i, 0], rows[i, 1], rows[i, 2], rows[i, 3])


@njit(cache=True, _nrt=False)
def _closest_exact(point, rows, n):
    """``closest_to(point, list)`` on full sensed vectors: the index of the element whose
    polar rebuild is nearest ``point`` (strict < from SENTINEL: the first of equals), or -1
    (the original's fresh zero vector) for an empty list."""
    dist = SENTINEL
    best = -1
    for i in range(n):
        q = vsub(polar(_row(rows, i)), point)
        if q[2] < dist:
            best = i
            dist = q[2]
    return best


@njit(cache=True, _nrt=False)
def _avoid_exact(move, ct, co):
    if ct[2] < AVOID:
        return push_away(move, ct[0], ct[1])
    if co[2] < AVOID:
        return push_away(move, co[0], co[1])
    return move


@njit(cache=True, _nrt=False)
def _drive_exact(b, gt, h, ct, co):
    if abs(b[3] - gt[3]) < PI / 10 and b[3] < CHARGE:
        move = setr(sett(ZERO, gt[3]), 1.0)
        return move, abs(h - gt[3]) < PI / 8 and gt[2] < SHOT
    return _avoid_exact(get_behind(b, gt), ct, co), False


@njit(cache=True, _nrt=False)
def decide_one_exact(st, ph, k, side_s, mates, opps):
    """(heading, speed, kick wanted) of robot k with the static SIDE = side_s (+-1.0), as
    the page computes it (full sensed vectors, every Vec2 step); :func:`decide_one` gives
    the same bits."""
    b = ego_ball(st, k)
    go = ego_our_goal(st, ph, k)
    gt = ego_their_goal(st, ph, k)
    n_m, n_o = sense_robots(st, ph, k, mates, opps)
    ct = _row(mates, _closest_exact(ZERO, mates, n_m))  # ME is a static (0, 0)
    i_co = _closest_exact(ZERO, opps, n_o)
    co = _row(opps, i_co)
    c = _row(mates, _closest_exact(b, mates, n_m))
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
            move, kick = _drive_exact(b, gt, heading(st, k), ct, co)
        else:
            P = polar(b)
            P = setx(P, P[0] + BACKUP * side_s)
            move = _avoid_exact(get_behind(P, gt), ct, co)
    elif num == 2:  # "offside": goal-side of their goalie
        i_g = _closest_exact(gt, opps, n_o)
        g = _row(opps, i_g)
        S = vadd(setr(vsub(gt, g), R), g)
        move = setr(sett(move, S[3]), 1.0)
        if not (i_g >= 0 and i_g == i_co):  # identity: two fresh zeros differ
            move = _avoid_exact(move, ct, co)
    elif num == 3:  # driver
        move, kick = _drive_exact(b, gt, heading(st, k), ct, co)
    elif num == 4:  # centre
        if closest:
            move, kick = _drive_exact(b, gt, heading(st, k), ct, co)
        else:
            px, py = position(st, k)
            p = vec(px, py)
            move = _avoid_exact(get_behind(setr(p, -p[2]), gt), ct, co)
    return move[3], move[2], kick


# -- the same decisions with only the work whose result is read --------------------------


@njit(cache=True, _nrt=False)
def signs_of_sincos(d):
    """(sin(d) > 0, cos(d) > 0) for fdlibm's sin and cos of d >= 0, by the quadrant of d;
    within SIGN_SLACK of a multiple of pi/2 (d = 0 included) by the calls themselves."""
    q = d / HALF_PI
    m = math.floor(q + 0.5)
    if not q < 1e6 or abs(d - m * HALF_PI) < SIGN_SLACK:  # (NaN included)
        s, c = sincos(d)
        return s > 0.0, c > 0.0
    quad = int(math.floor(q)) % 4
    return quad < 2, quad == 0 or quad == 3


@njit(cache=True, _nrt=False)
def behind_t(P, orient):
    """The angle of :func:`get_behind` (P, orient) (a unit move whose components only a
    zero-vector avoidance reads: ``(cos t, sin t)``), bit for bit, without its last
    setr and with the sine and cosine of the turn test reduced to their signs."""
    to = normalize_rad(orient[3])
    s, c = sincos(to)
    bx = orient[2] * c - P[0]  # polar(orient) - P
    by = orient[2] * s - P[1]
    bt = atan2(by, bx) if math.sqrt(bx * bx + by * by) > 0.0 else to
    s, c = sincos(bt)  # setr(-BEHIND): components, then the flipped angle
    bx = -BEHIND * c
    by = -BEHIND * s
    bt = clip_rad(bt + PI)
    pos_sin, pos_cos = signs_of_sincos(abs(P[3] - bt))
    if pos_cos:  # sett(bt +- pi/2) at length BEHIND
        bt = normalize_rad(bt + PI / 2 if pos_sin else bt - PI / 2)
        s, c = sincos(bt)
        bx = BEHIND * c
        by = BEHIND * s
    tp = normalize_rad(P[3])
    s, c = sincos(tp)
    x = P[2] * c + bx  # polar(P) + B
    y = P[2] * s + by
    return atan2(y, x) if math.sqrt(x * x + y * y) > 0.0 else tp


@njit(cache=True, _nrt=False)
def push_away_t(t, ex, ey):
    """The angle of :func:`push_away` applied to the unit move of angle t (components
    (cos t, sin t), as setr(1) leaves them): atan2(-e.y, -e.x), or for a zero e the angle
    setx(-e.x) gives (move.y read only then)."""
    x = -ex
    y = -ey
    if math.sqrt(x * x + y * y) > 0.0:
        return atan2(y, x)
    my = 1.0 * sincos(t)[0]
    return atan2(my, x) if math.sqrt(x * x + my * my) > 0.0 else t


@njit(cache=True, _nrt=False)
def surface_row(rows, i, R):
    """(x, y, r) of the sensed surface vector of row i of centre offsets (from
    :func:`~antsoccer.sim.sensing.sense_side_offsets`, robots of radius R), bit for bit
    as :func:`~antsoccer.sim.sensing.surface_vector` makes it; zeros for i < 0 (the
    original's fresh zero vector)."""
    if i < 0:
        return 0.0, 0.0, 0.0
    return surface_from_offset(rows[i, 0], rows[i, 1], R)


@njit(cache=True, _nrt=False)
def _approx_distance(px, py, rows, i, R):
    """|surface vector of row i - (px, py)|, within MARGIN / 2 of the polar-rebuilt one."""
    ax, ay = approx_surface(rows[i, 0], rows[i, 1], rows[i, 2], R)
    return vlen(ax - px, ay - py)


@njit(cache=True, _nrt=False)
def _polar_distance(px, py, rows, i, R):
    """|polar(sensed vector of row i) - (px, py)|, as :func:`_closest_exact` computes it."""
    x, y, r = surface_from_offset(rows[i, 0], rows[i, 1], R)
    s, c = sincos(normalize_rad(atan2(y, x)))
    return vlen(r * c - px, r * s - py)


@njit(cache=True, _nrt=False)
def closest_to(px, py, rows, n, R, sentinel=SENTINEL):
    """:func:`_closest_exact` of the point (px, py) over rows[:n] of centre offsets, from
    ``sentinel`` (JunTeamHeteroG's keeper search starts at 99999): (index, distance), or
    (-1, sentinel) when no element is nearer (an empty list).  The trig-free estimate
    ranks; only when another element is within MARGIN of the nearest (or the nearest is
    near the sentinel) are the candidates' polar distances compared.  A lone winner's
    distance is its estimate (callers compare it exactly where it is borderline)."""
    best = -1
    est = math.inf
    runner = math.inf  # the second-least estimate
    for i in range(n):
        a = _approx_distance(px, py, rows, i, R)
        if a < est:
            runner = est
            est = a
            best = i
        elif a < runner:
            runner = a
    if best < 0:
        return -1, sentinel
    if runner > est + MARGIN and est < sentinel - 1.0:
        return best, est
    bound = est + MARGIN
    best = -1
    dist = sentinel
    for i in range(n):
        if _approx_distance(px, py, rows, i, R) <= bound:
            q = _polar_distance(px, py, rows, i, R)
            if q < dist:
                best = i
                dist = q
    return best, dist


@njit(cache=True, _nrt=False)
def _nearest_within(rows, n, R, limit):
    """(fires, x, y): the element nearest me (``closest_to(ME, list)``) when its own
    length is below limit; an empty list's fresh zero always fires.  Only a list with
    some robot that may be that near is searched."""
    if n == 0:
        return True, 0.0, 0.0
    near = False
    for i in range(n):
        near = near or rows[i, 2] - R < limit + SENSE_SLACK
    if not near:
        return False, 0.0, 0.0
    x, y, r = surface_row(rows, closest_to(0.0, 0.0, rows, n, R)[0], R)
    return r < limit, x, y


@njit(cache=True, _nrt=False)
def avoid_target(mates, n_m, opps, n_o, R):
    """(fires, e.x, e.y) of avoid(): the nearest teammate if its length is below AVOID,
    else the nearest opponent if below AVOID (a fresh zero of an empty list, at tick 0,
    fires with e = (0, 0))."""
    fires, x, y = _nearest_within(mates, n_m, R, AVOID)
    if not fires:
        fires, x, y = _nearest_within(opps, n_o, R, AVOID)
    return fires, x, y


@njit(cache=True, _nrt=False)
def _avoid_t(t, mates, n_m, opps, n_o, R):
    fires, ex, ey = avoid_target(mates, n_m, opps, n_o, R)
    return push_away_t(t, ex, ey) if fires else t


@njit(cache=True, _nrt=False)
def _i_am_closest(b, mates, n_m, R):
    """``|polar(closest_to(b, T)) - b| > |b|`` (false with no teammates: the fresh zero
    is exactly |b| away); decided by the estimate unless it is within MARGIN of |b|."""
    if n_m == 0:
        return False
    i, est = closest_to(b[0], b[1], mates, n_m, R)
    if est > b[2] + MARGIN:
        return True
    if est < b[2] - MARGIN:
        return False
    return _polar_distance(b[0], b[1], mates, i, R) > b[2]


@njit(cache=True, _nrt=False)
def _drive(b, gt, h, mates, n_m, opps, n_o, R):
    """(heading, kick) of drive(): charge at their goal when the ball's raw bearing is
    within pi/10 of the goal's and below 0.24 (kick when facing it, raw difference, and
    near), else get behind the ball (and avoid)."""
    if abs(b[3] - gt[3]) < PI / 10 and b[3] < CHARGE:
        return normalize_rad(gt[3]), abs(h - gt[3]) < PI / 8 and gt[2] < SHOT
    return _avoid_t(behind_t(b, gt), mates, n_m, opps, n_o, R), False


@njit(cache=True, _nrt=False)
def decide_one(st, ph, k, side_s, mates, opps):
    """(heading, speed, kick wanted) of robot k with the static SIDE = side_s (+-1.0):
    :func:`decide_one_exact`'s values (mates / opps: scratch rows for centre offsets)."""
    rr = ph.robot_radius  # the sensed robots' radius
    side = side_of(ph, k)
    b = ego_ball(st, k)
    num = player_number(ph, k)
    if num == 0:  # goalie: never avoids, reads no robot
        if b[0] * side_s > 0.0:  # "behind me", per SIDE
            return normalize_rad(b[3]), 1.0, True
        go = ego_our_goal(st, ph, k)
        if abs(go[0]) > AVOID or abs(go[1]) > GOALIE_Y:
            return normalize_rad(go[3]), 1.0, False
        # sety(+-7) then setx(SIDE): atan2(+-7, SIDE); setr(0 / 1) keeps the angle
        t = atan2(7.0 if b[1] > 0.0 else -7.0, side_s)
        return t, 0.0 if abs(b[1]) < STOP_BAND else 1.0, False
    gt = ego_their_goal(st, ph, k)
    n_m = sense_side_offsets(st, ph, k, side, mates)
    n_o = sense_side_offsets(st, ph, k, 1 - side, opps)
    t = 0.0
    kick = False
    if num == 2:  # "offside": 0.06 m goal-side of the opponent nearest their goal
        i_g = closest_to(gt[0], gt[1], opps, n_o, rr)[0]
        gx, gy, _ = surface_row(opps, i_g, rr)
        S = vsub(gt, (gx, gy, 0.0, 0.0))
        S = setr(S, R)
        S = vadd(S, (gx, gy, 0.0, 0.0))
        t = normalize_rad(S[3])  # sett(S.t); setr(1)
        fires, ex, ey = avoid_target(mates, n_m, opps, n_o, rr)
        # avoid() unless g is the very element nearest me (two fresh zeros differ)
        if fires and not (i_g >= 0 and i_g == closest_to(0.0, 0.0, opps, n_o, rr)[0]):
            t = push_away_t(t, ex, ey)
    elif num == 3 or ((num == 1 or num == 4) and _i_am_closest(b, mates, n_m, rr)):
        # the driver, or the backup / centre when closest to the ball
        t, kick = _drive(b, gt, heading(st, k), mates, n_m, opps, n_o, rr)
    elif num == 1:  # backup: behind the ball shifted 0.18 m along SIDE
        P = polar(b)
        P = setx(P, P[0] + BACKUP * side_s)
        t = _avoid_t(behind_t(P, gt), mates, n_m, opps, n_o, rr)
    elif num == 4:  # centre: behind the field centre
        px, py = position(st, k)
        p = vec(px, py)
        t = _avoid_t(behind_t(setr(p, -p[2]), gt), mates, n_m, opps, n_o, rr)
    else:  # no such player in a team of five
        return 0.0, 0.0, False
    return t, 1.0, kick


@njit(cache=True, _nrt=False)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    side_s = side_sign(imem, side)
    for k in range(first, stop):
        h, s, kick = decide_one(st, ph, k, side_s, mates, opps)
        st.commands[k, C_HEADING] = h
        st.commands[k, C_SPEED] = s
        st.commands[k, C_KICK] = 1.0 if (kick and can_kick(st, ph, k)) else 0.0
