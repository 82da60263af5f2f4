"""One tick of the learner, shared by the learning team and the environments.

The learning team (:func:`antsoccer.teams.braitenberg.decide`) and the environment kernels
(:mod:`antsoccer.envs.kernels`) call these compiled functions, so a change to how the
learner senses, decides, rewards or acts is made once, and the environment's paper reward
is the team's by construction.  What stays with each caller: the team's Q(lambda) step
and delayed rewards (:mod:`antsoccer.learning.qlambda`, :mod:`antsoccer.learning.rewards`),
the environment's reward modes and batching.

A tick, for a team of ``n`` robots ``first..first+n-1`` (the last, player 0, the goalie):

1. :func:`sense` -- the team's picture in its own frame, the last tick's events (touches,
   a re-centred ball, a goal), noted per field player;
2. for each field player, :func:`decision_due`; when due, :func:`finished_reward` pays
   the action that ends (if one is pending) and :func:`start_action` starts the next;
3. :func:`act` -- every robot runs its current action (the goalie its fixed code);
   the team runs all five at once, :func:`act_all`, whose drive headings share one
   vector pass of ``atan2``.

Layouts (one for both callers):

- ``lp`` float64[>= LP]: the learner's parameters, slots ``L_*`` after the behaviour
  block (slots ``actions.P_*``); made by :func:`learner_params`.  The team's ``fmem``
  starts with it; the environment's ``prm`` is one.
- ``ri`` int64[n_field, RI] / ``rf`` float64[n_field, RF]: per-field-player state (slots
  ``RI_*`` / ``RF_*``); the team views them out of its flat ``imem`` / ``fmem``.
- ``tf`` float64[>= TF] / ``ti`` int64[>= TI]: per-team state of this tick (slots
  ``TF_*`` / ``TI_*``), likewise a view for the team, the first slots of the env's
  ``gf`` / ``gi``.
- ``mates`` float64[>= n, >= 4] / ``opps`` float64[>= n_o, >= 4]: own-frame positions (m),
  squared distances to the ball (m^2) and cells (the picture of :func:`sense`).

The per-robot steps, and the sensing, the state and the actions they use, are inlined
into their callers (``inline="always"``): numba passes the ``WorldState`` and ``Physics``
tuples to a called function field by field, and inlining saved ~30 % of the team's
time (docs/performance.md).

Time: ``now`` and ``lp[L_INTERVAL]`` share one unit, the caller's clock (the team counts
ms of game time, the environment ticks), and ``ri[:, RI_LAST]`` holds ``now`` at the
robot's last decision.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from antsoccer.behaviors import actions as A
from antsoccer.config import MAX_TEAM_SIZE
from antsoccer.learning.config import DELAYED_MODES
from antsoccer.learning.rewards import REWARD_MODES, action_reward, touch_events
from antsoccer.learning.state import (
    cell_of,
    field_rank,
    fill_picture,
    state_from_picture,
    with_rank,
)
from antsoccer.sim.fdlibm_lanes import atan2_lanes, padded
from antsoccer.sim.sensing import (
    can_kick,
    ego_ball_xy,
    heading,
    just_scored,
    mirror_heading,
    mirror_sign,
    position,
    sense_robot_centres,
)
from antsoccer.sim.state import C_KICK, I_TICK

# -- the learner's parameter slots (after the behaviour block) ---------------------------
(L_K, L_TAU, L_ALPHA, L_GAMMA, L_LAMBDA, L_REPLACING, L_PROB_EPS, L_INTERVAL, L_PROGRESS,
 L_TOUCH_MARGIN, L_I, L_D, L_REWARD_MODE, L_ON_CHANGE, L_ON_KICK, L_DELAYED_MODE,
 L_COUNTED, L_GAP, L_RANKS, L_SHARED, L_EPS_FLOOR, L_NEG, L_SARSA) = range(
     A.N_PARAMS, A.N_PARAMS + 23)
LP = A.N_PARAMS + 23

# -- per field player: ints (slots RI_*) and floats (slots RF_*) --------------------------
# current action (-1: none yet) and the state it started in; a finished action is owed its
# immediate reward; clock of the last decision; kicked in the last tick; touches during the
# action (self, a teammate, an opponent); history ring head and count (the team's);
# decides at this tick (the env's)
(RI_ACTION, RI_STATE, RI_PENDING, RI_LAST, RI_KICKED, RI_SELF_TOUCH, RI_MATE_TOUCH,
 RI_OPP_TOUCH, RI_HEAD, RI_COUNT, RI_NEED) = range(11)
RI = 11
# ball distance (m) to the opponent goal when the action started; reward of this env step
# (the env's); immediate reward of the last finished action
RF_START, RF_REWARD, RF_IMMEDIATE = range(3)
RF = 3

# -- per team, this tick --------------------------------------------------------------------
# ball (own frame, m), its distance to the opponent goal (m), the ball on the last tick
TF_BX, TF_BY, TF_DIST, TF_PREV_BX, TF_PREV_BY = range(5)
TF = 5
# opponents seen, the last toucher seen (-1 none), just_scored (+1 for, -1 against, 0),
# the ball's cell
TI_NO, TI_PREV_LT, TI_JS, TI_CELL = range(4)
TI = 4

#: scratch of :func:`act_all`: four arrays of LANE_W doubles (a team of up to
#: MAX_TEAM_SIZE robots, rounded up to whole vectors)
LANE_W = padded(MAX_TEAM_SIZE)
LANES = 4 * LANE_W

BALL_JUMP = 0.1  # m in one tick: only a reset moves the ball this far (max 0.025 m/tick)


def learner_params(cfg, interval: float | None = None, on_kick: bool | None = None,
                   on_change: bool | None = None) -> np.ndarray:
    """float64[LP]: the behaviour and learning parameters of a LearnerConfig.

    ``interval`` (the caller's clock unit) defaults to the config's decision interval in
    ms (the team's clock); ``on_kick`` / ``on_change``: decide again when the robot's kick
    is done / its state changes (each defaults to the config's)."""
    p = np.zeros(LP)
    p[: A.N_PARAMS] = A.params_from(cfg)
    p[L_K] = cfg.exploration_k
    p[L_TAU] = cfg.exploration_tau_s
    p[L_ALPHA] = cfg.alpha
    p[L_GAMMA] = cfg.gamma
    p[L_LAMBDA] = cfg.lam
    p[L_REPLACING] = 1.0 if cfg.replacing_traces else 0.0
    p[L_PROB_EPS] = cfg.prob_eps
    p[L_INTERVAL] = cfg.decision_interval_s * 1000.0 if interval is None else interval
    p[L_PROGRESS] = cfg.progress_threshold
    p[L_TOUCH_MARGIN] = cfg.touch_margin
    p[L_I] = cfg.immediate_reward
    p[L_D] = cfg.delayed_reward
    p[L_REWARD_MODE] = float(REWARD_MODES.index(cfg.immediate_reward_mode))
    p[L_DELAYED_MODE] = float(DELAYED_MODES.index(cfg.delayed_reward_mode))
    p[L_COUNTED] = 1.0 if cfg.step_size == "counted" else 0.0
    p[L_GAP] = cfg.action_gap
    p[L_RANKS] = float(cfg.state_ranks)
    p[L_SHARED] = 1.0 if cfg.shared_choice else 0.0
    p[L_EPS_FLOOR] = cfg.exploration_floor
    p[L_NEG] = cfg.negative_step
    p[L_SARSA] = 1.0 if cfg.td_rule == "sarsa" else 0.0
    change = cfg.redecide_on_state_change if on_change is None else on_change
    p[L_ON_CHANGE] = 1.0 if change else 0.0
    kick = cfg.redecide_after_kick if on_kick is None else on_kick
    p[L_ON_KICK] = 1.0 if kick else 0.0
    return p


@njit(cache=True)
def new_game(ri, rf):
    """Per-robot state at kick-off: no action yet (everyone decides), nothing pending."""
    for i in range(ri.shape[0]):
        for j in range(ri.shape[1]):
            ri[i, j] = 0
        ri[i, RI_ACTION] = -1
        ri[i, RI_STATE] = -1
        for j in range(rf.shape[1]):
            rf[i, j] = 0.0


@njit(cache=True, inline="always")
def sense(st, ph, side, first, n, lp, mates, opps, tf, ti, ri, rf, rows, cols):
    """The start of a tick: the team's picture and the last tick's events.

    Fills mates[:n] (every robot's own position, its squared distance to the ball and its
    cell of the rows x cols grid: :func:`~antsoccer.learning.state.fill_picture`),
    opps[:n_o] (likewise, seen from the first robot), ``tf[TF_BX, TF_BY, TF_DIST]``,
    ``ti[TI_NO, TI_JS, TI_CELL]``; notes touches in each field player's ``ri`` and
    restarts its ``rf[RF_START]`` when the ball was re-centred.
    ``tf[TF_PREV_*]`` and ``ti[TI_PREV_LT]`` carry over from the last tick (the caller
    resets ``ti[TI_PREV_LT] = -1`` at kick-off).  Returns just_scored."""
    tick = st.ints[I_TICK]
    sgn = mirror_sign(ph, first)
    # opponents from the first robot's sensors, every robot's own position from its own
    # sensor (teammates are seen from tick 1 on)
    n_m, n_o = sense_robot_centres(st, ph, first, mates, opps)
    see = tick > 0
    px, py = position(st, first)
    for j in range(n_o):
        opps[j, 0] = sgn * (px + opps[j, 0])
        opps[j, 1] = sgn * (py + opps[j, 1])
    for i in range(n):
        x, y = position(st, first + i)
        mates[i, 0] = sgn * x
        mates[i, 1] = sgn * y
    ti[TI_NO] = n_o
    ebx, eby = ego_ball_xy(st, first)
    bx = sgn * (px + ebx)
    by = sgn * (py + eby)
    dist_goal = math.hypot(ph.half_length - bx, by)
    tf[TF_BX] = bx
    tf[TF_BY] = by
    tf[TF_DIST] = dist_goal
    L = ph.half_length
    W = ph.half_width
    fill_picture(mates, n, bx, by, L, W, rows, cols)
    fill_picture(opps, n_o, bx, by, L, W, rows, cols)
    ti[TI_CELL] = cell_of(bx, by, L, W, rows, cols)
    rebase = tick == 0
    jx = bx - tf[TF_PREV_BX]
    jy = by - tf[TF_PREV_BY]
    if jx * jx + jy * jy > BALL_JUMP * BALL_JUMP:
        rebase = True  # the ball was re-centred: progress restarts from here
    tf[TF_PREV_BX] = bx
    tf[TF_PREV_BY] = by
    # touches: the last toucher changed, or a robot is in contact with the ball
    lt, new_lt, reach2, n_touching, opp_touch = touch_events(
        st, ph, side, first, n, mates, n_o, opps, see, bx, by, ti[TI_PREV_LT],
        lp[L_TOUCH_MARGIN])
    ti[TI_PREV_LT] = lt
    js = just_scored(st, ph, first)
    ti[TI_JS] = js
    for i in range(n - 1):
        dx = mates[i, 0] - bx
        dy = mates[i, 1] - by
        me_touch = dx * dx + dy * dy < reach2 or new_lt == first + i
        if me_touch:
            ri[i, RI_SELF_TOUCH] = 1
        if n_touching > (1 if me_touch else 0):
            ri[i, RI_MATE_TOUCH] = 1
        if opp_touch:
            ri[i, RI_OPP_TOUCH] = 1
        if rebase:
            rf[i, RF_START] = dist_goal
    return js


@njit(cache=True, inline="always")
def robot_state(st, ph, lp, i, n, mates, opps, tf, ti, rows, cols):
    """Robot i's state index (ballCell, closest, dominance) from this tick's picture
    (:func:`sense`): :func:`~antsoccer.learning.state.state_of`, bit for bit; with
    ``lp[L_RANKS]`` > 1 extended by its rank among the n - 1 field players."""
    see = st.ints[I_TICK] > 0
    s = state_from_picture(ti[TI_CELL], mates, n, i, see, opps, ti[TI_NO], tf[TF_BX],
                           tf[TF_BY], ph.half_length, ph.half_width, rows, cols)
    ranks = int(lp[L_RANKS])
    if ranks > 1:
        s = with_rank(s, field_rank(mates, n - 1, i, see), ranks)
    return s


@njit(cache=True, inline="always")
def decision_due(lp, ri, i, s_now, now, js):
    """Does field player i decide at this tick?  When it has no action yet, a goal was
    just scored, the decision interval ``lp[L_INTERVAL]`` has passed since its last
    decision (``now``: the caller's clock), its kick is done (``lp[L_ON_KICK]``) or its
    state changed (``lp[L_ON_CHANGE]``; ``s_now`` its state now)."""
    return (ri[i, RI_ACTION] < 0
            or (lp[L_ON_CHANGE] != 0.0 and s_now != ri[i, RI_STATE])
            or (lp[L_ON_KICK] != 0.0 and ri[i, RI_KICKED] != 0)
            or now - ri[i, RI_LAST] >= lp[L_INTERVAL]
            or js != 0)


@njit(cache=True, inline="always")
def shared_action(lp, ri, i, n_field, s_now, now):
    """The action of a field player other than i that started it in state s_now less than
    ``lp[L_INTERVAL]`` ago (the first such), or -1 (``lp[L_SHARED]`` off: always -1)."""
    if lp[L_SHARED] == 0.0:
        return -1
    for j in range(n_field):
        if (j != i and ri[j, RI_ACTION] >= 0 and ri[j, RI_STATE] == s_now
                and now - ri[j, RI_LAST] < lp[L_INTERVAL]):
            return ri[j, RI_ACTION]
    return -1


@njit(cache=True, inline="always")
def finished_reward(lp, ri, rf, i, tf):
    """The immediate reward of field player i's finished action (it must be pending), from
    the ball's progress towards the opponent goal since it started and the touches noted
    during it (:func:`antsoccer.learning.rewards.action_reward`; slots L_PROGRESS, L_I,
    L_REWARD_MODE).  Also kept in ``rf[i, RF_IMMEDIATE]``."""
    progress = rf[i, RF_START] - tf[TF_DIST]
    r = action_reward(progress, lp[L_PROGRESS], ri[i, RI_SELF_TOUCH] != 0,
                      ri[i, RI_MATE_TOUCH] != 0, ri[i, RI_OPP_TOUCH] != 0, lp[L_I],
                      int(lp[L_REWARD_MODE]))
    rf[i, RF_IMMEDIATE] = r
    return r


@njit(cache=True, inline="always")
def start_action(ri, rf, i, s_now, now, tf):
    """Field player i starts a new action in state s_now at clock ``now`` (the caller sets
    ``ri[i, RI_ACTION]``): it is owed a reward when it ends, touches restart."""
    ri[i, RI_STATE] = s_now
    ri[i, RI_PENDING] = 1
    ri[i, RI_LAST] = now
    ri[i, RI_SELF_TOUCH] = 0
    ri[i, RI_MATE_TOUCH] = 0
    ri[i, RI_OPP_TOUCH] = 0
    rf[i, RF_START] = tf[TF_DIST]


@njit(cache=True, inline="always")
def action_force(st, ph, first, n, i, lp, mates, opps, tf, ti, ri, aux):
    """Robot first + i's current action for this tick (the goalie, i = n - 1, its fixed
    code): (fx, fy, want_kick), the force in the team's own frame and whether it wants to
    kick (the caller adds ``can_kick``); ``aux[k, 0]`` = action id."""
    k = first + i
    hdg = mirror_heading(ph, k, heading(st, k))
    bx = tf[TF_BX]
    by = tf[TF_BY]
    if i == n - 1:
        aux[k, 0] = A.GOALIE
        return A.goalie(mates[i, 0], mates[i, 1], bx, by, hdg, lp, ph)
    a = ri[i, RI_ACTION]
    aux[k, 0] = a
    return A.field_player(a, i, mates, n, n - 1, st.ints[I_TICK] > 0, opps, ti[TI_NO], bx,
                          by, hdg, lp, ph)


@njit(cache=True, inline="always")
def kick_if(st, ph, first, n, i, want, ri):
    """Robot first + i kicks when it wants to and can; ``ri[i, RI_KICKED]`` = kicked
    (field players)."""
    k = first + i
    kick = want and can_kick(st, ph, k)
    st.commands[k, C_KICK] = 1.0 if kick else 0.0
    if i != n - 1:
        ri[i, RI_KICKED] = 1 if kick else 0


@njit(cache=True, inline="always")
def act(st, ph, first, n, i, lp, mates, opps, tf, ti, ri, aux):
    """Robot first + i runs its current action for this tick (:func:`action_force`): drive
    command (:func:`~antsoccer.behaviors.actions.drive_along`), kick when it wants to and
    can."""
    fx, fy, want = action_force(st, ph, first, n, i, lp, mates, opps, tf, ti, ri, aux)
    A.drive_along(st, ph, first + i, fx, fy)
    kick_if(st, ph, first, n, i, want, ri)


@njit(cache=True, inline="always")
def act_all(st, ph, first, n, lp, mates, opps, tf, ti, ri, aux, lanes):
    """:func:`act` for every robot of the team, the same commands bit for bit, with the
    drive headings' ``atan2`` computed side by side (:func:`~antsoccer.sim.fdlibm_lanes.
    atan2_lanes`: one branch-free vector pass instead of one table-driven call per robot).

    ``lanes`` float64[>= LANES] scratch: the forces' y and x, the headings and the wishes
    to kick, LANE_W each."""
    fy = lanes[:LANE_W]
    fx = lanes[LANE_W:2 * LANE_W]
    h = lanes[2 * LANE_W:3 * LANE_W]
    want = lanes[3 * LANE_W:LANES]
    for i in range(n):
        x, y, w = action_force(st, ph, first, n, i, lp, mates, opps, tf, ti, ri, aux)
        fx[i] = x
        fy[i] = y
        want[i] = 1.0 if w else 0.0
    atan2_lanes(fy, fx, h, n)
    for i in range(n):
        k = first + i
        A.command_heading(st, ph, k, fx[i], fy[i], h[i])
        kick_if(st, ph, first, n, i, want[i] != 0.0, ri)
