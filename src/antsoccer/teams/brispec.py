"""BriSpec (Brian McNamara): BrianTeam with a goalie and a forward, decision-exact
(``spec/ladder/BriSpec.md``).

Players 2, 3 and 4 are plain BrianTeam players (:func:`antsoccer.teams.brian.heading_and_kick`,
unchanged: they see the goalie and the forward in ``closestTo`` and in the repulsion).
Player 0 is a goalie: it steers at the point 0.06 m from (its goal-line x, ball y clamped
to +-0.21) toward the ball, a point beyond the robot's reach (|x| >= 1.31 m), so it slides
along its end wall.  Player 1 plays BrianTeam only in its zone (West x > -0.1, East
x < +0.1, strict) and otherwise runs for the centre spot.  The goalie, and the forward
outside its zone, kick whenever they can, whatever they face.  Speed is always 1.

Quirks kept: the goalie's clamp is +-0.21 (BrianTeam's GOAL_WIDTH 0.42), not the mouth's
+-0.25; the zone includes a 0.1 m strip of the own half; BrianTeam's statics are
debug-only and are not modelled; the goalie's write into ``ourGoal`` (aliasing) is never
read again in its tick, so it needs no modelling either.
"""

from numba import njit

from antsoccer.sim.sensing import (
    can_kick,
    ego_ball_xy,
    ego_our_goal_xy,
    ego_their_goal_xy,
    player_number,
    position,
    team_range,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED
from antsoccer.sim.vec import normalize_rad, setr, sety, vadd, vec, vsub
from antsoccer.teams.brian import GOAL_WIDTH, heading_and_kick, toward_t

GOALIE_STEP = 0.06  # m: the goalie's target lies this far from its goal-line point
ZONE_X = 0.1  # m: player 1 plays BrianTeam only beyond -0.1 (West) / below +0.1 (East)


@njit(cache=True)
def goalie_heading(st, ph, k):
    """Heading (rad, in [0, 2pi]) of the goalie, robot k: the bearing of the point
    GOALIE_STEP from (ourGoal.x, clamp(ball.y, +-0.21)) toward the ball, with the
    original's Vec2 bookkeeping (every point global, built as ego + me)."""
    px, py = position(st, k)
    me = vec(px, py)
    ebx, eby = ego_ball_xy(st, k)
    ball = vadd(vec(ebx, eby), me)
    eogx, eogy = ego_our_goal_xy(st, ph, k)
    g = vadd(vec(eogx, eogy), me)  # ourGoal
    _, etgy = ego_their_goal_xy(st, ph, k)
    theirgoaly = etgy + py
    topy = theirgoaly + GOAL_WIDTH / 2
    boty = theirgoaly - GOAL_WIDTH / 2
    if ball[1] > topy:
        g = sety(g, topy)
    elif ball[1] < boty:
        g = sety(g, boty)
    else:
        g = sety(g, ball[1])
    v = vsub(vec(ball[0], ball[1]), g)
    v = setr(v, GOALIE_STEP)
    v = vsub(vadd(v, g), me)
    return normalize_rad(v[3])


@njit(cache=True, inline="always")
def heading_and_kick_brispec(st, ph, k, mates, opps):
    """(heading, kick flag) of robot k: the goalie's or the out-of-zone forward's rule
    (both kick whenever they can), else BrianTeam's."""
    num = player_number(ph, k)
    if num == 0:
        return goalie_heading(st, ph, k), True
    if num == 1:
        px, py = position(st, k)
        eogx, _ = ego_our_goal_xy(st, ph, k)
        west = eogx + px < 0.0  # ourGoal.x < 0
        if not ((west and px > -ZONE_X) or (not west and px < ZONE_X)):
            return toward_t(px, py, 0.0, 0.0), True  # bearing(vec(0, 0) - me)
    return heading_and_kick(st, ph, k, mates, opps)


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    for k in range(first, stop):
        h, kick = heading_and_kick_brispec(st, ph, k, mates, opps)
        st.commands[k, C_HEADING] = h
        st.commands[k, C_SPEED] = 1.0
        st.commands[k, C_KICK] = 1.0 if (kick and can_kick(st, ph, k)) else 0.0
