"""FemmeBotsHeteroG (M. B. Dias, CMU 1999), decision-exact (``spec/ladder/FemmeBotsHeteroG.md``).

Fixed roles by player number, on ego vectors (m, global axes): 0 a goalkeeper sliding
along its goal line (heading atan2(+-7, +-1)) that clears balls behind it; 1 a defender at
a post (own goal + (0.18, 0.12), not mirrored for East) or the ball/own-goal midpoint;
3 a centre that goes to the ball or the centre spot; 2 and 4 attackers at the kick spot or
at posts (0.18, +-0.18) from the centre spot, not mirrored.  The centre and the attackers
strike (kick spot 0.06 m behind the ball) when no robot of either team is nearer the ball
(non-strict).  A robot kicks only when the ball is not behind it with respect to their
goal; otherwise, when it could kick, it turns to face away from the ball.

The one memory (``make_memory``): each robot's steering vector V (x, y, r, t), which
several branches edit in place (a teammate / opponent closer than 0.09 m pushes it away,
"stop" branches leave it as it was) and whose angle is the heading; (0, 0, 0, 0) at the
start, never reset.  Quirks kept: the nearest robots are chosen by their polar-rebuilt
surface vectors; at tick 0 no robot is seen, so every robot is "closest" and the zero
"nearest teammate" makes avoid() turn V to +-pi/2 (or keep its angle).  Players numbered
above 4 (teams of more than five) have no role: V is kept, speed 1.
"""

import numpy as np
from llvmlite import ir
from numba import njit, types

from antsoccer.config import MAX_TEAM_SIZE
from antsoccer.sim.fdlibm import _compile_as_stack_array, sincos
from antsoccer.sim.sensing import (
    can_kick,
    ego_ball,
    ego_our_goal,
    ego_their_goal,
    player_number,
    position,
    sense_robots,
    team_range,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED
from antsoccer.sim.vec import PI, normalize_rad, setr, sett, setx, sety, vadd, vec, vlen, vsub

R = 0.06  # abstract_robot.RADIUS
SENTINEL = 99999.0
AVOID = R * 1.5  # a teammate / opponent surface nearer than this pushes V away
AT_POST = R * 2  # "at the post": stop
POST_X = R * 3  # defender post offset from its own goal centre (+x for both sides)
POST_Y = R * 2
WING = R * 3  # attacker posts (WING, +-WING) from the centre spot, for both sides
BOX_X = R * 1.4  # goalie out of its box: |Go.x| > BOX_X ...
BOX_Y = R * 4.25  # ... or |Go.y| > BOX_Y
STOP_Y = R * 0.1  # goalie stops when |b.y| < STOP_Y
NEAR_GOAL = R * 5  # |Gt| < NEAR_GOAL: aim at their goal centre
#: fmem layout: V = (x, y, r, t) per robot of the team
MEMORY = 4 * MAX_TEAM_SIZE
#: rows of the polar-rebuild scratch: every other robot of a game
POL_ROWS = 2 * MAX_TEAM_SIZE


def _pol_scratch():
    """float64[3 * POL_ROWS]: (cos t', sin t', t') of each sensed vector (on the stack
    in compiled code)."""
    return [0.0] * (3 * POL_ROWS)


_compile_as_stack_array(_pol_scratch, types.float64, ir.DoubleType(), 3 * POL_ROWS)


@njit(cache=True)
def closest_to(rx, ry, rows, n, pol):
    """``closest_to(ref, list)``: of the first n rows (x, y, r, t), the one whose
    polar-rebuilt vector (r cos t', r sin t'), t' = t normalised to [0, 2pi], is nearest
    (rx, ry) (strict, first wins), as that rebuilt vector; (0, 0, 0, 0) for none.
    pol[3i:3i+3] = (cos t', sin t', t') of row i (the rebuild, shared by every call)."""
    best = (0.0, 0.0, 0.0, 0.0)
    min_d = SENTINEL
    for i in range(n):
        r = rows[i, 2]
        x = r * pol[3 * i]
        y = r * pol[3 * i + 1]
        d = vlen(x - rx, y - ry)
        if d < min_d:
            best = (x, y, r, pol[3 * i + 2])
            min_d = d
    return best


@njit(cache=True)
def rebuild_polar(rows, n, pol):
    """pol[3i:3i+3] = (cos t', sin t', t') of each row's angle t' = normalize_rad(t)."""
    for i in range(n):
        t = normalize_rad(rows[i, 3])
        s, c = sincos(t)
        pol[3 * i] = c
        pol[3 * i + 1] = s
        pol[3 * i + 2] = t


@njit(cache=True)
def avoid(v, nt, no):
    """V pushed straight away (length 1) from the nearest teammate, else opponent, when
    its surface is nearer than 0.09 m (component by component, as the original)."""
    if nt[2] < AVOID:
        n = nt
    elif no[2] < AVOID:
        n = no
    else:
        return v
    v = setx(v, -n[0])
    v = sety(v, -n[1])
    return setr(v, 1.0)


@njit(cache=True)
def striker(b, og, tg, kp):
    """The striker branch (centre and attackers, when nearest the ball): a new V."""
    if og[2] < R or tg[2] < NEAR_GOAL:
        return vec(tg[0], tg[1] + 0.0)
    return kp


@njit(cache=True)
def steer(num, v, px, py, b, og, tg, can, mates, n_m, opps, n_o, pol_m, pol_o):
    """(V, speed, kick) of player num with last tick's V, from its position, ego ball and
    goals (4-tuples), canKick and its surface vectors (rows x, y, r, t)."""
    center = vec(-px, -py)
    rebuild_polar(mates, n_m, pol_m)
    rebuild_polar(opps, n_o, pol_o)
    tnb = closest_to(b[0], b[1], mates, n_m, pol_m)
    onb = closest_to(b[0], b[1], opps, n_o, pol_o)
    speed = 1.0
    btt = vlen(tnb[0] - b[0], tnb[1] - b[1])  # |(tnb.x, tnb.y) - b|
    bto = vlen(onb[0] - b[0], onb[1] - b[1])
    nearest = bto if btt > bto else btt
    closest = nearest >= b[2]
    btg = vlen(tg[0] - b[0], tg[1] - b[1])  # |Gt - b|
    bth = vlen(og[0] - b[0], og[1] - b[1])  # |Go - b|
    nt = closest_to(0.0, 0.0, mates, n_m, pol_m)
    no = closest_to(0.0, 0.0, opps, n_o, pol_o)
    kick_it = b[0] * tg[0] >= 0.0
    # BasicTeam's kick spot, with the dead alternating aim (change = 0): b - (Gt.x, Gt.y + 0)
    kp = vadd(setr(vsub(b, (tg[0], tg[1] + R * 0.0, 0.0, 0.0)), R), b)
    if num == 3:  # centre
        if closest:
            v = striker(b, og, tg, kp)
        elif btt > b[2]:
            v = b
        elif center[2] < AT_POST:
            speed = 0.0
        else:
            v = avoid(center, nt, no)
    elif num == 2 or num == 4:  # attackers
        if closest:
            v = striker(b, og, tg, kp)
        elif btg <= bth:
            v = kp
        else:
            post = setx((0.0, 0.0, 0.0, 0.0), center[0] + WING)
            post = sety(post, center[1] + WING if num == 2 else center[1] - WING)
            if post[2] < AT_POST:
                speed = 0.0
            else:
                v = avoid(post, nt, no)
    elif num == 0:  # goalkeeper: V edited in place, never replaced
        if b[0] * og[0] > 0.0:  # the ball on my own-goal side: clear it
            v = sett(v, b[3])
            kick_it = True
        elif abs(og[0]) > BOX_X or abs(og[1]) > BOX_Y:
            v = avoid(sett(v, og[3]), nt, no)
        else:
            v = sety(v, 7.0 if b[1] > 0.0 else -7.0)
            v = setx(v, 1.0 if og[0] > 0.0 else -1.0)
            if abs(b[1]) < STOP_Y:
                speed = 0.0
    elif num == 1:  # defender
        if btg < 2 * bth:
            post = setx((0.0, 0.0, 0.0, 0.0), og[0] + POST_X)
            post = sety(post, og[1] + POST_Y)
            if post[2] < AT_POST:
                speed = 0.0
            else:
                v = avoid(post, nt, no)
        else:
            h = vadd(b, og)
            v = setr(h, h[2] * 0.5)
            if b[2] <= R:
                v = tg
    if not kick_it and can:
        v = sett(v, b[3] + PI)  # face away from the ball instead of kicking
    return v, speed, kick_it and can


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    kept = fmem.size >= MEMORY  # V, from make_memory
    # (cos t', sin t', t') of the sensed vectors' angles: the polar rebuild
    pol_m = _pol_scratch()
    pol_o = _pol_scratch()
    for k in range(first, stop):
        i = 4 * (k - first)
        v = (fmem[i], fmem[i + 1], fmem[i + 2], fmem[i + 3]) if kept else (0.0, 0.0, 0.0, 0.0)
        n_m, n_o = sense_robots(st, ph, k, mates, opps)
        px, py = position(st, k)
        v, speed, kick = steer(player_number(ph, k), v, px, py, ego_ball(st, k),
                               ego_our_goal(st, ph, k), ego_their_goal(st, ph, k),
                               can_kick(st, ph, k), mates, n_m, opps, n_o, pol_m, pol_o)
        if kept:
            fmem[i], fmem[i + 1], fmem[i + 2], fmem[i + 3] = v
        st.commands[k, C_HEADING] = v[3]
        st.commands[k, C_SPEED] = speed
        st.commands[k, C_KICK] = 1.0 if kick else 0.0


def make_memory(cfg, side: int, seed: int):
    """fmem: each robot's steering vector V = (x, y, r, t), (0, 0, 0, 0) at the start."""
    return np.zeros(MEMORY), np.zeros(1, np.int64)
