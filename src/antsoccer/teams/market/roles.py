"""MarketTeam's auction: who is attacker, defender and secondary attacker, every tick, by
every field robot from its own view (``opponents.md`` 9).

- attacker: ``mu1 |P_i - S| / v_max + mu2 |theta_i - angle(goal - ball)| / omega_max
  + mu3 n_blocked_i - mu4 [i is the current attacker]``, with ``S = ball - behind *
  unit(goal - ball)``; a current attacker that has not moved for ``stuck_time`` (trapped
  in a crowd) bids ``+ stuck_penalty`` instead of its bonus.  ``n_blocked_i`` counts the
  robots within ``block_radius`` of robot i's path P_i -> S (the spec's
  ``n_blocked(ball -> goal)`` is the same for every bidder, so it could never change the
  result); ``theta_i`` is robot i's direction of motion as everyone sees it
  (:mod:`~antsoccer.teams.market.view`);
- defender, among the rest: ``mu5 |P_i - D| / v_max - mu6 [i is the current defender]``,
  ``D = own goal + rho * unit(ball - own goal)`` kept inside its own half and the field;
- the remaining two are secondary attackers, matched to the support points
  ``ball + a u +- b n`` by least total distance.

Lowest cost wins, ties to the lower player number; the goalie (player 0, the last local
index) needs no auction.  Each robot remembers its own belief of the current attacker and
defender (the hysteresis) in ``imem``.  On the first tick the sensors show no robots, so
the roles come from the player numbers (:func:`fixed_roles`: 1 attacker, 2 defender, 3-4
secondary).  A robot whose inputs (view, estimates and beliefs) are bit-identical to those
of the robot that last ran the auction in this tick copies that result instead of
recomputing it (:func:`reuse`: the same function of the same numbers, four times cheaper;
``imem[I_MEMO_NO] = 1`` turns the shortcut off).
"""

from __future__ import annotations

import math

from numba import njit

from antsoccer.behaviors.fields import unit
from antsoccer.teams.market.geometry import clamp, dist, fast_atan2, near_segment
from antsoccer.teams.market.layout import (
    ATTACKER,
    B_ATT,
    B_DEF,
    B_POINT,
    B_ROLE,
    DEFENDER,
    F_MEMO,
    F_OBS,
    F_OX,
    F_PRM,
    F_TX,
    GOALIE,
    I_MEMO,
    I_MEMO_ATT,
    I_MEMO_DEF,
    I_MEMO_NO,
    I_MEMO_NOPP,
    I_OBS,
    NMAX,
    O_HEAD,
    O_STILL,
    OBS,
    OBSI,
    SECONDARY,
)
from antsoccer.teams.market.params import (
    BEHIND,
    BLOCK_RADIUS,
    FIELD_MARGIN,
    MU1,
    MU2,
    MU3,
    MU4,
    MU5,
    MU6,
    RHO,
    STUCK_PENALTY,
    STUCK_TIME,
    SUP_A,
    SUP_B,
)


@njit(cache=True)
def defence_point(fmem, bx, by, L, W):
    ex, ey = unit(bx + L, by)
    rho = fmem[F_PRM + RHO]
    m = fmem[F_PRM + FIELD_MARGIN]
    dx = clamp(-L + rho * ex, -L + m, 0.0)
    dy = clamp(rho * ey, -W + m, W - m)
    return dx, dy


@njit(cache=True)
def support_point(fmem, bx, by, side_sign, L, W):
    """ball + a u + side_sign b n, u towards their goal centre, clamped inside the field."""
    ux, uy = unit(L - bx, -by)
    a = fmem[F_PRM + SUP_A]
    b = fmem[F_PRM + SUP_B] * side_sign
    m = fmem[F_PRM + FIELD_MARGIN]
    return (clamp(bx + a * ux - b * uy, -L + m, L - m),
            clamp(by + a * uy + b * ux, -W + m, W - m))


@njit(cache=True, inline="always")
def _blocked(fmem, i, n, n_o, ax, ay, bx, by, r2):
    """How many robots (robot i excepted) are within sqrt(r2) of the segment a-b."""
    vx = bx - ax
    vy = by - ay
    vv = vx * vx + vy * vy
    ivv = 1.0 / vv if vv > 0.0 else 0.0
    c = 0
    for j in range(n):
        if j != i and near_segment(fmem[F_TX + 2 * j], fmem[F_TX + 2 * j + 1], ax, ay,
                                    vx, vy, ivv, r2):
            c += 1
    for j in range(n_o):
        if near_segment(fmem[F_OX + 2 * j], fmem[F_OX + 2 * j + 1], ax, ay, vx, vy, ivv, r2):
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
# robots' loop was slower (docs/performance.md)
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
    ux, uy = unit(L - bx, -by)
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
        d0 = dist(fmem[F_TX + 2 * r0] - q0x, fmem[F_TX + 2 * r0 + 1] - q0y)
        d1 = dist(fmem[F_TX + 2 * r0] - q1x, fmem[F_TX + 2 * r0 + 1] - q1y)
        imem[b + B_POINT + r0] = 1 if d1 < d0 else 0
    elif n_rest >= 2:
        a0x = fmem[F_TX + 2 * r0]
        a0y = fmem[F_TX + 2 * r0 + 1]
        a1x = fmem[F_TX + 2 * r1]
        a1y = fmem[F_TX + 2 * r1 + 1]
        straight = dist(a0x - q0x, a0y - q0y) + dist(a1x - q1x, a1y - q1y)
        crossed = dist(a0x - q1x, a0y - q1y) + dist(a1x - q0x, a1y - q0y)
        swap = crossed < straight
        imem[b + B_POINT + r0] = 1 if swap else 0
        imem[b + B_POINT + r1] = 0 if swap else 1
    imem[b + B_ATT] = att
    imem[b + B_DEF] = dfd


@njit(cache=True, inline="always")
def remember(fmem, imem, kl, n, n_o, bx, by):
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
def reuse(fmem, imem, kl, n, n_o, bx, by):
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
