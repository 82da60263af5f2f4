"""fdlibm's ``sin``, ``cos``, ``atan``, ``atan2``, ``asin`` and ``acos``, bit for bit
(``java.lang.StrictMath``).

Why: bit-exact replays of TeamBots games need fdlibm.  TeamBots is Java, and Java's
``StrictMath`` is defined as fdlibm (Sun's freely distributable math library).  The C
library behind ``math.sin`` and numba's ``math.sin`` is more accurate and therefore differs
from fdlibm in the last bit on a few percent of arguments; robot soccer is chaotic, so one
such bit is enough for a replayed game to part ways with the recording after a few hundred
ticks.

This is a port of the fdlibm 5.3 algorithms (``__ieee754_rem_pio2``, ``__kernel_rem_pio2``,
``__kernel_sin``, ``__kernel_cos``, ``atan``, ``__ieee754_atan2``, ``__ieee754_asin``,
``__ieee754_acos``): the same constants and
plain IEEE double arithmetic in the same operation order (no fastmath, no fused multiply-add;
numba does not contract ``a*b + c`` unless asked to).  In a few places a chain of branches is
replaced by a table or a select that computes exactly the same double (each is explained
where it is done); that keeps the compiled code free of hard-to-predict branches.

Every function is plain Python decorated with ``register_jitable``: called from Python it
runs as ordinary (slow, readable) Python, as the reference simulator does; called from
``@njit`` code it is compiled with the caller.  Word access (fdlibm's ``__HI``/``__LO``)
uses ``struct`` in Python and, in compiled code, an LLVM bitcast between float64 and int64,
so the common path allocates nothing.  Only arguments beyond ``2**19 * pi/2`` in magnitude
take ``_kernel_rem_pio2``, which uses small scratch arrays.

C's 32-bit words are held in Python or int64 integers: ``_high_word`` is the signed high
word, ``_low_word`` the unsigned low word, and the C idioms that rely on 32-bit wrap-around
(``(lx | -lx) >> 31`` for "lx != 0" and friends) are written as the equivalent comparisons.
"""

from __future__ import annotations

import math
import struct

import numpy as np
from llvmlite import ir
from numba import types
from numba.extending import intrinsic, lower_builtin, overload, register_jitable, type_callable

__all__ = ["acos", "asin", "atan", "atan2", "cos", "sin"]

# ---------------------------------------------------------------------------------------
# Word access.  In Python: struct.  In numba: a bitcast intrinsic (no memory, no allocation).
# ---------------------------------------------------------------------------------------

_F64 = struct.Struct("<d")
_U64 = struct.Struct("<Q")
_I64 = struct.Struct("<q")


def _to_bits(x):
    """The bit pattern of the double ``x`` as a signed 64-bit integer."""
    return _I64.unpack(_F64.pack(x))[0]


def _from_bits(b):
    """The double whose bit pattern is ``b`` (taken modulo 2**64)."""
    return _F64.unpack(_U64.pack(b & 0xFFFFFFFFFFFFFFFF))[0]


@intrinsic
def _bitcast_f64_i64(typingctx, x):
    if x != types.float64:
        return None

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.IntType(64))

    return types.int64(types.float64), codegen


@intrinsic
def _bitcast_i64_f64(typingctx, b):
    if b != types.int64:
        return None

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.DoubleType())

    return types.float64(types.int64), codegen


@overload(_to_bits, inline="always")
def _to_bits_jit(x):
    if isinstance(x, (types.Float, types.Integer)):
        return lambda x: _bitcast_f64_i64(float(x))
    return None


@overload(_from_bits, inline="always")
def _from_bits_jit(b):
    if isinstance(b, types.Integer):
        return lambda b: _bitcast_i64_f64(np.int64(b))
    return None


@register_jitable
def _high_word(x):
    """fdlibm's ``__HI(x)``: the high 32 bits, as a signed integer."""
    return _to_bits(x) >> 32


@register_jitable
def _low_word(x):
    """fdlibm's ``__LO(x)``: the low 32 bits, as an unsigned integer."""
    return _to_bits(x) & 0xFFFFFFFF


@register_jitable
def _from_words(hi, lo):
    """The double with high word ``hi`` and low word ``lo`` (each taken modulo 2**32)."""
    return _from_bits(((hi & 0xFFFFFFFF) << 32) | (lo & 0xFFFFFFFF))


@register_jitable
def _scalbn(x, n):
    """``x * 2**n``, exact for the arguments ``_kernel_rem_pio2`` uses (|n| < 1000)."""
    return x * _from_words((0x3FF + n) << 20, 0)


# Scratch arrays for the large-argument reduction: lists in Python; in compiled code,
# buffers on the stack (so that kernels compiled without numba's allocator, _nrt=False,
# can use it too, and nothing is allocated on the heap).


def _float_scratch3():
    return [0.0] * 3


def _float_scratch20():
    return [0.0] * 20


def _int_scratch20():
    return [0] * 20


def _compile_as_stack_array(func, dtype, llvm_type, size):
    """Inside compiled code, ``func()`` becomes a zeroed dtype[size] array on the stack.

    Typed and lowered as a builtin (not a compiled function that returns an array), so
    that it works without numba's allocator too (kernels compiled with ``_nrt=False``).
    """
    aryty = types.Array(dtype, 1, "C")

    @type_callable(func)
    def _type(context):
        return lambda: aryty

    @lower_builtin(func)
    def _lower(context, builder, sig, args):
        from numba.core import cgutils
        from numba.np.arrayobj import make_array, populate_array

        ptr = cgutils.alloca_once(builder, llvm_type, size=size)  # in the entry block
        cgutils.memset(builder, ptr, ir.Constant(ir.IntType(64), size * 8), 0)
        ary = make_array(aryty)(context, builder)
        intp = context.get_value_type(types.intp)
        populate_array(ary, data=ptr, shape=[ir.Constant(intp, size)],
                       strides=[ir.Constant(intp, 8)], itemsize=ir.Constant(intp, 8),
                       meminfo=None)
        return ary._getvalue()


_compile_as_stack_array(_float_scratch3, types.float64, ir.DoubleType(), 3)
_compile_as_stack_array(_float_scratch20, types.float64, ir.DoubleType(), 20)
_compile_as_stack_array(_int_scratch20, types.int64, ir.IntType(64), 20)


# ---------------------------------------------------------------------------------------
# Constants (bit patterns, so that no decimal conversion can get in the way).
# ---------------------------------------------------------------------------------------

_HALF = 0.5
_TWO24 = _from_bits(0x4170000000000000)  # 1.67772160000000000000e+07
_TWON24 = _from_bits(0x3E70000000000000)  # 5.96046447753906250000e-08
_TINY = 1.0e-300

# __kernel_sin
_S1 = _from_bits(0xBFC5555555555549)  # -1.66666666666666324348e-01
_S2 = _from_bits(0x3F8111111110F8A6)  # 8.33333333332248946124e-03
_S3 = _from_bits(0xBF2A01A019C161D5)  # -1.98412698298579493134e-04
_S4 = _from_bits(0x3EC71DE357B1FE7D)  # 2.75573137070700676789e-06
_S5 = _from_bits(0xBE5AE5E68A2B9CEB)  # -2.50507602534068634195e-08
_S6 = _from_bits(0x3DE5D93A5ACFD57C)  # 1.58969099521155010221e-10

# __kernel_cos
_C1 = _from_bits(0x3FA555555555554C)  # 4.16666666666666019037e-02
_C2 = _from_bits(0xBF56C16C16C15177)  # -1.38888888888741095749e-03
_C3 = _from_bits(0x3EFA01A019CB1590)  # 2.48015872894767294178e-05
_C4 = _from_bits(0xBE927E4F809C52AD)  # -2.75573143513906633035e-07
_C5 = _from_bits(0x3E21EE9EBDB4B1C4)  # 2.08757232129817482790e-09
_C6 = _from_bits(0xBDA8FAE9BE8838D4)  # -1.13596475577881948265e-11

# __ieee754_rem_pio2
_INVPIO2 = _from_bits(0x3FE45F306DC9C883)  # 53 bits of 2/pi
_PIO2_1 = _from_bits(0x3FF921FB54400000)  # first 33 bits of pi/2
_PIO2_1T = _from_bits(0x3DD0B4611A626331)  # pi/2 - _PIO2_1
_PIO2_2 = _from_bits(0x3DD0B4611A600000)  # second 33 bits of pi/2
_PIO2_2T = _from_bits(0x3BA3198A2E037073)  # pi/2 - (_PIO2_1 + _PIO2_2)
_PIO2_3 = _from_bits(0x3BA3198A2E000000)  # third 33 bits of pi/2
_PIO2_3T = _from_bits(0x397B839A252049C1)  # pi/2 - (_PIO2_1 + _PIO2_2 + _PIO2_3)

# High words of n*pi/2, n = 1..32 (a quick test for cancellation in the medium range).
_NPIO2_HW = np.array(
    [
        0x3FF921FB, 0x400921FB, 0x4012D97C, 0x401921FB, 0x401F6A7A, 0x4022D97C,
        0x4025FDBB, 0x402921FB, 0x402C463A, 0x402F6A7A, 0x4031475C, 0x4032D97C,
        0x40346B9C, 0x4035FDBB, 0x40378FDB, 0x403921FB, 0x403AB41B, 0x403C463A,
        0x403DD85A, 0x403F6A7A, 0x40407E4C, 0x4041475C, 0x4042106C, 0x4042D97C,
        0x4043A28C, 0x40446B9C, 0x404534AC, 0x4045FDBB, 0x4046C6CB, 0x40478FDB,
        0x404858EB, 0x404921FB,
    ],
    dtype=np.int64,
)  # fmt: skip

# 2/pi in 24-bit chunks (1584 bits, enough for every double).
_TWO_OVER_PI = np.array(
    [
        0xA2F983, 0x6E4E44, 0x1529FC, 0x2757D1, 0xF534DD, 0xC0DB62,
        0x95993C, 0x439041, 0xFE5163, 0xABDEBB, 0xC561B7, 0x246E3A,
        0x424DD2, 0xE00649, 0x2EEA09, 0xD1921C, 0xFE1DEB, 0x1CB129,
        0xA73EE8, 0x8235F5, 0x2EBB44, 0x84E99C, 0x7026B4, 0x5F7E41,
        0x3991D6, 0x398353, 0x39F49C, 0x845F8B, 0xBDF928, 0x3B1FF8,
        0x97FFDE, 0x05980F, 0xEF2F11, 0x8B5A0A, 0x6D1F6D, 0x367ECF,
        0x27CB09, 0xB74F46, 0x3F669E, 0x5FEA2D, 0x7527BA, 0xC7EBE5,
        0xF17B3D, 0x0739F7, 0x8A5292, 0xEA6BFB, 0x5FB11F, 0x8D5D08,
        0x560330, 0x46FC7B, 0x6BABF0, 0xCFBC20, 0x9AF436, 0x1DA9E3,
        0x91615E, 0xE61B08, 0x659985, 0x5F14A0, 0x68408D, 0xFFD880,
        0x4D7327, 0x310606, 0x1556CA, 0x73A8C9, 0x60E27B, 0xC08C6B,
    ],
    dtype=np.int64,
)  # fmt: skip

# pi/2 in chunks of 24 significant bits (__kernel_rem_pio2's PIo2).
_PIO2_CHUNKS = np.array(
    [
        _from_bits(0x3FF921FB40000000),  # 1.57079625129699707031e+00
        _from_bits(0x3E74442D00000000),  # 7.54978941586159635335e-08
        _from_bits(0x3CF8469880000000),  # 5.39030252995776476554e-15
        _from_bits(0x3B78CC5160000000),  # 3.28200341580791294123e-22
        _from_bits(0x39F01B8380000000),  # 1.27065575308067607349e-29
        _from_bits(0x387A252040000000),  # 1.22933308981111328932e-36
        _from_bits(0x36E3822280000000),  # 2.73370053816464559624e-44
        _from_bits(0x3569F31D00000000),  # 2.16741683877804819444e-51
    ],
    dtype=np.float64,
)

# atan.  Row i of these tables belongs to atan's interval i (see ``atan``): the reduced
# argument is t = (a*|x| - b) / (a + b*|x|) and the result hi - ((t*(s1 + s2) - lo) - t).
# Rows 1..4 hold fdlibm's atanhi[0..3] and atanlo[0..3]; row 0 is |x| < 7/16 (no reduction).
_ATAN_RED_A = np.array([1.0, 2.0, 1.0, 1.0, 0.0], dtype=np.float64)
_ATAN_RED_B = np.array([0.0, 1.0, 1.0, 1.5, 1.0], dtype=np.float64)
_ATAN_HI = np.array(
    [
        0.0,
        _from_bits(0x3FDDAC670561BB4F),  # atan(0.5) hi  4.63647609000806093515e-01
        _from_bits(0x3FE921FB54442D18),  # atan(1.0) hi  7.85398163397448278999e-01
        _from_bits(0x3FEF730BD281F69B),  # atan(1.5) hi  9.82793723247329054082e-01
        _from_bits(0x3FF921FB54442D18),  # atan(inf) hi  1.57079632679489655800e+00
    ],
    dtype=np.float64,
)
_ATAN_LO = np.array(
    [
        0.0,
        _from_bits(0x3C7A2B7F222F65E2),  # atan(0.5) lo  2.26987774529616870924e-17
        _from_bits(0x3C81A62633145C07),  # atan(1.0) lo  3.06161699786838301793e-17
        _from_bits(0x3C7007887AF0CBBD),  # atan(1.5) lo  1.39033110312309984516e-17
        _from_bits(0x3C91A62633145C07),  # atan(inf) lo  6.12323399573676603587e-17
    ],
    dtype=np.float64,
)
_ATAN_INF = float(_ATAN_HI[4] + _ATAN_LO[4])  # fdlibm's atanhi[3] + atanlo[3]
_AT0 = _from_bits(0x3FD555555555550D)  # 3.33333333333329318027e-01
_AT1 = _from_bits(0xBFC999999998EBC4)  # -1.99999999998764832476e-01
_AT2 = _from_bits(0x3FC24924920083FF)  # 1.42857142725034663711e-01
_AT3 = _from_bits(0xBFBC71C6FE231671)  # -1.11111104054623557880e-01
_AT4 = _from_bits(0x3FB745CDC54C206E)  # 9.09088713343650656196e-02
_AT5 = _from_bits(0xBFB3B0F2AF749A6D)  # -7.69187620504482999495e-02
_AT6 = _from_bits(0x3FB10D66A0D03D51)  # 6.66107313738753120669e-02
_AT7 = _from_bits(0xBFADDE2D52DEFD9A)  # -5.83357013379057348645e-02
_AT8 = _from_bits(0x3FA97B4B24760DEB)  # 4.97687799461593236017e-02
_AT9 = _from_bits(0xBFA2B4442C6A6C2F)  # -3.65315727442169155270e-02
_AT10 = _from_bits(0x3F90AD3AE322DA11)  # 1.62858201153657823623e-02

# atan2
_PI_O_4 = _from_bits(0x3FE921FB54442D18)  # 7.8539816339744827900e-01
_PI_O_2 = _from_bits(0x3FF921FB54442D18)  # 1.5707963267948965580e+00
_PI = _from_bits(0x400921FB54442D18)  # 3.1415926535897931160e+00
_PI_LO = _from_bits(0x3CA1A62633145C07)  # 1.2246467991473531772e-16

# asin and acos: pi/2 and pi/4 as hi + lo, and the rational approximation
# asin(x) = x + x*x**2*R(x**2), R(z) = P(z)/Q(z) with P = z*(pS0 + ... + pS5 z**5) and
# Q = 1 + qS1 z + ... + qS4 z**4 (fdlibm's e_asin.c / e_acos.c share them).
_PIO2_HI = _from_bits(0x3FF921FB54442D18)  # 1.57079632679489655800e+00
_PIO2_LO = _from_bits(0x3C91A62633145C07)  # 6.12323399573676603587e-17
_PIO4_HI = _from_bits(0x3FE921FB54442D18)  # 7.85398163397448278999e-01
_PS0 = _from_bits(0x3FC5555555555555)  # 1.66666666666666657415e-01
_PS1 = _from_bits(0xBFD4D61203EB6F7D)  # -3.25565818622400915405e-01
_PS2 = _from_bits(0x3FC9C1550E884455)  # 2.01212532134862925881e-01
_PS3 = _from_bits(0xBFA48228B5688F3B)  # -4.00555345006794114027e-02
_PS4 = _from_bits(0x3F49EFE07501B288)  # 7.91534994289814532176e-04
_PS5 = _from_bits(0x3F023DE10DFDF709)  # 3.47933107596021167570e-05
_QS1 = _from_bits(0xC0033A271C8A2D4B)  # -2.40339491173441421878e+00
_QS2 = _from_bits(0x40002AE59C598AC8)  # 2.02094576023350569471e+00
_QS3 = _from_bits(0xBFE6066C1B8D0159)  # -6.88283971605453293030e-01
_QS4 = _from_bits(0x3FB3B8C5B12E9282)  # 7.70381505559019352791e-02

# ---------------------------------------------------------------------------------------
# Kernels
# ---------------------------------------------------------------------------------------


@register_jitable
def _kernel_sin(x, y, iy):
    """sin(x + y) for |x| <= pi/4, y the tail of x; ``iy == 0`` means y is zero."""
    ix = _high_word(x) & 0x7FFFFFFF
    if ix < 0x3E400000:  # |x| < 2**-27: fdlibm's "(int)x == 0" always holds
        return x
    z = x * x
    v = z * x
    r = _S2 + z * (_S3 + z * (_S4 + z * (_S5 + z * _S6)))
    if iy == 0:
        return x + v * (_S1 + z * r)
    return x - ((z * (_HALF * y - v * r) - y) - v * _S1)


@register_jitable
def _kernel_cos(x, y):
    """cos(x + y) for |x| <= pi/4, y the tail of x."""
    ix = _high_word(x) & 0x7FFFFFFF
    if ix < 0x3E400000:  # |x| < 2**-27
        return 1.0
    z = x * x
    r = z * (_C1 + z * (_C2 + z * (_C3 + z * (_C4 + z * (_C5 + z * _C6)))))
    # fdlibm returns 1 - (z/2 - (z*r - x*y)) for |x| < 0.3 and a - (hz - (z*r - x*y)) with
    # hz = z/2 - qx, a = 1 - qx otherwise.  With qx = 0 the second expression is exactly
    # the first (1 - 0 and z/2 - 0 are exact), so one expression and a select serve all.
    if ix < 0x3FD33333:  # |x| < 0.3
        qx = 0.0
    elif ix > 0x3FE90000:  # |x| > 0.78125
        qx = 0.28125
    else:
        qx = _from_words(ix - 0x00200000, 0)  # |x| / 4, chopped
    hz = 0.5 * z - qx
    a = 1.0 - qx
    return a - (hz - (z * r - x * y))


@register_jitable
def _kernel_rem_pio2(tx0, tx1, tx2, nx, e0):
    """fdlibm's ``__kernel_rem_pio2`` with prec = 2 (53-bit doubles, jk = 4).

    The argument is ``(tx0 + tx1 * 2**-24 + tx2 * 2**-48) * 2**e0`` with nx of the three
    24-bit chunks non-zero.  Returns ``(n & 7, y0, y1)``, x - n*pi/2 = y0 + y1.
    """
    jk = 4
    jp = jk
    x = _float_scratch3()
    x[0] = tx0
    x[1] = tx1
    x[2] = tx2
    f = _float_scratch20()
    q = _float_scratch20()
    fq = _float_scratch20()
    iq = _int_scratch20()

    # determine jx, jv, q0 (note that 3 > q0); C's truncating division equals floor
    # division here because a negative quotient is clamped to zero anyway
    jx = nx - 1
    jv = (e0 - 3) // 24
    if jv < 0:
        jv = 0
    q0 = e0 - 24 * (jv + 1)

    # set up f[0] to f[jx + jk] where f[jx + jk] = two_over_pi[jv + jk]
    j = jv - jx
    m = jx + jk
    for i in range(m + 1):
        f[i] = 0.0 if j < 0 else float(_TWO_OVER_PI[j])
        j += 1

    # compute q[0], q[1], ... q[jk]
    for i in range(jk + 1):
        fw = 0.0
        for j in range(jx + 1):
            fw += x[j] * f[jx + i - j]
        q[i] = fw

    jz = jk
    while True:  # fdlibm's "recompute:" label
        # distill q[] into iq[] reversingly
        i = 0
        j = jz
        z = q[jz]
        while j > 0:
            fw = float(int(_TWON24 * z))
            iq[i] = int(z - _TWO24 * fw)
            z = q[j - 1] + fw
            i += 1
            j -= 1

        # compute n
        z = _scalbn(z, q0)  # actual value of z
        z -= 8.0 * math.floor(z * 0.125)  # trim off integer >= 8
        n = int(z)
        z -= float(n)
        ih = 0
        if q0 > 0:  # need iq[jz-1] to determine n
            i = iq[jz - 1] >> (24 - q0)
            n += i
            iq[jz - 1] -= i << (24 - q0)
            ih = iq[jz - 1] >> (23 - q0)
        elif q0 == 0:
            ih = iq[jz - 1] >> 23
        elif z >= 0.5:
            ih = 2

        if ih > 0:  # q > 0.5
            n += 1
            carry = 0
            for i in range(jz):  # compute 1 - q
                j = iq[i]
                if carry == 0:
                    if j != 0:
                        carry = 1
                        iq[i] = 0x1000000 - j
                else:
                    iq[i] = 0xFFFFFF - j
            if q0 == 1:  # rare case: chance is 1 in 12
                iq[jz - 1] &= 0x7FFFFF
            elif q0 == 2:
                iq[jz - 1] &= 0x3FFFFF
            if ih == 2:
                z = 1.0 - z
                if carry != 0:
                    z -= _scalbn(1.0, q0)

        # check if recomputation is needed
        if z == 0.0:
            j = 0
            for i in range(jz - 1, jk - 1, -1):
                j |= iq[i]
            if j == 0:  # need recomputation
                k = 1
                while iq[jk - k] == 0:  # k = no. of terms needed
                    k += 1
                for i in range(jz + 1, jz + k + 1):  # add q[jz+1] to q[jz+k]
                    f[jx + i] = float(_TWO_OVER_PI[jv + i])
                    fw = 0.0
                    for j in range(jx + 1):
                        fw += x[j] * f[jx + i - j]
                    q[i] = fw
                jz += k
                continue
        break

    # chop off zero terms
    if z == 0.0:
        jz -= 1
        q0 -= 24
        while iq[jz] == 0:
            jz -= 1
            q0 -= 24
    else:  # break z into 24-bit if necessary
        z = _scalbn(z, -q0)
        if z >= _TWO24:
            fw = float(int(_TWON24 * z))
            iq[jz] = int(z - _TWO24 * fw)
            jz += 1
            q0 += 24
            iq[jz] = int(fw)
        else:
            iq[jz] = int(z)

    # convert integer "bit" chunk to floating-point value
    fw = _scalbn(1.0, q0)
    for i in range(jz, -1, -1):
        q[i] = fw * float(iq[i])
        fw *= _TWON24

    # compute PIo2[0, ..., jp] * q[jz, ..., 0]
    for i in range(jz, -1, -1):
        fw = 0.0
        k = 0
        while k <= jp and k <= jz - i:
            fw += float(_PIO2_CHUNKS[k]) * q[i + k]
            k += 1
        fq[jz - i] = fw

    # compress fq[] into y[] (prec 2)
    fw = 0.0
    for i in range(jz, -1, -1):
        fw += fq[i]
    y0 = fw if ih == 0 else -fw
    fw = fq[0] - fw
    for i in range(1, jz + 1):
        fw += fq[i]
    y1 = fw if ih == 0 else -fw
    return n & 7, y0, y1


# Inlined into sin/cos at numba-IR level: LLVM would leave it a call, and the call plus the
# tuple returned through memory cost about 2 ns of a 15 ns sin.  (Only this helper: inlining
# the public functions into every caller multiplies compile times and provokes numba's
# "variable not in scope" warnings.)
@register_jitable(inline="always")
def _rem_pio2(x):
    """fdlibm's ``__ieee754_rem_pio2``: returns ``(n, y0, y1)``, x - n*pi/2 = y0 + y1."""
    hx = _high_word(x)
    ix = hx & 0x7FFFFFFF
    if ix <= 0x3FE921FB:  # |x| ~<= pi/4, no need for reduction
        return 0, x, 0.0
    if ix < 0x4002D97C:  # |x| < 3pi/4, special case with n = +-1
        if hx > 0:
            z = x - _PIO2_1
            if ix != 0x3FF921FB:  # 33+53 bit pi is good enough
                y0 = z - _PIO2_1T
                y1 = (z - y0) - _PIO2_1T
            else:  # near pi/2, use 33+33+53 bit pi
                z -= _PIO2_2
                y0 = z - _PIO2_2T
                y1 = (z - y0) - _PIO2_2T
            return 1, y0, y1
        z = x + _PIO2_1
        if ix != 0x3FF921FB:
            y0 = z + _PIO2_1T
            y1 = (z - y0) + _PIO2_1T
        else:
            z += _PIO2_2
            y0 = z + _PIO2_2T
            y1 = (z - y0) + _PIO2_2T
        return -1, y0, y1
    if ix <= 0x413921FB:  # |x| ~<= 2**19 * (pi/2), medium size
        t = abs(x)
        n = int(t * _INVPIO2 + _HALF)
        fn = float(n)
        r = t - fn * _PIO2_1
        w = fn * _PIO2_1T  # 1st round good to 85 bits
        if n < 32 and ix != _NPIO2_HW[n - 1]:
            y0 = r - w  # quick check: no cancellation
        else:
            j = ix >> 20
            y0 = r - w
            i = j - ((_high_word(y0) >> 20) & 0x7FF)
            if i > 16:  # 2nd iteration needed, good to 118 bits
                t = r
                w = fn * _PIO2_2
                r = t - w
                w = fn * _PIO2_2T - ((t - r) - w)
                y0 = r - w
                i = j - ((_high_word(y0) >> 20) & 0x7FF)
                if i > 49:  # 3rd iteration needed, 151 bits accuracy
                    t = r
                    w = fn * _PIO2_3
                    r = t - w
                    w = fn * _PIO2_3T - ((t - r) - w)
                    y0 = r - w
        y1 = (r - y0) - w
        if hx < 0:
            return -n, -y0, -y1
        return n, y0, y1
    if ix >= 0x7FF00000:  # x is inf or NaN
        nan = x - x
        return 0, nan, nan
    return _rem_pio2_large(x, hx, ix)


@register_jitable
def _rem_pio2_large(x, hx, ix):
    """``_rem_pio2`` for finite |x| > 2**19 * pi/2 (rare: not inlined into sin/cos)."""
    # z = scalbn(|x|, ilogb(x) - 23), cut into three 24-bit chunks
    e0 = (ix >> 20) - 1046
    z = _from_words(ix - (e0 << 20), _low_word(x))
    tx0 = float(int(z))
    z = (z - tx0) * _TWO24
    tx1 = float(int(z))
    z = (z - tx1) * _TWO24
    tx2 = z
    nx = 3
    if tx2 == 0.0:  # skip zero terms
        nx = 1 if tx1 == 0.0 else 2
    n, y0, y1 = _kernel_rem_pio2(tx0, tx1, tx2, nx, e0)
    if hx < 0:
        return -n, -y0, -y1
    return n, y0, y1


# ---------------------------------------------------------------------------------------
# Public functions
# ---------------------------------------------------------------------------------------


@register_jitable
def sin(x):
    """``StrictMath.sin(x)``."""
    ix = _high_word(x) & 0x7FFFFFFF
    if ix <= 0x3FE921FB:  # |x| ~< pi/4
        return _kernel_sin(x, 0.0, 0)
    if ix >= 0x7FF00000:  # sin(Inf or NaN) is NaN
        return x - x
    n, y0, y1 = _rem_pio2(x)
    # fdlibm's switch on n & 3: sin, cos, -sin, -cos (one copy of each kernel)
    if n & 1:
        r = _kernel_cos(y0, y1)
    else:
        r = _kernel_sin(y0, y1, 1)
    return -r if n & 2 else r


@register_jitable
def cos(x):
    """``StrictMath.cos(x)``."""
    ix = _high_word(x) & 0x7FFFFFFF
    if ix <= 0x3FE921FB:  # |x| ~< pi/4
        return _kernel_cos(x, 0.0)
    if ix >= 0x7FF00000:  # cos(Inf or NaN) is NaN
        return x - x
    n, y0, y1 = _rem_pio2(x)
    # fdlibm's switch on n & 3: cos, -sin, -cos, sin
    if n & 1:
        r = _kernel_sin(y0, y1, 1)
    else:
        r = _kernel_cos(y0, y1)
    return -r if (n + 1) & 2 else r


@register_jitable
def sincos(x):
    """``(StrictMath.sin(x), StrictMath.cos(x))`` sharing one argument reduction."""
    ix = _high_word(x) & 0x7FFFFFFF
    if ix <= 0x3FE921FB:  # |x| ~< pi/4
        return _kernel_sin(x, 0.0, 0), _kernel_cos(x, 0.0)
    if ix >= 0x7FF00000:
        nan = x - x
        return nan, nan
    n, y0, y1 = _rem_pio2(x)
    ks = _kernel_sin(y0, y1, 1)
    kc = _kernel_cos(y0, y1)
    if n & 1:
        sv, cv = kc, ks
    else:
        sv, cv = ks, kc
    return (-sv if n & 2 else sv), (-cv if (n + 1) & 2 else cv)


# error_model="numpy" drops numba's divide-by-zero checks; no divisor here can be zero.
@register_jitable(error_model="numpy")
def atan(x):
    """``StrictMath.atan(x)``."""
    hx = _high_word(x)
    ix = hx & 0x7FFFFFFF
    if ix >= 0x44100000:  # |x| >= 2**66, or NaN
        if x != x:
            return x + x
        if hx > 0:
            return _ATAN_INF
        return -_ATAN_INF
    if ix < 0x3E200000:  # |x| < 2**-29: atan(x) rounds to x
        return x
    # fdlibm picks one of five intervals of |x|:
    #   i = 0          |x| < 7/16   t = |x|       (fdlibm returns x - x*(s1 + s2))
    #   i = 1   7/16 <= |x| < 11/16  t = (2|x| - 1) / (2 + |x|)
    #   i = 2  11/16 <= |x| < 19/16  t = (|x| - 1) / (1 + |x|)
    #   i = 3  19/16 <= |x| < 39/16  t = (|x| - 1.5) / (1 + 1.5|x|)
    #   i = 4  39/16 <= |x| < 2**66  t = -1 / |x|
    # and for i > 0 returns +-(atanhi - ((t*(s1 + s2) - atanlo) - t)).  All five are
    # (a*|x| - b) / (a + b*|x|) with the table's a, b: the multiplications by 0 and 1 and
    # the additions of 0 are exact, so t is bit for bit fdlibm's; likewise with hi = lo = 0
    # the result expression is exactly t - t*(s1 + s2).  Looking the interval up instead of
    # branching on it saves mispredictions on arguments of random size (as in atan2).
    i = (ix >= 0x3FDC0000) + (ix >= 0x3FE60000) + (ix >= 0x3FF30000) + (ix >= 0x40038000)
    a = float(_ATAN_RED_A[i])
    b = float(_ATAN_RED_B[i])
    ax = abs(x)
    t = (a * ax - b) / (a + b * ax)
    z = _atan_reduced(t, float(_ATAN_HI[i]), float(_ATAN_LO[i]))
    return -z if hx < 0 else z


@register_jitable
def _atan_reduced(t, hi, lo):
    """atan's result from the reduced argument t and its interval's atanhi, atanlo."""
    z = t * t
    w = z * z
    # the sum of aT[i] z**(i+1), split into odd and even polynomials
    s1 = z * (_AT0 + w * (_AT2 + w * (_AT4 + w * (_AT6 + w * (_AT8 + w * _AT10)))))
    s2 = w * (_AT1 + w * (_AT3 + w * (_AT5 + w * (_AT7 + w * _AT9))))
    return hi - ((t * (s1 + s2) - lo) - t)


@register_jitable(error_model="numpy")  # y / x is only computed for x != 0
def atan2(y, x):
    """``StrictMath.atan2(y, x)``: the angle of the point (x, y)."""
    if x != x or y != y:  # x or y is NaN (fdlibm tests (ix | ((lx | -lx) >> 31)) > 0x7ff00000)
        return x + y
    if x == 1.0:  # fdlibm: ((hx - 0x3ff00000) | lx) == 0
        return atan(y)
    hx = _high_word(x)
    hy = _high_word(y)
    ix = hx & 0x7FFFFFFF
    iy = hy & 0x7FFFFFFF
    m = ((hy >> 31) & 1) | ((hx >> 30) & 2)  # 2*sign(x) + sign(y)

    if y == 0.0:
        if m <= 1:
            return y  # atan(+-0, +anything) = +-0
        if m == 2:
            return _PI + _TINY  # atan(+0, -anything) = pi
        return -_PI - _TINY  # atan(-0, -anything) = -pi
    if x == 0.0:
        return -_PI_O_2 - _TINY if hy < 0 else _PI_O_2 + _TINY

    if ix == 0x7FF00000:  # x is +-inf
        if iy == 0x7FF00000:
            if m == 0:
                return _PI_O_4 + _TINY  # atan(+inf, +inf)
            if m == 1:
                return -_PI_O_4 - _TINY  # atan(-inf, +inf)
            if m == 2:
                return 3.0 * _PI_O_4 + _TINY  # atan(+inf, -inf)
            return -3.0 * _PI_O_4 - _TINY  # atan(-inf, -inf)
        if m == 0:
            return 0.0  # atan(+..., +inf)
        if m == 1:
            return -0.0  # atan(-..., +inf)
        if m == 2:
            return _PI + _TINY  # atan(+..., -inf)
        return -_PI - _TINY  # atan(-..., -inf)
    if iy == 0x7FF00000:  # y is +-inf
        return -_PI_O_2 - _TINY if hy < 0 else _PI_O_2 + _TINY

    # compute y/x
    k = (iy - ix) >> 20
    if k > 60:  # |y/x| > 2**60
        z = _PI_O_2 + 0.5 * _PI_LO
    elif hx < 0 and k < -60:  # |y|/x < -2**60
        z = 0.0
    else:  # safe to do y/x
        z = atan(abs(y / x))
    # fdlibm: atan(+, +) = z, atan(-, +) = -z, atan(+, -) = pi - (z - pi_lo) and
    # atan(-, -) = (z - pi_lo) - pi, which is exactly -(pi - (z - pi_lo)).
    if hx < 0:
        z = _PI - (z - _PI_LO)
    return -z if hy < 0 else z


# ---------------------------------------------------------------------------------------
# asin and acos
# ---------------------------------------------------------------------------------------


@register_jitable(error_model="numpy")  # Q(z) >= 0.6 on [0, 0.5]: never a zero divisor
def _asin_ratio(z):
    """fdlibm's ``p/q`` of asin and acos: P(z)/Q(z) for z = x**2 or (1 - |x|)/2 in [0, 0.5]."""
    p = z * (_PS0 + z * (_PS1 + z * (_PS2 + z * (_PS3 + z * (_PS4 + z * _PS5)))))
    q = 1.0 + z * (_QS1 + z * (_QS2 + z * (_QS3 + z * _QS4)))
    return p / q


@register_jitable(error_model="numpy")  # s + w > 0 below: no zero divisor
def asin(x):
    """``StrictMath.asin(x)``, rad in [-pi/2, pi/2]; NaN (no exception) for |x| > 1 or NaN."""
    hx = _high_word(x)
    ix = hx & 0x7FFFFFFF
    if ix >= 0x3FF00000:  # |x| >= 1, or NaN
        if ix == 0x3FF00000 and _low_word(x) == 0:  # |x| == 1: +-pi/2
            return x * _PIO2_HI + x * _PIO2_LO
        return math.nan  # fdlibm's (x - x) / (x - x)
    if ix < 0x3FE00000:  # |x| < 0.5
        if ix < 0x3E400000:  # |x| < 2**-27: asin(x) rounds to x (fdlibm's huge + x > one)
            return x
        return x + x * _asin_ratio(x * x)
    # 0.5 <= |x| < 1: asin(|x|) = pi/2 - 2 asin(sqrt((1 - |x|)/2))
    t = (1.0 - abs(x)) * 0.5
    r = _asin_ratio(t)
    s = math.sqrt(t)  # correctly rounded, as fdlibm's __ieee754_sqrt
    if ix >= 0x3FEF3333:  # |x| > 0.975
        t = _PIO2_HI - (2.0 * (s + s * r) - _PIO2_LO)
    else:  # split s = w + c with w's low word cleared, and pi/2 = 2 * pi/4 for accuracy
        w = _from_words(_high_word(s), 0)
        c = (t - w * w) / (s + w)
        p = 2.0 * s * r - (_PIO2_LO - 2.0 * c)
        q = _PIO4_HI - 2.0 * w
        t = _PIO4_HI - (p - q)
    return t if hx > 0 else -t


@register_jitable(error_model="numpy")  # s + df > 0 below: no zero divisor
def acos(x):
    """``StrictMath.acos(x)``, rad in [0, pi]; NaN (no exception) for |x| > 1 or NaN."""
    hx = _high_word(x)
    ix = hx & 0x7FFFFFFF
    if ix >= 0x3FF00000:  # |x| >= 1, or NaN
        if ix == 0x3FF00000 and _low_word(x) == 0:  # |x| == 1
            if hx > 0:
                return 0.0
            return _PI + 2.0 * _PIO2_LO
        return math.nan  # fdlibm's (x - x) / (x - x)
    if ix < 0x3FE00000:  # |x| < 0.5
        if ix <= 0x3C600000:  # |x| < 2**-57
            return _PIO2_HI + _PIO2_LO
        r = _asin_ratio(x * x)
        return _PIO2_HI - (x - (_PIO2_LO - x * r))
    if hx < 0:  # x <= -0.5
        z = (1.0 + x) * 0.5
        s = math.sqrt(z)
        w = _asin_ratio(z) * s - _PIO2_LO
        return _PI - 2.0 * (s + w)
    # x >= 0.5
    z = (1.0 - x) * 0.5
    s = math.sqrt(z)
    df = _from_words(_high_word(s), 0)
    c = (z - df * df) / (s + df)
    w = _asin_ratio(z) * s + c
    return 2.0 * (df + w)
