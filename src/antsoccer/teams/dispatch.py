"""Compiled dispatch from a team id to its decision kernel (built-in teams only).

Every kernel has the signature ``decide(st, ph, side, fmem, imem, aux, mates, opps)``:
it reads its view through :mod:`antsoccer.sim.sensing` and writes the commands of its
side's robots into ``st.commands``.  ``fmem``/``imem`` are the team's own memory
(float64[:] / int64[:], layout owned by the team), ``aux`` int64[N, 2] per-robot labels
for recordings (e.g. action or role), ``mates``/``opps`` float64[N, 4] scratch buffers.

Where the team id is a compile-time constant, its kernel is inlined into
:func:`decide_team`, as are the big per-robot steps of most teams into their kernels and
the parts of the physics step into :func:`~antsoccer.sim.physics.physics_step`: numba
passes a tuple of arrays as all its fields, so each call with the ``WorldState`` and
``Physics`` tuples stored 70-110 words of arguments (inlined, the physics step runs 1.7x
faster and MarketTeam's decision 3x: docs/performance.md).
"""

from numba import njit, types
from numba.extending import overload

from antsoccer.specialise import SpecialisedCache
from antsoccer.teams import (
    aik,
    basic,
    braitenberg,
    brian,
    brispec,
    cdteamhetero,
    commteam,
    daveheterog,
    doogheterog,
    dooghomog,
    dteam,
    femmebotsheterog,
    gotoball,
    junteamheterog,
    kechze,
    loneforwardteamhomog,
    market,
    mattihetero,
    null,
    permhomog,
    schema_demo,
    schemanewhetero,
    sibheterog,
)

EMPTY, NULL, GOTOBALL = 0, 1, 2
BASIC, SCHEMA, BRIAN, AIK = 3, 4, 5, 6
MARKET = 7
BRAITENBERG = 8
#: the ladder teams (spec/ladder): fixed ids, one per TeamBots class
BRISPEC, CDTEAMHETERO, COMMTEAM, DTEAM = 9, 10, 11, 12
DAVEHETEROG, DOOGHETEROG, DOOGHOMOG, FEMMEBOTSHETEROG = 13, 14, 15, 16
JUNTEAMHETEROG, KECHZE, LONEFORWARDTEAMHOMOG, MATTIHETERO = 17, 18, 19, 20
PERMHOMOG, SCHEMANEWHETERO, SIBHETEROG = 21, 22, 23

_KERNELS = {
    NULL: null.decide, GOTOBALL: gotoball.decide, BASIC: basic.decide,
    SCHEMA: schema_demo.decide, BRIAN: brian.decide, AIK: aik.decide,
    MARKET: market.decide, BRAITENBERG: braitenberg.decide,
    BRISPEC: brispec.decide,
    CDTEAMHETERO: cdteamhetero.decide,
    COMMTEAM: commteam.decide,
    DTEAM: dteam.decide,
    DAVEHETEROG: daveheterog.decide,
    DOOGHETEROG: doogheterog.decide,
    DOOGHOMOG: dooghomog.decide,
    FEMMEBOTSHETEROG: femmebotsheterog.decide,
    JUNTEAMHETEROG: junteamheterog.decide,
    KECHZE: kechze.decide,
    LONEFORWARDTEAMHOMOG: loneforwardteamhomog.decide,
    MATTIHETERO: mattihetero.decide,
    PERMHOMOG: permhomog.decide,
    SCHEMANEWHETERO: schemanewhetero.decide,
    SIBHETEROG: sibheterog.decide,
}
#: each team id's kernel, inlined where the id is a compile-time constant (the same Python
#: function compiled into the caller: the kernels themselves stay ordinary functions, so
#: a loop over run-time ids calls them, as before, instead of compiling nine bodies in)
_INLINED = {tid: njit(inline="always")(getattr(kernel, "py_func", kernel))
            for tid, kernel in _KERNELS.items()}


def _runtime_chain(items):
    """An if-chain over (team id, kernel) pairs for a run-time id, made from the pairs
    themselves (one link per pair, each inlined into the one before: the chain compiles
    to plain comparisons and calls), so that _KERNELS is the only list of teams."""
    if not items:
        return njit(inline="always")(
            lambda tid, st, ph, side, fmem, imem, aux, mates, opps: None)
    (tid0, kernel), rest = items[0], _runtime_chain(items[1:])

    def link(tid, st, ph, side, fmem, imem, aux, mates, opps):
        if tid == tid0:
            kernel(st, ph, side, fmem, imem, aux, mates, opps)
        else:
            rest(tid, st, ph, side, fmem, imem, aux, mates, opps)
    return njit(inline="always")(link)


#: a run-time id's kernel (nothing for EMPTY or an unknown id)
_ANY_TEAM = _runtime_chain(sorted(_KERNELS.items()))


def _decide_one_team(tid, st, ph, side, fmem, imem, aux, mates, opps):
    """Team tid's kernel, when run as Python (numba switched off); compiled code uses the
    overload below."""
    kernel = _KERNELS.get(tid)
    if kernel is not None:
        kernel(st, ph, side, fmem, imem, aux, mates, opps)


@overload(_decide_one_team, prefer_literal=True)
def _decide_one_team_impl(tid, st, ph, side, fmem, imem, aux, mates, opps):
    """A constant id compiles that team's kernel alone, inlined (numba's branch pruning
    does not fold ``tid == CONST`` on a literal integer, so an if-chain on a constant id
    would still type every team's body); a run-time id calls the right kernel."""
    if isinstance(tid, types.IntegerLiteral):
        kernel = _INLINED.get(tid.literal_value)
        if kernel is None:  # EMPTY (no robots) or an id of no built-in team
            return lambda tid, st, ph, side, fmem, imem, aux, mates, opps: None

        def one(tid, st, ph, side, fmem, imem, aux, mates, opps):
            kernel(st, ph, side, fmem, imem, aux, mates, opps)
        return one

    def any_team(tid, st, ph, side, fmem, imem, aux, mates, opps):
        _ANY_TEAM(tid, st, ph, side, fmem, imem, aux, mates, opps)
    return any_team


@njit(cache=True)
def decide_team(tid, st, ph, side, fmem, imem, aux, mates, opps):
    """Team ``tid``'s decision for ``side`` (nothing for EMPTY or an unknown id)."""
    _decide_one_team(tid, st, ph, side, fmem, imem, aux, mates, opps)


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
