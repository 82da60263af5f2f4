"""TeamBots vector semantics as pure functions on 4-tuples ``(x, y, r, t)``.

The original stores every vector in both Cartesian and polar form and re-derives one
from the other in specific ways (``shared/spec/opponents.md`` section 1.2); exact
replays depend on doing the same.  These functions return new tuples (no allocation in
compiled code) and are usable from plain Python and from numba ``@njit`` code alike.
Angles in radians, lengths in metres.
"""

from __future__ import annotations

import math

from numba.extending import register_jitable

from antsoccer.sim.fdlibm import atan2, sincos

PI = math.pi
TWO_PI = 2.0 * math.pi
#: Squared lengths a, b with a * CLEAR < b have square roots (and hypot values) in the
#: same strict order, and a > r * r * CLEAR has sqrt(a) >= r: the margin is far above the
#: few ulps of rounding in a square, a square root or hypot.  Pre-tests on squares skip
#: roots (and hypot calls) whose outcome they already know, and change no result.
CLEAR = 1.0 + 1e-9


@register_jitable
def clip_rad(a):
    """Angle to [0, 2pi) (TeamBots ``ClipRad``)."""
    while a >= TWO_PI:
        a -= TWO_PI
    while a < 0.0:
        a += TWO_PI
    return a


@register_jitable
def normalize_rad(a):
    """Angle to [0, 2pi]: "while above 2pi subtract 2pi, while below 0 add 2pi"."""
    while a > TWO_PI:
        a -= TWO_PI
    while a < 0.0:
        a += TWO_PI
    return a


@register_jitable
def wrap_pi(a):
    """Angle to [-pi, pi]: while above pi subtract 2pi, while below -pi add 2pi."""
    while a > PI:
        a -= TWO_PI
    while a < -PI:
        a += TWO_PI
    return a


@register_jitable
def best_turn(a, b):
    """Signed shortest turn from heading ``a`` to heading ``b``, in [-pi, pi] (``BestTurnRad``)."""
    rot = clip_rad(b) - clip_rad(a)
    if rot > PI:
        rot -= TWO_PI
    elif rot < -PI:
        rot += TWO_PI
    return rot


@register_jitable
def vec(x, y):
    """A vector from its components: r by sqrt, t by atan2 (atan2(0, 0) = 0)."""
    return (x, y, math.sqrt(x * x + y * y), atan2(y, x))


@register_jitable
def _rederive(x, y, old_t):
    r = math.sqrt(x * x + y * y)
    t = atan2(y, x) if r > 0.0 else old_t
    return (x, y, r, t)


@register_jitable
def vadd(a, b):
    """a + b; the angle is re-derived only when the result is not zero."""
    return _rederive(a[0] + b[0], a[1] + b[1], a[3])


@register_jitable
def vsub(a, b):
    """a - b; the angle is re-derived only when the result is not zero."""
    return _rederive(a[0] - b[0], a[1] - b[1], a[3])



@register_jitable
def setx(a, x):
    return _rederive(x, a[1], a[3])


@register_jitable
def sety(a, y):
    return _rederive(a[0], y, a[3])


@register_jitable
def setr(a, m):
    """Rescale to length m along the stored angle; a negative m flips the direction.

    As the original: the components are m*cos(t), m*sin(t) with m as given, and only then
    is a negative length turned into a flipped angle (t + pi, clipped) and a positive r.
    """
    t = a[3]
    s, c = sincos(t)
    x = m * c
    y = m * s
    if m < 0.0:
        return (x, y, -m, clip_rad(t + PI))
    return (x, y, m, t)


@register_jitable
def sett(a, ang):
    """Turn to angle ``ang`` (normalised to [0, 2pi]) keeping the length."""
    ang = normalize_rad(ang)
    r = a[2]
    s, c = sincos(ang)
    return (r * c, r * s, r, ang)


@register_jitable
def unit(a):
    """``a`` rescaled to length 1 with ``setr``."""
    return setr(a, 1.0)



# -- lean helpers for hot team code ------------------------------------------------------
# The functions above re-derive a vector's angle by atan2 after every change, as TeamBots
# does.  Where a team provably never reads an angle, it may use these instead: they give
# the same components and lengths (the same float operations in the same order) and leave
# the angle out, or compute it only when asked.


@register_jitable
def vlen(x, y):
    """The length every function above gives the vector (x, y) (``vec``'s r)."""
    return math.sqrt(x * x + y * y)



@register_jitable
def setr_xy(t, m):
    """Components of ``setr(a, m)`` for a of angle t (both branches give m*cos t, m*sin t)."""
    s, c = sincos(t)
    return m * c, m * s


@register_jitable
def sett_t(ang):
    """Angle of ``sett(a, ang)`` (its only part that depends on nothing but ang)."""
    return normalize_rad(ang)
