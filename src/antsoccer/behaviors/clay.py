"""TeamBots' Clay motor schemas as compiled force-field functions (``opponents.md`` 4.2, 7).

Vectors are TeamBots 4-tuples ``(x, y, r, t)`` (m, rad; see :mod:`antsoccer.sim.vec`),
egocentric in global axes; lists of vectors are ``float64[N, 4]`` arrays with a count.
Every function is ``register_jitable``: callable from plain Python and from ``@njit``
team kernels, and allocation-free.

Each schema reproduces the original operation by operation, because exact replays
depend on it:

- every schema's output is rebuilt from its components (``new Vec2(x, y)``: r by sqrt,
  t by atan2), as Clay nodes return;
- rescaling uses the original ``Vec2.setr`` (:func:`jsetr`): for a negative length the
  components are ``m*cos(t), m*sin(t)`` and only then is t turned by pi;
- :func:`avoid`'s cap: a sum longer than 1 is rescaled to the *largest single* term's
  magnitude (it can shrink: two teammates at 0.6 each in the same direction give 0.6),
  and a teammate inside the safety radius weighs ``HUGE``, the float32 literal
  ``99999999999999f`` widened to double (1.00000000376832e14).

Clay's per-timestamp caches are not modelled here (they only matter at time 0, where
every node returns its initial value (1, 0); the teams handle that).
"""

from __future__ import annotations

import numpy as np
from numba.extending import register_jitable

from antsoccer.sim.fdlibm import sincos
from antsoccer.sim.vec import (
    PI,
    best_turn,
    clip_rad,
    normalize_rad,
    setr_xy,
    sett,
    vadd,
    vec,
)

#: TeamBots ``Units.HUGE``: the float literal 99999999999999f, widened to double.
HUGE = float(np.float32(99999999999999.0))

#: Clay's initial vector value, (1, 0): what every node returns at time 0.
INITIAL = (1.0, 0.0, 1.0, 0.0)
ZERO = (0.0, 0.0, 0.0, 0.0)


@register_jitable
def jsetr(v, m):
    """The original ``Vec2.setr(m)``: x = m*cos t, y = m*sin t; if m < 0, t += pi and r = -m."""
    t = v[3]
    s, c = sincos(t)
    x = m * c
    y = m * s
    if m < 0.0:
        return (x, y, -m, clip_rad(t + PI))
    return (x, y, m, t)


@register_jitable
def rebuild(v):
    """``new Vec2(v.x, v.y)``: r and t re-derived from the components."""
    return vec(v[0], v[1])


@register_jitable
def linear_attraction(v, cz, dz):
    """``v_LinearAttraction_v``: v rescaled to 0 inside dz, (|v|-dz)/(cz-dz) inside cz, else 1.

    With cz = dz = 0 neither test can pass, so the result is the unit vector along v.
    """
    r = v[2]
    if r < dz:
        mag = 0.0
    elif r < cz:
        mag = (r - dz) / (cz - dz)
    else:
        mag = 1.0
    return rebuild(jsetr(v, mag))


@register_jitable
def avoid(obs, n, sphere, safety):
    """``v_Avoid_va`` over the first n rows of obs (surface vectors, in list order).

    Each obstacle pushes directly away with magnitude HUGE inside ``safety``,
    (sphere - |o|)/(sphere - safety) inside ``sphere``, else 0; the pushes are summed,
    and a sum longer than 1 is rescaled to the largest single magnitude.
    """
    acc = ZERO
    max_mag = 0.0
    for i in range(n):
        o = (obs[i, 0], obs[i, 1], obs[i, 2], obs[i, 3])
        r = o[2]
        if r < safety:
            m = -1.0 * HUGE
        elif r < sphere:
            m = -1.0 * (sphere - r) / (sphere - safety)
        else:
            m = 0.0
        o = jsetr(o, m)
        if abs(m) > max_mag:
            max_mag = abs(m)
        acc = vadd(acc, o)
    if acc[2] > 1.0:
        acc = jsetr(acc, max_mag)
    return rebuild(acc)


@register_jitable
def _swirl_one(o, ref_t, sphere, safety):
    """(passes the +-90 degree gate?, swirl vector) of one obstacle."""
    delta = -best_turn(ref_t, o[3])
    if not abs(delta) < PI / 2:
        return False, ZERO
    # negative delta: the obstacle is CCW of the reference, swirl clockwise; 0 goes CCW
    o = sett(o, o[3] - PI / 2) if delta < 0.0 else sett(o, o[3] + PI / 2)
    r = o[2]
    if r < safety:
        m = 1.0
    elif r < sphere:
        m = (sphere - r) / (sphere - safety)
    else:
        m = 0.0
    return True, jsetr(o, m)


@register_jitable
def swirl_vv(o, ref, sphere, safety):
    """``v_Swirl_vv``: swirl round one obstacle o, on the side away from the reference.

    delta = -bestTurn(bearing(ref), bearing(o)); if |delta| < pi/2 the result points along
    bearing(o) -+ pi/2 (clockwise when delta < 0, else counter-clockwise) with magnitude 1
    inside ``safety``, (sphere - |o|)/(sphere - safety) inside ``sphere``, else 0;
    otherwise it is the zero vector.
    """
    ok, s = _swirl_one(o, ref[3], sphere, safety)
    if not ok:
        return rebuild(ZERO)
    return rebuild(vadd(ZERO, s))


@register_jitable
def swirl_vav(obs, n, ref, sphere, safety):
    """``v_Swirl_vav``: the swirls of every obstacle that passes the gate, summed, and the
    sum then (unconditionally) set to the largest single magnitude; zero if none passes."""
    acc = ZERO
    max_mag = 0.0
    for i in range(n):
        ok, s = _swirl_one((obs[i, 0], obs[i, 1], obs[i, 2], obs[i, 3]), ref[3], sphere, safety)
        if ok:
            if s[2] > max_mag:
                max_mag = s[2]
            acc = vadd(acc, s)
    return rebuild(jsetr(acc, max_mag))


@register_jitable
def closest_va(obs, n):
    """``v_Closest_va``: a copy of the shortest of the first n rows (first wins ties), or zero."""
    best = -1
    best_r = 0.0
    for i in range(n):
        if best < 0 or obs[i, 2] < best_r:
            best = i
            best_r = obs[i, 2]
    if best < 0:
        return ZERO
    return (obs[best, 0], obs[best, 1], obs[best, 2], obs[best, 3])


@register_jitable
def average_va(obs, n):
    """``v_Average_va``: the component-wise mean of the first n rows (sum, then / n), or zero."""
    if n == 0:
        return ZERO
    sx = 0.0
    sy = 0.0
    for i in range(n):
        sx += obs[i, 0]
        sy += obs[i, 1]
    return vec(sx / n, sy / n)


@register_jitable
def average_vv(a, b):
    """``v_Average_vv``: (a + b) rescaled to half its length (SchemaDemo's halfway point)."""
    s = vadd(a, b)
    return rebuild(jsetr(s, s[2] * 0.5))


@register_jitable
def weighted_add(acc, w, v):
    """One term of ``v_StaticWeightedSum_va``: acc + v rescaled to w*|v| (no normalisation)."""
    return vadd(acc, jsetr(v, v[2] * w))


@register_jitable
def weighted_sum2(w0, v0, w1, v1):
    """``v_StaticWeightedSum_va`` of two schemas."""
    return rebuild(weighted_add(weighted_add(ZERO, w0, v0), w1, v1))


@register_jitable
def weighted_sum3(w0, v0, w1, v1, w2, v2):
    """``v_StaticWeightedSum_va`` of three schemas."""
    return rebuild(weighted_add(weighted_add(weighted_add(ZERO, w0, v0), w1, v1), w2, v2))


# -- lean variants for hot team code -----------------------------------------------------
# The same results as the functions above, bit for bit, with the atan2/sincos calls whose
# results are never read left out.  Two facts make the omissions exact:
# - an accumulator that starts at ZERO never holds a -0.0 component (x + y is -0.0 only
#   when both are), so adding a term of length 0, whose components are +-0.0, changes
#   nothing: not its components, nor its length, nor (re-derived or kept) its angle;
# - an intermediate sum's angle is never read when the sum is rebuilt afterwards.

#: ``rebuild(ZERO)``: the zero vector with angle atan2(0, 0).
REBUILT_ZERO = rebuild(ZERO)


@register_jitable
def weighted_add_xy(ax, ay, w, v):
    """The components of :func:`weighted_add` (acc, w, v) for acc = (ax, ay) started at
    ZERO; a term of length 0 is skipped (see above; v's angle is finite)."""
    m = v[2] * w
    if m == 0.0:
        return ax, ay
    x, y = setr_xy(v[3], m)  # jsetr: m*cos t, m*sin t for either sign of m
    return ax + x, ay + y


# -- reusing a sine and cosine -------------------------------------------------------------
# Clay rebuilds every output from its components, r*cos t and r*sin t, by atan2: most of
# the time (about 85 % here) the rebuilt angle is t again, bit for bit, and its sine and
# cosine, which the next rescaling needs, are the ones already computed.


@register_jitable
def sincos_as(t, t0, s0, c0):
    """sincos(t), given (s0, c0) = sincos(t0): reused when t is t0 (not for zeros, whose
    sign ``==`` does not see)."""
    if t == t0 and t != 0.0:
        return s0, c0
    return sincos(t)


@register_jitable
def unit_along_sc(v, t0, s0, c0):
    """(``linear_attraction(v, 0, 0)``, sin, cos of v's angle), given sincos(t0)."""
    s, c = sincos_as(v[3], t0, s0, c0)
    return vec(1.0 * c, 1.0 * s), s, c


@register_jitable
def weighted_add_sc(ax, ay, w, v, t0, s0, c0):
    """:func:`weighted_add_xy` given (s0, c0) = sincos(t0), reused when v's angle is t0."""
    m = v[2] * w
    if m == 0.0:
        return ax, ay
    s, c = sincos_as(v[3], t0, s0, c0)
    return ax + m * c, ay + m * s


@register_jitable
def swirl_vv_sc(o, ref_t, sphere, safety):
    """(:func:`swirl_vv` of obstacle o for a reference of angle ref_t, t, sin t, cos t),
    bit for bit, with t the angle it was built along: one sincos instead of two (sett's
    components are replaced by jsetr's) and none for a zero result (0.0 + -0.0 = +0.0,
    so any zero-length swirl rebuilds to REBUILT_ZERO; t is nan then)."""
    delta = -best_turn(ref_t, o[3])
    if not abs(delta) < PI / 2:
        return REBUILT_ZERO, np.nan, 0.0, 0.0
    ang = normalize_rad(o[3] - PI / 2) if delta < 0.0 else normalize_rad(o[3] + PI / 2)
    r = o[2]
    if r < safety:
        m = 1.0
    elif r < sphere:
        m = (sphere - r) / (sphere - safety)
    else:
        m = 0.0
    if m == 0.0:
        return REBUILT_ZERO, np.nan, 0.0, 0.0
    s, c = sincos(ang)
    return vec(0.0 + m * c, 0.0 + m * s), ang, s, c
