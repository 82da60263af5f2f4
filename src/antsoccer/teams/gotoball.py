"""GoToBall (TeamBots' example team): every robot drives at the ball and kicks when it can.

``heading = bearing(ball); speed = 1; kick if can_kick`` for all players, every tick.
The whole team mobs the ball, and kicks go wherever a robot happens to face.
"""

from numba import njit

from antsoccer.sim.sensing import can_kick, ego_ball, team_range
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    for k in range(first, stop):
        b = ego_ball(st, k)
        st.commands[k, C_HEADING] = b[3]
        st.commands[k, C_SPEED] = 1.0
        st.commands[k, C_KICK] = 1.0 if can_kick(st, ph, k) else 0.0
