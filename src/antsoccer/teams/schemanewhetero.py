"""SchemaNewHetero, decision-exact (``spec/ladder/SchemaNewHetero.md``): SchemaDemo with a
3-bit perceptual state and a goalie.

The state is 4C + 2K + B on ego vectors (m): B is SchemaDemo's "behind the ball", K "the
ball centre within 0.05 m of my centre" (strict), C "closer to the ball than every
teammate": my centre distance against each teammate's *surface point* (nearest to me)
distance to the ball (strict).  SchemaDemo's assemblages (:mod:`antsoccer.teams.
schema_demo`) are chosen by it: not behind the ball, GET_BEHIND_BALL; behind it, the goalie
(player 0) MOVE_TO_BACKFIELD unless C, then MOVE_TO_BALL; players 1-4 MOVE_TO_BALL, or in
state 7 (C, K and B) the new MOVE_DOWNFIELD: 1.0 Avoid(opponents; 0.2, R - 0.01) + 1.2
LinearAttraction(their goal; 0.3, 0.2).  Capped to length 1; heading its bearing, speed its
length.  It kicks only when it can and is behind the ball.

Quirks kept: at time 0 Clay's caches give every robot heading 0, speed 1 and no kick (the
kick node is cached too); K is centre to centre (the ball must be inside the robot's
body, which the physics allows: a robot can dribble in state 7 for thousands of ticks).
"""

from numba import njit

from antsoccer.behaviors.clay import avoid, linear_attraction, weighted_sum2
from antsoccer.sim.sensing import (
    PAIR_ROWS,
    PAIRS,
    SR,
    SURFACE_RANGE,
    SX,
    SY,
    can_kick,
    ego_ball_xy,
    ego_our_goal_xy,
    ego_their_goal_xy,
    pair_index,
    player_number,
    sense_mates,
    sense_opponents,
    side_of,
    team_range,
    team_surfaces,
    time_ms,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED
from antsoccer.sim.vec import vec, vlen
from antsoccer.teams.schema_demo import (
    R,
    backfield_sc,
    behind_ball,
    get_behind_sc,
    make_memory,
    to_ball_sc,
)

CLOSE = 0.05  # K: |ball| < CLOSE (centre distance, strict)
OPP_SPHERE = 0.2  # MOVE_DOWNFIELD's avoid-opponents schema
OPP_SAFETY = R - 0.01
GOAL_CZ = 0.3  # ... and its attraction to their goal
GOAL_DZ = 0.2
SENTINEL = 99999999.0

__all__ = ["decide", "make_memory"]


@njit(cache=True)
def closest_bit(st, ph, k, bx, by, pairs, n_pairs, mates):
    """C: |ball| < |t - ball| for the teammate surface vector t nearest the ball (strict,
    the first of equals; false with no teammates).  Surface vectors from ``pairs``
    (:func:`~antsoccer.sim.sensing.team_surfaces`, n_pairs > 0) or sensed here."""
    best = 0.0  # v_Closest_va of an empty list: the zero vector
    d_min = SENTINEL
    if n_pairs > 0:
        first, stop = team_range(ph, side_of(ph, k))
        n = stop - first
        for j in range(n):
            if j == k - first:
                continue
            p = pair_index(n, k - first, j)
            if pairs[SR, p] >= SURFACE_RANGE:  # not sensed (never on the standard field)
                continue
            d = vlen(pairs[SX, p] - bx, pairs[SY, p] - by)
            if d < d_min:
                best = d
                d_min = d
    else:
        for i in range(sense_mates(st, ph, k, mates, False)):
            d = vlen(mates[i, 0] - bx, mates[i, 1] - by)
            if d < d_min:
                best = d
                d_min = d
    return vlen(bx, by) < best


@njit(cache=True)
def downfield(st, ph, k, tgx, tgy, opps):
    """MOVE_DOWNFIELD (players 1-4 in state 7)."""
    n_o = sense_opponents(st, ph, k, opps, True)
    return weighted_sum2(1.0, avoid(opps, n_o, OPP_SPHERE, OPP_SAFETY),
                         1.2, linear_attraction(vec(tgx, tgy), GOAL_CZ, GOAL_DZ))


@njit(cache=True, inline="always")
def steer(st, ph, k, pairs, n_pairs, mates, opps):
    """(steering vector before the cap, B) of robot k, for time > 0."""
    bx, by = ego_ball_xy(st, k)
    ogx, ogy = ego_our_goal_xy(st, ph, k)
    tgx, tgy = ego_their_goal_xy(st, ph, k)
    if not behind_ball((bx, by), (tgx, tgy)):  # B = 0: states 0, 2, 4, 6
        return get_behind_sc(st, ph, k, bx, by, ogx, ogy, pairs, n_pairs), False
    c = closest_bit(st, ph, k, bx, by, pairs, n_pairs, mates)
    if player_number(ph, k) == 0:
        if c:  # states 5, 7
            return to_ball_sc(st, ph, k, bx, by, tgx, tgy, pairs, n_pairs), True
        return backfield_sc(bx, by, ogx, ogy), True  # states 1, 3
    if c and vlen(bx, by) < CLOSE:  # state 7
        return downfield(st, ph, k, tgx, tgy, opps), True
    return to_ball_sc(st, ph, k, bx, by, tgx, tgy, pairs, n_pairs), True


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    t0 = time_ms(st, ph) == 0
    ok = fmem.size >= PAIR_ROWS * PAIRS  # memory from make_memory (else: per robot)
    pairs = fmem[: PAIR_ROWS * PAIRS if ok else 0].reshape(PAIR_ROWS if ok else 0, PAIRS)
    n_pairs = team_surfaces(st, ph, side, pairs) if ok and not t0 else 0
    for k in range(first, stop):
        if t0:  # Clay's cached defaults: (1, 0), no kick
            out = (1.0, 0.0, 1.0, 0.0)
            behind = False
        else:
            out, behind = steer(st, ph, k, pairs, n_pairs, mates, opps)
        st.commands[k, C_HEADING] = out[3]
        st.commands[k, C_SPEED] = 1.0 if out[2] > 1.0 else out[2]
        st.commands[k, C_KICK] = 1.0 if (behind and can_kick(st, ph, k)) else 0.0
