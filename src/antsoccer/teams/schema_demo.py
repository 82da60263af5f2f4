"""SchemaDemo (TeamBots' Clay example team), decision-exact (``opponents.md`` 4).

Motor schemas from :mod:`antsoccer.behaviors.clay`, egocentric vectors in m:

- not behind the ball (only x is tested: the ball at least R/2 = 0.03 m further towards
  their goal than me): 0.8 Avoid(teammates; 1.0, 0.16) + 1.2 Swirl(ball; ref = H; 0.5, 0)
  + 1.0 unit(H), where H is the midpoint of our goal and the ball;
- behind it, player 0 ("goalie"): unit(ball) + 1.2 LinearAttraction(our goal; 0.3, 0.2);
- behind it, players 1-4: 0.8 Avoid(teammates) + unit(sweet spot 0.06 m behind the ball).

The sum is capped to length 1; heading = its bearing, speed = its length; kick whenever
the ball is kickable.  Quirks kept: at time 0 Clay's caches return their initial value
(1, 0), so every robot commands heading 0 (East) at speed 1 on the first tick, on both
sides; Avoid's cap to the largest single magnitude and its float32 HUGE; Swirl's
delta = 0 -> counter-clockwise rule.
"""

import math

import numpy as np
from numba import njit

from antsoccer.behaviors.clay import (
    HUGE,
    average_vv,
    avoid,
    jsetr,
    linear_attraction,
    sincos_as,
    swirl_vv,
    swirl_vv_sc,
    unit_along_sc,
    weighted_add_sc,
    weighted_add_xy,
    weighted_sum2,
    weighted_sum3,
)
from antsoccer.sim.fdlibm import atan2, sincos
from antsoccer.sim.sensing import (
    OC,
    OS,
    OT,
    PAIR_ROWS,
    PAIRS,
    SR,
    ST,
    SURFACE_RANGE,
    SX,
    SY,
    can_kick,
    ego_ball,
    ego_ball_xy,
    ego_our_goal,
    ego_our_goal_xy,
    ego_their_goal,
    ego_their_goal_xy,
    pair_index,
    player_number,
    sense_robots,
    side_of,
    team_range,
    team_surfaces,
    time_ms,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED, I_TICK, RX, RY
from antsoccer.sim.vec import setr_xy, vadd, vec, vlen, vsub

R = 0.06  # abstract_robot.RADIUS
AVOID_SPHERE = 1.0
AVOID_SAFETY = R + 0.1
SWIRL_SPHERE = 0.5
SWIRL_SAFETY = 0.0
BACK_CZ = 0.3
BACK_DZ = 0.2


@njit(cache=True)
def behind_ball(b, tg):
    """``b_BehindBall_r``: ball and their goal on the same side in x, and |b.x| >= R/2."""
    same = (b[0] < 0.0 and tg[0] < 0.0) or (b[0] > 0.0 and tg[0] > 0.0)
    return same and abs(b[0]) >= R / 2


@njit(cache=True, inline="always")
def steer(st, ph, k, mates, opps):
    """The steering vector of robot k (before the final cap), for time > 0."""
    b = ego_ball(st, k)
    og = ego_our_goal(st, ph, k)
    tg = ego_their_goal(st, ph, k)
    n_m, _ = sense_robots(st, ph, k, mates, opps)
    if not behind_ball(b, tg):
        h = average_vv(og, b)
        av = avoid(mates, n_m, AVOID_SPHERE, AVOID_SAFETY)
        sw = swirl_vv(b, h, SWIRL_SPHERE, SWIRL_SAFETY)
        return weighted_sum3(0.8, av, 1.2, sw, 1.0, linear_attraction(h, 0.0, 0.0))
    if player_number(ph, k) == 0:
        return weighted_sum2(1.0, linear_attraction(b, 0.0, 0.0),
                             1.2, linear_attraction(og, BACK_CZ, BACK_DZ))
    ss = vadd(jsetr(vsub(vec(b[0], b[1]), tg), R), b)  # v_SweetSpot_r
    av = avoid(mates, n_m, AVOID_SPHERE, AVOID_SAFETY)
    return weighted_sum2(0.8, av, 1.0, linear_attraction(ss, 0.0, 0.0))


@njit(cache=True, inline="always")
def avoid_mates_sc(st, ph, k, sphere, safety, pairs, n_pairs):
    """:func:`~antsoccer.behaviors.clay.avoid` of the teammates' surface vectors, bit for
    bit, in one pass over the teammates (angles only for those inside ``sphere``), each
    surface vector's sine and cosine reused where its rebuilt angle is the same; returns
    (avoid vector, t, sin t, cos t), t the angle the capped sum was rescaled along (nan
    when not capped).  The surface vectors come from
    :func:`~antsoccer.sim.sensing.team_surfaces` (``pairs``, n_pairs > 0) or are computed
    here (n_pairs = 0)."""
    ax = 0.0
    ay = 0.0
    max_mag = 0.0
    if st.ints[I_TICK] != 0:  # the first control call senses no robots
        first, stop = team_range(ph, side_of(ph, k))
        r = st.robots
        R = ph.robot_radius
        for j in range(first, stop):
            if j == k:
                continue
            if n_pairs > 0:
                p = pair_index(stop - first, k - first, j - first)
                t = pairs[OT, p]
                s = pairs[OS, p]
                c = pairs[OC, p]
                x = pairs[SX, p]
                y = pairs[SY, p]
                rr = pairs[SR, p]
                ts = pairs[ST, p]
            else:  # surface_from_offset(dx, dy, R), keeping sincos of the offset's angle
                dx = r[j, RX] - r[k, RX]
                dy = r[j, RY] - r[k, RY]
                d = vlen(dx, dy)
                t = atan2(dy, dx)
                s, c = sincos(t)
                m0 = 0.0 if d < R else d - R
                x = m0 * c
                y = m0 * s
                rr = vlen(x, y)
                ts = math.nan  # computed below, where it is read
            if rr >= SURFACE_RANGE:
                continue
            if rr < safety:
                m = -1.0 * HUGE
            elif rr < sphere:
                m = -1.0 * (sphere - rr) / (sphere - safety)
            else:
                continue  # m = 0: a zero-length term
            if n_pairs == 0:
                ts = atan2(y, x)
            s2, c2 = sincos_as(ts, t, s, c)  # jsetr(o, m) along o's angle
            if abs(m) > max_mag:
                max_mag = abs(m)
            ax = ax + m * c2
            ay = ay + m * s2
    if vlen(ax, ay) > 1.0:
        t = atan2(ay, ax)
        s, c = sincos(t)
        return vec(max_mag * c, max_mag * s), t, s, c
    return vec(ax, ay), math.nan, 0.0, 0.0


@njit(cache=True, inline="always")
def get_behind_sc(st, ph, k, bx, by, ogx, ogy, pairs, n_pairs):
    """GET_BEHIND_BALL (state 0, every player) of :func:`steer`, lean (see :func:`steer_sc`):
    0.8 Avoid(teammates) + 1.2 Swirl(ball; ref = H) + 1.0 unit(H), H = ½(our goal + ball)."""
    b = vec(bx, by)
    sx = ogx + bx
    sy = ogy + by
    sr = vlen(sx, sy)
    ht = atan2(sy, sx) if sr > 0.0 else atan2(ogy, ogx)
    hs, hc = sincos(ht)
    h = vec((sr * 0.5) * hc, (sr * 0.5) * hs)  # setr_xy(ht, sr / 2)
    av, t, s, c = avoid_mates_sc(st, ph, k, AVOID_SPHERE, AVOID_SAFETY, pairs, n_pairs)
    x, y = weighted_add_sc(0.0, 0.0, 0.8, av, t, s, c)
    sw, t, s, c = swirl_vv_sc(b, h[3], SWIRL_SPHERE, SWIRL_SAFETY)
    x, y = weighted_add_sc(x, y, 1.2, sw, t, s, c)
    la, s, c = unit_along_sc(h, ht, hs, hc)
    x, y = weighted_add_sc(x, y, 1.0, la, h[3], s, c)
    return vec(x, y)


@njit(cache=True, inline="always")
def backfield_sc(bx, by, ogx, ogy):
    """MOVE_TO_BACKFIELD (the goalie behind the ball) of :func:`steer`, lean:
    unit(ball) + 1.2 LinearAttraction(our goal; 0.3, 0.2)."""
    b = vec(bx, by)
    la, s, c = unit_along_sc(b, math.nan, 0.0, 0.0)
    x, y = weighted_add_sc(0.0, 0.0, 1.0, la, b[3], s, c)
    x, y = weighted_add_xy(x, y, 1.2, linear_attraction(vec(ogx, ogy), BACK_CZ, BACK_DZ))
    return vec(x, y)


@njit(cache=True, inline="always")
def to_ball_sc(st, ph, k, bx, by, tgx, tgy, pairs, n_pairs):
    """MOVE_TO_BALL (players 1-4 behind the ball) of :func:`steer`, lean:
    0.8 Avoid(teammates) + unit(sweet spot 0.06 m behind the ball)."""
    qx = bx - tgx
    qy = by - tgy
    qt = atan2(qy, qx) if vlen(qx, qy) > 0.0 else atan2(by, bx)
    jx, jy = setr_xy(qt, R)
    ssx = jx + bx
    ssy = jy + by
    ssr = vlen(ssx, ssy)
    ss = (ssx, ssy, ssr, atan2(ssy, ssx) if ssr > 0.0 else qt)
    av, t, s, c = avoid_mates_sc(st, ph, k, AVOID_SPHERE, AVOID_SAFETY, pairs, n_pairs)
    x, y = weighted_add_sc(0.0, 0.0, 0.8, av, t, s, c)
    la, s, c = unit_along_sc(ss, math.nan, 0.0, 0.0)
    x, y = weighted_add_sc(x, y, 1.0, la, ss[3], s, c)
    return vec(x, y)


@njit(cache=True, inline="always")
def steer_sc(st, ph, k, pairs, n_pairs):
    """:func:`steer`, bit for bit, computing only the angles that are read (``x if r > 0
    else old`` keeps TeamBots' zero-length rule), sensing teammates only where Avoid reads
    them (opponents never), and reusing sines and cosines where Clay's rebuilt angles come
    out the same (see :mod:`antsoccer.behaviors.clay`), with the teammates' surface
    vectors of :func:`~antsoccer.sim.sensing.team_surfaces` (n_pairs = 0: sensed here)."""
    bx, by = ego_ball_xy(st, k)
    ogx, ogy = ego_our_goal_xy(st, ph, k)
    tgx, tgy = ego_their_goal_xy(st, ph, k)
    if not behind_ball((bx, by), (tgx, tgy)):
        return get_behind_sc(st, ph, k, bx, by, ogx, ogy, pairs, n_pairs)
    if player_number(ph, k) == 0:
        return backfield_sc(bx, by, ogx, ogy)
    return to_ball_sc(st, ph, k, bx, by, tgx, tgy, pairs, n_pairs)


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    t0 = time_ms(st, ph) == 0
    ok = fmem.size >= PAIR_ROWS * PAIRS  # memory from make_memory (else: per robot)
    pairs = fmem[: PAIR_ROWS * PAIRS if ok else 0].reshape(PAIR_ROWS if ok else 0, PAIRS)
    n_pairs = team_surfaces(st, ph, side, pairs) if ok and not t0 else 0
    for k in range(first, stop):
        # steer's result is already rebuilt (rebuilding again changes nothing), and
        # jsetr(out, 1) keeps the angle: only the speed is capped
        out = (1.0, 0.0, 1.0, 0.0) if t0 else steer_sc(st, ph, k, pairs, n_pairs)
        st.commands[k, C_HEADING] = out[3]
        st.commands[k, C_SPEED] = 1.0 if out[2] > 1.0 else out[2]
        st.commands[k, C_KICK] = 1.0 if can_kick(st, ph, k) else 0.0


def make_memory(cfg, side: int, seed: int):
    """Scratch: fmem = :func:`~antsoccer.sim.sensing.team_surfaces`' pair arrays."""
    return np.zeros(PAIR_ROWS * PAIRS), np.zeros(1, np.int64)
