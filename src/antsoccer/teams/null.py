"""NullTeam, the paper's stationary opponent: robots that never move and never kick.

They stand on their formation spots (put back after each goal like everyone else) and
command their current heading, so they do not even turn: obstacles only.
"""

from numba import njit

from antsoccer.sim.sensing import heading, team_range
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    for k in range(first, stop):
        st.commands[k, C_HEADING] = heading(st, k)
        st.commands[k, C_SPEED] = 0.0
        st.commands[k, C_KICK] = 0.0
