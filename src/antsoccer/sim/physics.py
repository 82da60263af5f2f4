"""The compiled tick: kicks, ball step, robot steps, goals and resets.

A line-by-line twin of :mod:`antsoccer.sim.reference` over the arrays of
:class:`~antsoccer.sim.state.WorldState`, bit for bit (fdlibm trig, no fast-math, the
original's order of every floating-point operation).  Only the parts of each vector
that are read later are computed; squared-distance pre-tests skip square roots only
where the exact test cannot pass.  Nothing here allocates.
"""

from __future__ import annotations

import math

import numpy as np
from llvmlite import ir
from numba import njit, types

from antsoccer.sim.fdlibm import _compile_as_stack_array, atan2, sincos
from antsoccer.sim.fdlibm_lanes import atan2_lanes, sincos_lanes
from antsoccer.sim.jrandom import next_double, scramble_seed, seed_math_random
from antsoccer.sim.state import (
    BX,
    BY,
    C_HEADING,
    C_KICK,
    C_SPEED,
    CLOCK,
    DA,
    DC,
    DS,
    HR,
    HT,
    HX,
    HY,
    I_EAST_SCORE,
    I_GOAL,
    I_JUST_SCORED,
    I_KICKOFF,
    I_LAST_TOUCH,
    I_TICK,
    I_WEST_SCORE,
    RX,
    RY,
    STAG,
    VR,
    VT,
    VX,
    VY,
)
from antsoccer.sim.vec import best_turn, clip_rad, normalize_rad, setr, sett, setx, sety, vec

PI = math.pi
_INITIAL_BALL_ANGLE = 5.5  # the original's is unseeded; it only fixes the signs of zeros


@njit(cache=True)
def goal_x_of(ph, k):
    """x of the goal that robot k attacks (West robots attack +x)."""
    return ph.half_length if k < ph.n_west else -ph.half_length


@njit(cache=True)
def set_heading(r, k, h):
    """Store robot k's heading vector h (a vec tuple) and its direction's angle, cos, sin."""
    r[k, HX] = h[0]
    r[k, HY] = h[1]
    r[k, HR] = h[2]
    r[k, HT] = h[3]
    d = atan2(h[1], h[0])
    s, c = sincos(d)
    r[k, DA] = d
    r[k, DC] = c
    r[k, DS] = s


@njit(cache=True)
def turn_heading_to(r, k, ang):
    """``sett(ang)`` on robot k's heading vector (ang in [0, 2pi]), keeping the cache.

    Exact shortcuts: an unchanged vector keeps its cached direction; a direction atan2
    equal to `ang` reuses sett's own sine and cosine.
    """
    s, c = sincos(ang)
    hr = r[k, HR]
    hx = hr * c
    hy = hr * s
    r[k, HT] = ang
    if hx == r[k, HX] and hy == r[k, HY]:
        return
    r[k, HX] = hx
    r[k, HY] = hy
    d = atan2(hy, hx)
    if d != ang:
        s, c = sincos(d)
    r[k, DA] = d
    r[k, DC] = c
    r[k, DS] = s


@njit(cache=True)
def place_robot(st, ph, spots, k):
    """Put robot k on its formation spot facing the opponent goal (raw atan2 heading)."""
    kick = st.ints[I_KICKOFF]
    x = spots[kick, k, 0]
    y = spots[kick, k, 1]
    r = st.robots
    r[k, RX] = x
    r[k, RY] = y
    set_heading(r, k, vec(goal_x_of(ph, k) - x, 0.0 - y))


@njit(cache=True)
def reset_ball(st, ph):
    """Ball to the centre spot, zero speed along its stored angle, shot clock full.

    The original re-centres with ``position.setr(0)``: the zeros keep the signs of the
    cosine and sine of the position's angle (atan2 of the position, when it is not zero).
    """
    b = st.ball
    if b[BX] != 0.0 or b[BY] != 0.0:
        s, c = sincos(atan2(b[BY], b[BX]))
        b[BX] = 0.0 * c
        b[BY] = 0.0 * s
    v = setr((b[VX], b[VY], b[VR], b[VT]), 0.0)
    b[VX] = v[0]
    b[VY] = v[1]
    b[VR] = v[2]
    b[VT] = v[3]
    b[CLOCK] = ph.shot_clock


@njit(cache=True)
def init_world(st, ph, spots, seed):
    """Kick-off state of a new game, after the loader's zero-length step.

    Both random streams are seeded from the game's seed N: the ball's noise with N + 5,
    the ``Math.random()`` stream with N, whose first draw the ball's construction takes
    (:mod:`antsoccer.sim.jrandom`; the drawn angle itself is not kept: the ball's
    stored angle stays ``_INITIAL_BALL_ANGLE``).
    """
    st.ints[:] = 0
    st.ints[I_LAST_TOUCH] = -1
    st.commands[:] = 0.0
    st.kicked[:] = 0
    st.rng[0] = np.uint64(scramble_seed(seed + 5))
    seed_math_random(st.mrandom, seed)
    b = st.ball
    b[:] = 0.0
    b[VT] = _INITIAL_BALL_ANGLE
    n = ph.n_west + ph.n_east
    for k in range(n):
        place_robot(st, ph, spots, k)
    # the zero-length step: headings normalised; the stagnation rule fires once (avg = 0)
    r = st.robots
    for k in range(n):
        turn_heading_to(r, k, normalize_rad(r[k, HT]))
    reset_ball(st, ph)


@njit(cache=True)
def can_kick(st, ph, k):
    """True when the ball centre is within kick_range of the spot kick_spot ahead of robot k."""
    r = st.robots
    # setr(vec(hx, hy), kick_spot), with the cached cos/sin of atan2(hy, hx)
    dx = st.ball[BX] - (ph.kick_spot * r[k, DC] + r[k, RX])
    dy = st.ball[BY] - (ph.kick_spot * r[k, DS] + r[k, RY])
    return math.sqrt(dx * dx + dy * dy) <= ph.kick_range


@njit(cache=True)
def set_ball_velocity(st, ph, speed, angle):
    """A push or a kick: the velocity (speed, angle) is handed over as components, rebuilt
    by the ball (length by sqrt, angle by atan2) and turned by one noise draw."""
    a = normalize_rad(angle)
    s, c = sincos(a)  # = (sin(a), cos(a)): one argument reduction for both
    set_ball_velocity_sc(st, ph, speed, s, c)


@njit(cache=True)
def set_ball_velocity_sc(st, ph, speed, s, c):
    """:func:`set_ball_velocity` given the sine and cosine of the normalised angle."""
    v = vec(speed * c, speed * s)
    u = next_double(st.rng) + ph.noise_offset
    v = sett(v, v[3] + ph.noise * u)
    b = st.ball
    b[VX] = v[0]
    b[VY] = v[1]
    b[VR] = v[2]
    b[VT] = v[3]


@njit(cache=True)
def kick(st, ph, k):
    """Robot k kicks along its current (stored) heading, if the ball is kickable."""
    if not can_kick(st, ph, k):
        return False
    set_ball_velocity(st, ph, ph.kick_speed, st.robots[k, HT])
    st.ints[I_LAST_TOUCH] = k
    return True


@njit(cache=True, inline="always")
def control_phase(st, ph):
    """Clip the commands and run the kicks, in scene order."""
    c = st.commands
    for k in range(ph.n_west + ph.n_east):
        c[k, C_HEADING] = clip_rad(c[k, C_HEADING])
        c[k, C_SPEED] = min(max(c[k, C_SPEED], 0.0), 1.0)
        st.kicked[k] = 0
        if c[k, C_KICK] != 0.0 and kick(st, ph, k):
            st.kicked[k] = 1


@njit(cache=True)
def _in_corner(ph, x, y, limit):
    """Is (x, y) within `limit` of a corner-disc centre (corner_radius added by the caller)?"""
    far = (ph.corner_radius + limit + 1e-6) * (ph.corner_radius + limit + 1e-6)
    for i in range(4):
        cx = ph.corner_x if i < 2 else -ph.corner_x
        cy = ph.corner_y if i % 2 == 0 else -ph.corner_y
        dx = x - cx
        dy = y - cy
        d2 = dx * dx + dy * dy
        if d2 < far and math.sqrt(d2) - ph.corner_radius < limit:
            return True
    return False


@njit(cache=True, inline="always")
def ball_step(st, ph):
    """Move the ball one tick: bounce, reflect, decelerate, score, re-centre."""
    b = st.ball
    ints = st.ints
    ints[I_JUST_SCORED] = 0
    ints[I_GOAL] = 0
    start_x = b[BX]
    start_y = b[BY]
    dt = ph.dt
    b[CLOCK] -= dt
    v = (b[VX], b[VY], b[VR], b[VT])
    st_t = np.nan  # the angle whose sine and cosine are in st_s, st_c
    st_s = 0.0
    st_c = 0.0
    if v[0] == 0.0 and v[1] == 0.0:
        stx = v[0]  # setr(vec(+-0, +-0), 0) keeps exactly these signed zeros
        sty = v[1]
    else:
        # the step is rebuilt from the velocity's components: setr(vec(vx, vy), |v| dt)
        st_t = atan2(v[1], v[0])
        st_s, st_c = sincos(st_t)
        sm = math.sqrt(v[0] * v[0] + v[1] * v[1]) * dt
        stx = sm * st_c
        sty = sm * st_s
    L = ph.half_length
    W = ph.half_width
    G = ph.goal_half_width
    br = ph.ball_radius
    tx = b[BX] + stx
    ty = b[BY] + sty
    if tx + br >= L and abs(ty) > G:
        v = setx(v, -abs(v[0]))
        stx = -abs(stx)
    elif ((tx + br <= -L) if ph.west_quirk else (tx - br <= -L)) and abs(ty) > G:
        v = setx(v, abs(v[0]))
        stx = abs(stx)
    tx = b[BX] + stx
    ty = b[BY] + sty
    if ty + br >= W:
        v = sety(v, -abs(v[1]))
        sty = -abs(sty)
    elif ty - br <= -W:
        v = sety(v, abs(v[1]))
        sty = abs(sty)
    tx = b[BX] + stx
    ty = b[BY] + sty
    # contact: the first obstacle in order (corner discs, then robots) reflects the ball
    far = (ph.corner_radius + 1e-6) * (ph.corner_radius + 1e-6)
    hit = False
    ox = 0.0
    oy = 0.0
    for i in range(4):
        cx = ph.corner_x if i < 2 else -ph.corner_x
        cy = ph.corner_y if i % 2 == 0 else -ph.corner_y
        dx = tx - cx
        dy = ty - cy
        d2 = dx * dx + dy * dy
        if d2 < far and math.sqrt(d2) <= ph.corner_radius:
            hit = True
            ox = cx
            oy = cy
            break
    if not hit:
        r = st.robots
        R = ph.robot_radius
        near = (R + 1e-6) * (R + 1e-6)
        for k in range(ph.n_west + ph.n_east):
            dx = tx - r[k, RX]
            dy = ty - r[k, RY]
            d2 = dx * dx + dy * dy
            if d2 < near and math.sqrt(d2) <= R:
                hit = True
                ox = r[k, RX]
                oy = r[k, RY]
                break
    if hit:
        n = atan2(oy - ty, ox - tx)
        v = sett(v, PI + best_turn(v[3], n) + n)
    else:
        b[BX] = tx
        b[BY] = ty
    # deceleration: setr along the stored angle (reusing the step's sine and cosine)
    speed = max(0.0, v[2] - ph.decel_step)
    if v[3] != st_t:
        st_s, st_c = sincos(v[3])
    b[VX] = speed * st_c
    b[VY] = speed * st_s
    b[VR] = speed
    b[VT] = v[3]
    x = b[BX]
    y = b[BY]
    if (x > L or x < -L) and abs(y) < G:
        if x > L:
            ints[I_WEST_SCORE] += 1
            ints[I_JUST_SCORED] = 1
            ints[I_KICKOFF] = 1
        else:
            ints[I_EAST_SCORE] += 1
            ints[I_JUST_SCORED] = -1
            ints[I_KICKOFF] = 0
        ints[I_GOAL] = 1
        reset_ball(st, ph)
    if b[CLOCK] <= 0.0:
        reset_ball(st, ph)
    dx = b[BX] - start_x
    dy = b[BY] - start_y
    b[STAG] = ph.stag_decay * b[STAG] + math.sqrt(dx * dx + dy * dy)
    if b[STAG] < ph.stag_threshold:
        reset_ball(st, ph)


def _lane_scratch():
    return [0.0] * LANES


#: Robots a tick's lanes hold: two sides of at most 11, rounded up to whole vectors.
LANES = 24
_compile_as_stack_array(_lane_scratch, types.float64, ir.DoubleType(), LANES)


@njit(cache=True, inline="always")
def turn_all(st, ph, stx, sty):
    """Turn every robot to its new heading and fill stx[k], sty[k] (m) with the step it
    will try: the first part of each robot's move, which reads nothing but its own state,
    so every robot's is computed side by side (the trig in vector lanes,
    :mod:`antsoccer.sim.fdlibm_lanes`); :func:`robot_step` does the rest in scene order.

    Turning is ``sett(ang)`` on the heading vector, keeping its cached direction (angle,
    cos, sin): an unchanged vector keeps it; a direction equal to ``ang`` reuses sett's
    own sine and cosine.  The velocity is ``setr(vec(hx, hy), speed)`` along that
    direction, and the step is rebuilt from it: ``setr(vec(vx, vy), |v| dt)``."""
    r = st.robots
    c = st.commands
    n = ph.n_west + ph.n_east
    ang = _lane_scratch()
    s1 = _lane_scratch()
    c1 = _lane_scratch()
    hx = _lane_scratch()
    hy = _lane_scratch()
    d = _lane_scratch()
    s2 = _lane_scratch()
    c2 = _lane_scratch()
    for k in range(n):
        turn = best_turn(r[k, HT], c[k, C_HEADING])
        turn = max(-ph.max_turn, min(ph.max_turn, turn))
        ang[k] = normalize_rad(r[k, HT] + turn)
    sincos_lanes(ang, s1, c1, n)
    for k in range(n):
        hx[k] = r[k, HR] * c1[k]
        hy[k] = r[k, HR] * s1[k]
    atan2_lanes(hy, hx, d, n)
    sincos_lanes(d, s2, c2, n)
    for k in range(n):
        r[k, HT] = ang[k]
        if hx[k] == r[k, HX] and hy[k] == r[k, HY]:
            continue
        r[k, HX] = hx[k]
        r[k, HY] = hy[k]
        r[k, DA] = d[k]
        r[k, DC] = c1[k] if d[k] == ang[k] else c2[k]
        r[k, DS] = s1[k] if d[k] == ang[k] else s2[k]
    vx = hx
    vy = hy
    for k in range(n):
        m = ph.max_speed * c[k, C_SPEED]
        vx[k] = m * r[k, DC]
        vy[k] = m * r[k, DS]
    atan2_lanes(vy, vx, d, n)
    dt = ph.dt
    for k in range(n):
        if vx[k] == 0.0 and vy[k] == 0.0:
            stx[k] = vx[k]  # setr(vec(+-0, +-0), 0) keeps exactly these signed zeros
            sty[k] = vy[k]
            continue
        if d[k] == r[k, DA]:
            vs, vc = r[k, DS], r[k, DC]
        else:
            vs, vc = sincos(d[k])
        sm = math.sqrt(vx[k] * vx[k] + vy[k] * vy[k]) * dt
        stx[k] = sm * vc
        sty[k] = sm * vs


@njit(cache=True, inline="always")
def robot_step(st, ph, k, stx, sty):
    """Move robot k, already turned by :func:`turn_all`, by its step (stx, sty) (m):
    walls, corners, collisions with the robots before it in scene order, the push."""
    r = st.robots
    R = ph.robot_radius
    m = ph.max_speed * st.commands[k, C_SPEED]
    vx = m * r[k, DC]
    vy = m * r[k, DS]
    speed = m
    px = r[k, RX]
    py = r[k, RY]
    tx = px + stx
    ty = py + sty
    L = ph.half_length
    W = ph.half_width
    # setx / sety of the velocity: only its length is read afterwards (the push speed),
    # so its angle is not re-derived
    if tx + R > L or tx - R < -L:
        vx = 0.0
        speed = math.sqrt(vx * vx + vy * vy)
        stx = 0.0
    if ty + R > W or ty - R < -W:
        vy = 0.0
        speed = math.sqrt(vx * vx + vy * vy)
        sty = 0.0
    tx = px + stx
    ty = py + sty
    blocked = _in_corner(ph, tx, ty, R)
    if not blocked:
        near = (2.0 * R + 1e-6) * (2.0 * R + 1e-6)
        for j in range(ph.n_west + ph.n_east):
            if j == k:
                continue
            dx = tx - r[j, RX]
            dy = ty - r[j, RY]
            d2 = dx * dx + dy * dy
            if d2 < near and math.sqrt(d2) - R < R:
                blocked = True
                break
    # the push uses the tentative position, blocked or not
    b = st.ball
    dx = b[BX] - tx
    dy = b[BY] - ty
    d2 = dx * dx + dy * dy
    if d2 < (R + 1e-6) * (R + 1e-6):
        d = math.sqrt(d2)
        if d < R:
            # out = setr(vec(dx, dy), R - d) with R - d > 0; the ball takes out's angle,
            # whose sine and cosine serve again when normalising leaves it unchanged
            t = atan2(dy, dx)
            s, co = sincos(t)
            b[BX] = b[BX] + (R - d) * co
            b[BY] = b[BY] + (R - d) * s
            a = normalize_rad(t)
            if a != t:
                s, co = sincos(a)
            set_ball_velocity_sc(st, ph, speed, s, co)
            st.ints[I_LAST_TOUCH] = k
    if not blocked:
        r[k, RX] = tx
        r[k, RY] = ty


@njit(cache=True)
def physics_step(st, ph, spots):
    """Everything after the controllers: kicks, the ball, then every robot in scene order."""
    control_phase(st, ph)
    ball_step(st, ph)
    goal = st.ints[I_GOAL] != 0
    stx = _lane_scratch()
    sty = _lane_scratch()
    turn_all(st, ph, stx, sty)
    for k in range(ph.n_west + ph.n_east):
        robot_step(st, ph, k, stx[k], sty[k])
        if goal:
            place_robot(st, ph, spots, k)
    st.ints[I_TICK] += 1
