"""Compiled kernels specialised on team ids, called without numba's slow path.

A game loop holding one branch per built-in team is 1.3-2x slower than one holding just the
two teams that play (the optimiser sees one huge function).  So the loops take their team
ids as compile-time constants (``numba.literally``), and numba compiles one loop per
pair.  But numba resolves literal arguments on every call by an exception-driven slow path
(milliseconds: as long as a whole game of simple teams), so callers fetch the compiled
specialisation once with :func:`specialised` and call it directly.
"""

from __future__ import annotations

import numpy as np
from numba import typeof
from numba.core import types

from antsoccer import cachelock

cachelock.install()  # workers compiling different pairs at once must not mix cache entries


def specialised(kernel, args: tuple, literal_positions: tuple[int, ...]):
    """The entry point of ``kernel`` compiled (or loaded from the cache) for the types of
    ``args``, with the integer arguments at ``literal_positions`` as literals.  Call it with
    arguments of exactly those types (and those literal values)."""
    sig = tuple(types.literal(int(a)) if i in literal_positions else typeof(a)
                for i, a in enumerate(args))
    return kernel.compile(sig)


def type_key(a):
    """A hashable stand-in for ``numba.typeof(a)``, several times cheaper to compute, for
    the kinds of arguments kernels take: arrays (dtype, dimensions, layout, writeable,
    aligned: everything numba's array type holds), tuples and named tuples of them, and
    scalars (by Python type).  Equal keys mean equal numba types."""
    if isinstance(a, np.ndarray):
        f = a.flags
        return (a.dtype.str, a.ndim, f.c_contiguous, f.f_contiguous, f.writeable, f.aligned)
    if isinstance(a, tuple):
        return (type(a), *[type_key(x) for x in a])
    return type(a)


class SpecialisedCache:
    """:func:`specialised` entry points of one kernel, by literal values and argument types.

    Looked up by :func:`type_key` (numba's ``typeof`` of every argument costs about as
    much as a short game of simple teams); ``entries`` is keyed by the numba types."""

    def __init__(self, kernel, literal_positions: tuple[int, ...]):
        self.kernel = kernel
        self.literal_positions = literal_positions
        self.entries: dict = {}
        self._by_key: dict = {}

    def __call__(self, *args):
        return self.entry(*args)(*args)

    def entry(self, *args):
        """The compiled entry point for these arguments' literal values and types (call it
        with the same arguments: a loop calling one kernel many times fetches it once)."""
        fast = tuple(int(args[i]) if i in self.literal_positions else type_key(a)
                     for i, a in enumerate(args))
        entry = self._by_key.get(fast)
        if entry is None:
            key = tuple(int(args[i]) if i in self.literal_positions else typeof(a)
                        for i, a in enumerate(args))
            entry = self.entries.get(key)
            if entry is None:
                entry = self.entries[key] = specialised(self.kernel, args,
                                                        self.literal_positions)
            entry = self._by_key[fast] = entry
        return entry
