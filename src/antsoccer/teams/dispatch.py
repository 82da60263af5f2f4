"""Compiled dispatch from a team id to its decision kernel (built-in teams only).

Every kernel has the signature ``decide(st, ph, side, fmem, imem, aux, mates, opps)``:
it reads its view through :mod:`antsoccer.sim.sensing` and writes the commands of its
side's robots into ``st.commands``.  ``fmem``/``imem`` are the team's own memory
(float64[:] / int64[:], layout owned by the team), ``aux`` int64[N, 2] per-robot labels
for recordings (e.g. action or role), ``mates``/``opps`` float64[N, 4] scratch buffers.

Every kernel is ``inline="always"`` (inlined by numba into :func:`decide_team`, which is
compiled per team id), as are the big per-robot steps of most teams and the parts of the
physics step: numba passes a tuple of arrays as all their fields, so each call with the
``WorldState`` and ``Physics`` tuples stored 70-110 words of arguments (inlined, the
physics step runs 1.7x faster and MarketTeam's decision 3x: README, "Speed").
"""

from numba import njit

from antsoccer.specialise import SpecialisedCache
from antsoccer.teams import aik, basic, braitenberg, brian, gotoball, market, null, schema_demo

EMPTY, NULL, GOTOBALL = 0, 1, 2
BASIC, SCHEMA, BRIAN, AIK = 3, 4, 5, 6
MARKET = 7
BRAITENBERG = 8


@njit(cache=True)
def decide_team(tid, st, ph, side, fmem, imem, aux, mates, opps):
    if tid == GOTOBALL:
        gotoball.decide(st, ph, side, fmem, imem, aux, mates, opps)
    elif tid == NULL:
        null.decide(st, ph, side, fmem, imem, aux, mates, opps)
    elif tid == BASIC:
        basic.decide(st, ph, side, fmem, imem, aux, mates, opps)
    elif tid == SCHEMA:
        schema_demo.decide(st, ph, side, fmem, imem, aux, mates, opps)
    elif tid == BRIAN:
        brian.decide(st, ph, side, fmem, imem, aux, mates, opps)
    elif tid == AIK:
        aik.decide(st, ph, side, fmem, imem, aux, mates, opps)
    elif tid == BRAITENBERG:
        braitenberg.decide(st, ph, side, fmem, imem, aux, mates, opps)
    elif tid == MARKET:
        market.decide(st, ph, side, fmem, imem, aux, mates, opps)


@njit(cache=True, inline="always")
def decide_both(st, ph, wid, eid, wf, wi, ef, ei, aux, mates, opps):
    """Both teams' decisions, West first.  The side is a run-time integer: literal sides
    (``decide_team(wid, st, ph, 0, ...)``) make numba compile every kernel once per literal."""
    for side in range(2):
        if side == 0:
            decide_team(wid, st, ph, side, wf, wi, aux, mates, opps)
        else:
            decide_team(eid, st, ph, side, ef, ei, aux, mates, opps)


#: ``team_decision(tid, st, ph, side, fmem, imem, aux, mates, opps)``: :func:`decide_team`
#: called from Python (tick-by-tick loops, the recorder, ``World.decide``), compiled for
#: that team id as a constant, as the game loops call it: it holds (and compiles) that
#: team's kernel only, the very one the game loops use, where a run-time id would compile
#: every team's.  (Constant sides too were tried: 2-19 % faster for some pairs, 7-18 %
#: slower for others, by LLVM's inlining of the larger loops; not kept.)
team_decision = SpecialisedCache(decide_team, (0,))
