"""The learning team's five actions and its goalie, built from the two primitives.

``shared/spec/learning-team.md`` section 2.  Everything here is in the team's own frame
(it attacks +x: the opponent goal centre is (+L, 0), the home goal (-L, 0)).

| id | action        | towards                     | away from | kicks |
|----|---------------|-----------------------------|-----------|-------|
| 0  | attack        | ball, aiming at their goal  |           | yes   |
| 1  | support       | their goal                  | ball      | no    |
| 2  | defend        | ball and home goal          |           | no    |
| 3  | pass_closest  | ball, aiming at the teammate closest to me             | | yes |
| 4  | pass_forward  | ball, aiming at the teammate closest to their goal     | | yes |
| 5  | goalie        | its spot on the goalie line |           | optional |

- "Towards the ball while aiming at a point" is
  :func:`~antsoccer.behaviors.fields.circular_approach`; the robot kicks as soon as the
  aim point is within the orientation threshold of its heading and the ball is kickable
  (the caller checks ``can_kick``).
- defend = the sum of two unit pulls (ball, home goal): zero anywhere on the segment
  between them, so the robot settles on the line between ball and home goal.
- support = a pull towards their goal (gain ``support_goal_gain``) plus "away from the
  ball" as a spring (pushes inside ``support_sphere``, pulls back beyond it) plus a push
  out of the ball-goal lane (``support_lane_*``): it settles ahead of and beside the
  ball, out of the attacker's shooting lane.  With ``support_lane_gain = 0`` it is the
  pure two-primitive field (then it settles on the lane, ahead of the ball).
- Always added for the field players: repulsion from every other robot and from the
  walls (:mod:`~antsoccer.behaviors.fields`).
- A pass with no eligible teammate in sight (first tick, a team of one) falls back to attack.
- goalie: attraction to the point of the goalie line (``goalie_line`` in front of the goal
  line) where the line from the ball to the centre of its goal crosses it, clamped to the
  goal mouth.

Parameters come in one float64 block ``prm`` whose slots are the ``P_*`` constants below
(:func:`params_from` fills it from a config object with the same attribute names as
:class:`~antsoccer.learning.config.LearnerConfig`); geometry comes from the game's
``Physics`` tuple ``ph``.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from antsoccer.behaviors.fields import (
    ZERO_FORCE,
    attraction,
    circular_approach,
    facing,
    repulsion,
    repulsion_magnitude,
    spring_away,
    to_command,
    walls_repulsion,
)
from antsoccer.sim.sensing import heading, mirror_heading
from antsoccer.sim.state import C_HEADING, C_SPEED
from antsoccer.sim.vec import CLEAR

ATTACK, SUPPORT, DEFEND, PASS_CLOSEST, PASS_FORWARD, GOALIE = range(6)
ACTION_NAMES = ("attack", "support", "defend", "pass_closest", "pass_forward", "goalie")

(P_RAMP, P_ROBOT_S, P_ROBOT_SAFE, P_WALL_S, P_WALL_SAFE, P_ROBOT_GAIN, P_WALL_GAIN,
 P_APPROACH, P_CIRCLE, P_BEHIND, P_DEF_BALL, P_DEF_GOAL, P_SUP_GOAL, P_SUP_S, P_SUP_SAFE,
 P_SUP_LANE_S, P_SUP_LANE_GAIN, P_KICK_COS, P_GOALIE_LINE, P_GOALIE_KICKS,
 P_PASS_GOALIE, P_CONE_COS) = range(22)
N_PARAMS = 22

#: the ball must be this close (centre to centre, m) before a kick is even considered
KICK_CONSIDER = 0.1


def params_from(cfg) -> np.ndarray:
    """The parameter block of a config (a LearnerConfig or anything with its attributes)."""
    p = np.zeros(N_PARAMS)
    p[P_RAMP] = cfg.attraction_ramp
    p[P_ROBOT_S] = cfg.robot_sphere
    p[P_ROBOT_SAFE] = cfg.robot_safety
    p[P_WALL_S] = cfg.wall_sphere
    p[P_WALL_SAFE] = cfg.wall_safety
    p[P_ROBOT_GAIN] = cfg.robot_gain
    p[P_WALL_GAIN] = cfg.wall_gain
    p[P_APPROACH] = cfg.approach_radius
    p[P_CIRCLE] = cfg.circle_radius
    p[P_BEHIND] = cfg.behind_distance
    p[P_DEF_BALL] = cfg.defend_ball_gain
    p[P_DEF_GOAL] = cfg.defend_goal_gain
    p[P_SUP_GOAL] = cfg.support_goal_gain
    p[P_SUP_S] = cfg.support_sphere
    p[P_SUP_SAFE] = cfg.support_safety
    p[P_SUP_LANE_S] = cfg.support_lane_sphere
    p[P_SUP_LANE_GAIN] = cfg.support_lane_gain
    p[P_KICK_COS] = math.cos(math.radians(cfg.kick_threshold_deg))
    p[P_GOALIE_LINE] = cfg.goalie_line
    p[P_GOALIE_KICKS] = 1.0 if cfg.goalie_kicks else 0.0
    p[P_PASS_GOALIE] = 1.0 if cfg.pass_to_goalie else 0.0
    p[P_CONE_COS] = math.cos(math.radians(cfg.dribble_cone_deg))
    return p


@njit(cache=True, inline="always")
def _receiver_offset(action, me, j, team, goalie, prm, half_length):
    """(eligible, dx, dy): may teammate j receive the pass, and the vector whose length
    ranks it (to it from me for pass_closest, from it to their goal centre otherwise)."""
    if j == me or (j == goalie and prm[P_PASS_GOALIE] == 0.0):
        return False, 0.0, 0.0
    if action == PASS_CLOSEST:
        return True, team[j, 0] - team[me, 0], team[j, 1] - team[me, 1]
    return True, half_length - team[j, 0], team[j, 1]


@njit(cache=True, inline="always")
def pass_receiver(action, me, team, n_team, goalie, see_others, prm, half_length):
    """Team index of the receiver of a pass (-1: nobody eligible): the least distance
    (hypot), the first of equals."""
    if not see_others:
        return -1
    # by squared distances first: when one is clearly the least, it is hypot's least too
    best = -1
    best_q = math.inf
    second_q = math.inf
    for j in range(n_team):
        ok, dx, dy = _receiver_offset(action, me, j, team, goalie, prm, half_length)
        if not ok:
            continue
        q = dx * dx + dy * dy
        if q < best_q:
            second_q = best_q
            best_q = q
            best = j
        elif q < second_q:
            second_q = q
    if best < 0 or best_q * CLEAR < second_q:
        return best
    # a near tie: hypot decides, as it always did
    best = -1
    best_d = math.inf
    for j in range(n_team):
        ok, dx, dy = _receiver_offset(action, me, j, team, goalie, prm, half_length)
        if not ok:
            continue
        d = math.hypot(dx, dy)
        if d < best_d:
            best_d = d
            best = j
    return best


@njit(cache=True, inline="always")
def support_field(mx, my, bx, by, me, prm, half_length):
    """Towards their goal, away from the ball (spring) and out of the ball-goal lane."""
    gx = half_length
    fx, fy = attraction(gx - mx, -my, prm[P_RAMP])
    fx *= prm[P_SUP_GOAL]
    fy *= prm[P_SUP_GOAL]
    sx, sy = spring_away(bx - mx, by - my, prm[P_SUP_S], prm[P_SUP_SAFE])
    fx += sx
    fy += sy
    if prm[P_SUP_LANE_GAIN] > 0.0:
        # closest point of the segment ball -> goal centre
        lx = gx - bx
        ly = -by
        ll = lx * lx + ly * ly
        t = 0.0
        if ll > 0.0:
            t = ((mx - bx) * lx + (my - by) * ly) / ll
            t = min(1.0, max(0.0, t))
        qx = bx + t * lx
        qy = by + t * ly
        hx = mx - qx
        hy = my - qy
        h = math.sqrt(hx * hx + hy * hy)
        if h < prm[P_SUP_LANE_S]:
            if h <= 1e-9:  # exactly on the lane: step to a side (left for even robots)
                nx = -ly
                ny = lx
                nl = math.sqrt(nx * nx + ny * ny)
                if nl <= 0.0:
                    nx, ny, nl = 0.0, 1.0, 1.0
                side = 1.0 if me % 2 == 0 else -1.0
                hx, hy = side * nx / nl, side * ny / nl
            else:
                hx /= h
                hy /= h
            m = repulsion_magnitude(h, prm[P_SUP_LANE_S], 0.0) * prm[P_SUP_LANE_GAIN]
            fx += m * hx
            fy += m * hy
    return fx, fy


@njit(cache=True, inline="always")
def field_player(action, me, team, n_team, goalie, see_others, opps, n_opps, bx, by, hdg,
                 prm, ph):
    """One tick of a field player's action, own frame.

    team / opps: own-frame positions (rows), me: the robot's row, hdg: its heading (own
    frame).  Returns (fx, fy, want_kick): the summed force and whether the robot wants to
    kick now (the caller adds ``can_kick``).
    """
    L = ph.half_length
    mx = team[me, 0]
    my = team[me, 1]
    dbx = bx - mx
    dby = by - my
    fx = 0.0
    fy = 0.0
    aim_x = 0.0
    aim_y = 0.0
    aims = False
    act = action
    if act in (PASS_CLOSEST, PASS_FORWARD):
        j = pass_receiver(act, me, team, n_team, goalie, see_others, prm, L)
        if j < 0:
            act = ATTACK
        else:
            aim_x = team[j, 0]
            aim_y = team[j, 1]
            aims = True
    if act == ATTACK:
        aim_x = L
        aim_y = 0.0
        aims = True
    if aims:
        fx, fy = circular_approach(dbx, dby, aim_x - mx, aim_y - my, prm[P_APPROACH],
                                   prm[P_CIRCLE], prm[P_BEHIND], prm[P_RAMP], prm[P_CONE_COS])
    elif act == DEFEND:
        ax, ay = attraction(dbx, dby, prm[P_RAMP])
        gx, gy = attraction(-L - mx, -my, prm[P_RAMP])
        fx = prm[P_DEF_BALL] * ax + prm[P_DEF_GOAL] * gx
        fy = prm[P_DEF_BALL] * ay + prm[P_DEF_GOAL] * gy
    else:  # SUPPORT
        fx, fy = support_field(mx, my, bx, by, me, prm, L)
    # always added: other robots and the walls
    rg = prm[P_ROBOT_GAIN]
    if rg > 0.0 and see_others:
        for j in range(n_team):
            if j != me:
                rx, ry = repulsion(team[j, 0] - mx, team[j, 1] - my, prm[P_ROBOT_S],
                                   prm[P_ROBOT_SAFE])
                fx += rg * rx
                fy += rg * ry
        for j in range(n_opps):
            rx, ry = repulsion(opps[j, 0] - mx, opps[j, 1] - my, prm[P_ROBOT_S],
                               prm[P_ROBOT_SAFE])
            fx += rg * rx
            fy += rg * ry
    wg = prm[P_WALL_GAIN]
    if wg > 0.0:
        wx, wy = walls_repulsion(mx, my, L, ph.half_width, ph.goal_half_width, ph.corner_x,
                                 ph.corner_y, ph.corner_radius, prm[P_WALL_S],
                                 prm[P_WALL_SAFE])
        fx += wg * wx
        fy += wg * wy
    want = False
    if aims and dbx * dbx + dby * dby < KICK_CONSIDER * KICK_CONSIDER:
        want = facing(hdg, aim_x - mx, aim_y - my, prm[P_KICK_COS])
    return fx, fy, want


@njit(cache=True)
def goalie_spot(bx, by, prm, ph):
    """The goalie's spot (own frame): on the goalie line, on the ball-goal-centre line."""
    L = ph.half_length
    G = ph.goal_half_width
    x = -L + prm[P_GOALIE_LINE]
    if bx > x + 1e-9:
        y = by * (x + L) / (bx + L)
    else:
        y = by
    return x, min(G, max(-G, y))


@njit(cache=True, inline="always")
def goalie(mx, my, bx, by, hdg, prm, ph):
    """The goalie (not learned): (fx, fy, want_kick), own frame."""
    x, y = goalie_spot(bx, by, prm, ph)
    fx, fy = attraction(x - mx, y - my, prm[P_RAMP])
    want = False
    if prm[P_GOALIE_KICKS] != 0.0:
        dbx = bx - mx
        dby = by - my
        if dbx * dbx + dby * dby < KICK_CONSIDER * KICK_CONSIDER:
            want = facing(hdg, 1.0, 0.0, 0.0)
    return fx, fy, want


@njit(cache=True)
def drive_along(st, ph, k, fx, fy):
    """Command robot k along the force (fx, fy) of its team's own frame (:func:`to_command`):
    the heading wrapped to [0, 2 pi) and mirrored to the world, the speed the force's
    length clipped to 1; a zero force keeps the robot's heading and stops it."""
    h_own, speed = to_command(fx, fy, 0.0)
    _command(st, ph, k, h_own, speed)


@njit(cache=True, inline="always")
def command_heading(st, ph, k, fx, fy, h_own):
    """:func:`drive_along` given the force's own-frame heading ``h_own`` = atan2(fy, fx),
    computed by the caller (used only when the force is not zero)."""
    m = math.sqrt(fx * fx + fy * fy)
    if m <= ZERO_FORCE:
        _command(st, ph, k, 0.0, 0.0)
    else:
        _command(st, ph, k, h_own, min(1.0, m))


@njit(cache=True, inline="always")
def _command(st, ph, k, h_own, speed):
    if speed > 0.0:
        st.commands[k, C_HEADING] = mirror_heading(ph, k, h_own if h_own >= 0.0
                                                   else h_own + 2.0 * math.pi)
    else:
        st.commands[k, C_HEADING] = heading(st, k)
    st.commands[k, C_SPEED] = speed
