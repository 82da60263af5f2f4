"""fdlibm's ``sincos`` and ``atan2`` over arrays, bit for bit, in a form the compiler
vectorises (SIMD lanes): the same doubles as :func:`~antsoccer.sim.fdlibm.sincos` and
:func:`~antsoccer.sim.fdlibm.atan2`, element by element.

Why: the physics turns and moves every robot each tick, and its sines, cosines and angles
were most of its cost, one robot at a time.  Those of all robots are independent of each
other, so they can be computed side by side.

How: each function has a *common* domain where fdlibm takes one path whose branches are
all simple enough to become selects (both sides computed, one kept), so the loop over the
elements has no branch and LLVM turns it into vector code.  An element outside that
domain gets the scalar function in a second, rarely taken, pass.  The common domains:

- ``sincos``: |x| < 7 (n = round(|x| 2/pi) <= 4), finite, and not within fdlibm's
  "cancellation" high words (x's high word that of a multiple of pi/2): there
  ``__ieee754_rem_pio2`` is one subtraction of n*pio2_1 and of n*pio2_1t.  For n = 1 this
  is the same arithmetic as fdlibm's special n = +-1 case (1 * pio2_1 is exact, and the
  negative case is the mirror image, IEEE rounding being symmetric).  For |x| <= pi/4 no
  reduction, and the kernels' y = 0 forms.
- ``atan2``: x and y finite and non-zero, x != 1, y's exponent at most 60 above x's
  (and, for x < 0, at most 60 below): there atan2 is atan(|y/x|) and a quadrant fix, and
  atan is its table-free form (:func:`~antsoccer.sim.fdlibm.atan`: the interval's
  constants by selects).

The arrays are float64[>= padded(n)]; an output must not be one of the inputs (the
second pass reads the inputs again); nothing is allocated.  tests/test_fdlibm_lanes.py
compares every element with StrictMath's vectors and the scalar functions.
"""

from __future__ import annotations

from numba.extending import register_jitable

from antsoccer.sim.fdlibm import (
    _ATAN_HI,
    _ATAN_LO,
    _C1,
    _C2,
    _C3,
    _C4,
    _C5,
    _C6,
    _INVPIO2,
    _PI,
    _PI_LO,
    _PIO2_1,
    _PIO2_1T,
    _S1,
    _S2,
    _S3,
    _S4,
    _S5,
    _S6,
    _atan_reduced,
    _from_words,
    _high_word,
    _to_bits,
    atan2,
    sincos,
)

_ATAN_HI1, _ATAN_HI2, _ATAN_HI3, _ATAN_HI4 = (float(v) for v in _ATAN_HI[1:])
_ATAN_LO1, _ATAN_LO2, _ATAN_LO3, _ATAN_LO4 = (float(v) for v in _ATAN_LO[1:])


@register_jitable
def padded(n):
    """n rounded up to a whole number of 8-double vectors: the vector pass computes the
    padding elements too (whatever they hold; the results are not used), so that no
    scalar remainder loop is needed."""
    return (n + 7) & ~7


@register_jitable
def _sincos_common(x):
    """True if :func:`sincos_lanes` computes sincos(x) in its vector pass."""
    ix = _high_word(x) & 0x7FFFFFFF
    # high words of pi/2, pi, 3pi/2, 2pi: fdlibm's quick cancellation test fails there
    return ix < 0x401C0000 and not (ix == 0x3FF921FB or ix == 0x400921FB
                                    or ix == 0x4012D97C or ix == 0x401921FB)


@register_jitable(error_model="numpy")
def sincos_lanes(x, s_out, c_out, n):
    """s_out[i], c_out[i] = sincos(x[i]) for i < n (``StrictMath.sin``, ``cos``); the
    arrays' length must be at least n rounded up to a multiple of 8 (:func:`padded`)."""
    for i in range(padded(n)):
        xi = x[i]
        hx = _high_word(xi)
        ix = hx & 0x7FFFFFFF
        small = ix <= 0x3FE921FB  # |x| ~<= pi/4: no reduction
        t = abs(xi)
        q = int(t * _INVPIO2 + 0.5)
        fn = float(q)
        r = t - fn * _PIO2_1
        w = fn * _PIO2_1T
        y0 = r - w
        y1 = (r - y0) - w
        neg = hx < 0
        q = -q if neg else q
        y0 = -y0 if neg else y0
        y1 = -y1 if neg else y1
        q = 0 if small else q
        y0 = xi if small else y0
        y1 = 0.0 if small else y1
        # __kernel_sin(y0, y1, iy) with iy = 0 exactly when not reduced
        iy = _high_word(y0) & 0x7FFFFFFF
        z = y0 * y0
        v = z * y0
        rs = _S2 + z * (_S3 + z * (_S4 + z * (_S5 + z * _S6)))
        ks_plain = y0 + v * (_S1 + z * rs)
        ks_tail = y0 - ((z * (0.5 * y1 - v * rs) - y1) - v * _S1)
        ks = ks_plain if small else ks_tail
        ks = y0 if iy < 0x3E400000 else ks
        # __kernel_cos(y0, y1)
        rc = z * (_C1 + z * (_C2 + z * (_C3 + z * (_C4 + z * (_C5 + z * _C6)))))
        qx = _from_words(iy - 0x00200000, 0)
        qx = 0.28125 if iy > 0x3FE90000 else qx
        qx = 0.0 if iy < 0x3FD33333 else qx
        kc = (1.0 - qx) - ((0.5 * z - qx) - (z * rc - y0 * y1))
        kc = 1.0 if iy < 0x3E400000 else kc
        odd = (q & 1) != 0
        sv = kc if odd else ks
        cv = ks if odd else kc
        s_out[i] = -sv if (q & 2) != 0 else sv
        c_out[i] = -cv if ((q + 1) & 2) != 0 else cv
    for i in range(n):
        if not _sincos_common(x[i]):
            s_out[i], c_out[i] = sincos(x[i])


@register_jitable
def _atan2_common(y, x):
    """True if :func:`atan2_lanes` computes atan2(y, x) in its vector pass."""
    hx = _high_word(x)
    ix = hx & 0x7FFFFFFF
    iy = _high_word(y) & 0x7FFFFFFF
    k = (iy - ix) >> 20
    return (ix < 0x7FF00000 and iy < 0x7FF00000 and x != 0.0 and y != 0.0 and x != 1.0
            and k <= 60 and (hx >= 0 or k >= -60))


@register_jitable(error_model="numpy")
def atan2_lanes(y, x, out, n):
    """out[i] = atan2(y[i], x[i]) for i < n (``StrictMath.atan2``); the arrays' length
    must be at least :func:`padded` (n)."""
    for i in range(padded(n)):
        yi = y[i]
        xi = x[i]
        a = abs(yi / xi)
        ia = _high_word(a) & 0x7FFFFFFF
        # atan(a): the interval's reduction constants and atanhi/atanlo, by selects
        ra = 1.0
        rb = 0.0
        hi = 0.0
        lo = 0.0
        ra = 2.0 if ia >= 0x3FDC0000 else ra
        rb = 1.0 if ia >= 0x3FDC0000 else rb
        hi = _ATAN_HI1 if ia >= 0x3FDC0000 else hi
        lo = _ATAN_LO1 if ia >= 0x3FDC0000 else lo
        ra = 1.0 if ia >= 0x3FE60000 else ra
        hi = _ATAN_HI2 if ia >= 0x3FE60000 else hi
        lo = _ATAN_LO2 if ia >= 0x3FE60000 else lo
        rb = 1.5 if ia >= 0x3FF30000 else rb
        hi = _ATAN_HI3 if ia >= 0x3FF30000 else hi
        lo = _ATAN_LO3 if ia >= 0x3FF30000 else lo
        ra = 0.0 if ia >= 0x40038000 else ra
        rb = 1.0 if ia >= 0x40038000 else rb
        hi = _ATAN_HI4 if ia >= 0x40038000 else hi
        lo = _ATAN_LO4 if ia >= 0x40038000 else lo
        z = _atan_reduced((ra * a - rb) / (ra + rb * a), hi, lo)
        z = a if ia < 0x3E200000 else z  # atan(a) rounds to a
        z = _PI - (z - _PI_LO) if _to_bits(xi) < 0 else z
        out[i] = -z if _to_bits(yi) < 0 else z
    for i in range(n):
        if not _atan2_common(y[i], x[i]):
            out[i] = atan2(y[i], x[i])
