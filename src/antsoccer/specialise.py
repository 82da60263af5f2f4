"""Compiled kernels specialised on team ids, called without numba's slow path.

A game loop holding one branch per built-in team is 1.3-2x slower than one holding just the
two teams that play (the optimiser sees one huge function).  So the loops take their team
ids as compile-time constants (``numba.literally``), and numba compiles one loop per
pair.  But numba resolves literal arguments on every call by an exception-driven slow path
(milliseconds: as long as a whole game of simple teams), so callers fetch the compiled
specialisation once with :func:`specialised` and call it directly.
"""

from __future__ import annotations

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


class SpecialisedCache:
    """:func:`specialised` entry points of one kernel, by literal values and argument types."""

    def __init__(self, kernel, literal_positions: tuple[int, ...]):
        self.kernel = kernel
        self.literal_positions = literal_positions
        self.entries: dict = {}

    def __call__(self, *args):
        key = tuple(int(args[i]) if i in self.literal_positions else typeof(a)
                    for i, a in enumerate(args))
        entry = self.entries.get(key)
        if entry is None:
            entry = self.entries[key] = specialised(self.kernel, args, self.literal_positions)
        return entry(*args)
