"""What a robot senses: the view a team's code is allowed to read.

These compiled functions are the only door from a team to the world (teams never read
:class:`~antsoccer.sim.state.WorldState` directly).  They follow the original's sensors
exactly (``shared/spec/soccerbots.md``, "What a controller senses"): egocentric vectors
in global axes, teammates and opponents as vectors to their *nearest surface point*,
no noise, and empty robot lists on the first control call of a game.

Vectors are TeamBots 4-tuples ``(x, y, r, t)`` (see :mod:`antsoccer.sim.vec`).
The *mirrored* helpers give the same quantities in a team's own frame, in which it
attacks +x: for East a rotation by pi (x -> -x, y -> -y, headings + pi), so left stays left.
"""

from __future__ import annotations

import math

from numba import njit

from antsoccer.sim.fdlibm import atan2
from antsoccer.sim.fdlibm_lanes import atan2_lanes, sincos_lanes
from antsoccer.sim.physics import can_kick as _can_kick
from antsoccer.sim.state import BX, BY, HT, I_JUST_SCORED, I_LAST_TOUCH, I_TICK, RX, RY
from antsoccer.sim.vec import PI, clip_rad, setr, setr_xy, vec, vlen

SURFACE_RANGE = 4.0  # m: robots farther than this are not seen (never on the standard field)
#: m: a bound, with a wide safety factor, on how far any sensed vector (computed through
#: sqrt, atan2, sin and cos, each within an ulp or two) lies from the exact geometry on a
#: field of a few metres (its errors are below 1e-13 m).  Shortcuts that skip the exact
#: computation for a robot provably out of some range keep this margin.
SENSE_SLACK = 1e-9


@njit(cache=True)
def team_range(ph, side):
    """(first, stop) robot indices of a team: side 0 West, 1 East."""
    if side == 0:
        return 0, ph.n_west
    return ph.n_west, ph.n_west + ph.n_east


@njit(cache=True)
def side_of(ph, k):
    return 0 if k < ph.n_west else 1


@njit(cache=True)
def player_number(ph, k):
    """Player number of robot k: the j-th robot listed (j = 0, 1, ...) is (j + 1) mod n.

    So with five a side the listed robots are players 1, 2, 3, 4, 0; player 0 starts on
    the goal spot.
    """
    first, stop = team_range(ph, side_of(ph, k))
    return ((k - first) + 1) % (stop - first)


@njit(cache=True)
def time_ms(st, ph):
    """Simulation time in ms of the current control call (0 on the first)."""
    return int(round(st.ints[I_TICK] * ph.dt * 1000.0))


@njit(cache=True)
def position(st, k):
    """Own global position (x, y), m."""
    return st.robots[k, RX], st.robots[k, RY]


@njit(cache=True)
def heading(st, k):
    """Own actual heading, rad (raw atan2 value on the tick after a reset)."""
    return st.robots[k, HT]


@njit(cache=True)
def ego_ball(st, k):
    """Vector from robot k to the ball centre."""
    return vec(st.ball[BX] - st.robots[k, RX], st.ball[BY] - st.robots[k, RY])


@njit(cache=True)
def ego_our_goal(st, ph, k):
    """Vector from robot k to the centre of the goal it defends."""
    gx = -ph.half_length if k < ph.n_west else ph.half_length
    return vec(gx - st.robots[k, RX], 0.0 - st.robots[k, RY])


@njit(cache=True)
def ego_their_goal(st, ph, k):
    """Vector from robot k to the centre of the goal it attacks."""
    gx = ph.half_length if k < ph.n_west else -ph.half_length
    return vec(gx - st.robots[k, RX], 0.0 - st.robots[k, RY])


@njit(cache=True)
def ego_our_goal_xy(st, ph, k):
    """The components of :func:`ego_our_goal` (no atan2)."""
    gx = -ph.half_length if k < ph.n_west else ph.half_length
    return gx - st.robots[k, RX], 0.0 - st.robots[k, RY]


@njit(cache=True)
def ego_their_goal_xy(st, ph, k):
    """The components of :func:`ego_their_goal` (no atan2)."""
    gx = ph.half_length if k < ph.n_west else -ph.half_length
    return gx - st.robots[k, RX], 0.0 - st.robots[k, RY]


@njit(cache=True)
def surface_vector(st, ph, k, j):
    """Vector from robot k to the point of robot j's disc nearest to k (length >= 0)."""
    r = st.robots
    d = vec(r[j, RX] - r[k, RX], r[j, RY] - r[k, RY])
    R = ph.robot_radius
    d = setr(d, 0.0) if d[2] < R else setr(d, d[2] - R)
    return vec(d[0], d[1])


@njit(cache=True)
def sense_robots(st, ph, k, mates, opps):
    """Fill mates[i] / opps[i] (float64[>=n, 4]) with surface vectors in scene order.

    Returns (n_mates, n_opps).  On the first control call of a game both lists are empty.
    """
    if st.ints[I_TICK] == 0:
        return 0, 0
    side = side_of(ph, k)
    n_m = 0
    n_o = 0
    for j in range(ph.n_west + ph.n_east):
        if j == k:
            continue
        v = surface_vector(st, ph, k, j)
        if v[2] >= SURFACE_RANGE:
            continue
        if side_of(ph, j) == side:
            mates[n_m, 0] = v[0]
            mates[n_m, 1] = v[1]
            mates[n_m, 2] = v[2]
            mates[n_m, 3] = v[3]
            n_m += 1
        else:
            opps[n_o, 0] = v[0]
            opps[n_o, 1] = v[1]
            opps[n_o, 2] = v[2]
            opps[n_o, 3] = v[3]
            n_o += 1
    return n_m, n_o


@njit(cache=True)
def surface_from_offset(dx, dy, R):
    """(x, y, r) of the surface vector of a robot of radius R whose centre is at offset
    (dx, dy), as :func:`surface_vector` computes it, without its angle (one atan2 fewer)."""
    d = vec(dx, dy)
    x, y = setr_xy(d[3], 0.0 if d[2] < R else d[2] - R)  # setr with a length >= 0
    return x, y, vlen(x, y)


@njit(cache=True)
def approx_surface(dx, dy, d, R):
    """(x, y) within SENSE_SLACK of :func:`surface_from_offset` (dx, dy, R), without trig:
    the offset shortened by R (to zero when d = vlen(dx, dy) < R, the same rule)."""
    if d < R:
        return 0.0, 0.0
    f = (d - R) / d
    return dx * f, dy * f


@njit(cache=True)
def surface_xyr(st, ph, k, j):
    """(x, y, r) of :func:`surface_vector` (k, j) without its angle (one atan2 fewer)."""
    r = st.robots
    return surface_from_offset(r[j, RX] - r[k, RX], r[j, RY] - r[k, RY], ph.robot_radius)


@njit(cache=True)
def surface_angle(rows, i):
    """The angle :func:`surface_vector` gives row i of a list filled without angles."""
    return atan2(rows[i, 1], rows[i, 0])


@njit(cache=True)
def sense_side(st, ph, k, side, out, with_angle):
    """One list of :func:`sense_robots`: the surface vectors from robot k to the robots of
    `side` (k skipped), in the same order, with the same range rule and the same empty
    first call; returns the count.  With ``with_angle`` False column 3 is left unset
    (read it with :func:`surface_angle` where needed)."""
    if st.ints[I_TICK] == 0:
        return 0
    first, stop = team_range(ph, side)
    n = 0
    for j in range(first, stop):
        if j == k:
            continue
        x, y, rr = surface_xyr(st, ph, k, j)
        if rr >= SURFACE_RANGE:
            continue
        out[n, 0] = x
        out[n, 1] = y
        out[n, 2] = rr
        if with_angle:
            out[n, 3] = atan2(y, x)
        n += 1
    return n


@njit(cache=True)
def sense_side_offsets(st, ph, k, side, out):
    """The robots :func:`sense_side` lists, in its order, as rows (dx, dy, |d|, nan) of
    offsets to their *centres* (two subtractions and a sqrt each), for teams that need the
    exact surface vectors (:func:`surface_from_offset` of dx, dy) of only a few of them.

    Every sensed vector lies within SENSE_SLACK of the exact geometry (its rounding
    errors are below 1e-13 m), so the range rule needs the exact surface length only for
    robots within SENSE_SLACK of the range (never on the standard field).
    """
    first, stop = team_range(ph, side)
    # the first control call: empty lists.  One exit: with an early `return 0` here the
    # compiled function took ~120 ns a call in a five-a-side game, in this form ~6 ns
    if st.ints[I_TICK] == 0:
        stop = first
    r = st.robots
    R = ph.robot_radius
    n = 0
    for j in range(first, stop):
        dx = r[j, RX] - r[k, RX]
        dy = r[j, RY] - r[k, RY]
        d = vlen(dx, dy)
        # only a borderline robot needs the exact rule (k itself is skipped)
        if j != k and (d < SURFACE_RANGE + R - SENSE_SLACK
                       or not surface_from_offset(dx, dy, R)[2] >= SURFACE_RANGE):
            out[n, 0] = dx
            out[n, 1] = dy
            out[n, 2] = d
            out[n, 3] = math.nan
            n += 1
    return n


@njit(cache=True)
def nearest_surface_within(rows, n, R, limit):
    """(found, x, y): the surface vector nearest robot k (the first of equals) among rows
    of centre offsets (from :func:`sense_side_offsets`, robots of radius R), if its length
    is below limit.  As a scan of the full surface vectors from any longer sentinel, but
    only robots whose surface may be nearer than limit (its length is within SENSE_SLACK
    of max(d - R, 0)) get their exact surface vector: the others are farther than any
    robot that passes, or than limit."""
    best_r = math.inf
    bx = 0.0
    by = 0.0
    for i in range(n):
        if rows[i, 2] - R >= limit + SENSE_SLACK:
            continue
        x, y, r = surface_from_offset(rows[i, 0], rows[i, 1], R)
        if r < best_r:
            best_r = r
            bx = x
            by = y
    return best_r < limit, bx, by


@njit(cache=True)
def sense_mates(st, ph, k, mates, with_angle):
    """The teammates list of :func:`sense_robots` alone (see :func:`sense_side`)."""
    return sense_side(st, ph, k, side_of(ph, k), mates, with_angle)


@njit(cache=True)
def sense_opponents(st, ph, k, opps, with_angle):
    """The opponents list of :func:`sense_robots` alone (see :func:`sense_side`)."""
    return sense_side(st, ph, k, 1 - side_of(ph, k), opps, with_angle)


@njit(cache=True)
def can_kick(st, ph, k):
    """True when the ball is on robot k's kick spot."""
    return _can_kick(st, ph, k)


@njit(cache=True)
def just_scored(st, ph, k):
    """+1 on the tick after robot k's team scored, -1 after it conceded, else 0."""
    js = st.ints[I_JUST_SCORED]
    return js if k < ph.n_west else -js


# -- the mirrored frame (every team attacks +x) ------------------------------------------


@njit(cache=True)
def mirror_sign(ph, k):
    """+1 for West robots, -1 for East: multiply x and y by it to get the team's own frame."""
    return 1.0 if k < ph.n_west else -1.0


@njit(cache=True)
def mirror_heading(ph, k, a):
    """A global heading in robot k's team frame (or back again: the map is its own inverse)."""
    return a if k < ph.n_west else clip_rad(a + PI)




@njit(cache=True)
def distance(ax, ay, bx, by):
    dx = ax - bx
    dy = ay - by
    return math.sqrt(dx * dx + dy * dy)


# -- additions for the learning team (Cartesian only: no polar re-derivation, cheap) -----


@njit(cache=True)
def last_toucher(st):
    """Index (scene order) of the last robot that pushed or kicked the ball, -1 if none yet.

    A robot is told who touched the ball last (as a referee would); with :func:`side_of`
    a team learns whether it was itself, a teammate or an opponent.
    """
    return st.ints[I_LAST_TOUCH]


@njit(cache=True)
def ego_ball_xy(st, k):
    """(dx, dy): the vector from robot k to the ball centre, components only (m)."""
    return st.ball[BX] - st.robots[k, RX], st.ball[BY] - st.robots[k, RY]


@njit(cache=True)
def sense_robot_centres(st, ph, k, mates, opps):
    """Like :func:`sense_robots`, but vectors (dx, dy) to the robots' *centres*.

    The same information as the surface vectors (a surface vector extended by the known
    robot radius), without the polar form: fills mates[i, 0:2] / opps[i, 0:2] in scene
    order (k itself skipped) and returns (n_mates, n_opps); both 0 on the first control
    call of a game, as for :func:`sense_robots`.
    """
    if st.ints[I_TICK] == 0:
        return 0, 0
    side = side_of(ph, k)
    n_m = 0
    n_o = 0
    r = st.robots
    far = SURFACE_RANGE + ph.robot_radius  # the same range rule as sense_robots
    for j in range(ph.n_west + ph.n_east):
        if j == k:
            continue
        dx = r[j, RX] - r[k, RX]
        dy = r[j, RY] - r[k, RY]
        if dx * dx + dy * dy >= far * far:
            continue
        if side_of(ph, j) == side:
            mates[n_m, 0] = dx
            mates[n_m, 1] = dy
            n_m += 1
        else:
            opps[n_o, 0] = dx
            opps[n_o, 1] = dy
            n_o += 1
    return n_m, n_o


#: Ordered pairs of robots in a team of 11 (110), in whole 8-double vectors.
PAIRS = 112
#: Rows of :func:`team_surfaces`' float64[PAIR_ROWS, PAIRS] array: the surface vector
#: (x, y, length, angle) from robot a to robot b, and the angle of the centre offset with
#: its sine and cosine (from which the surface vector was made).
SX, SY, SR, ST, OT, OS, OC = range(7)
PAIR_ROWS = 7


@njit(cache=True)
def pair_index(n, a, b):
    """Column of the ordered pair (a, b), a != b, of a team of n (indices within the team)."""
    return a * (n - 1) + b - (1 if b > a else 0)


@njit(cache=True, inline="always")
def team_surfaces(st, ph, side, pairs):
    """:func:`surface_vector` (a, b) for every ordered pair of the side's robots, side by
    side: the same doubles (vec of the offset, setr to its length less R (0 inside R),
    vec again), with each step's trig over every pair in vector lanes
    (:mod:`antsoccer.sim.fdlibm_lanes`), into pairs' columns (:func:`pair_index`; rows
    SX..OC).  Returns the pair count."""
    first, stop = team_range(ph, side)
    r = st.robots
    sx = pairs[SX]
    sy = pairs[SY]
    p = 0
    for a in range(first, stop):
        for b in range(first, stop):
            if a != b:
                sx[p] = r[b, RX] - r[a, RX]
                sy[p] = r[b, RY] - r[a, RY]
                p += 1
    atan2_lanes(sy, sx, pairs[OT], p)
    sincos_lanes(pairs[OT], pairs[OS], pairs[OC], p)
    R = ph.robot_radius
    sr = pairs[SR]
    os_ = pairs[OS]
    oc = pairs[OC]
    for i in range(p):
        d = vlen(sx[i], sy[i])
        m = 0.0 if d < R else d - R
        sx[i] = m * oc[i]
        sy[i] = m * os_[i]
        sr[i] = vlen(sx[i], sy[i])
    atan2_lanes(sy, sx, pairs[ST], p)
    return p
