"""LoneForwardTeamHomoG (Bryan Nagy), decision-exact (``spec/ladder/LoneForwardTeamHomoG.md``).

Every robot runs the same stateless rule on ego vectors (m, global axes).  A robot that
judges itself nearest to the ball (its centre distance x 0.95 against each teammate's
*surface point* distance to the ball) is a "lone forward": it heads for the kick spot
0.06 m behind the ball on the line from their goal, side-steps to 0.12 m north / south of
the ball when nearer the front spot, and kicks when within 0.006 m of the kick spot, able
to kick and at most 1 m from their goal centre.  Every other robot defends: it heads for
a point on its own goal line computed in the own-goal vector *in place*, so the later
tests read the modified values (the aliasing), with a teammate side-step and a trap rule
whose first write is dead (the final vector is (2y, y)).  Speed is always 1.

Quirks kept: at tick 0 no teammates are seen, so every robot is a forward; b.y = 0 counts
as "north of me" (south spot); the closest test uses teammates' surface points.
"""

from numba import njit

from antsoccer.sim.fdlibm import atan2
from antsoccer.sim.sensing import (
    can_kick,
    ego_ball,
    ego_our_goal,
    ego_their_goal_xy,
    sense_mates,
    team_range,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED
from antsoccer.sim.vec import PI, setr, sett, setx, sety, vadd, vec, vlen, vsub

R = 0.06  # abstract_robot.RADIUS
SENTINEL = 99999.0
HANDICAP = 0.95  # |b| * 0.95 > minD: not the closest
ON_SPOT = R * 0.1  # kick spot reached (strict <)
SHOOT_RANGE = 1.0  # |Gt| <= 1 to kick
MATE_NEAR = 0.08  # teammate side-step trigger (surface distance, strict <)
SIDE_X = 2.0  # ... only when |G.x| < 2
TRAP_X = R * 5  # 0.3
TRAP_Y = R * 3  # 0.18


@njit(cache=True)
def heading_and_kick(b, og, tgx, tgy, can, mates, n_m):
    """(heading, kick) of one robot from its ego ball b and own goal og (4-tuples), their
    goal (tgx, tgy), canKick and its n_m teammate surface vectors (rows x, y, r)."""
    # nearest teammate (surface), from the sentinel Vec2(99999, 0); strict, first wins
    cx = SENTINEL
    cy = 0.0
    cr = SENTINEL
    min_d = SENTINEL
    for i in range(n_m):
        tx = mates[i, 0]
        ty = mates[i, 1]
        if mates[i, 2] < cr:
            cr = mates[i, 2]
            cx = tx
            cy = ty
        dx = b[0] - tx
        dy = b[1] - ty
        d = vlen(dx, dy)  # pow(pow(dx, 2) + pow(dy, 2), .5)
        if d < min_d:
            min_d = d
    closest = not (b[2] * HANDICAP > min_d)
    if closest:
        q = vsub(b, (tgx, tgy, 0.0, 0.0))
        kick = vadd(setr(q, R), b)
        front = vadd(setr(q, -R * 2), b)
        if kick[2] > front[2]:  # nearer the front spot: the wrong side
            return atan2(b[1] + R * 2, b[0]) if b[1] < 0.0 else atan2(b[1] - R * 2, b[0]), False
        if kick[2] < ON_SPOT:
            return b[3], can and vlen(tgx, tgy) <= SHOOT_RANGE
        return kick[3], False
    # defend: G is the own-goal vector itself, so each write is seen by what follows
    g = vec(og[0] + b[0], og[1] + b[1])
    gpy = setr(g, g[2] * 0.5)[1]  # midpoint of ball and own goal: only its y is used
    G = sety(og, (og[1] + gpy * 0.5) / 2)
    G = setx(G, G[0] + b[0] * 0.01)
    if abs(G[0]) < SIDE_X and cr < MATE_NEAR:
        a = vec(cx, cy)
        G = sety(G, sett(a, a[3] + PI)[1] * 1.5)  # away from that teammate, in y
        G = setx(G, 0.0)
    if abs(G[0]) < TRAP_X and abs((G[1] + gpy * 0.5) / 2) > TRAP_Y:
        G = setx(G, G[0] * (-500.0))  # a dead write (still re-derives the angle)
        G = setx(G, G[1] * 2)
    return G[3], False


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    for k in range(first, stop):
        n_m = sense_mates(st, ph, k, mates, False)
        tgx, tgy = ego_their_goal_xy(st, ph, k)
        h, kick = heading_and_kick(ego_ball(st, k), ego_our_goal(st, ph, k), tgx, tgy,
                                   can_kick(st, ph, k), mates, n_m)
        st.commands[k, C_HEADING] = h
        st.commands[k, C_SPEED] = 1.0
        st.commands[k, C_KICK] = 1.0 if kick else 0.0
