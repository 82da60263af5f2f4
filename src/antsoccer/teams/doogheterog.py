"""DoogHeteroG, decision-exact (``spec/ladder/DoogHeteroG.md``): DoogHomoG
(:mod:`antsoccer.teams.dooghomog`, whose code it runs) with two differences.

- The stuck limit is 100 ticks (DoogHomoG: 50): random headings while the counter is
  101 .. 201, one ``Math.random()`` draw each, from the game's shared stream.
- Player 4 (the 4th robot listed) is always "Tocchet": it heads for the *last* opponent
  whose ego surface vector o, read as a field position (the original's bug), passes
  ClosestTo(o, their goal) against its teammates' points t + o; heading 0 (East) when
  none does (always at time 0).  It never attacks, so its KickIt stays false: it never
  kicks.

Memory: as DoogHomoG (:func:`make_memory`).
"""

from numba import njit

from antsoccer.teams.dooghomog import make_memory, run_team

STUCK_LIMIT = 100  # ticks

__all__ = ["STUCK_LIMIT", "decide", "make_memory"]


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    run_team(st, ph, side, fmem, imem, mates, opps, STUCK_LIMIT, True)
