"""Small geometry of MarketTeam's own frame (plain floats, every function compiled).

Trigonometry is fdlibm's (:mod:`antsoccer.sim.fdlibm`) or the polynomial
:func:`fast_atan2`: plain IEEE arithmetic, so games are the same on every machine.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from antsoccer.teams.market.layout import GRID, IGRID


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
def on_grid(x):
    """x on the 2^-30 m grid (so equal-up-to-rounding views become equal).  np.floor
    stays a float (math.floor makes an int, and the product a float again: two
    conversions more, for the same double while |x| < 2^23 m)."""
    return np.floor(x * GRID + 0.5) * IGRID


@njit(cache=True)
def dist(dx, dy):
    return math.sqrt(dx * dx + dy * dy)


@njit(cache=True)
def clamp(v, lo, hi):
    return min(hi, max(lo, v))


@njit(cache=True)
def seg_dist2(px, py, ax, ay, bx, by):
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
def near_segment(px, py, ax, ay, vx, vy, ivv, r2):
    """Is p within sqrt(r2) of the segment a -> a + v (ivv = 1 / |v|^2, 0 if v = 0)?"""
    wx = px - ax
    wy = py - ay
    t = min(1.0, max(0.0, (wx * vx + wy * vy) * ivv))
    dx = wx - t * vx
    dy = wy - t * vy
    return dx * dx + dy * dy < r2
