"""SchemaDemo (TeamBots' Clay example team), decision-exact (``opponents.md`` 4).

Motor schemas from :mod:`antsoccer.behaviors.clay`, egocentric vectors in m:

- not behind the ball (only x is tested: the ball at least R/2 = 0.03 m further towards
  their goal than me): 0.8 Avoid(teammates; 1.0, 0.16) + 1.2 Swirl(ball; ref = H; 0.5, 0)
  + 1.0 unit(H), where H is the midpoint of our goal and the ball;
- behind it, player 0 ("goalie"): unit(ball) + 1.2 LinearAttraction(our goal; 0.3, 0.2);
- behind it, players 1-4: 0.8 Avoid(teammates) + unit(sweet spot 0.06 m behind the ball).

The sum is capped to length 1; heading = its bearing, speed = its length; kick whenever
the ball is kickable.  Quirks kept: at time 0 Clay's caches return their initial value
(1, 0), so every robot commands heading 0 (East) at speed 1 on the first tick, on both
sides; Avoid's cap to the largest single magnitude and its float32 HUGE; Swirl's
delta = 0 -> counter-clockwise rule.
"""

from numba import njit

from antsoccer.behaviors.clay import (
    average_vv,
    avoid,
    jsetr,
    linear_attraction,
    rebuild,
    swirl_vv,
    weighted_sum2,
    weighted_sum3,
)
from antsoccer.sim.sensing import (
    can_kick,
    ego_ball,
    ego_our_goal,
    ego_their_goal,
    player_number,
    sense_robots,
    team_range,
    time_ms,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED
from antsoccer.sim.vec import vadd, vec, vsub

R = 0.06  # abstract_robot.RADIUS
AVOID_SPHERE = 1.0
AVOID_SAFETY = R + 0.1
SWIRL_SPHERE = 0.5
SWIRL_SAFETY = 0.0
BACK_CZ = 0.3
BACK_DZ = 0.2


@njit(cache=True)
def behind_ball(b, tg):
    """``b_BehindBall_r``: ball and their goal on the same side in x, and |b.x| >= R/2."""
    same = (b[0] < 0.0 and tg[0] < 0.0) or (b[0] > 0.0 and tg[0] > 0.0)
    return same and abs(b[0]) >= R / 2


@njit(cache=True)
def steer(st, ph, k, mates, opps):
    """The steering vector of robot k (before the final cap), for time > 0."""
    b = ego_ball(st, k)
    og = ego_our_goal(st, ph, k)
    tg = ego_their_goal(st, ph, k)
    n_m, _ = sense_robots(st, ph, k, mates, opps)
    if not behind_ball(b, tg):
        h = average_vv(og, b)
        av = avoid(mates, n_m, AVOID_SPHERE, AVOID_SAFETY)
        sw = swirl_vv(b, h, SWIRL_SPHERE, SWIRL_SAFETY)
        return weighted_sum3(0.8, av, 1.2, sw, 1.0, linear_attraction(h, 0.0, 0.0))
    if player_number(ph, k) == 0:
        return weighted_sum2(1.0, linear_attraction(b, 0.0, 0.0),
                             1.2, linear_attraction(og, BACK_CZ, BACK_DZ))
    ss = vadd(jsetr(vsub(vec(b[0], b[1]), tg), R), b)  # v_SweetSpot_r
    av = avoid(mates, n_m, AVOID_SPHERE, AVOID_SAFETY)
    return weighted_sum2(0.8, av, 1.0, linear_attraction(ss, 0.0, 0.0))


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    t0 = time_ms(st, ph) == 0
    for k in range(first, stop):
        out = (1.0, 0.0, 1.0, 0.0) if t0 else rebuild(steer(st, ph, k, mates, opps))
        if out[2] > 1.0:
            out = jsetr(out, 1.0)
        st.commands[k, C_HEADING] = out[3]
        st.commands[k, C_SPEED] = out[2]
        st.commands[k, C_KICK] = 1.0 if can_kick(st, ph, k) else 0.0
