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

from antsoccer.sim.physics import can_kick as _can_kick
from antsoccer.sim.state import BX, BY, HT, I_JUST_SCORED, I_LAST_TOUCH, I_TICK, RX, RY
from antsoccer.sim.vec import PI, clip_rad, setr, vec

SURFACE_RANGE = 4.0  # m: robots farther than this are not seen (never on the standard field)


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
def own_frame_position(st, ph, k, x, y):
    """A global point (x, y) in robot k's team frame."""
    s = mirror_sign(ph, k)
    return s * x, s * y


@njit(cache=True)
def ball_position_own(st, ph, k):
    """The ball's position in robot k's team frame (x towards the goal it attacks)."""
    b = ego_ball(st, k)
    s = mirror_sign(ph, k)
    return s * (st.robots[k, RX] + b[0]), s * (st.robots[k, RY] + b[1])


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
