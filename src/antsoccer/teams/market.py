"""MarketTeam: market-driven role allocation on GA-tuned potential fields (``opponents.md`` 9).

The paper's strong opponent, never published; our design after Köse, Meriçli, Kaplan &
Akın (ISCIS / FIRA 2003) and Kaplan & Akın (TAINN 2003).  Every number is a named,
bounded slot of one parameter vector (:mod:`antsoccer.teams.market_params`).

**Roles** (``aux[k, 0]``): 0 goalie (player 0, fixed), 1 primary attacker, 2 defender,
3 secondary attacker.  **Auction**, every tick, by *every* field robot from its own view:

- attacker: ``mu1 |P_i - S| / v_max + mu2 |theta_i - angle(goal - ball)| / omega_max
  + mu3 n_blocked_i - mu4 [i is the current attacker]``, with ``S = ball - behind *
  unit(goal - ball)``; a current attacker that has not moved for ``stuck_time`` (trapped
  in a crowd) bids ``+ stuck_penalty`` instead of its bonus.  ``n_blocked_i`` counts the
  robots within ``block_radius`` of robot i's path P_i -> S (the spec's
  ``n_blocked(ball -> goal)`` is the same for every bidder, so it could never change the
  result); ``theta_i`` is robot i's direction of motion as
  everyone sees it (the sensors show no one else's heading): the direction of its last
  displacement of at least 3 mm, +x after a reset;
- defender, among the rest: ``mu5 |P_i - D| / v_max - mu6 [i is the current defender]``,
  ``D = own goal + rho * unit(ball - own goal)`` kept inside its own half and the field;
- the remaining two are secondary attackers, matched to the support points
  ``ball + a u +- b n`` by least total distance.

Lowest cost wins, ties to the lower player number.  Everyone sees everything, so all
robots reach the same allocation without messages: each robot rebuilds the positions of
all robots as its own position plus its ego vectors, *rounded to a 2^-30 m grid* (so the
views of different robots, equal up to the last bit, become identical numbers), and
then runs the same arithmetic in the same order.  Each robot remembers its own belief of
the current attacker and defender (the hysteresis) in ``imem``; beliefs, motion and
ball-velocity estimates are reset on the first tick of a game.  On that first tick the
sensors show no robots, so the roles come from the player numbers (1 attacker,
2 defender, 3-4 secondary).  (The goalie needs no auction.  A robot whose inputs, view,
estimates and beliefs, are bit-identical to those of the robot that last ran the auction
in this tick copies that result instead of recomputing it: the same function of the same
numbers, four times cheaper; ``imem[I_MEMO_NO] = 1`` turns the shortcut off.)
Recordings get the role in ``aux[k, 0]`` and the support point (0: +n, 1: -n) in
``aux[k, 1]``.

**Behaviours**, force fields in the team's own frame (it attacks +x), heading along the
sum and speed its length clipped to 1; always added (except for the goalie): repulsion
from the other robots ``gain (S - d) / (S - s)`` and from the walls and corner discs
(none from an end wall inside the goal mouth):

- attacker: a circular approach to the ball aiming at the centre of the widest free gap
  of the goal mouth as seen from the ball, turned by ``dodge_angle`` away from an
  opponent standing on that line just ahead of the ball when the ball is beyond
  ``dodge_x`` or jammed (far: to the point ``behind`` the ball;
  near and behind it: drive through it along the circle that meets the aim line at the
  ball, which dribbles it towards the goal; on the wrong side: circle round it);
- secondary attackers: hold their support point, kept ``sec_ball_sphere`` from the ball;
  when the ball is jammed (within ``jam_dist`` of its running mean position: pushed from
  all sides, it stays put) those within ``jam_radius`` of it attack it too;
- defender: hold D facing the ball; attack a ball within ``def_engage`` of it;
- goalie: on its line ``goalie_line`` in front of its goal, at the height where the line
  from the ball (looked ``goalie_lookahead`` s ahead on the estimated velocity) to its
  goal centre crosses it, blended (``goalie_intercept``) with where the ball's path
  crosses it when the ball comes towards the goal, clamped to ``goalie_clamp``; attacks a
  ball within ``goalie_engage`` of it.  The ball velocity is the position change of the
  ball between ticks (the original sensors give no velocity), kept in ``fmem``.

**Kicks** (only when ``can_kick``): any robot shoots when its heading, plus the expected
kick noise ``kick_noise_comp``, sends the ball into the mouth (shrunk by ``aim_margin``)
within ``kick_threshold`` of its aim, the goal line is within ``kick_range`` and no
opponent is on the ball's path; field players also clear forward when the ball is behind
``clear_x`` and the defender and goalie whenever the kick goes away from their goal
(cos of the angle above ``clear_cos``).

Memory: ``fmem`` = the parameter vector, then per-robot observation blocks and scratch;
``imem`` = per-robot beliefs and allocations (see the ``F_*``/``I_*`` constants).
Trigonometry is fdlibm's sincos and a polynomial atan2 (plain IEEE arithmetic), so games
are the same on every machine.
"""

from __future__ import annotations

import math
import os

import numpy as np
from numba import njit

from antsoccer.errors import ConfigError
from antsoccer.sim.fdlibm import sincos
from antsoccer.sim.sensing import (
    can_kick,
    ego_ball_xy,
    heading,
    mirror_sign,
    position,
    sense_robot_centres,
    team_range,
    time_ms,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED
from antsoccer.teams import market_params as MP
from antsoccer.teams.market_params import (
    AIM_MARGIN,
    APPROACH_RADIUS,
    ATT_OPP_GAIN,
    BEHIND,
    BLOCK_RADIUS,
    CIRCLE_RADIUS,
    CLEAR_COS,
    CLEAR_X,
    CONE_COS,
    DEF_ENGAGE,
    DODGE_ANGLE,
    DODGE_DIST,
    DODGE_WIDTH,
    DODGE_X,
    FIELD_MARGIN,
    GOALIE_CLAMP,
    GOALIE_ENGAGE,
    GOALIE_INTERCEPT,
    GOALIE_LINE,
    GOALIE_LOOKAHEAD,
    GOALIE_RAMP,
    JAM_DIST,
    JAM_RADIUS,
    KICK_NOISE_COMP,
    KICK_RANGE,
    KICK_THRESHOLD,
    MATE_GAIN,
    MU1,
    MU2,
    MU3,
    MU4,
    MU5,
    MU6,
    OPP_GAIN,
    RAMP,
    RHO,
    ROBOT_SAFETY,
    ROBOT_SPHERE,
    SEC_BALL_SPHERE,
    SHOT_BLOCK_MARGIN,
    STUCK_PENALTY,
    STUCK_TIME,
    SUP_A,
    SUP_B,
    WALL_GAIN,
    WALL_SAFETY,
    WALL_SPHERE,
)

GOALIE, ATTACKER, DEFENDER, SECONDARY = 0, 1, 2, 3
ROLE_NAMES = ("goalie", "attacker", "defender", "support")
#: what MarketTeam writes in recordings' aux[k, 0]
TEAM_INFO = {"kind": "market", "roles": list(ROLE_NAMES)}

NMAX = 11  # robots per team
GRID = 1073741824.0  # 2^30: views are rounded to multiples of 2^-30 m
IGRID = 1.0 / GRID  # exact (a power of two)
MOVE_MIN = 0.003  # m per tick: a displacement this long gives a direction of motion
JUMP = 0.05  # m per tick: longer displacements are resets (formation, centre spot)
BALL_JUMP = 0.1
JAM_DECAY = 0.9  # per tick: the running mean of the ball's position
BALL_RADIUS_SHOT = 0.02

# -- fmem layout --
F_PRM = 0
F_OBS = MP.N_PARAMS  # one block per robot (local index kl)
O_BPX, O_BPY, O_BVX, O_BVY = 0, 1, 2, 3  # previous ball, estimated ball velocity (m/s)
O_BMX, O_BMY = 4, 5  # running mean of the ball's position (a jammed ball stays near it)
O_PREV = 6  # previous positions of the teammates, [NMAX, 2]
O_HEAD = O_PREV + 2 * NMAX  # directions of motion of the teammates, [NMAX, 2]
O_STILL = O_HEAD + 2 * NMAX  # ticks since each teammate last moved, [NMAX]
OBS = O_STILL + NMAX
F_TX = F_OBS + NMAX * OBS  # scratch: the team's positions (own frame, rounded), [NMAX, 2]
F_OX = F_TX + 2 * NMAX  # scratch: the opponents' positions, [NMAX, 2]
F_IV = F_OX + 2 * NMAX  # scratch: blocked intervals of the goal mouth, [NMAX, 2]
F_MEMO = F_IV + 2 * NMAX  # the view of this tick's last auction: ball, team, opponents
F_SIZE = F_MEMO + 2 + 4 * NMAX

# -- imem layout --
I_N = 0  # team size
I_KICKS, I_SHOTS, I_CLEARS = 1, 2, 3  # counters of this game
I_HAVE = 4  # per robot: 1 once it has a previous observation, [NMAX]
I_MEMO = 15  # the robot whose auction of this tick is in F_MEMO (-1: none)
I_MEMO_ATT, I_MEMO_DEF, I_MEMO_NOPP = 16, 17, 18  # its beliefs before it, its n_opps
I_MEMO_NO = 19  # 1: never reuse an auction (tests)
I_RECOMPUTED = 20  # auctions computed this game (the others reused an identical one)
I_OBS = 21  # one block per robot
B_ATT, B_DEF = 0, 1  # belief: current attacker / defender (local index, -1 none)
B_ROLE = 2  # the allocation this robot computed: role of each local index, [NMAX]
B_POINT = B_ROLE + NMAX  # support point (0: +n side, 1: -n side) of each, [NMAX]
OBSI = B_POINT + NMAX
I_SIZE = I_OBS + NMAX * OBSI


# -- small geometry (own frame, plain floats) ---------------------------------------------


@njit(cache=True)
def fast_atan2(y, x):
    """atan2 to about 1e-5 rad by a polynomial (Abramowitz & Stegun 4.4.49): pure IEEE
    arithmetic, so the same on every machine, and several times cheaper than fdlibm's."""
    ax = abs(x)
    ay = abs(y)
    if ax == 0.0 and ay == 0.0:
        return 0.0
    if ay > ax:
        z = ax / ay
    else:
        z = ay / ax
    z2 = z * z
    a = z * (0.9998660 + z2 * (-0.3302995 + z2 * (0.1801410 + z2 * (-0.0851330
                                                                        + z2 * 0.0208351))))
    if ay > ax:
        a = 0.5 * math.pi - a
    if x < 0.0:
        a = math.pi - a
    if y < 0.0:
        a = -a
    return a


@njit(cache=True)
def _q(x):
    """x on the 2^-30 m grid (so equal-up-to-rounding views become equal).  np.floor
    stays a float (math.floor makes an int, and the product a float again: two
    conversions more, for the same double while |x| < 2^23 m)."""
    return np.floor(x * GRID + 0.5) * IGRID


@njit(cache=True)
def _unit(x, y):
    d = math.sqrt(x * x + y * y)
    if d <= 0.0:
        return 1.0, 0.0
    return x / d, y / d


@njit(cache=True)
def _dist(dx, dy):
    return math.sqrt(dx * dx + dy * dy)


@njit(cache=True)
def _seg_dist2(px, py, ax, ay, bx, by):
    """Squared distance from point p to the segment a-b."""
    vx = bx - ax
    vy = by - ay
    wx = px - ax
    wy = py - ay
    vv = vx * vx + vy * vy
    t = 0.0
    if vv > 0.0:
        t = (wx * vx + wy * vy) / vv
        t = min(1.0, max(0.0, t))
    dx = wx - t * vx
    dy = wy - t * vy
    return dx * dx + dy * dy


@njit(cache=True)
def _rep_mag(d, sphere, safety):
    if d >= sphere:
        return 0.0
    if d <= safety:
        return 1.0
    return (sphere - d) / (sphere - safety)


@njit(cache=True)
def _clamp(v, lo, hi):
    return min(hi, max(lo, v))


@njit(cache=True)
def _attract(dx, dy, ramp):
    d = math.sqrt(dx * dx + dy * dy)
    if d <= 0.0:
        return 0.0, 0.0
    m = 1.0 if d >= ramp else d / ramp
    return m * dx / d, m * dy / d


@njit(cache=True)
def _univector(px, py, ux, uy):
    """Unit heading at p (relative to a point Q) that reaches Q moving along u: u turned by
    2 phi, phi the angle of p round Q from -u (the circle through p touching u's line at Q)."""
    d = math.sqrt(px * px + py * py)
    if d <= 0.0:
        return ux, uy
    rx = px / d
    ry = py / d
    c = -(ux * rx + uy * ry)
    s = -ux * ry + uy * rx
    c2 = c * c - s * s
    s2 = 2.0 * c * s
    return ux * c2 - uy * s2, ux * s2 + uy * c2


@njit(cache=True, inline="always")
def _approach(rx, ry, bx, by, ux, uy, fmem):
    """Unit field of the circular approach: robot at r, ball at b, aim direction u."""
    behind = fmem[F_PRM + BEHIND]
    pxx = bx - behind * ux
    pyy = by - behind * uy
    dx = bx - rx
    dy = by - ry
    d = math.sqrt(dx * dx + dy * dy)
    if d > fmem[F_PRM + APPROACH_RADIUS]:
        return _unit(pxx - rx, pyy - ry)
    if d <= 0.0:
        return ux, uy
    qx = -dx / d  # unit ball -> robot
    qy = -dy / d
    if -(ux * qx + uy * qy) >= fmem[F_PRM + CONE_COS]:
        return _univector(-dx, -dy, ux, uy)
    if (rx - pxx) * ux + (ry - pyy) * uy <= 0.0:  # behind P: curve in to P facing u
        return _univector(rx - pxx, ry - pyy, ux, uy)
    tx = qy  # clockwise tangent
    ty = -qx
    if tx * ux + ty * uy > 0.0:  # go round backwards, towards the point behind the ball
        tx = -tx
        ty = -ty
    cr = fmem[F_PRM + CIRCLE_RADIUS]
    e = _clamp((d - cr) / cr, -1.0, 1.0)
    fx = tx - e * qx
    fy = ty - e * qy
    return _unit(fx, fy)


@njit(cache=True, inline="always")
def _walls(x, y, L, W, GW, cxx, cyy, crr, fmem):
    sphere = fmem[F_PRM + WALL_SPHERE]
    safety = fmem[F_PRM + WALL_SAFETY]
    g = fmem[F_PRM + WALL_GAIN]
    fx = 0.0
    fy = 0.0
    if abs(y) >= GW:
        fx -= _rep_mag(L - x, sphere, safety)
        fx += _rep_mag(x + L, sphere, safety)
    fy -= _rep_mag(W - y, sphere, safety)
    fy += _rep_mag(y + W, sphere, safety)
    for i in range(4):
        cx = cxx if i < 2 else -cxx
        cy = cyy if i % 2 == 0 else -cyy
        dx = x - cx
        dy = y - cy
        dc2 = dx * dx + dy * dy
        if dc2 >= (crr + sphere) * (crr + sphere):
            continue
        dc = math.sqrt(dc2)
        gap = dc - crr
        if gap < sphere and dc > 0.0:
            m = _rep_mag(gap, sphere, safety)
            fx += m * dx / dc
            fy += m * dy / dc
    return g * fx, g * fy


@njit(cache=True, inline="always")
def _robots(fmem, kl, n, n_o, x, y, mate_gain, opp_gain):
    """Repulsion from the other robots (centres in the scratch views)."""
    sphere = fmem[F_PRM + ROBOT_SPHERE]
    safety = fmem[F_PRM + ROBOT_SAFETY]
    s2 = sphere * sphere
    fx = 0.0
    fy = 0.0
    if mate_gain > 0.0:
        for j in range(n):
            if j == kl:
                continue
            dx = x - fmem[F_TX + 2 * j]
            dy = y - fmem[F_TX + 2 * j + 1]
            d2 = dx * dx + dy * dy
            if 0.0 < d2 < s2:
                d = math.sqrt(d2)
                m = mate_gain * _rep_mag(d, sphere, safety) / d
                fx += m * dx
                fy += m * dy
    if opp_gain > 0.0:
        for j in range(n_o):
            dx = x - fmem[F_OX + 2 * j]
            dy = y - fmem[F_OX + 2 * j + 1]
            d2 = dx * dx + dy * dy
            if 0.0 < d2 < s2:
                d = math.sqrt(d2)
                m = opp_gain * _rep_mag(d, sphere, safety) / d
                fx += m * dx
                fy += m * dy
    return fx, fy


# -- the view ------------------------------------------------------------------------------


@njit(cache=True, inline="always")
def observe(st, ph, k, kl, n, s, fmem, mates, opps):
    """Fill the scratch views (team by local index, opponents in scene order) from robot
    k's sensors, in the team's own frame, rounded.  Returns (n_seen_mates, n_opps, bx, by)."""
    px, py = position(st, k)
    ox = s * px
    oy = s * py
    ebx, eby = ego_ball_xy(st, k)
    bx = _q(ox + s * ebx)
    by = _q(oy + s * eby)
    n_m, n_o = sense_robot_centres(st, ph, k, mates, opps)
    fmem[F_TX + 2 * kl] = _q(ox)
    fmem[F_TX + 2 * kl + 1] = _q(oy)
    for i in range(n_m):
        j = i if i < kl else i + 1
        fmem[F_TX + 2 * j] = _q(ox + s * mates[i, 0])
        fmem[F_TX + 2 * j + 1] = _q(oy + s * mates[i, 1])
    for i in range(n_o):
        fmem[F_OX + 2 * i] = _q(ox + s * opps[i, 0])
        fmem[F_OX + 2 * i + 1] = _q(oy + s * opps[i, 1])
    return n_m, n_o, bx, by


@njit(cache=True, inline="always")
def _track(fmem, imem, kl, n, bx, by, dt):
    """Update robot kl's estimates: ball velocity and the teammates' directions of motion."""
    o = F_OBS + kl * OBS
    if imem[I_HAVE + kl] == 0:
        imem[I_HAVE + kl] = 1
        fmem[o + O_BVX] = 0.0
        fmem[o + O_BVY] = 0.0
        fmem[o + O_BMX] = bx
        fmem[o + O_BMY] = by
        for j in range(n):
            fmem[o + O_HEAD + 2 * j] = 1.0
            fmem[o + O_HEAD + 2 * j + 1] = 0.0
    else:
        dx = bx - fmem[o + O_BPX]
        dy = by - fmem[o + O_BPY]
        if dx * dx + dy * dy > BALL_JUMP * BALL_JUMP:
            fmem[o + O_BVX] = 0.0
            fmem[o + O_BVY] = 0.0
            fmem[o + O_BMX] = bx
            fmem[o + O_BMY] = by
        else:
            fmem[o + O_BVX] = dx / dt
            fmem[o + O_BVY] = dy / dt
            fmem[o + O_BMX] = JAM_DECAY * fmem[o + O_BMX] + (1.0 - JAM_DECAY) * bx
            fmem[o + O_BMY] = JAM_DECAY * fmem[o + O_BMY] + (1.0 - JAM_DECAY) * by
        for j in range(n):
            mx = fmem[F_TX + 2 * j] - fmem[o + O_PREV + 2 * j]
            my = fmem[F_TX + 2 * j + 1] - fmem[o + O_PREV + 2 * j + 1]
            m2 = mx * mx + my * my
            if m2 > JUMP * JUMP:
                fmem[o + O_HEAD + 2 * j] = 1.0
                fmem[o + O_HEAD + 2 * j + 1] = 0.0
                fmem[o + O_STILL + j] = 0.0
            elif m2 >= MOVE_MIN * MOVE_MIN:
                m = math.sqrt(m2)
                fmem[o + O_HEAD + 2 * j] = mx / m
                fmem[o + O_HEAD + 2 * j + 1] = my / m
                fmem[o + O_STILL + j] = 0.0
            else:
                fmem[o + O_STILL + j] += 1.0
    fmem[o + O_BPX] = bx
    fmem[o + O_BPY] = by
    for j in range(n):
        fmem[o + O_PREV + 2 * j] = fmem[F_TX + 2 * j]
        fmem[o + O_PREV + 2 * j + 1] = fmem[F_TX + 2 * j + 1]


# -- the auction ---------------------------------------------------------------------------


@njit(cache=True)
def defence_point(fmem, bx, by, L, W):
    ex, ey = _unit(bx + L, by)
    rho = fmem[F_PRM + RHO]
    m = fmem[F_PRM + FIELD_MARGIN]
    dx = _clamp(-L + rho * ex, -L + m, 0.0)
    dy = _clamp(rho * ey, -W + m, W - m)
    return dx, dy


@njit(cache=True)
def support_point(fmem, bx, by, side_sign, L, W):
    """ball + a u + side_sign b n, u towards their goal centre, clamped inside the field."""
    ux, uy = _unit(L - bx, -by)
    a = fmem[F_PRM + SUP_A]
    b = fmem[F_PRM + SUP_B] * side_sign
    m = fmem[F_PRM + FIELD_MARGIN]
    return (_clamp(bx + a * ux - b * uy, -L + m, L - m),
            _clamp(by + a * uy + b * ux, -W + m, W - m))


@njit(cache=True)
def _near_segment(px, py, ax, ay, vx, vy, ivv, r2):
    """Is p within sqrt(r2) of the segment a -> a + v (ivv = 1 / |v|^2, 0 if v = 0)?"""
    wx = px - ax
    wy = py - ay
    t = min(1.0, max(0.0, (wx * vx + wy * vy) * ivv))
    dx = wx - t * vx
    dy = wy - t * vy
    return dx * dx + dy * dy < r2


@njit(cache=True, inline="always")
def _blocked(fmem, i, n, n_o, ax, ay, bx, by, r2):
    """How many robots (robot i excepted) are within sqrt(r2) of the segment a-b."""
    vx = bx - ax
    vy = by - ay
    vv = vx * vx + vy * vy
    ivv = 1.0 / vv if vv > 0.0 else 0.0
    c = 0
    for j in range(n):
        if j != i and _near_segment(fmem[F_TX + 2 * j], fmem[F_TX + 2 * j + 1], ax, ay,
                                    vx, vy, ivv, r2):
            c += 1
    for j in range(n_o):
        if _near_segment(fmem[F_OX + 2 * j], fmem[F_OX + 2 * j + 1], ax, ay, vx, vy, ivv, r2):
            c += 1
    return c


@njit(cache=True)
def fixed_roles(imem, kl, n):
    """Roles by player number (the first tick, or a robot that cannot see its team)."""
    b = I_OBS + kl * OBSI
    for j in range(n):
        imem[b + B_POINT + j] = 0
        if n == 1:
            imem[b + B_ROLE + j] = ATTACKER
        elif j == n - 1:
            imem[b + B_ROLE + j] = GOALIE
        elif j == 0:
            imem[b + B_ROLE + j] = ATTACKER
        elif j == 1:
            imem[b + B_ROLE + j] = DEFENDER
        else:
            imem[b + B_ROLE + j] = SECONDARY
            imem[b + B_POINT + j] = (j - 2) % 2


# a call, not inlined: it runs once a tick (the other robots reuse it); inlined, the
# robots' loop was slower (README, "Speed")
@njit(cache=True)
def auction(fmem, imem, kl, n, n_o, bx, by, L, W, v_max, omega_max, dt):
    """Robot kl's allocation of every role from its view; updates its beliefs."""
    b = I_OBS + kl * OBSI
    o = F_OBS + kl * OBS
    if n == 1:
        imem[b + B_ROLE] = ATTACKER
        imem[b + B_POINT] = 0
        imem[b + B_ATT] = 0
        imem[b + B_DEF] = -1
        return
    n_field = n - 1  # local n-1 is player 0, the goalie
    imem[b + B_ROLE + n - 1] = GOALIE
    imem[b + B_POINT + n - 1] = 0
    ux, uy = _unit(L - bx, -by)
    behind = fmem[F_PRM + BEHIND]
    sx = bx - behind * ux
    sy = by - behind * uy
    r = fmem[F_PRM + BLOCK_RADIUS]
    r2 = r * r
    att_prev = imem[b + B_ATT]
    best = -1
    best_cost = 0.0
    for i in range(n_field):
        px = fmem[F_TX + 2 * i]
        py = fmem[F_TX + 2 * i + 1]
        dx = sx - px
        dy = sy - py
        cost = fmem[F_PRM + MU1] * math.sqrt(dx * dx + dy * dy) / v_max
        hx = fmem[o + O_HEAD + 2 * i]
        hy = fmem[o + O_HEAD + 2 * i + 1]
        ang = fast_atan2(abs(hx * uy - hy * ux), hx * ux + hy * uy)
        cost += fmem[F_PRM + MU2] * ang / omega_max
        if fmem[F_PRM + MU3] > 0.0:
            cost += fmem[F_PRM + MU3] * _blocked(fmem, i, n, n_o, px, py, sx, sy, r2)
        if i == att_prev:
            if fmem[o + O_STILL + i] * dt >= fmem[F_PRM + STUCK_TIME]:
                cost += fmem[F_PRM + STUCK_PENALTY]  # stuck (in a crowd, say): let go
            else:
                cost -= fmem[F_PRM + MU4]
        if best < 0 or cost < best_cost:
            best = i
            best_cost = cost
    att = best
    imem[b + B_ROLE + att] = ATTACKER
    imem[b + B_POINT + att] = 0
    # the defender, among the rest
    ddx, ddy = defence_point(fmem, bx, by, L, W)
    def_prev = imem[b + B_DEF]
    best = -1
    for i in range(n_field):
        if i == att:
            continue
        dx = ddx - fmem[F_TX + 2 * i]
        dy = ddy - fmem[F_TX + 2 * i + 1]
        cost = fmem[F_PRM + MU5] * math.sqrt(dx * dx + dy * dy) / v_max
        if i == def_prev:
            cost -= fmem[F_PRM + MU6]
        if best < 0 or cost < best_cost:
            best = i
            best_cost = cost
    dfd = best
    if dfd >= 0:
        imem[b + B_ROLE + dfd] = DEFENDER
        imem[b + B_POINT + dfd] = 0
    # secondary attackers: the rest, matched to the support points
    q0x, q0y = support_point(fmem, bx, by, 1.0, L, W)
    q1x, q1y = support_point(fmem, bx, by, -1.0, L, W)
    r0 = -1
    r1 = -1
    n_rest = 0
    for i in range(n_field):
        if i in (att, dfd):
            continue
        imem[b + B_ROLE + i] = SECONDARY
        imem[b + B_POINT + i] = n_rest % 2  # more than two: alternate (greedy order)
        if n_rest == 0:
            r0 = i
        elif n_rest == 1:
            r1 = i
        n_rest += 1
    if n_rest == 1:
        d0 = _dist(fmem[F_TX + 2 * r0] - q0x, fmem[F_TX + 2 * r0 + 1] - q0y)
        d1 = _dist(fmem[F_TX + 2 * r0] - q1x, fmem[F_TX + 2 * r0 + 1] - q1y)
        imem[b + B_POINT + r0] = 1 if d1 < d0 else 0
    elif n_rest >= 2:
        a0x = fmem[F_TX + 2 * r0]
        a0y = fmem[F_TX + 2 * r0 + 1]
        a1x = fmem[F_TX + 2 * r1]
        a1y = fmem[F_TX + 2 * r1 + 1]
        straight = _dist(a0x - q0x, a0y - q0y) + _dist(a1x - q1x, a1y - q1y)
        crossed = _dist(a0x - q1x, a0y - q1y) + _dist(a1x - q0x, a1y - q0y)
        swap = crossed < straight
        imem[b + B_POINT + r0] = 1 if swap else 0
        imem[b + B_POINT + r1] = 0 if swap else 1
    imem[b + B_ATT] = att
    imem[b + B_DEF] = dfd


@njit(cache=True, inline="always")
def _remember(fmem, imem, kl, n, n_o, bx, by):
    """Keep robot kl's auction inputs (its view and its beliefs before the auction)."""
    b = I_OBS + kl * OBSI
    imem[I_MEMO] = kl
    imem[I_MEMO_ATT] = imem[b + B_ATT]
    imem[I_MEMO_DEF] = imem[b + B_DEF]
    imem[I_MEMO_NOPP] = n_o
    fmem[F_MEMO] = bx
    fmem[F_MEMO + 1] = by
    for i in range(2 * n):
        fmem[F_MEMO + 2 + i] = fmem[F_TX + i]
    for i in range(2 * n_o):
        fmem[F_MEMO + 2 + 2 * NMAX + i] = fmem[F_OX + i]


@njit(cache=True, inline="always")
def _reuse(fmem, imem, kl, n, n_o, bx, by):
    """An implementation shortcut, not a message: when robot kl's auction inputs (view,
    estimates and beliefs) are bit-identical to those of the robot that last ran the
    auction this tick, its result is the same function of the same numbers, so it is
    copied instead of recomputed.  Returns True when it copied."""
    m = imem[I_MEMO]
    if m < 0 or imem[I_MEMO_NO] != 0:
        return False
    b = I_OBS + kl * OBSI
    if (imem[b + B_ATT] != imem[I_MEMO_ATT] or imem[b + B_DEF] != imem[I_MEMO_DEF]
            or fmem[F_MEMO] != bx or fmem[F_MEMO + 1] != by or imem[I_MEMO_NOPP] != n_o):
        return False
    for i in range(2 * n):
        if fmem[F_MEMO + 2 + i] != fmem[F_TX + i]:
            return False
    for i in range(2 * n_o):
        if fmem[F_MEMO + 2 + 2 * NMAX + i] != fmem[F_OX + i]:
            return False
    om = F_OBS + m * OBS + O_HEAD
    ok = F_OBS + kl * OBS + O_HEAD
    for i in range(2 * n):
        if fmem[om + i] != fmem[ok + i]:
            return False
    bm = I_OBS + m * OBSI
    for j in range(n):
        imem[b + B_ROLE + j] = imem[bm + B_ROLE + j]
        imem[b + B_POINT + j] = imem[bm + B_POINT + j]
    imem[b + B_ATT] = imem[bm + B_ATT]
    imem[b + B_DEF] = imem[bm + B_DEF]
    return True


@njit(cache=True)
def _jammed(fmem, o, x, y, bx, by):
    """Is the ball jammed (within jam_dist of its running mean) and within jam_radius of
    the robot at (x, y)?  Then a supporter joins the attack to break the jam."""
    jr = fmem[F_PRM + JAM_RADIUS]
    if jr <= 0.0 or not _ball_jammed(fmem, o, bx, by):
        return False
    rx = bx - x
    ry = by - y
    return rx * rx + ry * ry < jr * jr


@njit(cache=True)
def _ball_jammed(fmem, o, bx, by):
    """Is the ball within jam_dist of its running mean position (it stays put)?"""
    jd = fmem[F_PRM + JAM_DIST]
    if jd <= 0.0:
        return False
    dx = bx - fmem[o + O_BMX]
    dy = by - fmem[o + O_BMY]
    return dx * dx + dy * dy < jd * jd


@njit(cache=True)
def _dodge(fmem, n_o, bx, by, ux, uy, jammed):
    """The aim direction u turned by dodge_angle away from the nearest opponent standing
    on it within dodge_dist ahead of the ball (within dodge_width of the line), when the
    ball is beyond dodge_x or jammed: pushing the ball straight into a robot only jams it."""
    best = fmem[F_PRM + DODGE_DIST]
    if best <= 0.0 or (bx <= fmem[F_PRM + DODGE_X] and not jammed):
        return ux, uy
    width = fmem[F_PRM + DODGE_WIDTH]
    side = 0.0
    found = False
    for j in range(n_o):
        wx = fmem[F_OX + 2 * j] - bx
        wy = fmem[F_OX + 2 * j + 1] - by
        t = wx * ux + wy * uy
        if 0.0 < t < best:
            lat = ux * wy - uy * wx  # > 0: the opponent is left of the line
            if abs(lat) < width:
                best = t
                side = lat
                found = True
    if not found:
        return ux, uy
    a = fmem[F_PRM + DODGE_ANGLE]
    if side > 0.0:
        a = -a
    sa, ca = sincos(a)
    return ux * ca - uy * sa, ux * sa + uy * ca


# -- shots ---------------------------------------------------------------------------------


@njit(cache=True)
def aim_point(fmem, n_o, bx, by, L, GW):
    """y on their goal line of the centre of the widest gap of the mouth (shrunk by
    aim_margin) not hidden by an opponent, as seen from the ball (0 if none is free)."""
    m = GW - fmem[F_PRM + AIM_MARGIN]
    if m <= 0.0:
        return 0.0
    span = L - bx
    if span <= 0.0:
        return _clamp(by, -m, m)
    rr = 0.06 + BALL_RADIUS_SHOT
    cnt = 0
    for j in range(n_o):
        dx = fmem[F_OX + 2 * j] - bx
        dy = fmem[F_OX + 2 * j + 1] - by
        if dx <= 0.0:
            continue
        d2 = dx * dx + dy * dy
        if d2 <= rr * rr:
            lo = -1e9
            hi = 1e9
        else:
            t = rr / math.sqrt(d2 - rr * rr)
            s0 = dy / dx
            den_lo = 1.0 + s0 * t
            den_hi = 1.0 - s0 * t
            lo = by + span * ((s0 - t) / den_lo) if den_lo > 0.0 else -1e9
            hi = by + span * ((s0 + t) / den_hi) if den_hi > 0.0 else 1e9
        if hi <= -m or lo >= m:
            continue
        # insertion by lo
        p = cnt
        while p > 0 and fmem[F_IV + 2 * (p - 1)] > lo:
            fmem[F_IV + 2 * p] = fmem[F_IV + 2 * (p - 1)]
            fmem[F_IV + 2 * p + 1] = fmem[F_IV + 2 * (p - 1) + 1]
            p -= 1
        fmem[F_IV + 2 * p] = lo
        fmem[F_IV + 2 * p + 1] = hi
        cnt += 1
    best_w = -1.0
    best_y = 0.0
    cur = -m
    for p in range(cnt):
        lo = fmem[F_IV + 2 * p]
        hi = fmem[F_IV + 2 * p + 1]
        if lo > cur:
            w = min(lo, m) - cur
            if w > best_w:
                best_w = w
                best_y = 0.5 * (cur + min(lo, m))
        cur = max(cur, hi)
        if cur >= m:
            break
    if cur < m and m - cur > best_w:
        best_w = m - cur
        best_y = 0.5 * (cur + m)
    if best_w <= 0.0:
        return 0.0
    return best_y


@njit(cache=True)
def shot_ok(fmem, n_o, bx, by, c, s, ay, L, GW):
    """Would a kick along the unit direction (c, s) from the ball score (unblocked,
    in range, within kick_threshold of the aim point (L, ay))?"""
    if c <= 0.0:
        return False
    span = L - bx
    if span <= 0.0:
        return False
    dist = span / c
    if dist > fmem[F_PRM + KICK_RANGE]:
        return False
    yc = by + span * s / c
    if abs(yc) >= GW - fmem[F_PRM + AIM_MARGIN]:
        return False
    ax, ay2 = _unit(span, ay - by)
    ct = c * ax + s * ay2
    if ct < math.cos(fmem[F_PRM + KICK_THRESHOLD]):
        return False
    rr = 0.06 + BALL_RADIUS_SHOT + fmem[F_PRM + SHOT_BLOCK_MARGIN]
    if rr > 0.0:
        ex = bx + dist * c
        ey = by + dist * s
        for j in range(n_o):
            if _seg_dist2(fmem[F_OX + 2 * j], fmem[F_OX + 2 * j + 1], bx, by, ex, ey) < rr * rr:
                return False
    return True


# -- the kernel ----------------------------------------------------------------------------


@njit(cache=True)
def reset_game(fmem, imem, n):
    imem[I_N] = n
    imem[I_KICKS] = 0
    imem[I_SHOTS] = 0
    imem[I_CLEARS] = 0
    imem[I_MEMO] = -1
    imem[I_RECOMPUTED] = 0
    for i in range(F_OBS, F_SIZE):  # estimates and scratch (the parameters stay)
        fmem[i] = 0.0
    for kl in range(NMAX):
        imem[I_HAVE + kl] = 0
        b = I_OBS + kl * OBSI
        imem[b + B_ATT] = -1
        imem[b + B_DEF] = -1
        for j in range(NMAX):
            imem[b + B_ROLE + j] = 0
            imem[b + B_POINT + j] = 0


@njit(cache=True)
def _command(st, k, s, fx, fy, cur):
    m = math.sqrt(fx * fx + fy * fy)
    if m <= 1e-12:
        st.commands[k, C_HEADING] = cur
        st.commands[k, C_SPEED] = 0.0
    else:
        st.commands[k, C_HEADING] = fast_atan2(s * fy, s * fx)
        st.commands[k, C_SPEED] = min(1.0, m)


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    n = stop - first
    if n <= 0:
        return
    tick0 = time_ms(st, ph) == 0
    if tick0 or imem[I_N] != n:
        reset_game(fmem, imem, n)
    imem[I_MEMO] = -1
    s = mirror_sign(ph, first)
    L = ph.half_length
    W = ph.half_width
    GW = ph.goal_half_width
    v_max = ph.max_speed
    omega_max = ph.max_turn / ph.dt
    for kl in range(n):
        k = first + kl
        n_m, n_o, bx, by = observe(st, ph, k, kl, n, s, fmem, mates, opps)
        b = I_OBS + kl * OBSI
        if tick0 or n_m < n - 1:
            fixed_roles(imem, kl, n)
        else:
            _track(fmem, imem, kl, n, bx, by, ph.dt)
            if n > 1 and kl == n - 1:
                pass  # the goalie's role is fixed: it needs no auction
            elif not _reuse(fmem, imem, kl, n, n_o, bx, by):
                _remember(fmem, imem, kl, n, n_o, bx, by)
                auction(fmem, imem, kl, n, n_o, bx, by, L, W, v_max, omega_max, ph.dt)
                imem[I_RECOMPUTED] += 1
        role = imem[b + B_ROLE + kl]
        aux[k, 0] = role
        aux[k, 1] = imem[b + B_POINT + kl]
        behave(st, ph, k, kl, n, n_o, s, role, imem[b + B_POINT + kl], bx, by, fmem, imem,
               L, W, GW)


@njit(cache=True, inline="always")
def behave(st, ph, k, kl, n, n_o, s, role, point, bx, by, fmem, imem, L, W, GW):
    x = fmem[F_TX + 2 * kl]
    y = fmem[F_TX + 2 * kl + 1]
    cur = heading(st, k)
    cxx = ph.corner_x
    cyy = ph.corner_y
    crr = ph.corner_radius
    ramp = fmem[F_PRM + RAMP]
    o = F_OBS + kl * OBS
    engage = False
    # every role but the holding goalie ends in one shared step: the repulsions from the
    # robots (gains mg, og) and walls added to its field, then the command (one copy of
    # that code, not three)
    fx = 0.0
    fy = 0.0
    mg = 0.0
    og = 0.0
    shared = False
    sec_sphere = False  # a secondary attacker keeps off the ball
    face = False  # a defender on its spot faces the ball
    if role == GOALIE:
        gdx = x - bx
        gdy = y - by
        if (gdx * gdx + gdy * gdy < fmem[F_PRM + GOALIE_ENGAGE] ** 2
                and bx < -L + 0.45):
            engage = True
        else:
            xg = -L + fmem[F_PRM + GOALIE_LINE]
            vx = fmem[o + O_BVX]
            vy = fmem[o + O_BVY]
            la = fmem[F_PRM + GOALIE_LOOKAHEAD]
            lx = bx + la * vx
            ly = by + la * vy
            if lx + L > 1e-6:
                y1 = ly * (xg + L) / (lx + L)
            else:
                y1 = ly
            yt = y1
            if vx < -0.02 and bx > xg:
                t = (xg - bx) / vx
                y2 = by + vy * t
                w = fmem[F_PRM + GOALIE_INTERCEPT]
                yt = w * y2 + (1.0 - w) * y1
            cl = fmem[F_PRM + GOALIE_CLAMP]
            yt = _clamp(yt, -cl, cl)
            fx, fy = _attract(xg - x, yt - y, fmem[F_PRM + GOALIE_RAMP])
            _command(st, k, s, fx, fy, cur)
    elif role == DEFENDER:
        ddx = x - bx
        ddy = y - by
        if ddx * ddx + ddy * ddy < fmem[F_PRM + DEF_ENGAGE] ** 2:
            engage = True
        else:
            tx, ty = defence_point(fmem, bx, by, L, W)
            fx, fy = _attract(tx - x, ty - y, ramp)
            mg = fmem[F_PRM + MATE_GAIN]
            og = fmem[F_PRM + OPP_GAIN]
            shared = True
            face = (tx - x) ** 2 + (ty - y) ** 2 < ramp * ramp
    elif role == SECONDARY and _jammed(fmem, o, x, y, bx, by):
        engage = True
    elif role == SECONDARY:
        tx, ty = support_point(fmem, bx, by, 1.0 if point == 0 else -1.0, L, W)
        fx, fy = _attract(tx - x, ty - y, ramp)
        mg = fmem[F_PRM + MATE_GAIN]
        og = fmem[F_PRM + OPP_GAIN]
        shared = True
        sec_sphere = True
    else:
        engage = True
    ay = 0.0
    if engage:
        ay = aim_point(fmem, n_o, bx, by, L, GW)
        ux, uy = _unit(L - bx, ay - by)
        ux, uy = _dodge(fmem, n_o, bx, by, ux, uy, _ball_jammed(fmem, o, bx, by))
        fx, fy = _approach(x, y, bx, by, ux, uy, fmem)
        og = fmem[F_PRM + ATT_OPP_GAIN]
        mg = fmem[F_PRM + MATE_GAIN] if role != GOALIE else 0.0
        shared = True
    if shared:
        rx, ry = _robots(fmem, kl, n, n_o, x, y, mg, og)
        wx, wy = _walls(x, y, L, W, GW, cxx, cyy, crr, fmem)
        fx += rx + wx
        fy += ry + wy
        sb = fmem[F_PRM + SEC_BALL_SPHERE]
        if sec_sphere and sb > 0.0:
            dx = x - bx
            dy = y - by
            d = math.sqrt(dx * dx + dy * dy)
            if 0.0 < d < sb:
                m = (sb - d) / sb / d
                fx += m * dx
                fy += m * dy
        _command(st, k, s, fx, fy, cur)
        if face:
            st.commands[k, C_HEADING] = fast_atan2(s * (by - y), s * (bx - x))
    # kicks
    if can_kick(st, ph, k):
        sn, c = sincos(cur + fmem[F_PRM + KICK_NOISE_COMP])
        c *= s
        sn *= s
        if not engage:
            ay = aim_point(fmem, n_o, bx, by, L, GW)
        kick = False
        if shot_ok(fmem, n_o, bx, by, c, sn, ay, L, GW):
            kick = True
            imem[I_SHOTS] += 1
        else:
            ex, ey = _unit(bx + L, by)
            away = c * ex + sn * ey > fmem[F_PRM + CLEAR_COS]
            if away and (role in (GOALIE, DEFENDER) or bx < fmem[F_PRM + CLEAR_X]):
                kick = True
                imem[I_CLEARS] += 1
        if kick:
            imem[I_KICKS] += 1
            st.commands[k, C_KICK] = 1.0
        else:
            st.commands[k, C_KICK] = 0.0
    else:
        st.commands[k, C_KICK] = 0.0


# -- Python side ---------------------------------------------------------------------------


def memory(params=None, cfg=None, side: int = 0):
    """(fmem, imem) for one game with a parameter vector (default: the package's)."""
    if cfg is not None:
        n = cfg.west_size if side == 0 else cfg.east_size
        if n > NMAX:
            raise ConfigError(f"MarketTeam supports at most {NMAX} robots a side, got {n}")
    v = MP.default_params() if params is None else MP.check_vector(params)
    fmem = np.zeros(F_SIZE)
    fmem[F_PRM:F_PRM + MP.N_PARAMS] = v
    imem = np.zeros(I_SIZE, np.int64)
    imem[I_N] = -1
    return fmem, imem


#: a parameter file named by this environment variable replaces the package's defaults
PARAMS_ENV = "ANTSOCCER_MARKET_PARAMS"


def make_memory(cfg, side: int, seed: int):
    """Registry hook: fresh beliefs and the package's default parameters, or those of the
    file named by ``$ANTSOCCER_MARKET_PARAMS`` (e.g. a ``antsoccer tune`` result)."""
    path = os.environ.get(PARAMS_ENV)
    return memory(MP.load(path) if path else None, cfg, side)


def allocation(imem, kl: int, n: int) -> list[int]:
    """Robot kl's last computed allocation: the role of each local index (tests, tools)."""
    b = I_OBS + kl * OBSI
    return [int(imem[b + B_ROLE + j]) for j in range(n)]
