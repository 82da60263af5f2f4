"""Compiled kernels of the environments: a batch of games, each stepped decision by decision.

One *game* of an environment is a SoccerBots world in which one side (the *learning side*)
is played by agents: every field player of that side is an agent, its goalie (the last
robot in scene order, player 0) keeps the learning team's fixed goalie code, and the other
side is any built-in team of the registry.  A single game is a batch of one: the
single-game environments and the vector environment call the same kernels.

The kernels reuse the learning team's parts (:mod:`antsoccer.learning.state`,
:mod:`antsoccer.learning.rewards`, :mod:`antsoccer.behaviors.actions`) and follow
:func:`antsoccer.teams.braitenberg.decide` line for line where they do what it does (the
team's picture, touches, when a robot decides again, the immediate reward), so that an
environment driven by the built-in learner's decisions replays the built-in learner's
games exactly (``tests/test_envs.py`` checks this).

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
- ``team[g]`` float64[N, 2]: own-frame positions of the learning side's robots;
  ``opp[g]`` float64[N, 2]: own-frame positions of the opponents (first ``gi[GI_NO]``);
- ``gf[g]``: slots ``GF_*``; ``gi[g]``: slots ``GI_*``;
- ``ri[g]`` int64[NF, RI]: slots ``R_*``; ``rf[g]`` float64[NF, RF]: slots ``RF_*``;
- ``act_in[g]`` int64[NF]: the macro actions to apply; ``raw_in[g]`` float64[NF, 3];
- ``obs_state[g]`` int64[NF]; ``obs_vec[g]`` float32[NF, D]; ``reward[g]`` float64[NF].
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import literally, njit

from antsoccer.behaviors import actions as A
from antsoccer.learning.rewards import action_reward, touch_events
from antsoccer.learning.state import state_of
from antsoccer.sim.physics import init_world, physics_step
from antsoccer.sim.sensing import (
    can_kick,
    ego_ball_xy,
    heading,
    just_scored,
    mirror_heading,
    mirror_sign,
    position,
    sense_robot_centres,
    team_range,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED, I_TICK, WorldState
from antsoccer.sim.vec import clip_rad
from antsoccer.teams.dispatch import decide_team

#: the learner's threshold (m in one tick) for "the ball was re-centred"
BALL_JUMP = 0.1

# per-agent ints
R_ACTION, R_STATE, R_PENDING, R_LAST, R_KICKED, R_SELF, R_MATE, R_OPP, R_NEED = range(9)
RI = 9
# per-agent floats: start distance of the ball to their goal, reward of this step,
# immediate reward of the last finished action
RF_START, RF_REWARD, RF_IMMEDIATE = range(3)
RF = 3
# per-game floats
GF_BX, GF_BY, GF_DIST, GF_PREV_BX, GF_PREV_BY = range(5)
GF = 8
# per-game ints: opponents seen, previous last toucher, ticks of this step, goals for and
# against in this step, game over, the last just_scored seen
GI_NO, GI_PREV_LT, GI_TICKS, GI_FOR, GI_AGAINST, GI_DONE, GI_JS = range(7)
GI = 8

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
    learner_rule: bool  #: decide as the learner does (state change, kick done, goal, interval)
    interval: int  #: ticks between decisions (the decision interval)
    on_change: bool  #: learner rule: decide again when the state changes
    reward_mode: int  #: REWARD_PAPER or REWARD_GOALS
    rows: int  #: GD rows
    cols: int  #: GD columns
    touch_margin: float  #: m beyond contact that counts as a touch
    progress: float  #: progress threshold of the immediate reward (m)
    immediate: float  #: I
    delayed: float  #: D (reward per goal scored, minus per goal conceded)
    imm_mode: int  #: the immediate reward's mode (antsoccer.learning.rewards codes)
    vec_obs: bool  #: fill the continuous observation


class WorldBatch(NamedTuple):
    """G stacked WorldState arrays (leading axis = game)."""

    robots: np.ndarray
    ball: np.ndarray
    ints: np.ndarray
    commands: np.ndarray
    kicked: np.ndarray
    rng: np.ndarray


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
    return WorldState(W.robots[g], W.ball[g], W.ints[g], W.commands[g], W.kicked[g], W.rng[g])


# -- one game ---------------------------------------------------------------------------


@njit(cache=True)
def new_game(gi, ri, rf):
    """Per-game state of the agents at kick-off (no action yet: everyone decides)."""
    for i in range(ri.shape[0]):
        for j in range(RI):
            ri[i, j] = 0
        ri[i, R_ACTION] = -1
        ri[i, R_STATE] = -1
        for j in range(RF):
            rf[i, j] = 0.0
    for j in range(GI):
        gi[j] = 0
    gi[GI_PREV_LT] = -1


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
    sgn = mirror_sign(ph, first)
    L = ph.half_length
    # the team's picture, own frame (as the learning team builds it)
    n_m, n_o = sense_robot_centres(st, ph, first, team, opp)
    see = tick > 0
    px, py = position(st, first)
    for j in range(n_o):
        opp[j, 0] = sgn * (px + opp[j, 0])
        opp[j, 1] = sgn * (py + opp[j, 1])
    for i in range(n):
        x, y = position(st, first + i)
        team[i, 0] = sgn * x
        team[i, 1] = sgn * y
    gi[GI_NO] = n_o
    ebx, eby = ego_ball_xy(st, first)
    bx = sgn * (px + ebx)
    by = sgn * (py + eby)
    dist_goal = math.hypot(L - bx, by)
    gf[GF_BX] = bx
    gf[GF_BY] = by
    gf[GF_DIST] = dist_goal
    # events of the last tick
    rebase = tick == 0
    jx = bx - gf[GF_PREV_BX]
    jy = by - gf[GF_PREV_BY]
    if jx * jx + jy * jy > BALL_JUMP * BALL_JUMP:
        rebase = True
    gf[GF_PREV_BX] = bx
    gf[GF_PREV_BY] = by
    lt, new_lt, reach2, n_touching, opp_touch = touch_events(
        st, ph, side, first, n, team, n_o, opp, see, bx, by, gi[GI_PREV_LT],
        ep.touch_margin)
    gi[GI_PREV_LT] = lt
    js = just_scored(st, ph, first)
    gi[GI_JS] = js
    if js != 0:
        if js > 0:
            gi[GI_FOR] += 1
        else:
            gi[GI_AGAINST] += 1
        for i in range(nf):
            ri[i, R_PENDING] = 0  # an action ended by a goal earns only the goal's reward
            if ep.reward_mode == REWARD_PAPER:
                rf[i, RF_REWARD] += ep.delayed * js
    if ep.reward_mode == REWARD_GOALS and js != 0:
        for i in range(nf):
            rf[i, RF_REWARD] += js
    any_need = False
    for i in range(nf):
        k = first + i
        dx = team[i, 0] - bx
        dy = team[i, 1] - by
        me_touch = dx * dx + dy * dy < reach2 or new_lt == k
        if me_touch:
            ri[i, R_SELF] = 1
        if n_touching > (1 if me_touch else 0):
            ri[i, R_MATE] = 1
        if opp_touch:
            ri[i, R_OPP] = 1
        if rebase:
            rf[i, RF_START] = dist_goal
        act = ri[i, R_ACTION]
        due = tick - ri[i, R_LAST] >= ep.interval
        s_now = -1
        if ep.learner_rule:
            s_now = state_of(bx, by, team, n, i, see, opp, n_o, L, ph.half_width, ep.rows,
                             ep.cols)
            obs_state[i] = s_now
            changed = s_now != ri[i, R_STATE] and ep.on_change
            need = act < 0 or changed or ri[i, R_KICKED] != 0 or due or js != 0
        else:  # the state is needed only when someone decides (filled below)
            need = act < 0 or due or js != 0
        need = need or final
        if need:
            if ri[i, R_PENDING] != 0:
                progress = rf[i, RF_START] - dist_goal
                r = action_reward(progress, ep.progress, ri[i, R_SELF] != 0,
                                  ri[i, R_MATE] != 0, ri[i, R_OPP] != 0, ep.immediate,
                                  ep.imm_mode)
                rf[i, RF_IMMEDIATE] = r
                if ep.reward_mode == REWARD_PAPER:
                    rf[i, RF_REWARD] += r
            ri[i, R_STATE] = s_now
            ri[i, R_PENDING] = 1
            ri[i, R_LAST] = tick
            ri[i, R_SELF] = 0
            ri[i, R_MATE] = 0
            ri[i, R_OPP] = 0
            rf[i, RF_START] = dist_goal
            ri[i, R_NEED] = 1
            any_need = True
        else:
            ri[i, R_NEED] = 0
    if any_need and not ep.learner_rule:
        for i in range(nf):
            s_now = state_of(bx, by, team, n, i, see, opp, n_o, L, ph.half_width, ep.rows,
                             ep.cols)
            obs_state[i] = s_now
            ri[i, R_STATE] = s_now
    return any_need


@njit(cache=True)
def act(st, ph, ep, prm, team, opp, gf, gi, ri, raw_in, aux):
    """Commands of the learning side for this tick: actions (or raw commands), goalie."""
    first, stop = team_range(ph, ep.side)
    n = stop - first
    goalie_i = n - 1
    see = st.ints[I_TICK] > 0
    n_o = gi[GI_NO]
    bx = gf[GF_BX]
    by = gf[GF_BY]
    for i in range(n):
        k = first + i
        hdg = mirror_heading(ph, k, heading(st, k))
        h = 0.0
        sp = 0.0
        if i == goalie_i:
            fx, fy, want = A.goalie(team[i, 0], team[i, 1], bx, by, hdg, prm, ph)
            aux[k, 0] = A.GOALIE
        elif ep.raw:
            h = clip_rad(raw_in[i, 0])
            sp = min(1.0, max(0.0, raw_in[i, 1]))
            fx = 0.0
            fy = 0.0
            want = raw_in[i, 2] > 0.5
            aux[k, 0] = -1
        else:
            fx, fy, want = A.field_player(ri[i, R_ACTION], i, team, n, goalie_i, see, opp, n_o,
                                          bx, by, hdg, prm, ph)
            aux[k, 0] = ri[i, R_ACTION]
        if i != goalie_i and ep.raw:
            # raw commands go to the robot as given (heading in the team's frame)
            st.commands[k, C_HEADING] = mirror_heading(ph, k, h)
            st.commands[k, C_SPEED] = sp
        else:
            A.drive_along(st, ph, k, fx, fy)
        kick = want and can_kick(st, ph, k)
        st.commands[k, C_KICK] = 1.0 if kick else 0.0
        if i != goalie_i:
            ri[i, R_KICKED] = 1 if kick else 0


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
        if ri[i, R_NEED] != 0:
            ri[i, R_ACTION] = act_in[i]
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
