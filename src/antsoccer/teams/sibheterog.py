"""SibHeteroG (Mark Sibenac): a BasicTeam derivative, decision-exact
(``spec/ladder/SibHeteroG.md``).

All vectors ego (m), with BasicTeam's kick spot (0.06 m behind the ball on the line from
their goal) and back spot (0.30 m):

- goalie (player 0): beyond 0.5 m of the ball, the point of its own goal line (x = +-1.37,
  out of reach: it presses against the end wall) at the ball's y, or at its own y once it
  is more than 0.2 m off-centre on the ball's side; nearer, the kick spot;
- cherry picker (1): waits at (-0.2, 0) West / (+0.2, 0) East unless the ball is within
  0.3 m of it *and* it is within 0.3 m of the field centre;
- wings (2, 4): 0.38125 m north / south of the back spot while the ball is beyond 0.3 m;
- lead forward (3): the kick spot.

Every "kick spot" becomes the ball itself within 0.066 m.  Players 1, 2 and 4 head
straight away from the nearest teammate whose surface is within 0.12 m.  Speed is always
1; field players may kick only outside their own quarter (West x > -0.685, East
x < 0.685), the goalie always.  Quirks kept: player 1's second test reads |P|, the
distance from the *field centre*; the goalie's target y is not clamped to the mouth and
its "ball on my side" test compares the ego ball y with its global y; teammates are
empty at time 0 (no repulsion).
"""

from numba import njit

from antsoccer.sim.fdlibm import atan2
from antsoccer.sim.sensing import (
    can_kick,
    ego_ball_xy,
    ego_our_goal_xy,
    ego_their_goal_xy,
    nearest_surface_within,
    player_number,
    position,
    sense_side_offsets,
    side_of,
    team_range,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED
from antsoccer.sim.vec import PI, sett_t, vlen
from antsoccer.teams.basic import behind_ball_t

R = 0.06  # abstract_robot.RADIUS
FAR_AWAY = R * 5  # 0.3 m
KICK_DIST = R * 1.1  # 0.066 m
GOALIE_FAR = 0.5  # m
WING = 1.525 / 4  # m: 0.38125
GOALIE_BAND = 0.2  # m
CHERRY_X = 0.2  # m
REPULSION = R * 2  # 0.12 m, nearest teammate surface
KICK_BAN = 2.74 / 4  # m: 0.685


@njit(cache=True, inline="always")
def heading_and_kick(st, ph, k, mates):
    """(heading, may kick) of robot k; the heading is the stored angle of the chosen
    vector (atan2 of its components, or sett's normalised angle for the repulsion)."""
    num = player_number(ph, k)
    px, py = position(st, k)
    bx, by = ego_ball_xy(st, k)
    br = vlen(bx, by)
    gox, _ = ego_our_goal_xy(st, ph, k)
    g = gox + px  # my own goal's global x
    may_kick = num == 0 or (g < 0.0 and px > -KICK_BAN) or (g > 0.0 and px < KICK_BAN)
    if num != 0 and num != 3:  # the repulsion replaces the role's vector
        n_m = sense_side_offsets(st, ph, k, side_of(ph, k), mates)
        near, x, y = nearest_surface_within(mates, n_m, ph.robot_radius, REPULSION)
        if near:  # sett(away, away.t + pi) of away = vec(closest)
            return sett_t(atan2(y, x) + PI), may_kick
    tgx, tgy = ego_their_goal_xy(st, ph, k)
    if num == 0:
        if br > GOALIE_FAR:
            yy = by
            if (by > 0.0 and py > GOALIE_BAND) or (by < 0.0 and py < -GOALIE_BAND):
                yy = 0.0
            return atan2(yy, gox), may_kick  # vec(Go.x, y)
    elif num == 1:
        if br > FAR_AWAY or vlen(px, py) > FAR_AWAY:
            cx = CHERRY_X if px + gox > 0.0 else -CHERRY_X
            x, y = cx - px, 0.0 - py  # vec(cherry) - P; cherry's own angle 0 or pi
            return (atan2(y, x) if vlen(x, y) > 0.0 else (0.0 if cx > 0.0 else PI)), may_kick
    elif num == 2 or num == 4:
        if br > FAR_AWAY:
            x, y, _ = behind_ball_t(bx, by, tgx, tgy, FAR_AWAY)  # back spot
            return atan2(y + WING if num == 2 else y - WING, x), may_kick
    elif num > 4:  # no role in the original (teams of more than five)
        return 0.0, may_kick
    if br > KICK_DIST:
        return behind_ball_t(bx, by, tgx, tgy, R)[2], may_kick  # the kick spot
    return atan2(by, bx), may_kick


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    for k in range(first, stop):
        h, may_kick = heading_and_kick(st, ph, k, mates)
        st.commands[k, C_HEADING] = h
        st.commands[k, C_SPEED] = 1.0
        st.commands[k, C_KICK] = 1.0 if (may_kick and can_kick(st, ph, k)) else 0.0

