"""``java.util.Random``, bit for bit: the two random streams of a game of the original.

- **The ball's noise** (``WorldState.rng``): TeamBots seeds the ball's generator with
  ``seed + 5`` and draws one ``nextDouble()`` per push or kick.
- **``Math.random()``** (``WorldState.mrandom``): Java's one JVM-wide generator, which
  DaveHeteroG, DoogHeteroG and DoogHomoG call (no other team draws).  The original never
  seeds it; the ladder games (``shared/data/teambots/ladder``) were recorded with it set
  to ``new Random(seed)`` before the scene is loaded, seed = the game's (dsc) seed N.
  The ball's constructor takes its first ``nextDouble()``
  (:func:`~antsoccer.sim.physics.init_world` does the same), then every robot's call
  takes the next one, in control order: tick by tick West's robots 1st..5th listed,
  then East's.  A team draws with :func:`math_random` on the world state, so the stream
  is one per game, shared by both teams, and part of "same seed, same game".

Reproducing the 48-bit linear congruential generator exactly is what makes replays of
original games possible.  A generator state is one ``uint64`` (the low 48 bits are used)
so it can live in a plain state array inside compiled code.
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


@register_jitable
def seed_math_random(state, seed):
    """``state`` (uint64[1]) as the game's ``Math.random()`` generator after the scene is
    loaded: ``new Random(seed)`` with the ball constructor's one ``nextDouble()`` taken."""
    state[0] = np.uint64(scramble_seed(seed))
    next_double(state)


@register_jitable
def math_random(st):
    """Java's ``Math.random()`` in a game: the next ``nextDouble()`` in [0, 1) of the
    world state's shared stream ``st.mrandom`` (one call per draw of the original)."""
    return next_double(st.mrandom)


class JavaRandom:
    """A readable, pure-Python ``java.util.Random`` (the reference simulator's stream)."""

    def __init__(self, seed: int):
        self.seed = scramble_seed(int(seed))

    def _next(self, bits: int) -> int:
        self.seed = (self.seed * MULTIPLIER + ADDEND) & MASK48
        return self.seed >> (48 - bits)

    def next_double(self) -> float:
        return ((self._next(26) << 27) + self._next(27)) * _DOUBLE_UNIT
