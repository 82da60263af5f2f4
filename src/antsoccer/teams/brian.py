"""BrianTeam (Brian McNamara's homogeneous team), decision-exact (``opponents.md`` 5).

Every player runs the same rules on global points built as ego + me (m):
with the ball (within 0.12 m of it and "behind" it, i.e. the ball is between the
directions to their posts at y +-0.21) it dribbles at the ball, kicking to shoot or to
clear from its own goal box (|x| > 1.0); otherwise, if it is (one of) the closest to the
ball, it heads 0.08 m behind the ball in x, circling +-60 degrees when within 0.12 m;
the one closest to our goal goes to the centre spot when in the attacking half; the
rest get away from an opponent surface within 0.12 m or a teammate within 0.24 m, or
head for the ball.  Speed is always 1.

Quirks kept: the shoot test measures |ego(their goal) - me|, true within 0.15 m of
(+-0.685, 0); the circling side switches at y = 0.1, not 0; ``closestTo`` compares
teammate *surface* points with a 0.05 m fudge (several robots can be closest; at time 0
every robot is); the attacking-half test is ``x > 0`` for West and ``x <= 0`` for East.
"""

from numba import njit

from antsoccer.sim.sensing import (
    can_kick,
    ego_ball,
    ego_our_goal,
    ego_their_goal,
    position,
    sense_robots,
    team_range,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED
from antsoccer.sim.vec import PI, TWO_PI, sett, vadd, vec, vsub, wrap_pi

ROBOT_RADIUS = 0.06
BALL_RADIUS = 0.01
CLOSENESS = 0.05
GOAL_WIDTH = 0.42
GOAL_X = 1.0
FUDGE = 0.02
CLOSEST_FUDGE = 0.05
SHOOT_DISTANCE = 0.3
TOP_HALF_Y = 0.1


@njit(cache=True)
def wrap_2pi(a):
    """BrianTeam's ``normalize_pi``: while a > 2pi subtract 2pi, while a < 0 add 2pi."""
    while a > TWO_PI:
        a -= TWO_PI
    while a < 0.0:
        a += TWO_PI
    return a


@njit(cache=True)
def between(a, b, c):
    return a <= max(b, c) and a >= min(b, c)


@njit(cache=True)
def toward(a, b):
    """Vector from a to b: ``new Vec2(b.x, b.y)`` minus a."""
    return vsub(vec(b[0], b[1]), a)


@njit(cache=True)
def closest_to(me, p, mates, n_m):
    """``i_am_closest_to(p)``: no teammate surface point is nearer p by more than 0.05."""
    my = vsub(vec(me[0], me[1]), p)[2]
    for i in range(n_m):
        their = vsub(vadd(vec(mates[i, 0], mates[i, 1]), me), p)[2]
        if their < my - CLOSEST_FUDGE:
            return False
    return True


@njit(cache=True)
def heading_and_kick(st, ph, k, mates, opps):
    """(heading, kick flag) of robot k."""
    px, py = position(st, k)
    me = vec(px, py)
    eb = ego_ball(st, k)
    ball = vadd(vec(eb[0], eb[1]), me)
    eog = ego_our_goal(st, ph, k)
    ourgoal = vadd(vec(eog[0], eog[1]), me)
    etg = ego_their_goal(st, ph, k)
    theirgoal = vadd(vec(etg[0], etg[1]), me)
    n_m, n_o = sense_robots(st, ph, k, mates, opps)
    west = ourgoal[0] < 0.0
    east = not west
    top = vec(theirgoal[0], theirgoal[1] + GOAL_WIDTH / 2)
    bot = vec(theirgoal[0], theirgoal[1] - GOAL_WIDTH / 2)

    close = not (vsub(vec(me[0], me[1]), ball)[2] > ROBOT_RADIUS + BALL_RADIUS + CLOSENESS)
    behind = (ball[0] < me[0]) if east else (ball[0] > me[0])
    if behind:
        rel_top = wrap_pi(vsub(top, me)[3] - eb[3])
        rel_bot = wrap_pi(vsub(bot, me)[3] - eb[3])
        behind = between(0.0, rel_top, rel_bot)
    have_ball = close and behind

    if have_ball:
        heading = toward(me, ball)[3]
        if east:
            d_ball = wrap_2pi(toward(me, ball)[3])
            d_top = wrap_2pi(toward(me, top)[3])
            d_bot = wrap_2pi(toward(me, bot)[3])
        else:
            d_ball = wrap_pi(toward(me, ball)[3])
            d_top = wrap_pi(toward(me, top)[3])
            d_bot = wrap_pi(toward(me, bot)[3])
        clear_shot = between(d_ball, d_top, d_bot)
        if clear_shot and toward(me, etg)[2] < SHOOT_DISTANCE:  # the shoot-distance bug
            return heading, True
        in_goalbox = me[0] > GOAL_X if east else me[0] < -GOAL_X
        return heading, in_goalbox  # clear, or dribble without kicking

    if closest_to(me, ball, mates, n_m):
        off = ROBOT_RADIUS + FUDGE
        target = vec(ball[0] + off, ball[1]) if east else vec(ball[0] - off, ball[1])
        t = vsub(target, me)[3]
        if close:  # near the ball but not behind it: run round it
            if (me[1] > TOP_HALF_Y) != east:
                t = t + PI / 3
            else:
                t = t - PI / 3
        return sett((1.0, 0.0, 1.0, 0.0), t)[3], False

    if closest_to(me, ourgoal, mates, n_m) and ((me[0] > 0.0) == west):
        return toward(me, vec(0.0, 0.0))[3], False

    # nearest opponent / teammate surface, from a sentinel of length 99999 (angle pi)
    o = vec(-99999.0, 0.0)
    for i in range(n_o):
        if opps[i, 2] < o[2]:
            o = (opps[i, 0], opps[i, 1], opps[i, 2], opps[i, 3])
    if o[2] < 2 * ROBOT_RADIUS:
        return sett(o, o[3] + PI)[3], False
    m = vec(-99999.0, 0.0)
    for i in range(n_m):
        if mates[i, 2] < m[2]:
            m = (mates[i, 0], mates[i, 1], mates[i, 2], mates[i, 3])
    if m[2] < 4 * ROBOT_RADIUS:
        return sett(m, m[3] + PI)[3], False
    return toward(me, ball)[3], False


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    for k in range(first, stop):
        h, kick = heading_and_kick(st, ph, k, mates, opps)
        st.commands[k, C_HEADING] = h
        st.commands[k, C_SPEED] = 1.0
        st.commands[k, C_KICK] = 1.0 if (kick and can_kick(st, ph, k)) else 0.0
