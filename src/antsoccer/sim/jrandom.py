"""``java.util.Random``, bit for bit: the ball's noise stream of the original simulator.

TeamBots seeds the ball's generator with ``seed + 5`` and draws one ``nextDouble()`` per
push or kick; reproducing the 48-bit linear congruential generator exactly is what makes
replays of original games possible.  The generator state is one ``uint64`` (the low 48
bits are used) so it can live in a plain state array inside compiled code.
"""

from __future__ import annotations

import numpy as np
from numba.extending import register_jitable

MULTIPLIER = 0x5DEECE66D
ADDEND = 0xB
MASK48 = (1 << 48) - 1
_DOUBLE_UNIT = 1.0 / (1 << 53)


@register_jitable
def scramble_seed(seed):
    """Initial generator state for ``new java.util.Random(seed)`` (``seed`` is a Java long)."""
    return (seed ^ MULTIPLIER) & MASK48


@register_jitable
def next_bits(state, bits):
    """Advance ``state`` (uint64[1]) and return the top ``bits`` (< 32) of the new seed."""
    s = (state[0] * np.uint64(MULTIPLIER) + np.uint64(ADDEND)) & np.uint64(MASK48)
    state[0] = s
    return np.int64(s >> np.uint64(48 - bits))


@register_jitable
def next_double(state):
    """``Random.nextDouble()``: a double in [0, 1) from a 26-bit and a 27-bit draw."""
    hi = next_bits(state, 26)
    lo = next_bits(state, 27)
    return float((hi << 27) + lo) * _DOUBLE_UNIT


class JavaRandom:
    """A readable, pure-Python ``java.util.Random`` (the reference simulator's stream)."""

    def __init__(self, seed: int):
        self.seed = scramble_seed(int(seed))

    def _next(self, bits: int) -> int:
        self.seed = (self.seed * MULTIPLIER + ADDEND) & MASK48
        return self.seed >> (48 - bits)

    def next_double(self) -> float:
        return ((self._next(26) << 27) + self._next(27)) * _DOUBLE_UNIT
