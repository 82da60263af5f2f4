"""BasicTeam (TeamBots' example team without Clay), decision-exact (``opponents.md`` 3).

Each player heads for a role spot, all egocentric (m): the goalie (player 0) for the
midpoint of its goal and the ball, the midback (1) for ``backspot`` 0.30 m behind the
ball on the line from their goal through it, north (2) / south (4) for backspot
+-0.7 m in y (often beyond the side walls), and everyone for the ``kickspot`` 0.06 m
behind the ball, or the ball itself, when near it.  All but the lead forward (3) head
straight away from the nearest teammate when its *surface* is closer than 0.3 m.
Speed is always 1 and every robot kicks whenever it can, whatever it faces.
Quirks kept: teammates are empty at time 0 (no repulsion), the source comment calls
backspot "three radii" (it is five).
"""

from numba import njit

from antsoccer.sim.fdlibm import atan2
from antsoccer.sim.sensing import (
    can_kick,
    ego_ball,
    ego_ball_xy,
    ego_our_goal,
    ego_our_goal_xy,
    ego_their_goal,
    ego_their_goal_xy,
    nearest_surface_within,
    player_number,
    sense_robots,
    sense_side_offsets,
    side_of,
    team_range,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED
from antsoccer.sim.vec import PI, setr, setr_xy, sett, sett_t, vadd, vec, vlen, vsub

R = 0.06  # robot radius (abstract_robot.RADIUS)


@njit(cache=True, inline="always")
def _decide_one(st, ph, k, mates, opps):
    b = ego_ball(st, k)
    og = ego_our_goal(st, ph, k)
    tg = ego_their_goal(st, ph, k)
    n_m, _ = sense_robots(st, ph, k, mates, opps)
    # nearest teammate (surface), from a sentinel of length 99999
    cr = 99999.0
    cx = 99999.0
    cy = 0.0
    for i in range(n_m):
        if mates[i, 2] < cr:
            cr = mates[i, 2]
            cx = mates[i, 0]
            cy = mates[i, 1]
    num = player_number(ph, k)
    if num > 4:  # no role in the original (teams of more than five): result (0, 0)
        return 0.0
    bx = vec(b[0], b[1])
    if num == 3:
        res = vadd(setr(vsub(bx, tg), R), b) if b[2] > 0.3 else b
        return res[3]
    if b[2] > 0.5:
        if num == 0:
            g = vec(og[0] + b[0], og[1] + b[1])
            res = setr(g, g[2] * 0.5)
        else:
            back = vadd(setr(vsub(bx, tg), R * 5), b)
            if num == 1:
                res = back
            elif num == 2:
                res = vec(back[0], back[1] + 0.7)
            else:
                res = vec(back[0], back[1] - 0.7)
    elif b[2] > (0.1 if num == 0 else 0.3):
        res = vadd(setr(vsub(bx, tg), R), b)
    else:
        res = b
    if cr < 0.3:
        a = vec(cx, cy)
        res = sett(a, a[3] + PI)
    return res[3]


@njit(cache=True)
def behind_ball_t(bx, by, tgx, tgy, m):
    """(x, y, angle) of vadd(setr(vsub(vec(b), tg), m), b) for m > 0 (a spot m behind
    the ball on the line from their goal through it), with TeamBots' zero-length rule."""
    qx = bx - tgx
    qy = by - tgy
    qt = atan2(qy, qx) if vlen(qx, qy) > 0.0 else atan2(by, bx)  # vec(b)'s angle
    jx, jy = setr_xy(qt, m)
    x = jx + bx
    y = jy + by
    return x, y, (atan2(y, x) if vlen(x, y) > 0.0 else qt)


@njit(cache=True, inline="always")
def heading_of(st, ph, k, mates):
    """:func:`_decide_one`, bit for bit, computing only the angles that are read and
    sensing teammates only for the robots they can repel (the repulsion, when it acts,
    replaces the role's vector, so the role is computed only when it does not)."""
    num = player_number(ph, k)
    if num > 4:  # no role in the original (teams of more than five): result (0, 0)
        return 0.0
    bx, by = ego_ball_xy(st, k)
    br = vlen(bx, by)
    tgx, tgy = ego_their_goal_xy(st, ph, k)
    if num == 3:
        return behind_ball_t(bx, by, tgx, tgy, R)[2] if br > 0.3 else atan2(by, bx)
    n_m = sense_side_offsets(st, ph, k, side_of(ph, k), mates)
    near, x, y = nearest_surface_within(mates, n_m, ph.robot_radius, 0.3)
    if near:  # sett(a, a.t + pi)[3] of a = vec(nearest)
        return sett_t(atan2(y, x) + PI)
    if br > 0.5:
        if num == 0:  # setr(g, |g| / 2) keeps g's angle
            ogx, ogy = ego_our_goal_xy(st, ph, k)
            return atan2(ogy + by, ogx + bx)
        x, y, t = behind_ball_t(bx, by, tgx, tgy, R * 5)
        if num == 1:
            return t
        return atan2(y + 0.7, x) if num == 2 else atan2(y - 0.7, x)
    if br > (0.1 if num == 0 else 0.3):
        return behind_ball_t(bx, by, tgx, tgy, R)[2]
    return atan2(by, bx)


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    for k in range(first, stop):
        st.commands[k, C_HEADING] = heading_of(st, ph, k, mates)
        st.commands[k, C_SPEED] = 1.0
        st.commands[k, C_KICK] = 1.0 if can_kick(st, ph, k) else 0.0
