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

from antsoccer.sim.fdlibm import atan2
from antsoccer.sim.sensing import (
    SENSE_SLACK,
    approx_surface,
    can_kick,
    ego_ball_xy,
    ego_our_goal_xy,
    ego_their_goal_xy,
    nearest_surface_within,
    position,
    sense_side_offsets,
    side_of,
    surface_from_offset,
    team_range,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED
from antsoccer.sim.vec import PI, TWO_PI, sett_t, vadd, vec, vlen, vsub, wrap_pi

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
def closest_to_xy(px, py, qx, qy, mates, n_m):
    """:func:`closest_to` of me = (px, py) and p = (qx, qy), without the angles it never
    reads: the same components and lengths, in the same order (mates need no column 3)."""
    my = vlen(px - qx, py - qy)
    for i in range(n_m):
        their = vlen((mates[i, 0] + px) - qx, (mates[i, 1] + py) - qy)
        if their < my - CLOSEST_FUDGE:
            return False
    return True


@njit(cache=True, inline="always")  # called with an array: inlined, no argument stores
def closest_to_offsets(px, py, qx, qy, rows, n, rs):
    """:func:`closest_to_xy` over teammates given as centre offsets (``sense_side_offsets``,
    robots of radius rs): a trig-free surface vector decides every teammate whose
    distance is not within SENSE_SLACK of the threshold; the others get the exact one."""
    my = vlen(px - qx, py - qy)
    thr = my - CLOSEST_FUDGE
    for i in range(n):
        sx, sy = approx_surface(rows[i, 0], rows[i, 1], rows[i, 2], rs)
        their = vlen((sx + px) - qx, (sy + py) - qy)
        if their >= thr + SENSE_SLACK:  # the exact distance is >= thr too
            continue
        if their >= thr - SENSE_SLACK:  # borderline: the exact surface vector decides
            sx, sy, _ = surface_from_offset(rows[i, 0], rows[i, 1], rs)
            if not vlen((sx + px) - qx, (sy + py) - qy) < thr:
                continue
        return False
    return True


@njit(cache=True)
def toward_t(px, py, bx, by):
    """``toward(me, b)[3]``: the angle of vsub(vec(b), me), whose old angle is vec(b)'s."""
    x, y = bx - px, by - py
    return atan2(y, x) if vlen(x, y) > 0.0 else atan2(by, bx)


@njit(cache=True, inline="always")
def heading_and_kick(st, ph, k, mates, opps):
    """(heading, kick flag) of robot k.

    The original builds every point as a full vector (``vec``, ``vadd``, ``vsub``), i.e.
    re-derives each angle by atan2; here only the angles that are read are computed, from
    the very same components (``x if r > 0 else old`` keeps TeamBots' zero-length rule),
    and teammates / opponents are sensed only on the paths that read them.
    """
    px, py = position(st, k)
    ebx, eby = ego_ball_xy(st, k)  # ego_ball's components; its angle only if behind
    ballx = ebx + px  # ball = vadd(vec(eb), me)
    bally = eby + py
    eogx, eogy = ego_our_goal_xy(st, ph, k)
    ourgoalx = eogx + px  # ourgoal = vadd(vec(eog), me)
    ourgoaly = eogy + py
    west = ourgoalx < 0.0
    east = not west
    etgx, etgy = ego_their_goal_xy(st, ph, k)
    theirgoalx = etgx + px
    theirgoaly = etgy + py
    topy = theirgoaly + GOAL_WIDTH / 2  # top = vec(theirgoal.x, theirgoal.y + w/2)
    boty = theirgoaly - GOAL_WIDTH / 2

    close = not (vlen(px - ballx, py - bally) > ROBOT_RADIUS + BALL_RADIUS + CLOSENESS)
    behind = (ballx < px) if east else (ballx > px)
    t_top = 0.0
    t_bot = 0.0
    if behind:
        ebt = atan2(eby, ebx)  # ego_ball's angle (vec: always atan2)
        # vsub(top, me)[3], the old angle being top's own (vec)
        x, y = theirgoalx - px, topy - py
        t_top = atan2(y, x) if vlen(x, y) > 0.0 else atan2(topy, theirgoalx)
        x, y = theirgoalx - px, boty - py
        t_bot = atan2(y, x) if vlen(x, y) > 0.0 else atan2(boty, theirgoalx)
        behind = between(0.0, wrap_pi(t_top - ebt), wrap_pi(t_bot - ebt))
    have_ball = close and behind

    if have_ball:
        t_ball = toward_t(px, py, ballx, bally)
        # toward(me, top / bot) equal vsub(top / bot, me): vec(top) has top's angle
        if east:
            clear_shot = between(wrap_2pi(t_ball), wrap_2pi(t_top), wrap_2pi(t_bot))
        else:
            clear_shot = between(wrap_pi(t_ball), wrap_pi(t_top), wrap_pi(t_bot))
        # toward(me, etg)[2]: the shoot-distance bug
        if clear_shot and vlen(etgx - px, etgy - py) < SHOOT_DISTANCE:
            return t_ball, True
        in_goalbox = px > GOAL_X if east else px < -GOAL_X
        return t_ball, in_goalbox  # clear, or dribble without kicking

    rs = ph.robot_radius
    n_m = sense_side_offsets(st, ph, k, side_of(ph, k), mates)
    if closest_to_offsets(px, py, ballx, bally, mates, n_m, rs):
        off = ROBOT_RADIUS + FUDGE
        tx = ballx + off if east else ballx - off  # target = vec(tx, ball.y)
        x, y = tx - px, bally - py  # vsub(target, me)
        t = atan2(y, x) if vlen(x, y) > 0.0 else atan2(bally, tx)
        if close:  # near the ball but not behind it: run round it
            if (py > TOP_HALF_Y) != east:
                t = t + PI / 3
            else:
                t = t - PI / 3
        return sett_t(t), False  # sett((1, 0), t)[3]

    # both tests are pure: the cheap one first
    if ((px > 0.0) == west) and closest_to_offsets(px, py, ourgoalx, ourgoaly, mates, n_m, rs):
        # toward(me, vec(0, 0))[3]: vec(0, 0) has angle atan2(0, 0) = 0
        x, y = 0.0 - px, 0.0 - py
        return (atan2(y, x) if vlen(x, y) > 0.0 else atan2(0.0, 0.0)), False

    # get away from the nearest opponent / teammate surface within 0.12 / 0.24 m
    n_o = sense_side_offsets(st, ph, k, 1 - side_of(ph, k), opps)
    # (only the nearest counts, from a sentinel of length 99999: any longer one is alike)
    near, x, y = nearest_surface_within(opps, n_o, rs, 2 * ROBOT_RADIUS)
    if near:
        return sett_t(atan2(y, x) + PI), False  # sett(o, o.t + pi)[3], o.t = vec's angle
    near, x, y = nearest_surface_within(mates, n_m, rs, 4 * ROBOT_RADIUS)
    if near:
        return sett_t(atan2(y, x) + PI), False
    return toward_t(px, py, ballx, bally), False


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    for k in range(first, stop):
        h, kick = heading_and_kick(st, ph, k, mates, opps)
        st.commands[k, C_HEADING] = h
        st.commands[k, C_SPEED] = 1.0
        st.commands[k, C_KICK] = 1.0 if (kick and can_kick(st, ph, k)) else 0.0
