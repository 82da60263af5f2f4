"""AIKHomoG (H. Younes' homogeneous team), decision-exact (``opponents.md`` 6).

Every robot is an *attacker* unless a teammate is clearly nearer the ball (or is on our
side of it and near it while I am past it).  Attackers drive (speed 1) for a kick spot
0.042 m (R/sqrt 2) beyond the ball from the goal direction, circling round the ball,
steering past robots with ``freeDirection``; when the ball is kickable they kick if it
lies within 15 degrees of the free goal direction, else they turn to ``-F.t``.
*Support* robots feel 1/d^2 repulsion from teammates and walls and 2/d^2 pulls to the
unfilled goalie spot (x = -+1.31) and two offensive spots (+-1.096, +-0.31): below a
net force of 1 they stop and face the ball, else they move at half speed.  Angles rad,
distances m, vectors ego in global axes.

Bugs kept: ``freeDirection`` only ever tests the first (leftmost) obstacle;
``ObstacleList.add`` inserts a second *reference* to a shifted obstacle, removes by
object identity and later merges change every copy (the list holds indices into an
obstacle pool; see :func:`list_add`); the ``-F.t`` heading; the ignored kick flag; the
support role feeding its force vector to ``freeDirection``; Java ``acos`` (fdlibm, NaN
outside [-1, 1] and for 0/0, every comparison with NaN false).

Memory (``make_memory``): fmem holds the obstacle pool (left angles, then right angles),
imem the obstacle list (pool indices).  The list can double per insertion in the worst
case; beyond its capacity (1024) further insertions are dropped.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from numba.extending import register_jitable

from antsoccer.sim.fdlibm import (  # acos: Java's Math.acos = fdlibm's, bit for bit
    acos,
    atan2,
    cos,
    sin,
    sincos,
)
from antsoccer.sim.fdlibm_lanes import sincos_lanes
from antsoccer.sim.sensing import (
    OC,
    OS,
    PAIR_ROWS,
    PAIRS,
    SENSE_SLACK,
    SR,
    ST,
    SURFACE_RANGE,
    can_kick,
    ego_ball,
    ego_their_goal,
    pair_index,
    position,
    sense_mates,
    sense_opponents,
    sense_side_offsets,
    side_of,
    surface_from_offset,
    team_range,
    team_surfaces,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED, I_TICK
from antsoccer.sim.vec import PI, normalize_rad, setr, setr_xy, vlen

FIELD_WIDTH = 1.525
FIELD_LENGTH = 2.74
GOAL_WIDTH = 0.5
MARGIN = 0.02
RANGE = 0.3
TEAMMATE_G = 1.0
WALL_G = 1.0
GOALIE_G = 2.0
FORCE_LIMIT = 1.0
R = 0.06  # abstract_robot.RADIUS
OBSTACLE_D = R + R + MARGIN  # Obstacle(goal, p, r, ownR): d = ownR + r + MARGIN
NEAR = 2 * R + MARGIN
KICK_OFFSET = (1.0 / math.sqrt(2)) * R
WIDE = 1.1 * PI / 2.0  # the near-obstacle half arc (99 degrees)

POOL = 32  # obstacles per freeDirection call (at most opponents + teammates)
LIST_CAP = 1024

NAN = float("nan")


@register_jitable
def cross(v, u):
    return v[0] * u[1] - v[1] * u[0]


@register_jitable
def ang_a(alpha, beta):
    """Angle between two directions, acos(cos(alpha - beta)), in [0, pi]."""
    return acos(cos(alpha - beta))


@register_jitable
def ang_v(v, u):
    """Angle between two vectors, with Java semantics: NaN for a zero vector (0/0)."""
    den = v[2] * u[2]
    if den == 0.0:
        return NAN
    return acos((v[0] * u[0] + v[1] * u[1]) / den)


@register_jitable
def centre(s):
    """Surface vector -> vector to the robot's centre (lengthened by R)."""
    return setr(s, s[2] + R)


@register_jitable
def is_behind(west, a, b):
    return a < b if west else b < a


# ---------------------------------------------------------------------------------------
# Obstacles: angles (left, right) in (-pi, pi], kept in a pool; the list holds pool ids.
# ---------------------------------------------------------------------------------------


@register_jitable
def obscures(left, right, a):
    """Is the direction a strictly inside the CCW arc from right to left?"""
    if left * right < 0.0:
        if left > 0.0:
            return left > a and a > right
        return left > a or a > right
    if left > right:
        return left > a and a > right
    return left > a or a > right


@register_jitable
def _bound(p, d, t, near):
    """Angle of one bound of ``new Obstacle``: vec(d cos t, d sin t), plus p unless near
    (the sum's old angle being vec's, computed only if the sum is zero)."""
    s, c = sincos(t)
    x1 = d * c
    y1 = d * s
    if near:
        return atan2(y1, x1)
    x = x1 + p[0]
    y = y1 + p[1]
    return atan2(y, x) if vlen(x, y) > 0.0 else atan2(y1, x1)


@register_jitable
def make_obstacle(g, p):
    """(left, right) of the obstacle at centre vector p for target g (``new Obstacle``)."""
    cp = cross(g, p)
    d = OBSTACLE_D
    near = p[2] <= d
    t = g[3]
    if cp >= 0.0:
        t = p[3] - WIDE if near else t - PI / 2.0
    else:
        t = p[3] + WIDE if near else t + PI / 2.0
    a1 = _bound(p, d, t, near)
    if near:
        t = p[3] + WIDE if cp >= 0.0 else p[3] - WIDE
    else:
        t = g[3] + PI
    a2 = _bound(p, d, t, near)
    if cp >= 0.0:
        return a2, a1
    return a1, a2


@register_jitable
def compare(lefts, rights, o, q):
    """``o.compare(q)``: 0 if they overlap, +1 if o lies right of q, -1 if left."""
    lo = lefts[o]
    ro = rights[o]
    lq = lefts[q]
    rq = rights[q]
    if (obscures(lo, ro, lq) or obscures(lo, ro, rq) or obscures(lq, rq, lo)
            or obscures(lq, rq, ro)):
        return 0
    return 1 if ang_a(lo, rq) < ang_a(ro, lq) else -1


@register_jitable
def merge(lefts, rights, tmp, o):
    """``tmp.merge(o)``: take o's bound for each of tmp's bounds that o obscures."""
    if obscures(lefts[o], rights[o], lefts[tmp]):
        lefts[tmp] = lefts[o]
    if obscures(lefts[o], rights[o], rights[tmp]):
        rights[tmp] = rights[o]


@register_jitable
def list_insert(lst, n, at, item):
    """Insert item at index ``at`` of lst[:n]; returns the new length (unchanged if full)."""
    if n >= lst.shape[0]:
        return n
    for j in range(n, at, -1):
        lst[j] = lst[j - 1]
    lst[at] = item
    return n + 1


@register_jitable
def list_add(lefts, rights, lst, n, o):
    """``ObstacleList.add(o)``, literally (duplicates and identity removal included).

    lst[:n] holds pool ids; returns the new length.
    """
    if n == 0:
        if lst.shape[0] > 0:
            lst[0] = o
            return 1
        return 0
    i = n - 1
    while i >= 0:
        tmp = lst[i]
        c = compare(lefts, rights, o, tmp)
        if c < 0:
            n = list_insert(lst, n, i + 1, tmp)  # BUG: a second reference to tmp
            if i == 0:
                lst[0] = o
        elif c > 0:
            n = list_insert(lst, n, i + 1, o)
            break
        else:
            merge(lefts, rights, tmp, o)
            if i > 0:
                # Vector.removeElement(tmp): the first element that IS tmp
                for j in range(n):
                    if lst[j] == tmp:
                        for m in range(j, n - 1):
                            lst[m] = lst[m + 1]
                        n -= 1
                        break
                o = tmp
        i -= 1
    return n


@register_jitable
def free_direction_c(goal, rng, mates, n_m, opps, n_o, fmem, imem, surface_r):
    """``getFreeDirection(goal, range)`` over *centre* vectors (:func:`centre` of each
    surface vector, as :func:`centres` leaves them): an angle in (-pi, pi] (or goal's).

    Rows may also be centre offsets (from ``sense_side_offsets``, robots of radius
    surface_r): each is replaced by its exact centre vector the first time a call cannot
    rule it out as an obstacle."""
    pool = fmem.shape[0] // 2
    lefts = fmem[:pool]
    rights = fmem[pool : 2 * pool]
    n_pool = 0
    n = 0
    for kk in range(2):
        cnt = n_o if kk == 0 else n_m
        rows = opps if kk == 0 else mates
        for i in range(cnt):
            if math.isnan(rows[i, 3]):  # an offset row (see sense_side_offsets)
                d = rows[i, 2]
                # its centre is within SENSE_SLACK of (dx, dy): provably no obstacle?
                if d >= NEAR + SENSE_SLACK and (
                        d >= rng + SENSE_SLACK or d >= goal[2] + R + SENSE_SLACK
                        or vlen(goal[0] - rows[i, 0], goal[1] - rows[i, 1])
                        >= goal[2] + SENSE_SLACK):
                    continue
                x, y, cr, ct = centre_of_offset(rows[i, 0], rows[i, 1], surface_r)
                rows[i, 0] = x
                rows[i, 1] = y
                rows[i, 2] = cr
                rows[i, 3] = ct
            pr = rows[i, 2]
            # the original's test, reordered (all pure); diff = vsub(goal, p), length only
            if n_pool < pool and (pr < NEAR or (
                    pr < rng and pr < goal[2] + R
                    and vlen(goal[0] - rows[i, 0], goal[1] - rows[i, 1]) < goal[2])):
                lf, rt = make_obstacle(goal, (rows[i, 0], rows[i, 1], pr, rows[i, 3]))
                lefts[n_pool] = lf
                rights[n_pool] = rt
                n = list_add(lefts, rights, imem, n, n_pool)
                n_pool += 1
    d = goal[3]
    if n > 0:
        first = imem[0]
        lf = lefts[first]
        rt = rights[first]
        # BUG: the original loops over the list but always looks at element 0
        if obscures(lf, rights[imem[n - 1]], d) and obscures(lf, rt, d):
            d = lf if ang_a(d, lf) < ang_a(rt, d) else rt
    return d


def free_direction(goal, rng, mates, n_m, opps, n_o, fmem, imem):
    """``getFreeDirection(goal, range)`` over surface vectors (plain Python: it copies
    them to centre vectors and calls :func:`free_direction_c`)."""
    mc = np.array([centre(tuple(mates[i])) for i in range(n_m)] or [(0.0,) * 4])
    oc = np.array([centre(tuple(opps[i])) for i in range(n_o)] or [(0.0,) * 4])
    return free_direction_c(goal, rng, mc, n_m, oc, n_o, fmem, imem, R)


@register_jitable
def kick_position(b, target):
    """``getKickPosition``: ego spot R/sqrt2 beyond the ball from target, turned to be
    perpendicular to my line of sight when it lies on the far side of the ball.

    Angles re-derived by the original but never read are skipped (v's own angle is only
    read when v is turned, or as the kept angle of a zero sum)."""
    x = target[0] - b[0]  # vsub(target, b)
    y = target[1] - b[1]
    alpha = (atan2(y, x) if vlen(x, y) > 0.0 else target[3]) + PI
    s, c = sincos(alpha)
    x = KICK_OFFSET * c  # v = vec(...)
    y = KICK_OFFSET * s
    r = vlen(x, y)
    alpha = ang_v(b, (x, y, r))
    turned = alpha < PI / 2.0
    t = 0.0
    if turned:
        t = atan2(y, x)
        t = normalize_rad(t + (PI / 2.0 - alpha) if cross(b, (x, y)) > 0.0
                          else t - (PI / 2.0 - alpha))
        s, c = sincos(t)  # sett: length kept
        x = r * c
        y = r * s
    ox = x + b[0]  # vadd(v, b)
    oy = y + b[1]
    orr = vlen(ox, oy)
    if orr > 0.0:
        return (ox, oy, orr, atan2(oy, ox))
    return (ox, oy, orr, t if turned else atan2(y, x))


@register_jitable
def is_closest_to_ball(b, mates, n_m, west):
    """Over teammate *centre* vectors (see :func:`centres`)."""
    for i in range(n_m):
        cx = mates[i, 0]
        dr = vlen(b[0] - cx, b[1] - mates[i, 1])  # vsub(b, c), length only
        if is_behind(west, cx, b[0]) and is_behind(west, b[0], 0.0) and dr < RANGE:
            return False
        if b[2] >= RANGE and dr + MARGIN < b[2]:
            return False
    return True


@register_jitable
def _spot_filled(mates, n_m, sx, sy):
    """Is a teammate centre within MARGIN of the spot (sx, sy)?  vsub(c, spot), length only."""
    for i in range(n_m):  # noqa: SIM110 (numba: no generators)
        if vlen(mates[i, 0] - sx, mates[i, 1] - sy) < MARGIN:
            return True
    return False


@register_jitable
def side_constants(west):
    """(forward angle, goalie x, offensive spot 1 (x, y), offensive spot 2 (x, y))."""
    if west:
        return (0.0, -FIELD_LENGTH / 2 + R, 4.0 * FIELD_LENGTH / 10.0, GOAL_WIDTH / 2.0 + R,
                4.0 * FIELD_LENGTH / 10.0, -GOAL_WIDTH / 2.0 - R)
    return (PI, FIELD_LENGTH / 2 - R, -4.0 * FIELD_LENGTH / 10.0, GOAL_WIDTH / 2.0 + R,
            -4.0 * FIELD_LENGTH / 10.0, -GOAL_WIDTH / 2.0 - R)


@register_jitable
def force(px, py, b, mates, n_m, west):
    """``getForce`` over teammate centre vectors: (x, y, length) of the support robot's
    force (global axes); zero = hold position.

    Every step is a vadd onto an accumulator that starts at (0, 0), so no angle of it is
    read but the final one (computed by the caller, whose test ensures a length > 0)."""
    _, goalie_x, o1x, o1y, o2x, o2y = side_constants(west)
    fx = 0.0
    fy = 0.0
    for i in range(n_m):
        # p = setr(sett(c, c.t + pi), 1/|c|^2): sett keeps c's length, setr replaces its
        # components (m > 0), so only the turned angle is needed
        cr = mates[i, 2]
        x, y = setr_xy(normalize_rad(mates[i, 3] + PI), TEAMMATE_G / (cr * cr))
        fx = fx + x
        fy = fy + y
    r1 = FIELD_WIDTH / 2 - py
    r2 = FIELD_WIDTH / 2 + py
    fx = fx + 0.0  # vadd(f, vec(0.0, ...))
    fy = fy + (WALL_G / (r2 * r2) - WALL_G / (r1 * r1))
    r1 = FIELD_LENGTH / 2 - px
    r2 = FIELD_LENGTH / 2 + px
    fx = fx + (WALL_G / (r2 * r2) - WALL_G / (r1 * r1))
    fy = fy + 0.0
    gpx = goalie_x - px  # gp = vsub(vec(goalie_x, 0.0), pos)
    gpy = 0.0 - py
    wx = b[0] - gpx  # w = vsub(b, gp), whose old angle is b's
    wy = b[1] - gpy
    if is_behind(west, wx, 0.0):
        kk = -1.0 if wy < 0.0 else 1.0
    else:
        kk = sin(atan2(wy, wx) if vlen(wx, wy) > 0.0 else b[3])
    sy = kk * GOAL_WIDTH / 2
    gpx = goalie_x - px  # gp = vsub(vec(goalie_x, sy), pos)
    gpy = sy - py
    gr = vlen(gpx, gpy)
    if gr < MARGIN:
        return 0.0, 0.0, 0.0
    if not _spot_filled(mates, n_m, gpx, gpy):
        x, y = setr_xy(atan2(gpy, gpx), GOALIE_G / (gr * gr))  # gr > 0: gp's angle is atan2
        fx = fx + x
        fy = fy + y
    for j in range(2):
        rpx = (o1x if j == 0 else o2x) - px  # rp = vsub(vec(spot), pos)
        rpy = (o1y if j == 0 else o2y) - py
        rr = vlen(rpx, rpy)
        if rr < MARGIN:
            return 0.0, 0.0, 0.0
        if not _spot_filled(mates, n_m, rpx, rpy):
            x, y = setr_xy(atan2(rpy, rpx), GOALIE_G / (rr * rr))  # rr > 0, as above
            fx = fx + x
            fy = fy + y
        else:
            fx = fx + 0.0  # vadd(f, vec(0.0, 0.0))
            fy = fy + 0.0
    return fx, fy, vlen(fx, fy)


@njit(cache=True)
def centre_of_offset(dx, dy, surface_r):
    """:func:`centre` of the surface vector of a robot at centre offset (dx, dy)."""
    x, y, r = surface_from_offset(dx, dy, surface_r)
    t = atan2(y, x)  # the surface vector's angle (vec)
    cx, cy = setr_xy(t, r + R)  # centre = setr(s, |s| + R), R > 0
    return cx, cy, r + R, t


@njit(cache=True)
def centres(st, ph, k, rows, opponents):
    """Fill rows with the :func:`centre` of each surface vector of robot k's teammates
    (or opponents), in :func:`~antsoccer.sim.sensing.sense_robots` order; returns the
    count.  (:func:`team_centres` computes the teammates' for a whole team at once.)"""
    if opponents:
        n = sense_opponents(st, ph, k, rows, True)
    else:
        n = sense_mates(st, ph, k, rows, True)
    for i in range(n):
        x, y = setr_xy(rows[i, 3], rows[i, 2] + R)  # centre = setr(s, |s| + R), R > 0
        rows[i, 0] = x
        rows[i, 1] = y
        rows[i, 2] = rows[i, 2] + R
    return n


# fmem after the obstacle pool: float64[PAIR_ROWS + 2, PAIRS], team_surfaces' rows, then
# the centre vectors' x and y (reshaped where used: kernels compiled without numba's
# allocator cannot return array views)
_CX = PAIR_ROWS
_CY = PAIR_ROWS + 1
MEMORY = 2 * POOL + (PAIR_ROWS + 2) * PAIRS  # fmem's size


@njit(cache=True)
def team_centres(st, ph, side, fmem):
    """:func:`centres` (k, teammates) of every robot k of the team, side by side: the
    surface vectors of :func:`~antsoccer.sim.sensing.team_surfaces`, each then set to
    its length + R along its angle (the trig in vector lanes), into fmem's pair arrays."""
    pairs = fmem[2 * POOL :].reshape(PAIR_ROWS + 2, PAIRS)
    n = team_surfaces(st, ph, side, pairs)
    # the offset's sine and cosine are no longer needed: reuse their rows
    sincos_lanes(pairs[ST], pairs[OS], pairs[OC], n)
    for i in range(n):
        m = pairs[SR, i] + R  # centre = setr(s, |s| + R), R > 0
        pairs[_CX, i] = m * pairs[OC, i]
        pairs[_CY, i] = m * pairs[OS, i]


@njit(cache=True, inline="always")
def mate_centres(st, ph, k, rows, fmem):
    """:func:`centres` (k, teammates) read from :func:`team_centres`' arrays: the same
    rows, the same range rule and order, none on the first control call."""
    if st.ints[I_TICK] == 0:
        return 0
    pairs = fmem[2 * POOL :].reshape(PAIR_ROWS + 2, PAIRS)
    first, stop = team_range(ph, side_of(ph, k))
    n = 0
    for j in range(first, stop):
        if j == k:
            continue
        p = pair_index(stop - first, k - first, j - first)
        if pairs[SR, p] >= SURFACE_RANGE:
            continue
        rows[n, 0] = pairs[_CX, p]
        rows[n, 1] = pairs[_CY, p]
        rows[n, 2] = pairs[SR, p] + R
        rows[n, 3] = pairs[ST, p]
        n += 1
    return n


@njit(cache=True, inline="always")
def decide_one(st, ph, k, west, mates, opps, fmem, imem, shared):
    """(heading, speed, kick) of robot k (teammates from :func:`team_centres`' arrays if
    ``shared``, else sensed here).

    Opponents are sensed only where freeDirection reads them (as offsets, made exact one
    by one as it needs them), and pure results that are not read (the kick position of a
    kicking robot, freeDirection's vector for an unused aim) are not computed."""
    b = ego_ball(st, k)
    rs = ph.robot_radius
    # teammates: from the team's pair arrays (shared) or robot by robot, the same rows
    n_m = mate_centres(st, ph, k, mates, fmem) if shared else centres(st, ph, k, mates, False)
    fmem = fmem[: 2 * POOL]  # the obstacle pool
    if not is_closest_to_ball(b, mates, n_m, west):  # support
        px, py = position(st, k)
        fx, fy, fr = force(px, py, b, mates, n_m, west)
        if fr < FORCE_LIMIT:
            return b[3], 0.0, False
        n_o = sense_side_offsets(st, ph, k, 1 - side_of(ph, k), opps)
        f = (fx, fy, fr, atan2(fy, fx))  # fr > 0: the last vadd re-derived the angle
        return free_direction_c(f, RANGE, mates, n_m, opps, n_o, fmem, imem, rs), 0.5, False
    forward = side_constants(west)[0]
    g = ego_their_goal(st, ph, k)
    n_o = sense_side_offsets(st, ph, k, 1 - side_of(ph, k), opps)
    fgt = normalize_rad(free_direction_c(g, g[2], mates, n_m, opps, n_o, fmem, imem, rs))
    if not can_kick(st, ph, k):
        if ang_a(fgt, forward) > PI / 6.0:
            aim = g
        else:
            s, c = sincos(fgt)  # fg = sett(g, fgt)
            aim = (g[2] * c, g[2] * s, g[2], fgt)
        kp = kick_position(b, aim)
        return free_direction_c(kp, RANGE, mates, n_m, opps, n_o, fmem, imem, rs), 1.0, False
    if ang_a(fgt, b[3]) > PI / 12:
        return -fgt, 1.0, False  # BUG: the negated angle; no kick
    s, c = sincos(fgt)
    fg = (g[2] * c, g[2] * s, g[2], fgt)
    return kick_position(b, fg)[3], 1.0, True  # the kick flag is ignored: always kick


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    west = side == 0
    shared = fmem.size >= MEMORY  # memory from make_memory (else: robot by robot)
    if shared and st.ints[I_TICK] != 0:
        team_centres(st, ph, side, fmem)
    for k in range(first, stop):
        h, s, kick = decide_one(st, ph, k, west, mates, opps, fmem, imem, shared)
        st.commands[k, C_HEADING] = h
        st.commands[k, C_SPEED] = s
        st.commands[k, C_KICK] = 1.0 if kick else 0.0


def make_memory(cfg, side: int, seed: int):
    """Scratch: fmem = freeDirection's obstacle pool (lefts, rights), then the pair
    arrays of :func:`team_centres`; imem = the obstacle list."""
    return np.zeros(MEMORY), np.zeros(LIST_CAP, np.int64)
