"""CDTeamHetero (C. Dima): BasicTeam plus a closest-to-ball test, decision-exact
(``spec/ladder/CDTeamHetero.md``).

Every robot that thinks it is closest to the ball (no teammate surface point nearer the
ball by more than 0.06 m) goes for BasicTeam's kick spot (0.06 m behind the ball on the
line from their goal), at full speed beyond 0.1 m of the ball, at half speed nearer.  The
others take role spots (ego vectors, m): player 4 a forward (the kick spot shifted 0.18 m
south, or a "centre" point (-+0.09, 0) while the ball is in our half), player 3 a
midfielder (the back spot 0.21 m behind the ball, or the centre point shifted 0.36 m
south), players 2, 1, 0 on arcs of radius 1.2, 0.8 and 0.44 / 0.68 m round a point 0.4 m
behind the own goal, on its line to the ball.  Role spots within 0.03 m stop the robot.
Heading away from the nearest teammate (surface <= 0.10 m) and then (players 1-4) from
"the closest opponent" (<= 0.10 m) overrides the heading but not the speed.  Every robot
kicks whenever it can.

Quirks kept: the closest opponent is the *last* one (scene order) nearer than the closest
teammate (the original compares with the wrong length); near the ball with the kick spot
beyond it, the closest robot drives due north or south (the x of its target dropped);
the south shifts are global -y for both sides; at time 0 teammates and opponents are
empty, so every robot is closest and the closest opponent is the length-99999 sentinel.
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
    player_number,
    position,
    sense_side,
    sense_side_offsets,
    side_of,
    surface_from_offset,
    team_range,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED
from antsoccer.sim.vec import PI, setr_xy, sett_t, vlen
from antsoccer.teams.basic import behind_ball_t

R = 0.06  # ROBOT_RADIUS and abstract_robot.RADIUS
GOAL_WIDTH = 0.4
CENTRE_OFFSET = 1.5 * R  # 0.09 m: the centre point's distance from the field centre
BACKSPOT = 3.5 * R  # 0.21 m
NEAR_BALL = 0.1  # m: the closest robot slows to half speed within it
FALSE_KICK = 2 * R  # 0.12 m: y offset of the due-north/south target
SOUTH_4 = 3 * R  # 0.18 m: player 4's southward shift
SOUTH_3 = 6 * R  # 0.36 m: player 3's
ARC_2 = 3 * GOAL_WIDTH  # 1.2000000000000002 m
ARC_1 = 2 * GOAL_WIDTH  # 0.8 m
ARC_0_BLOCKED = 1.7 * GOAL_WIDTH  # 0.68 m: goalie's arc with an opponent within BLOCKED
ARC_0 = 1.1 * GOAL_WIDTH  # 0.44000000000000006 m
BLOCKED = 2 * R  # 0.12 m
STOP = 0.5 * R  # 0.03 m
REPULSION = 0.10  # m, surface distance (non-strict)
SENTINEL = 99999.0
#: m: tests decided from trig-free surface lengths by more than this (4x the bound on
#: their error, SENSE_SLACK) have the exact outcome; nearer ones are decided exactly
MARGIN = 4 * SENSE_SLACK


@njit(cache=True)
def centre_point(gox, goy, gtx, gty):
    """(x, y, angle) of the ego vector to the virtual centre: (Gt - Go) rescaled to
    |Gt - Go| / 2 - 0.09 along its stored angle, plus Go (for East the angle pi leaves a
    1e-16 residue in y, as in the original)."""
    dx = gtx - gox
    dy = gty - goy
    d = vlen(dx, dy)
    t = atan2(dy, dx) if d > 0.0 else atan2(gty, gtx)  # vec(Gt) - Go
    sx, sy = setr_xy(t, d / 2 - CENTRE_OFFSET)
    x = sx + gox
    y = sy + goy
    return x, y, (atan2(y, x) if vlen(x, y) > 0.0 else t)


@njit(cache=True)
def sety_t(x, y, t):
    """(r, angle) of a vector of angle t after ``sety(y)`` (components x, y)."""
    r = vlen(x, y)
    return r, (atan2(y, x) if r > 0.0 else t)


@njit(cache=True)
def sense_exact(st, ph, k, mates, opps):
    """The sensed quantities the decision reads, from the full surface vectors, as the
    original computes them: (closest, teammate repulsion, its heading, opponent
    repulsion, its heading, goalie blocked).  The readable form of :func:`sense_fast`."""
    bx, by = ego_ball_xy(st, k)
    br = vlen(bx, by)
    side = side_of(ph, k)
    n_m = sense_side(st, ph, k, side, mates, False)
    n_o = sense_side(st, ph, k, 1 - side, opps, False)
    ct_r = SENTINEL  # closest teammate: strict, first wins
    ct_i = -1
    for i in range(n_m):
        if mates[i, 2] < ct_r:
            ct_r = mates[i, 2]
            ct_i = i
    co_r = SENTINEL  # "closest" opponent: the last one nearer than the closest teammate
    co_i = -1
    for i in range(n_o):
        if opps[i, 2] < ct_r:
            co_r = opps[i, 2]
            co_i = i
    closest = True
    for i in range(n_m):
        if vlen(bx - mates[i, 0], by - mates[i, 1]) + R < br:
            closest = False
            break
    rep_t = ct_r <= REPULSION
    away_t = sett_t(atan2(mates[ct_i, 1], mates[ct_i, 0]) + PI) if rep_t else 0.0
    rep_o = co_r <= REPULSION
    away_o = sett_t(atan2(opps[co_i, 1], opps[co_i, 0]) + PI) if rep_o else 0.0
    return closest, rep_t, away_t, rep_o, away_o, co_r <= BLOCKED


@njit(cache=True)
def _away(rows, i, R):
    """sett(v, v.t + pi)'s angle of the exact surface vector v of row i (centre offsets)."""
    x, y, _ = surface_from_offset(rows[i, 0], rows[i, 1], R)
    return sett_t(atan2(y, x) + PI)


@njit(cache=True, inline="always")
def sense_fast(st, ph, k, mates, opps):
    """(ok, ...) :func:`sense_exact`'s values from centre offsets, without trig: every
    surface length is taken as max(d - R, 0), within SENSE_SLACK of the exact one, so a
    test decided by more than MARGIN has the exact outcome.  ok is False (nothing
    decided) when some test is within MARGIN of its threshold."""
    bx, by = ego_ball_xy(st, k)
    br = vlen(bx, by)
    side = side_of(ph, k)
    rs = ph.robot_radius
    n_m = sense_side_offsets(st, ph, k, side, mates)
    n_o = sense_side_offsets(st, ph, k, 1 - side, opps)
    ct_a = SENTINEL  # exact when there is no teammate
    ct_i = -1
    for i in range(n_m):
        a = max(mates[i, 2] - rs, 0.0)
        if a < ct_a:
            ct_a = a
            ct_i = i
    for i in range(n_m):  # a near tie for the closest teammate: the exact lengths decide
        if i != ct_i and max(mates[i, 2] - rs, 0.0) <= ct_a + MARGIN:
            return False, False, False, 0.0, False, 0.0, False
    co_a = SENTINEL
    co_i = -1
    for i in range(n_o):
        a = max(opps[i, 2] - rs, 0.0)
        if a < ct_a - MARGIN:
            co_a = a
            co_i = i
        elif a <= ct_a + MARGIN:
            return False, False, False, 0.0, False, 0.0, False
    closest = True
    borderline = False
    for i in range(n_m):
        sx, sy = approx_surface(mates[i, 0], mates[i, 1], mates[i, 2], rs)
        d = vlen(bx - sx, by - sy) + R
        if d < br - MARGIN:
            closest = False
            break
        if d <= br + MARGIN:
            borderline = True
    if closest and borderline:
        return False, False, False, 0.0, False, 0.0, False
    if (abs(ct_a - REPULSION) <= MARGIN or abs(co_a - REPULSION) <= MARGIN
            or abs(co_a - BLOCKED) <= MARGIN):
        return False, False, False, 0.0, False, 0.0, False
    rep_t = ct_a <= REPULSION
    away_t = _away(mates, ct_i, rs) if rep_t else 0.0
    rep_o = co_a <= REPULSION
    away_o = _away(opps, co_i, rs) if rep_o else 0.0
    return True, closest, rep_t, away_t, rep_o, away_o, co_a <= BLOCKED


@njit(cache=True, inline="always")
def heading_and_speed(st, ph, k, closest, rep_t, away_t, rep_o, away_o, blocked):
    """(heading, speed) of robot k (rad, the stored angle of the chosen vector; 0..1),
    given what :func:`sense_exact` returns."""
    num = player_number(ph, k)
    px, py = position(st, k)
    bx, by = ego_ball_xy(st, k)
    br = vlen(bx, by)
    gox, goy = ego_our_goal_xy(st, ph, k)
    gtx, gty = ego_their_goal_xy(st, ph, k)
    direction = -1.0 if gtx < gox else 1.0
    in_our_half = (bx + px) * direction < 0.0  # ballabs = ego + position

    speed = 0.0
    t = 0.0  # result = (0, 0)
    if closest:
        kx, ky, kt = behind_ball_t(bx, by, gtx, gty, R)
        if br > NEAR_BALL:
            t = kt
            speed = 1.0
        else:
            speed = 0.5
            if vlen(kx, ky) > br:  # the kick spot lies beyond the ball
                s = -1.0 if py > goy else 1.0
                _, t = sety_t(0.0, ky + (2 * s) * R, 0.0)  # vec(0, 0).sety(...)
            else:
                t = kt
    elif num == 4:
        if in_our_half:
            x, y, t = centre_point(gox, goy, gtx, gty)
            speed = 1.0 if vlen(x, y) > STOP else 0.0
        else:
            kx, ky, kt = behind_ball_t(bx, by, gtx, gty, R)
            _, t = sety_t(kx, ky - SOUTH_4, kt)
            speed = 1.0
    elif num == 3:
        if not in_our_half:
            t = behind_ball_t(bx, by, gtx, gty, BACKSPOT)[2]
            speed = 1.0
        else:
            x, y, ct = centre_point(gox, goy, gtx, gty)
            r, t = sety_t(x, y - SOUTH_3, ct)
            speed = 1.0 if r > STOP else 0.0
    elif num <= 2:
        vcx = gox - direction * GOAL_WIDTH  # copy(Go).setx: 0.4 m behind our goal line
        vcy = goy
        if num == 2:
            arc = ARC_2
        elif num == 1:
            arc = ARC_1
        else:
            arc = ARC_0_BLOCKED if blocked else ARC_0
        x, y = bx - vcx, by - vcy  # vec(b) - vc
        rt = atan2(y, x) if vlen(x, y) > 0.0 else atan2(by, bx)
        sx, sy = setr_xy(rt, arc)
        x, y = sx + vcx, sy + vcy
        r = vlen(x, y)
        t = atan2(y, x) if r > 0.0 else rt
        speed = 1.0 if r > STOP else 0.0
    # (players beyond 4, in teams of more than five, keep result (0, 0) and speed 0)

    if rep_t:  # away from the closest teammate (all players)
        t = away_t
    if rep_o and num != 0:  # then from the "closest" opponent
        t = away_o
    return t, speed


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    for k in range(first, stop):
        ok, closest, rep_t, away_t, rep_o, away_o, blocked = sense_fast(st, ph, k, mates, opps)
        if not ok:
            closest, rep_t, away_t, rep_o, away_o, blocked = sense_exact(st, ph, k, mates, opps)
        h, speed = heading_and_speed(st, ph, k, closest, rep_t, away_t, rep_o, away_o, blocked)
        st.commands[k, C_HEADING] = h
        st.commands[k, C_SPEED] = speed
        st.commands[k, C_KICK] = 1.0 if can_kick(st, ph, k) else 0.0
