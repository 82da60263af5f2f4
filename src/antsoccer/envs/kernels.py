"""Compiled kernels of the environments: a batch of games, each stepped decision by decision.

One *game* of an environment is a SoccerBots world in which one side (the *learning side*)
is played by agents: every field player of that side is an agent, its goalie (the last
robot in scene order, player 0) keeps the learning team's fixed goalie code, and the other
side is any built-in team of the registry.  A single game is a batch of one: the
single-game environments and the vector environment call the same kernels.

The kernels call the learning team's own tick (:mod:`antsoccer.teams.learner_tick`: the
team's picture, touches, when a robot decides again, the immediate reward of a finished
action, acting), the functions :func:`antsoccer.teams.braitenberg.decide` calls, so an
environment driven by the built-in learner's decisions replays the built-in learner's
games exactly (``tests/test_envs.py`` checks this) and its paper reward is the team's.

A tick of a game is split in two phases:

- :func:`sense` (the start of a tick): the team's picture in its own frame, the events of
  the last tick (touches, a re-centred ball, goals), every agent's state
  (ballCell, closest, dominance), and which agents decide now; the immediate reward of
  each finished action;
- :func:`act` + the opponent's decision + :func:`~antsoccer.sim.physics.physics_step`:
  every robot of the learning side executes its current action (or raw command).

An environment step (:func:`game_advance`) applies the new decisions, then runs ticks
until some agent decides again (or the game is over).  Everything is allocation-free and
the batched drivers are compiled without reference counting (``_nrt=False``), like
:func:`antsoccer.match.run_game`.

Layouts (all per game ``g``; ``NF`` = field players of the learning side):

- world: stacked :class:`~antsoccer.sim.state.WorldState` arrays (leading axis g);
- ``team[g]`` float64[N, 4]: own-frame positions of the learning side's robots (then
  their squared distances to the ball and cells: ``learner_tick.sense``'s picture);
  ``opp[g]`` float64[N, 4]: the same of the opponents (first ``gi[GI_NO]``);
- ``gf[g]`` float64[GF]: the tick's per-team slots ``learner_tick.TF_*``, then
  ``learner_tick.act_all``'s scratch (from ``GF_LANES``); ``gi[g]``
  int64[GI]: the tick's ``learner_tick.TI_*``, then slots ``GI_*``;
- ``ri[g]`` int64[NF, RI] / ``rf[g]`` float64[NF, RF]: the tick's per-robot slots
  ``learner_tick.RI_*`` / ``RF_*``;
- ``prm`` float64[LP]: the learner's parameters (:func:`~antsoccer.teams.learner_tick.
  learner_params`), the decision interval in ticks;
- ``act_in[g]`` int64[NF]: the macro actions to apply; ``raw_in[g]`` float64[NF, 3];
- ``obs_state[g]`` int64[NF]; ``obs_vec[g]`` float32[NF, D]; ``reward[g]`` float64[NF].
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import literally, njit

from antsoccer.sim.physics import init_world, physics_step
from antsoccer.sim.sensing import (
    can_kick,
    ego_ball_xy,
    heading,
    mirror_heading,
    mirror_sign,
    position,
    team_range,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED, I_TICK, WorldState
from antsoccer.sim.vec import clip_rad
from antsoccer.teams import learner_tick as LT
from antsoccer.teams.dispatch import decide_team
from antsoccer.teams.learner_tick import (
    RF_REWARD,
    RI_ACTION,
    RI_NEED,
    RI_PENDING,
    RI_STATE,
)

# per-game floats: the tick's TF_* slots (ball, its distance to their goal, last ball),
# then the scratch of the actions' drive commands (learner_tick.act_all)
GF_LANES = 8
GF = GF_LANES + LT.LANES
# per-game ints: the tick's TI_* slots (opponents seen, last toucher, the last
# just_scored seen), then ticks of this step, goals for and against in this step, game over
GI_NO, GI_JS = LT.TI_NO, LT.TI_JS
GI_TICKS, GI_FOR, GI_AGAINST, GI_DONE = range(LT.TI, LT.TI + 4)
GI = 8
RI, RF = LT.RI, LT.RF

REWARD_PAPER, REWARD_GOALS = 0, 1

# the continuous observation: fixed entries, then teammates and opponents (dx, dy each)
(O_BALL_X, O_BALL_Y, O_THEIR_X, O_THEIR_Y, O_OUR_X, O_OUR_Y, O_COS, O_SIN, O_CAN_KICK,
 O_TIME) = range(10)
O_FIXED = 10


class EnvParams(NamedTuple):
    """Per-batch constants of the environment kernels (derived once in Python)."""

    side: int  #: the learning side: 0 West, 1 East
    opponent: int  #: compiled team id of the other side (antsoccer.teams.dispatch)
    raw: bool  #: raw control (heading, speed, kick) instead of macro actions
    learner_rule: bool  #: decide as the learner does (state change, kick done, goal,
    #: interval; the rule itself is in ``prm``), else every interval and at a goal
    reward_mode: int  #: REWARD_PAPER or REWARD_GOALS
    rows: int  #: GD rows
    cols: int  #: GD columns
    vec_obs: bool  #: fill the continuous observation


class WorldBatch(NamedTuple):
    """G stacked WorldState arrays (leading axis = game)."""

    robots: np.ndarray
    ball: np.ndarray
    ints: np.ndarray
    commands: np.ndarray
    kicked: np.ndarray
    rng: np.ndarray
    mrandom: np.ndarray


class OpponentBatch(NamedTuple):
    """The opponent team's memory and the decision kernels' scratch, per game."""

    fmem: np.ndarray
    imem: np.ndarray
    aux: np.ndarray
    mates: np.ndarray
    opps: np.ndarray


class AgentBatch(NamedTuple):
    """The environment's own per-game state, inputs and outputs (see the module docstring)."""

    team: np.ndarray
    opp: np.ndarray
    gf: np.ndarray
    gi: np.ndarray
    ri: np.ndarray
    rf: np.ndarray
    act_in: np.ndarray
    raw_in: np.ndarray
    obs_state: np.ndarray
    obs_vec: np.ndarray
    reward: np.ndarray


@njit(cache=True)
def world_of(W, g):
    """Game g's WorldState (views into the stacked arrays)."""
    return WorldState(W.robots[g], W.ball[g], W.ints[g], W.commands[g], W.kicked[g], W.rng[g],
                      W.mrandom[g])


# -- one game ---------------------------------------------------------------------------


@njit(cache=True)
def new_game(gi, ri, rf):
    """Per-game state of the agents at kick-off (no action yet: everyone decides)."""
    LT.new_game(ri, rf)
    for j in range(GI):
        gi[j] = 0
    gi[LT.TI_PREV_LT] = -1


@njit(cache=True)
def sense(st, ph, ep, prm, team, opp, gf, gi, ri, rf, obs_state, final):
    """The start of a tick (see the module docstring).  Returns True when an agent decides.

    ``final``: the game is over; every pending action ends (its immediate reward is paid).
    """
    side = ep.side
    first, stop = team_range(ph, side)
    n = stop - first
    nf = n - 1
    tick = st.ints[I_TICK]
    if tick == 0:
        new_game(gi, ri, rf)
    js = LT.sense(st, ph, side, first, n, prm, team, opp, gf, gi, ri, rf, ep.rows, ep.cols)
    if js != 0:
        if js > 0:
            gi[GI_FOR] += 1
        else:
            gi[GI_AGAINST] += 1
        for i in range(nf):
            ri[i, RI_PENDING] = 0  # an action ended by a goal earns only the goal's reward
            if ep.reward_mode == REWARD_PAPER:
                rf[i, RF_REWARD] += prm[LT.L_D] * js
    if ep.reward_mode == REWARD_GOALS and js != 0:
        for i in range(nf):
            rf[i, RF_REWARD] += js
    any_need = False
    for i in range(nf):
        s_now = -1
        if ep.learner_rule:
            s_now = LT.robot_state(st, ph, prm, i, n, team, opp, gf, gi, ep.rows, ep.cols)
            obs_state[i] = s_now
        # (without the learner rule the state is needed only when someone decides: below)
        need = LT.decision_due(prm, ri, i, s_now, tick, js) or final
        if need:
            if ri[i, RI_PENDING] != 0:
                r = LT.finished_reward(prm, ri, rf, i, gf)
                if ep.reward_mode == REWARD_PAPER:
                    rf[i, RF_REWARD] += r
            LT.start_action(ri, rf, i, s_now, tick, gf)
            ri[i, RI_NEED] = 1
            any_need = True
        else:
            ri[i, RI_NEED] = 0
    if any_need and not ep.learner_rule:
        for i in range(nf):
            s_now = LT.robot_state(st, ph, prm, i, n, team, opp, gf, gi, ep.rows, ep.cols)
            obs_state[i] = s_now
            ri[i, RI_STATE] = s_now
    return any_need


@njit(cache=True)
def act(st, ph, ep, prm, team, opp, gf, gi, ri, raw_in, aux):
    """Commands of the learning side for this tick: actions (or raw commands), goalie."""
    first, stop = team_range(ph, ep.side)
    n = stop - first
    if not ep.raw:  # the learning team's own act, headings in one vector pass
        LT.act_all(st, ph, first, n, prm, team, opp, gf, gi, ri, aux,
                   gf[GF_LANES:GF_LANES + LT.LANES])
        return
    goalie_i = n - 1
    for i in range(n):
        if i == goalie_i:
            LT.act(st, ph, first, n, i, prm, team, opp, gf, gi, ri, aux)
            continue
        # raw commands go to the robot as given (heading in the team's frame)
        k = first + i
        st.commands[k, C_HEADING] = mirror_heading(ph, k, clip_rad(raw_in[i, 0]))
        st.commands[k, C_SPEED] = min(1.0, max(0.0, raw_in[i, 1]))
        aux[k, 0] = -1
        kick = raw_in[i, 2] > 0.5 and can_kick(st, ph, k)
        st.commands[k, C_KICK] = 1.0 if kick else 0.0
        ri[i, LT.RI_KICKED] = 1 if kick else 0


@njit(cache=True)
def fill_obs_vec(st, ph, ep, team, opp, gi, out):
    """The continuous egocentric observation of every agent, own frame (see envs docs)."""
    first, stop = team_range(ph, ep.side)
    n = stop - first
    L = ph.half_length
    n_o = gi[GI_NO]
    m_slots = (out.shape[1] - O_FIXED - 2 * (n - 1)) // 2
    see = st.ints[I_TICK] > 0
    sgn = mirror_sign(ph, first)
    ebx, eby = ego_ball_xy(st, first)
    px, py = position(st, first)
    bx = sgn * (px + ebx)
    by = sgn * (py + eby)
    for i in range(n - 1):
        k = first + i
        mx = team[i, 0]
        my = team[i, 1]
        hdg = mirror_heading(ph, k, heading(st, k))
        out[i, O_BALL_X] = bx - mx
        out[i, O_BALL_Y] = by - my
        out[i, O_THEIR_X] = L - mx
        out[i, O_THEIR_Y] = -my
        out[i, O_OUR_X] = -L - mx
        out[i, O_OUR_Y] = -my
        out[i, O_COS] = math.cos(hdg)
        out[i, O_SIN] = math.sin(hdg)
        out[i, O_CAN_KICK] = 1.0 if can_kick(st, ph, k) else 0.0
        out[i, O_TIME] = st.ints[I_TICK] / ph.n_ticks
        c = O_FIXED
        for j in range(n):
            if j == i:
                continue
            out[i, c] = team[j, 0] - mx if see else 0.0
            out[i, c + 1] = team[j, 1] - my if see else 0.0
            c += 2
        for j in range(m_slots):
            if see and j < n_o:
                out[i, c] = opp[j, 0] - mx
                out[i, c + 1] = opp[j, 1] - my
            else:
                out[i, c] = 0.0
                out[i, c + 1] = 0.0
            c += 2


@njit(cache=True)
def game_advance(st, ph, spots, ep, prm, of, oi, aux, mates, opps, team, opp, gf, gi, ri,
                 rf, act_in, raw_in, obs_state, opp_id):
    """One environment step of one game: apply the decisions, run ticks until an agent
    decides again or the game ends.  Returns True when the game is over.  ``opp_id`` is
    ``ep.opponent`` as a compile-time constant (see :func:`batch_step`)."""
    nf = ri.shape[0]
    for i in range(nf):
        if ri[i, RI_NEED] != 0:
            ri[i, RI_ACTION] = act_in[i]
        rf[i, RF_REWARD] = 0.0
    gi[GI_TICKS] = 0
    gi[GI_FOR] = 0
    gi[GI_AGAINST] = 0
    other = 1 - ep.side
    while True:
        act(st, ph, ep, prm, team, opp, gf, gi, ri, raw_in, aux)
        decide_team(opp_id, st, ph, other, of, oi, aux, mates, opps)
        physics_step(st, ph, spots)
        gi[GI_TICKS] += 1
        if st.ints[I_TICK] >= ph.n_ticks:
            sense(st, ph, ep, prm, team, opp, gf, gi, ri, rf, obs_state, True)
            gi[GI_DONE] = 1
            return True
        if sense(st, ph, ep, prm, team, opp, gf, gi, ri, rf, obs_state, False):
            return False


# -- batched drivers ----------------------------------------------------------------------


@njit(cache=True, _nrt=False)
def batch_reset(W, O, S, ph, spots, ep, prm, which, seeds):
    """Kick-off of the games g with which[g] (new seed seeds[g]); fills their observations.

    The opponent memory of those games must have been refreshed by the caller."""
    for g in range(which.shape[0]):
        if not which[g]:
            continue
        st = world_of(W, g)
        init_world(st, ph, spots, seeds[g])
        sense(st, ph, ep, prm, S.team[g], S.opp[g], S.gf[g], S.gi[g], S.ri[g], S.rf[g],
              S.obs_state[g], False)
        nf = S.ri.shape[1]
        for i in range(nf):
            S.reward[g, i] = 0.0
        if ep.vec_obs:
            fill_obs_vec(st, ph, ep, S.team[g], S.opp[g], S.gi[g], S.obs_vec[g])


@njit(cache=True, _nrt=False)
def batch_step(W, O, S, ph, spots, ep, prm, active, done, opp_id):
    """One environment step of every game g with active[g]; done[g] = game over.

    ``opp_id`` (= ``ep.opponent``) is made a literal, so each opponent gets a loop of its
    own (1.3-2x faster); call the entry point of :func:`antsoccer.specialise.specialised`."""
    for g in range(active.shape[0]):
        if not active[g]:
            done[g] = False
            continue
        st = world_of(W, g)
        d = game_advance(st, ph, spots, ep, prm, O.fmem[g], O.imem[g], O.aux[g], O.mates[g],
                         O.opps[g], S.team[g], S.opp[g], S.gf[g], S.gi[g], S.ri[g], S.rf[g],
                         S.act_in[g], S.raw_in[g], S.obs_state[g], literally(opp_id))
        done[g] = d
        nf = S.ri.shape[1]
        for i in range(nf):
            S.reward[g, i] = S.rf[g, i, RF_REWARD]
        if ep.vec_obs:
            fill_obs_vec(st, ph, ep, S.team[g], S.opp[g], S.gi[g], S.obs_vec[g])
