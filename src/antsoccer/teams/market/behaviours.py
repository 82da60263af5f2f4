"""MarketTeam's behaviours: one force field per role, in the team's own frame (it attacks
+x), built from :mod:`antsoccer.behaviors.fields`; heading along the sum and speed its
length clipped to 1.  Always added (except for the goalie): the repulsion from the other
robots ``gain (S - d) / (S - s)`` and from the walls and corner discs (none from an end
wall inside the goal mouth).

- attacker: the circular approach to the ball (:func:`~antsoccer.behaviors.fields.
  approach_field`) along the direction to the aim point, dodged
  (:mod:`~antsoccer.teams.market.aim`): far, to the point ``behind`` the ball; near and
  behind it, through it along the circle that meets the aim line at the ball, which
  dribbles it towards the goal; on the wrong side, round it;
- secondary attackers: hold their support point, kept ``sec_ball_sphere`` from the ball;
  when the ball is jammed those within ``jam_radius`` of it attack it too;
- defender: hold D facing the ball; attack a ball within ``def_engage`` of it;
- goalie: on its line ``goalie_line`` in front of its goal, at the height where the line
  from the ball (looked ``goalie_lookahead`` s ahead on the estimated velocity) to its
  goal centre crosses it, blended (``goalie_intercept``) with where the ball's path
  crosses it when the ball comes towards the goal, clamped to ``goalie_clamp``; attacks a
  ball within ``goalie_engage`` of it.

**Kicks** (only when ``can_kick``): any robot shoots when its heading, plus the expected
kick noise ``kick_noise_comp``, sends the ball into the mouth within ``kick_threshold`` of
its aim (:func:`~antsoccer.teams.market.aim.shot_ok`); field players also clear forward
when the ball is behind ``clear_x``, and the defender and goalie whenever the kick goes
away from their goal (cos of the angle above ``clear_cos``).
"""

from __future__ import annotations

import math

from numba import njit

from antsoccer.behaviors.fields import (
    ZERO_FORCE,
    approach_field,
    attraction,
    repulsion_magnitude,
    unit,
    walls_field,
    weighted_repulsion,
)
from antsoccer.sim.fdlibm import sincos
from antsoccer.sim.sensing import can_kick, heading
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED
from antsoccer.teams.market.aim import aim_point, ball_jammed, dodge, jammed, shot_ok
from antsoccer.teams.market.geometry import clamp, fast_atan2
from antsoccer.teams.market.layout import (
    DEFENDER,
    F_OBS,
    F_OX,
    F_PRM,
    F_TX,
    GOALIE,
    I_CLEARS,
    I_KICKS,
    I_SHOTS,
    O_BVX,
    O_BVY,
    OBS,
    SECONDARY,
)
from antsoccer.teams.market.params import (
    APPROACH_RADIUS,
    ATT_OPP_GAIN,
    BEHIND,
    CIRCLE_RADIUS,
    CLEAR_COS,
    CLEAR_X,
    CONE_COS,
    DEF_ENGAGE,
    GOALIE_CLAMP,
    GOALIE_ENGAGE,
    GOALIE_INTERCEPT,
    GOALIE_LINE,
    GOALIE_LOOKAHEAD,
    GOALIE_RAMP,
    KICK_NOISE_COMP,
    MATE_GAIN,
    OPP_GAIN,
    RAMP,
    ROBOT_SAFETY,
    ROBOT_SPHERE,
    SEC_BALL_SPHERE,
    WALL_GAIN,
    WALL_SAFETY,
    WALL_SPHERE,
)
from antsoccer.teams.market.roles import defence_point, support_point


@njit(cache=True, inline="always")
def approach(rx, ry, bx, by, ux, uy, fmem):
    """The attacker's unit field: robot at r, ball at b (absolute, own frame), arriving at
    the ball along u; P, ``behind`` the ball, is computed here from the absolute ball, and
    far from the ball the pull to P does not fade (ramp 0)."""
    behind = fmem[F_PRM + BEHIND]
    return approach_field(bx - rx, by - ry, ux, uy, (bx - behind * ux) - rx,
                          (by - behind * uy) - ry, fmem[F_PRM + APPROACH_RADIUS],
                          fmem[F_PRM + CIRCLE_RADIUS], 0.0, fmem[F_PRM + CONE_COS])


@njit(cache=True, inline="always")
def walls(x, y, L, W, GW, cxx, cyy, crr, fmem):
    """The walls' and corners' repulsion times wall_gain; a corner is skipped from
    (corner_radius + sphere)^2 on."""
    sphere = fmem[F_PRM + WALL_SPHERE]
    fx, fy = walls_field(x, y, L, W, GW, cxx, cyy, crr, sphere, fmem[F_PRM + WALL_SAFETY],
                         (crr + sphere) * (crr + sphere))
    g = fmem[F_PRM + WALL_GAIN]
    return g * fx, g * fy


@njit(cache=True, inline="always")
def robots(fmem, kl, n, n_o, x, y, mate_gain, opp_gain):
    """Repulsion from the other robots (centres in the scratch views), each weighted by its
    side's gain."""
    sphere = fmem[F_PRM + ROBOT_SPHERE]
    safety = fmem[F_PRM + ROBOT_SAFETY]
    fx = 0.0
    fy = 0.0
    if mate_gain > 0.0:
        for j in range(n):
            if j == kl:
                continue
            rx, ry = weighted_repulsion(x - fmem[F_TX + 2 * j], y - fmem[F_TX + 2 * j + 1],
                                        sphere, safety, mate_gain)
            fx += rx
            fy += ry
    if opp_gain > 0.0:
        for j in range(n_o):
            rx, ry = weighted_repulsion(x - fmem[F_OX + 2 * j], y - fmem[F_OX + 2 * j + 1],
                                        sphere, safety, opp_gain)
            fx += rx
            fy += ry
    return fx, fy


@njit(cache=True)
def command(st, k, s, fx, fy, cur):
    """Robot k drives along the force (fx, fy) of the own frame (s: the mirror sign), at
    its length clipped to 1; a zero force keeps the heading `cur` and stops."""
    m = math.sqrt(fx * fx + fy * fy)
    if m <= ZERO_FORCE:
        st.commands[k, C_HEADING] = cur
        st.commands[k, C_SPEED] = 0.0
    else:
        st.commands[k, C_HEADING] = fast_atan2(s * fy, s * fx)
        st.commands[k, C_SPEED] = min(1.0, m)


@njit(cache=True, inline="always")
def behave(st, ph, k, kl, n, n_o, s, role, point, bx, by, fmem, imem, L, W, GW):
    """Robot k's command (heading, speed, kick) for its role; `s` the mirror sign of its
    side, (bx, by) the ball in its view, `point` its support point (0: +n, 1: -n)."""
    x = fmem[F_TX + 2 * kl]
    y = fmem[F_TX + 2 * kl + 1]
    cur = heading(st, k)
    cxx = ph.corner_x
    cyy = ph.corner_y
    crr = ph.corner_radius
    ramp = fmem[F_PRM + RAMP]
    o = F_OBS + kl * OBS
    engage = False
    # every role but the holding goalie ends in one shared step: the repulsions from the
    # robots (gains mg, og) and walls added to its field, then the command (one copy of
    # that code, not three)
    fx = 0.0
    fy = 0.0
    mg = 0.0
    og = 0.0
    shared = False
    sec_sphere = False  # a secondary attacker keeps off the ball
    face = False  # a defender on its spot faces the ball
    if role == GOALIE:
        gdx = x - bx
        gdy = y - by
        if (gdx * gdx + gdy * gdy < fmem[F_PRM + GOALIE_ENGAGE] ** 2
                and bx < -L + 0.45):
            engage = True
        else:
            xg = -L + fmem[F_PRM + GOALIE_LINE]
            vx = fmem[o + O_BVX]
            vy = fmem[o + O_BVY]
            la = fmem[F_PRM + GOALIE_LOOKAHEAD]
            lx = bx + la * vx
            ly = by + la * vy
            if lx + L > 1e-6:
                y1 = ly * (xg + L) / (lx + L)
            else:
                y1 = ly
            yt = y1
            if vx < -0.02 and bx > xg:
                t = (xg - bx) / vx
                y2 = by + vy * t
                w = fmem[F_PRM + GOALIE_INTERCEPT]
                yt = w * y2 + (1.0 - w) * y1
            cl = fmem[F_PRM + GOALIE_CLAMP]
            yt = clamp(yt, -cl, cl)
            fx, fy = attraction(xg - x, yt - y, fmem[F_PRM + GOALIE_RAMP])
            command(st, k, s, fx, fy, cur)
    elif role == DEFENDER:
        ddx = x - bx
        ddy = y - by
        if ddx * ddx + ddy * ddy < fmem[F_PRM + DEF_ENGAGE] ** 2:
            engage = True
        else:
            tx, ty = defence_point(fmem, bx, by, L, W)
            fx, fy = attraction(tx - x, ty - y, ramp)
            mg = fmem[F_PRM + MATE_GAIN]
            og = fmem[F_PRM + OPP_GAIN]
            shared = True
            face = (tx - x) ** 2 + (ty - y) ** 2 < ramp * ramp
    elif role == SECONDARY and jammed(fmem, o, x, y, bx, by):
        engage = True
    elif role == SECONDARY:
        tx, ty = support_point(fmem, bx, by, 1.0 if point == 0 else -1.0, L, W)
        fx, fy = attraction(tx - x, ty - y, ramp)
        mg = fmem[F_PRM + MATE_GAIN]
        og = fmem[F_PRM + OPP_GAIN]
        shared = True
        sec_sphere = True
    else:
        engage = True
    ay = 0.0
    if engage:
        ay = aim_point(fmem, n_o, bx, by, L, GW)
        ux, uy = unit(L - bx, ay - by)
        ux, uy = dodge(fmem, n_o, bx, by, ux, uy, ball_jammed(fmem, o, bx, by))
        fx, fy = approach(x, y, bx, by, ux, uy, fmem)
        og = fmem[F_PRM + ATT_OPP_GAIN]
        mg = fmem[F_PRM + MATE_GAIN] if role != GOALIE else 0.0
        shared = True
    if shared:
        rx, ry = robots(fmem, kl, n, n_o, x, y, mg, og)
        wx, wy = walls(x, y, L, W, GW, cxx, cyy, crr, fmem)
        fx += rx + wx
        fy += ry + wy
        sb = fmem[F_PRM + SEC_BALL_SPHERE]
        if sec_sphere and sb > 0.0:  # a linear repulsion from the ball (no saturation)
            dx = x - bx
            dy = y - by
            d = math.sqrt(dx * dx + dy * dy)
            if 0.0 < d < sb:
                m = repulsion_magnitude(d, sb, 0.0) / d
                fx += m * dx
                fy += m * dy
        command(st, k, s, fx, fy, cur)
        if face:
            st.commands[k, C_HEADING] = fast_atan2(s * (by - y), s * (bx - x))
    # kicks
    if can_kick(st, ph, k):
        sn, c = sincos(cur + fmem[F_PRM + KICK_NOISE_COMP])
        c *= s
        sn *= s
        if not engage:
            ay = aim_point(fmem, n_o, bx, by, L, GW)
        kick = False
        if shot_ok(fmem, n_o, bx, by, c, sn, ay, L, GW):
            kick = True
            imem[I_SHOTS] += 1
        else:
            ex, ey = unit(bx + L, by)
            away = c * ex + sn * ey > fmem[F_PRM + CLEAR_COS]
            if away and (role in (GOALIE, DEFENDER) or bx < fmem[F_PRM + CLEAR_X]):
                kick = True
                imem[I_CLEARS] += 1
        if kick:
            imem[I_KICKS] += 1
            st.commands[k, C_KICK] = 1.0
        else:
            st.commands[k, C_KICK] = 0.0
    else:
        st.commands[k, C_KICK] = 0.0
