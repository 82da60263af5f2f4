"""PermHomoG (Gita Sukthankar), decision-exact (``spec/ladder/PermHomoG.md``).

Every robot computes five tactical spots from its own view (ego vectors, m): 0 the kick
spot 0.06 m behind the ball on the line from their goal, 1 the midpoint of ball and own
goal, 2 the midpoint of the ball and the opponent nearest it, 3 the own goal line at the
ball's y, 4 the back spot 0.30 m behind the ball.  It then assigns the five team members
(itself as member 0, its teammates' surface points in scene order as 1-4) to the spots by
trying all 120 permutations in a fixed order, keeping the first of least total distance,
and drives (speed 1) to the spot it gave itself, dodging by pi/8 when the ball or a robot
is within 0.12 m and within pi/8 of that bearing (the dodge's sign is the parity of the
winning row).  Within 0.03 m of its spot it stops (speed 0) facing their goal.  It kicks
whenever it can while the ball is on their side of it in x.

Quirks kept: the unwrapped cone test; surface points everywhere; the unclamped goalie
spot; on the first tick (no teammates seen) no command is set, so the actuators keep their
initial or last values (heading 0, speed 0 at the start of a game), held in the team's
memory (``make_memory``; without it the world's current commands stay).

Teams of other sizes (the original assumes five): members beyond four teammates are
ignored, and a missing member's distances count as 0.
"""

import numpy as np
from llvmlite import ir
from numba import njit, types

from antsoccer.config import MAX_TEAM_SIZE
from antsoccer.sim.fdlibm import _compile_as_stack_array
from antsoccer.sim.sensing import (
    can_kick,
    ego_ball,
    ego_our_goal,
    ego_their_goal,
    sense_robots,
    team_range,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED
from antsoccer.sim.vec import PI, setr, vadd, vec, vlen, vsub

R = 0.06  # abstract_robot.RADIUS
ARRIVED = 0.5 * R  # |spot| < 0.03: stop and face their goal
BLOCK = 2 * R  # ball / robot "right in front": nearer than 0.12 ...
CONE = PI / 8  # ... and within pi/8 of the spot's bearing (raw difference, no wrap)
LEAST_START = 9999.0
SENTINEL = 99999.0
N_SPOTS = 5
#: fmem layout: (heading, speed) last commanded, per robot of the team
MEMORY = 2 * MAX_TEAM_SIZE


def permutation_table() -> np.ndarray:
    """int64[120, 5]: row i gives spot row[i, k] to member k, in the original's order."""
    rows = np.zeros((120, N_SPOTS), np.int64)
    for i in range(120):
        d = (i // 24, (i % 24) // 6, (i % 6) // 2, i % 2, 0)
        free = [0, 1, 2, 3, 4]
        for v in range(N_SPOTS):
            rows[i, free.pop(d[v])] = v
    return rows


PERMUTATIONS = permutation_table()


def _dist_scratch():
    """float64[25]: the member-to-spot distances (on the stack in compiled code)."""
    return [0.0] * (N_SPOTS * N_SPOTS)


_compile_as_stack_array(_dist_scratch, types.float64, ir.DoubleType(), N_SPOTS * N_SPOTS)


@njit(cache=True)
def _spot(i, kick, dfn, block, goal, back):
    if i == 0:
        return kick
    if i == 1:
        return dfn
    if i == 2:
        return block
    if i == 3:
        return goal
    return back


@njit(cache=True)
def _in_cone(v, t):
    return v[2] < BLOCK and abs(v[3] - t) < CONE


@njit(cache=True)
def heading_speed_kick(b, og, tg, can, mates, n_m, opps, n_o, dist):
    """(heading, speed, kick) of one robot with teammates (n_m > 0) from its ego ball,
    goals (4-tuples), canKick and its teammate / opponent surface vectors (rows x, y, r,
    t); dist is float64[25] scratch (member j, spot s at 5j + s)."""
    q = vsub(b, tg)
    kick = vadd(setr(q, R), b)
    dfn = vadd(b, og)
    dfn = setr(dfn, dfn[2] / 2)
    # the opponent (surface vector) nearest the ball; (1, 0) when there is none
    m = (1.0, 0.0, 1.0, 0.0)
    best = SENTINEL
    for i in range(n_o):
        d = vlen(opps[i, 0] - b[0], opps[i, 1] - b[1])
        if d < best:
            best = d
            m = (opps[i, 0], opps[i, 1], opps[i, 2], opps[i, 3])
    block = vadd(b, m)
    block = setr(block, block[2] / 2)
    goal = vec(og[0], b[1])
    back = vadd(setr(q, R * 5), b)
    for s in range(N_SPOTS):
        v = _spot(s, kick, dfn, block, goal, back)
        dist[s] = vlen(0.0 - v[0], 0.0 - v[1])
        for j in range(1, N_SPOTS):
            if j <= n_m:
                dist[N_SPOTS * j + s] = vlen(mates[j - 1, 0] - v[0], mates[j - 1, 1] - v[1])
            else:
                dist[N_SPOTS * j + s] = 0.0
    row = 0
    least = LEAST_START
    for i in range(120):
        total = 0.0
        for j in range(N_SPOTS):
            total += dist[N_SPOTS * j + PERMUTATIONS[i, j]]
        if total < least:
            row = i
            least = total
    res = _spot(PERMUTATIONS[row, 0], kick, dfn, block, goal, back)
    kicks = b[0] * tg[0] > 0.0 and can
    if res[2] < ARRIVED:
        return tg[3], 0.0, kicks
    t = res[3]
    blocked = _in_cone(b, t)
    for i in range(n_m):
        if blocked:
            break
        blocked = mates[i, 2] < BLOCK and abs(mates[i, 3] - t) < CONE
    for i in range(n_o):
        if blocked:
            break
        blocked = opps[i, 2] < BLOCK and abs(opps[i, 3] - t) < CONE
    offset = -CONE if blocked else 0.0
    if row % 2 == 1:
        offset = -offset
    return t + offset, 1.0, kicks


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    kept = fmem.size >= MEMORY  # the last commands, from make_memory
    dist = _dist_scratch()
    for k in range(first, stop):
        i = k - first
        n_m, n_o = sense_robots(st, ph, k, mates, opps)
        st.commands[k, C_KICK] = 0.0
        if n_m == 0:  # the first tick: no command is set
            if kept:
                st.commands[k, C_HEADING] = fmem[2 * i]
                st.commands[k, C_SPEED] = fmem[2 * i + 1]
            continue
        h, s, kick = heading_speed_kick(ego_ball(st, k), ego_our_goal(st, ph, k),
                                        ego_their_goal(st, ph, k), can_kick(st, ph, k),
                                        mates, n_m, opps, n_o, dist)
        st.commands[k, C_HEADING] = h
        st.commands[k, C_SPEED] = s
        st.commands[k, C_KICK] = 1.0 if kick else 0.0
        if kept:
            fmem[2 * i] = h
            fmem[2 * i + 1] = s


def make_memory(cfg, side: int, seed: int):
    """fmem: each robot's last commanded (heading, speed), (0, 0) before its first."""
    return np.zeros(MEMORY), np.zeros(1, np.int64)
