"""What each MarketTeam robot sees and estimates, in the team's own frame (it attacks +x).

Each robot rebuilds the positions of all robots as its own position plus its ego vectors,
*rounded to a 2^-30 m grid* (so the views of different robots, equal up to the last bit,
become identical numbers: the auction then gives the same result on every robot without
messages).  It also keeps its own estimates: the ball's velocity (the position change
between ticks; the original sensors give no velocity), the ball's running mean position
(a jammed ball stays near it), and each teammate's direction of motion (the direction of
its last displacement of at least 3 mm, +x after a reset) and how long it has stood still.
"""

from __future__ import annotations

import math

from numba import njit

from antsoccer.sim.sensing import ego_ball_xy, position, sense_robot_centres
from antsoccer.teams.market.geometry import on_grid
from antsoccer.teams.market.layout import (
    BALL_JUMP,
    F_OBS,
    F_OX,
    F_TX,
    I_HAVE,
    JAM_DECAY,
    JUMP,
    MOVE_MIN,
    O_BMX,
    O_BMY,
    O_BPX,
    O_BPY,
    O_BVX,
    O_BVY,
    O_HEAD,
    O_PREV,
    O_STILL,
    OBS,
)


@njit(cache=True, inline="always")
def observe(st, ph, k, kl, n, s, fmem, mates, opps):
    """Fill the scratch views (team by local index, opponents in scene order) from robot
    k's sensors, in the team's own frame, rounded.  Returns (n_seen_mates, n_opps, bx, by)."""
    px, py = position(st, k)
    ox = s * px
    oy = s * py
    ebx, eby = ego_ball_xy(st, k)
    bx = on_grid(ox + s * ebx)
    by = on_grid(oy + s * eby)
    n_m, n_o = sense_robot_centres(st, ph, k, mates, opps)
    fmem[F_TX + 2 * kl] = on_grid(ox)
    fmem[F_TX + 2 * kl + 1] = on_grid(oy)
    for i in range(n_m):
        j = i if i < kl else i + 1
        fmem[F_TX + 2 * j] = on_grid(ox + s * mates[i, 0])
        fmem[F_TX + 2 * j + 1] = on_grid(oy + s * mates[i, 1])
    for i in range(n_o):
        fmem[F_OX + 2 * i] = on_grid(ox + s * opps[i, 0])
        fmem[F_OX + 2 * i + 1] = on_grid(oy + s * opps[i, 1])
    return n_m, n_o, bx, by


@njit(cache=True, inline="always")
def track(fmem, imem, kl, n, bx, by, dt):
    """Update robot kl's estimates: ball velocity and the teammates' directions of motion."""
    o = F_OBS + kl * OBS
    if imem[I_HAVE + kl] == 0:
        imem[I_HAVE + kl] = 1
        fmem[o + O_BVX] = 0.0
        fmem[o + O_BVY] = 0.0
        fmem[o + O_BMX] = bx
        fmem[o + O_BMY] = by
        for j in range(n):
            fmem[o + O_HEAD + 2 * j] = 1.0
            fmem[o + O_HEAD + 2 * j + 1] = 0.0
    else:
        dx = bx - fmem[o + O_BPX]
        dy = by - fmem[o + O_BPY]
        if dx * dx + dy * dy > BALL_JUMP * BALL_JUMP:
            fmem[o + O_BVX] = 0.0
            fmem[o + O_BVY] = 0.0
            fmem[o + O_BMX] = bx
            fmem[o + O_BMY] = by
        else:
            fmem[o + O_BVX] = dx / dt
            fmem[o + O_BVY] = dy / dt
            fmem[o + O_BMX] = JAM_DECAY * fmem[o + O_BMX] + (1.0 - JAM_DECAY) * bx
            fmem[o + O_BMY] = JAM_DECAY * fmem[o + O_BMY] + (1.0 - JAM_DECAY) * by
        for j in range(n):
            mx = fmem[F_TX + 2 * j] - fmem[o + O_PREV + 2 * j]
            my = fmem[F_TX + 2 * j + 1] - fmem[o + O_PREV + 2 * j + 1]
            m2 = mx * mx + my * my
            if m2 > JUMP * JUMP:
                fmem[o + O_HEAD + 2 * j] = 1.0
                fmem[o + O_HEAD + 2 * j + 1] = 0.0
                fmem[o + O_STILL + j] = 0.0
            elif m2 >= MOVE_MIN * MOVE_MIN:
                m = math.sqrt(m2)
                fmem[o + O_HEAD + 2 * j] = mx / m
                fmem[o + O_HEAD + 2 * j + 1] = my / m
                fmem[o + O_STILL + j] = 0.0
            else:
                fmem[o + O_STILL + j] += 1.0
    fmem[o + O_BPX] = bx
    fmem[o + O_BPY] = by
    for j in range(n):
        fmem[o + O_PREV + 2 * j] = fmem[F_TX + 2 * j]
        fmem[o + O_PREV + 2 * j + 1] = fmem[F_TX + 2 * j + 1]
