"""Where MarketTeam aims: the widest free gap of the goal mouth, a dodge round an opponent
in front of the ball, jams, and whether a kick along the current heading would score.

- :func:`aim_point`: the centre of the widest gap of their goal mouth (shrunk by
  ``aim_margin``) not hidden by an opponent, as seen from the ball;
- :func:`dodge`: the aim direction turned by ``dodge_angle`` away from an opponent standing
  on that line just ahead of the ball, when the ball is beyond ``dodge_x`` or jammed;
- :func:`ball_jammed` / :func:`jammed`: the ball within ``jam_dist`` of its running mean
  position (pushed from all sides, it stays put), and a robot within ``jam_radius`` of it;
- :func:`shot_ok`: a kick along a direction goes into the mouth within ``kick_threshold``
  of the aim, the goal line is within ``kick_range`` and no opponent is on the ball's path.
"""

from __future__ import annotations

import math

from numba import njit

from antsoccer.behaviors.fields import unit
from antsoccer.sim.fdlibm import sincos
from antsoccer.teams.market.geometry import clamp, seg_dist2
from antsoccer.teams.market.layout import BALL_RADIUS_SHOT, F_IV, F_OX, F_PRM, O_BMX, O_BMY
from antsoccer.teams.market.params import (
    AIM_MARGIN,
    DODGE_ANGLE,
    DODGE_DIST,
    DODGE_WIDTH,
    DODGE_X,
    JAM_DIST,
    JAM_RADIUS,
    KICK_RANGE,
    KICK_THRESHOLD,
    SHOT_BLOCK_MARGIN,
)


@njit(cache=True)
def jammed(fmem, o, x, y, bx, by):
    """Is the ball jammed (within jam_dist of its running mean) and within jam_radius of
    the robot at (x, y)?  Then a supporter joins the attack to break the jam."""
    jr = fmem[F_PRM + JAM_RADIUS]
    if jr <= 0.0 or not ball_jammed(fmem, o, bx, by):
        return False
    rx = bx - x
    ry = by - y
    return rx * rx + ry * ry < jr * jr


@njit(cache=True)
def ball_jammed(fmem, o, bx, by):
    """Is the ball within jam_dist of its running mean position (it stays put)?"""
    jd = fmem[F_PRM + JAM_DIST]
    if jd <= 0.0:
        return False
    dx = bx - fmem[o + O_BMX]
    dy = by - fmem[o + O_BMY]
    return dx * dx + dy * dy < jd * jd


@njit(cache=True)
def dodge(fmem, n_o, bx, by, ux, uy, jammed):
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


@njit(cache=True)
def aim_point(fmem, n_o, bx, by, L, GW):
    """y on their goal line of the centre of the widest gap of the mouth (shrunk by
    aim_margin) not hidden by an opponent, as seen from the ball (0 if none is free)."""
    m = GW - fmem[F_PRM + AIM_MARGIN]
    if m <= 0.0:
        return 0.0
    span = L - bx
    if span <= 0.0:
        return clamp(by, -m, m)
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
    ax, ay2 = unit(span, ay - by)
    ct = c * ax + s * ay2
    if ct < math.cos(fmem[F_PRM + KICK_THRESHOLD]):
        return False
    rr = 0.06 + BALL_RADIUS_SHOT + fmem[F_PRM + SHOT_BLOCK_MARGIN]
    if rr > 0.0:
        ex = bx + dist * c
        ey = by + dist * s
        for j in range(n_o):
            if seg_dist2(fmem[F_OX + 2 * j], fmem[F_OX + 2 * j + 1], bx, by, ex, ey) < rr * rr:
                return False
    return True
