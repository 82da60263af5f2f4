"""Compiled dispatch from a team id to its decision kernel (built-in teams only).

Every kernel has the signature ``decide(st, ph, side, fmem, imem, aux, mates, opps)``:
it reads its view through :mod:`antsoccer.sim.sensing` and writes the commands of its
side's robots into ``st.commands``.  ``fmem``/``imem`` are the team's own memory
(float64[:] / int64[:], layout owned by the team), ``aux`` int64[N, 2] per-robot labels
for recordings (e.g. action or role), ``mates``/``opps`` float64[N, 4] scratch buffers.
"""

from numba import njit

from antsoccer.teams import gotoball, null

EMPTY, NULL, GOTOBALL = 0, 1, 2


@njit(cache=True)
def decide_team(tid, st, ph, side, fmem, imem, aux, mates, opps):
    if tid == GOTOBALL:
        gotoball.decide(st, ph, side, fmem, imem, aux, mates, opps)
    elif tid == NULL:
        null.decide(st, ph, side, fmem, imem, aux, mates, opps)
