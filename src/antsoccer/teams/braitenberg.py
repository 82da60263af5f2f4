"""The Braitenberg learning team of "Soccer Without Intelligence" (Mericli & Akin, 2008).

Four learning field players and a goalie (player 0, the last robot in scene order) per
five robots; any team size works (all but player 0 learn).  Each field player, in its
team's own frame (so one table serves either side):

1. encodes its state (ballCell, closest, dominance) (:mod:`antsoccer.learning.state`);
2. decides again when that state changes, when its kick is done, or after
   ``decision_interval_s``; at a decision it rewards its finished action (immediate
   reward, :mod:`antsoccer.learning.rewards`), does one Watkins Q(lambda) step on the
   table shared by the whole team with its own eligibility traces, and picks the next
   action (epsilon-greedy with epsilon = K ** (t / tau), t the game time);
3. executes its current action (:mod:`antsoccer.behaviors.actions`).

A goal rewards (or punishes) the last HS history entries of every field player (D / k),
then clears histories and traces (the world is reset, so no transition bootstraps across
it).  All of it runs compiled inside the game loop; nothing allocates per tick.

``aux[k, 0]`` = current action id (0..4, goalie 5), ``aux[k, 1]`` = current state index.

Sensing, deciding when, the immediate reward and acting are the compiled functions of
:mod:`antsoccer.teams.learner_tick`, which the environments call too; the Q(lambda) step
and the delayed rewards stay here.

Python side: :class:`LearningTeam` holds the memory; ``team.memory(...)`` goes to
:class:`~antsoccer.match.Game` (:func:`antsoccer.training.play_game` plays one game);
``team.table`` is a live view of the Q table; ``freeze`` plays without learning (the table
is not changed; the decision rule, exploration schedule included, is the same: set K = 0
for purely greedy play).  ``config.forced_action >= 0`` makes every field player run that
action (debugging; no learning).

Memory layout (all offsets are also stored in ``imem``'s header, so the kernel and any
reader agree); the per-robot and per-team blocks are the layout of
:mod:`antsoccer.teams.learner_tick`, which the environments use too:

fmem float64:
  [0, LT.LP)             behaviour and learning parameters (slots ``actions.P_*``,
                         ``learner_tick.L_*``; the decision interval in ms)
  F_REWARD_SUM, F_REWARD_N  sum and count of immediate rewards this game (diagnostics)
  [F_TEAM, +LT.TF)       per-team state of the tick (``learner_tick.TF_*``)
  [F_DIAG, +30)          immediate rewards per (closest, action): sums, then counts
  [F_LANES, +LT.LANES)   scratch of the team's drive commands (``learner_tick.act_all``)
  [imem[IM_OFF_Q], +S*A)        the Q table, entry s * 5 + a
  [imem[IM_OFF_N], +S*A)        visit counts of the entries (the count-based step size)
  [imem[IM_OFF_P], +S*A)        the table the robots act on: Q itself while learning; the
                                running average P of Q over games when frozen (stored
                                after the visit counts when ``policy_average_games`` > 0)
  [imem[IM_OFF_E], +NMAX*S*A)   eligibility traces, one block of S*A per robot
  [imem[IM_OFF_RF], +NMAX*RF)   per-robot floats, [NMAX, RF] (``learner_tick.RF_*``)
imem int64:
  header slots ``IM_*`` (layout version, sizes, flags, rng state, offsets, counters)
  [I_TEAM, +LT.TI)              per-team state of the tick (``learner_tick.TI_*``)
  [imem[IM_OFF_RI], +NMAX*RI)   per-robot ints, [NMAX, RI] (``learner_tick.RI_*``)
  [imem[IM_OFF_HIST], +NMAX*HS) per-robot history ring buffers (flat entries s * 5 + a)
  [imem[IM_OFF_ACTIVE], +NMAX*(1+S*A))  per robot, its live traces: a count, then the
                                indices of its non-zero traces (``qlambda.*_listed``)
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from numba import njit

from antsoccer.config import MAX_TEAM_SIZE
from antsoccer.errors import ConfigError
from antsoccer.learning import qlambda as QL
from antsoccer.learning.config import LearnerConfig
from antsoccer.learning.packaged import packaged_table
from antsoccer.learning.rewards import apply_delayed, apply_delayed_once, history_push
from antsoccer.learning.table import UNKNOWN_VISITS, ExperienceTable
from antsoccer.sim.sensing import team_range, time_ms
from antsoccer.sim.state import I_TICK
from antsoccer.teams import learner_tick as LT

LAYOUT_VERSION = 7  # 3: the visit counts after the Q table; 4: lists of live traces;
# 5: the scratch of LT.act_all before the Q table; 6: the policy table after the counts;
# 7: five more learner parameters (LT.L_RANKS, L_SHARED, L_EPS_FLOOR, L_NEG, L_SARSA)
N_ACT = QL.N_ACTIONS
NMAX = MAX_TEAM_SIZE  # robots a memory can serve (any team size up to this)

# fmem slots after the learner's parameters (fmem[:LT.LP], slots LT.L_*)
F_REWARD_SUM, F_REWARD_N = LT.LP, LT.LP + 1
F_TEAM = 48  # LT.TF slots: the per-team state of the tick (LT.TF_*)
assert F_REWARD_N < F_TEAM, "the learner's parameters outgrew the fmem header"
F_DIAG = 64  # 2 x 15 slots: sum and count of immediate rewards per (closest, action)
F_LANES = 128  # LT.LANES slots: the scratch of LT.act_all
F_HEADER = F_LANES + LT.LANES
# delayed reward modes (LearnerConfig.delayed_reward_mode, in DELAYED_MODES order)
DELAYED_PER_ROBOT, DELAYED_ONCE, DELAYED_TARGET, DELAYED_TERMINAL, DELAYED_PER_ROBOT_TARGET = \
    range(5)

# imem header slots
(IM_VERSION, IM_NS, IM_ROWS, IM_COLS, IM_HS, IM_NMAX, IM_FREEZE, IM_FORCED, IM_RNG,
 IM_FREE, IM_GAMES, IM_OFF_Q, IM_OFF_E, IM_OFF_RF, IM_OFF_RI, IM_OFF_HIST,
 IM_DECISIONS, IM_EXPLORED, IM_UPDATES, IM_GOAL_REWARDS) = range(20)
I_TEAM = 20  # LT.TI slots: the per-team state of the tick (LT.TI_*)
IM_ACTION_COUNT = 24  # 6 slots: decisions per action (5 = goalie, unused) this game
IM_OFF_N = 30  # offset of the visit counts in fmem
IM_OFF_ACTIVE = 31  # offset of the per-robot lists of live traces in imem
IM_OFF_P = 32  # offset in fmem of the table the robots act on (set by LearningTeam.memory)
I_HEADER = 33

# per-robot blocks: imem[IM_OFF_RI:][:NMAX * RI] and fmem[IM_OFF_RF:][:NMAX * RF], viewed
# as [NMAX, RI] / [NMAX, RF] (slots LT.RI_* / LT.RF_*)
RI = LT.RI
RF = LT.RF


# -- the compiled kernel --------------------------------------------------------------


@njit(cache=True, inline="always")
def _blocks(fmem, imem):
    """Views of the shared tick layout: ri [NMAX, RI], rf [NMAX, RF], tf [TF], ti [TI]."""
    nmax = imem[IM_NMAX]
    ori = imem[IM_OFF_RI]
    orf = imem[IM_OFF_RF]
    # reshape, not as_strided: as_strided cannot compile without reference counting
    # (_nrt=False, the env's batched loops), and a reshape costs only ~2% of a tick
    ri = imem[ori:ori + nmax * RI].reshape(nmax, RI)
    rf = fmem[orf:orf + nmax * RF].reshape(nmax, RF)
    return ri, rf, fmem[F_TEAM:F_TEAM + LT.TF], imem[I_TEAM:I_TEAM + LT.TI]


@njit(cache=True)
def _new_game(fmem, imem):
    """Per-game state: traces, histories, current actions; exploration restarts (t = 0)."""
    ns = imem[IM_NS]
    sa = ns * N_ACT
    nmax = imem[IM_NMAX]
    oe = imem[IM_OFF_E]
    for i in range(nmax * sa):
        fmem[oe + i] = 0.0
    oa = imem[IM_OFF_ACTIVE]
    for i in range(nmax):
        imem[oa + i * (sa + 1)] = 0  # no live traces
    ri, rf, tf, ti = _blocks(fmem, imem)
    LT.new_game(ri, rf)
    ti[LT.TI_PREV_LT] = -1
    imem[IM_DECISIONS] = 0
    imem[IM_EXPLORED] = 0
    imem[IM_UPDATES] = 0
    imem[IM_GOAL_REWARDS] = 0
    for a in range(6):
        imem[IM_ACTION_COUNT + a] = 0
    fmem[F_REWARD_SUM] = 0.0
    fmem[F_REWARD_N] = 0.0
    for i in range(30):
        fmem[F_DIAG + i] = 0.0


@njit(cache=True)
def _goal_rewards(fmem, imem, js, n_field, learning):
    """A goal in the last tick (js = +1 for us, -1 against): the delayed rewards of the
    actions in each field player's history, and a fresh history.  Rare (a few ticks a
    game), so it is a call of its own, out of the tick's code."""
    sa = imem[IM_NS] * N_ACT
    hs = imem[IM_HS]
    oh = imem[IM_OFF_HIST]
    oe = imem[IM_OFF_E]
    oa = imem[IM_OFF_ACTIVE]
    q = fmem[imem[IM_OFF_Q]:imem[IM_OFF_Q] + sa]
    visits = fmem[imem[IM_OFF_N]:imem[IM_OFF_N] + sa]
    counted = fmem[LT.L_COUNTED] != 0.0
    ri = _blocks(fmem, imem)[0]
    dmode = int(fmem[LT.L_DELAYED_MODE])
    if learning and dmode in (DELAYED_ONCE, DELAYED_TARGET):
        apply_delayed_once(q, imem[oh:oh + n_field * hs].reshape(n_field, hs), hs,
                           ri[:n_field, LT.RI_HEAD], ri[:n_field, LT.RI_COUNT], n_field,
                           float(js), fmem[LT.L_D], fmem[LT.L_ALPHA],
                           dmode == DELAYED_TARGET)
    for i in range(n_field):
        if learning:
            if dmode in (DELAYED_PER_ROBOT, DELAYED_PER_ROBOT_TARGET):
                apply_delayed(q, imem[oh + i * hs:oh + (i + 1) * hs], hs,
                              ri[i, LT.RI_HEAD], ri[i, LT.RI_COUNT], float(js),
                              fmem[LT.L_D], fmem[LT.L_ALPHA],
                              dmode == DELAYED_PER_ROBOT_TARGET)
            elif dmode == DELAYED_TERMINAL and ri[i, LT.RI_PENDING] != 0:
                QL.watkins_terminal_listed(
                    q, fmem[oe + i * sa:oe + (i + 1) * sa],
                    imem[oa + i * (sa + 1):oa + (i + 1) * (sa + 1)], ri[i, LT.RI_STATE],
                    ri[i, LT.RI_ACTION], js * fmem[LT.L_D], fmem[LT.L_ALPHA],
                    fmem[LT.L_REPLACING] != 0.0, N_ACT, visits, counted)
            imem[IM_GOAL_REWARDS] += 1
            QL.clear_listed(fmem[oe + i * sa:oe + (i + 1) * sa],
                            imem[oa + i * (sa + 1):oa + (i + 1) * (sa + 1)])
        ri[i, LT.RI_COUNT] = 0
        ri[i, LT.RI_HEAD] = 0
        ri[i, LT.RI_PENDING] = 0


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    n = stop - first
    if n == 0:
        return
    if st.ints[I_TICK] == 0:
        _new_game(fmem, imem)
    t_ms = time_ms(st, ph)
    ns = imem[IM_NS]
    sa = ns * N_ACT
    rows = imem[IM_ROWS]
    cols = imem[IM_COLS]
    hs = imem[IM_HS]
    oq = imem[IM_OFF_Q]
    oe = imem[IM_OFF_E]
    oh = imem[IM_OFF_HIST]
    oa = imem[IM_OFF_ACTIVE]
    forced = imem[IM_FORCED]
    learning = imem[IM_FREEZE] == 0 and forced < 0
    q = fmem[oq:oq + sa]
    policy = fmem[imem[IM_OFF_P]:imem[IM_OFF_P] + sa]  # what the robots act on
    visits = fmem[imem[IM_OFF_N]:imem[IM_OFF_N] + sa]
    counted = fmem[LT.L_COUNTED] != 0.0
    ri, rf, tf, ti = _blocks(fmem, imem)

    # the team's picture and the last tick's events (shared with the environments)
    js = LT.sense(st, ph, side, first, n, fmem, mates, opps, tf, ti, ri, rf, rows, cols)
    goalie_i = n - 1
    n_field = n - 1

    if js != 0:
        _goal_rewards(fmem, imem, js, n_field, learning)

    eps = -1.0  # the exploration rate, computed at the tick's first decision (a pow)

    for i in range(n):
        k = first + i
        s_now = LT.robot_state(st, ph, fmem, i, n, mates, opps, tf, ti, rows, cols)
        if i != goalie_i and LT.decision_due(fmem, ri, i, s_now, t_ms, js):
            if forced >= 0:
                a2 = forced
                explored = False
            else:
                if eps < 0.0:
                    eps = QL.epsilon_at(fmem[LT.L_K], t_ms / 1000.0, fmem[LT.L_TAU],
                                         fmem[LT.L_EPS_FLOOR])
                a2 = LT.shared_action(fmem, ri, i, n_field, s_now, t_ms)
                explored = False  # a teammate's action taken over is not a draw of its own
                if a2 < 0:
                    a2, explored = QL.choose(policy, s_now, N_ACT, eps, imem, IM_RNG)
            act = ri[i, LT.RI_ACTION]
            if ri[i, LT.RI_PENDING] != 0:
                # the reward is counted also when frozen or forced (diagnostics)
                r = LT.finished_reward(fmem, ri, rf, i, tf)
                fmem[F_REWARD_SUM] += r
                fmem[F_REWARD_N] += 1.0
                closest = (ri[i, LT.RI_STATE] // int(fmem[LT.L_RANKS]) // 3) % 3
                dslot = closest * N_ACT + act
                fmem[F_DIAG + dslot] += r
                fmem[F_DIAG + 15 + dslot] += 1.0
                if learning:
                    QL.watkins_update_listed(
                        q, fmem[oe + i * sa:oe + (i + 1) * sa],
                        imem[oa + i * (sa + 1):oa + (i + 1) * (sa + 1)], ri[i, LT.RI_STATE],
                        act, r, s_now, a2, fmem[LT.L_ALPHA], fmem[LT.L_GAMMA],
                        fmem[LT.L_LAMBDA], fmem[LT.L_REPLACING] != 0.0, N_ACT, visits,
                        counted, fmem[LT.L_GAP], fmem[LT.L_NEG], fmem[LT.L_SARSA] != 0.0)
                    imem[IM_UPDATES] += 1
            if learning:
                head, count = history_push(imem[oh + i * hs:oh + (i + 1) * hs], hs,
                                           ri[i, LT.RI_HEAD], ri[i, LT.RI_COUNT],
                                           s_now * N_ACT + a2)
                ri[i, LT.RI_HEAD] = head
                ri[i, LT.RI_COUNT] = count
            LT.start_action(ri, rf, i, s_now, t_ms, tf)
            ri[i, LT.RI_ACTION] = a2
            imem[IM_DECISIONS] += 1
            imem[IM_ACTION_COUNT + a2] += 1
            if explored:
                imem[IM_EXPLORED] += 1
        aux[k, 1] = s_now
    # every robot acts on this tick's decisions (an action reads only its own robot's)
    LT.act_all(st, ph, first, n, fmem, mates, opps, tf, ti, ri, aux,
               fmem[F_LANES:F_LANES + LT.LANES])


# -- the Python side ------------------------------------------------------------------


def _sizes(config: LearnerConfig):
    ns = config.n_states
    sa = ns * N_ACT
    off_q = F_HEADER
    off_n = off_q + sa
    off_p = off_n + sa
    off_e = off_p + sa
    off_rf = off_e + NMAX * sa
    f_len = off_rf + NMAX * RF
    off_ri = I_HEADER
    off_hist = off_ri + NMAX * RI
    off_active = off_hist + NMAX * config.history_size
    i_len = off_active + NMAX * (1 + sa)
    return off_q, off_n, off_p, off_e, off_rf, f_len, off_ri, off_hist, off_active, i_len


class LearningTeam:
    """The learning team's memory, owned from Python and carried from game to game.

    ``LearningTeam(config=None, table=None, freeze=False)``; ``table`` may be an
    :class:`~antsoccer.learning.table.ExperienceTable`, a q array [n_states, 5] or a path.

    - :meth:`memory` -> (fmem, imem) to pass to :class:`~antsoccer.match.Game`
      (``Game("braitenberg", opp, seed, memories=(team.memory(seed=seed), None))``);
    - :meth:`game_done` counts a game played with that memory
      (:func:`antsoccer.training.play_game` plays one game and counts it);
    - :attr:`table` is a live view of the Q values, :attr:`probabilities` their
      normalisation; :meth:`save` / :meth:`load` write and read table files.
    """

    def __init__(self, config: LearnerConfig | None = None, table=None, freeze: bool = False):
        self.config = config or LearnerConfig()
        self.freeze = bool(freeze)
        self.games_played = 0
        (off_q, off_n, off_p, off_e, off_rf, f_len, off_ri, off_hist, off_active,
         i_len) = _sizes(self.config)
        self.fmem = np.zeros(f_len)
        self.imem = np.zeros(i_len, np.int64)
        c = self.config
        im = self.imem
        im[IM_VERSION] = LAYOUT_VERSION
        im[IM_NS] = c.n_states
        im[IM_ROWS] = c.grid_rows
        im[IM_COLS] = c.grid_cols
        im[IM_HS] = c.history_size
        im[IM_NMAX] = NMAX
        im[IM_OFF_Q] = off_q
        im[IM_OFF_N] = off_n
        self._off_p = off_p if c.policy_average_games > 0 else off_q
        im[IM_OFF_P] = off_q  # a learning team acts on Q; a frozen one on P (memory())
        im[IM_OFF_E] = off_e
        im[IM_OFF_RF] = off_rf
        im[IM_OFF_RI] = off_ri
        im[IM_OFF_HIST] = off_hist
        im[IM_OFF_ACTIVE] = off_active
        self.fmem[: LT.LP] = LT.learner_params(c)  # the team's clock: ms of game time
        QL.seed_rng(self.imem, IM_RNG, 0)
        self.table[:] = c.initial_q
        self.policy[:] = c.initial_q
        if table is not None:
            self.set_table(table)

    # -- the table --
    @property
    def table(self) -> np.ndarray:
        """Live view of the Q values, float64[n_states, 5] (writes change the team)."""
        off = int(self.imem[IM_OFF_Q])
        return self.fmem[off: off + self.config.n_states * N_ACT].reshape(
            self.config.n_states, N_ACT)

    @property
    def visits(self) -> np.ndarray:
        """Live view of how often each entry was updated, float64[n_states, 5] (the
        count-based step size reads it)."""
        off = int(self.imem[IM_OFF_N])
        return self.fmem[off: off + self.config.n_states * N_ACT].reshape(
            self.config.n_states, N_ACT)

    @property
    def policy(self) -> np.ndarray:
        """Live view of the values the team fields, float64[n_states, 5]: the running
        average of :attr:`table` over games (``policy_average_games``; what a frozen team
        acts on), or the table itself when averaging is off."""
        off = self._off_p
        return self.fmem[off: off + self.config.n_states * N_ACT].reshape(
            self.config.n_states, N_ACT)

    @property
    def averaging(self) -> bool:
        return self.config.policy_average_games > 0

    @property
    def probabilities(self) -> np.ndarray:
        """The normalised values of :attr:`policy` (what the robots act on)."""
        return QL.probabilities(self.policy, self.config.prob_eps)

    def experience_table(self) -> ExperienceTable:
        return ExperienceTable(self.config, self.table.copy(), self.games_played,
                               self.visits.copy(),
                               self.policy.copy() if self.averaging else None)

    def set_table(self, table) -> None:
        if isinstance(table, (str, bytes)) or hasattr(table, "__fspath__"):
            table = ExperienceTable.load(table, expect=self.config)
        policy = None
        if isinstance(table, ExperienceTable):
            table.check_compatible(self.config)
            self.games_played = table.games_played
            q = table.q
            policy = table.policy
            self.visits[:] = UNKNOWN_VISITS if table.visits is None else table.visits
        else:
            q = np.asarray(table, dtype=np.float64)
        if q.shape != (self.config.n_states, N_ACT):
            raise ConfigError(f"table shape {q.shape} does not fit GD {self.config.gd} "
                              f"(expected {(self.config.n_states, N_ACT)})")
        self.table[:] = q
        if self.averaging:  # a table without a policy: the robots start acting on Q
            self.policy[:] = q if policy is None else policy

    def save(self, path):
        return self.experience_table().save(path)

    def load(self, path) -> LearningTeam:
        """Replace the Q values by a table file's (it must have the same GD)."""
        self.set_table(ExperienceTable.load(path, expect=self.config))
        return self

    @classmethod
    def from_file(cls, path, config: LearnerConfig | None = None, freeze: bool = False
                  ) -> LearningTeam:
        """A team from a table file; its config is the file's unless one is given."""
        t = ExperienceTable.load(path, expect=config)
        return cls(config or t.config, t, freeze=freeze)

    # -- games --
    def memory(self, match_config=None, side: int = 0, seed: int = 0):
        """(fmem, imem) for one game: per-game state reset, rng seeded from (seed, side)."""
        if match_config is not None:
            n = match_config.west_size if side == 0 else match_config.east_size
            if n > NMAX:
                raise ConfigError(f"the learning team supports at most {NMAX} robots, got {n}")
        self.imem[IM_FREEZE] = 1 if self.freeze else 0
        # learning, the robots act on Q (the paper's on-policy Q(lambda)); frozen, on the
        # running average P when there is one: the average is what the team fields
        self.imem[IM_OFF_P] = self._off_p if self.freeze else self.imem[IM_OFF_Q]
        self.imem[IM_FORCED] = self.config.forced_action
        self.imem[IM_GAMES] = self.games_played
        QL.seed_rng(self.imem, IM_RNG, int(seed) * 2 + int(side))
        _new_game(self.fmem, self.imem)
        return self.fmem, self.imem

    def game_done(self) -> None:
        """Count one game played with :meth:`memory` (not when frozen or forced), and move
        the policy towards the table: P += (Q - P) / min(games, H) (a plain average over
        the first H games, then an exponential one over about H games)."""
        if not self.freeze and self.config.forced_action < 0:
            self.games_played += 1
            self.imem[IM_GAMES] = self.games_played
            if self.averaging:
                self.policy[:] += (self.table - self.policy) / min(
                    self.games_played, self.config.policy_average_games)

    def stats(self) -> dict:
        """Counters of the last game (decisions, explorations, updates, rewards)."""
        im, f = self.imem, self.fmem
        return {
            "decisions": int(im[IM_DECISIONS]),
            "explored": int(im[IM_EXPLORED]),
            "updates": int(im[IM_UPDATES]),
            "goal_rewards": int(im[IM_GOAL_REWARDS]),
            "action_counts": [int(x) for x in im[IM_ACTION_COUNT: IM_ACTION_COUNT + 5]],
            "mean_immediate_reward": float(f[F_REWARD_SUM] / f[F_REWARD_N])
            if f[F_REWARD_N] else 0.0,
            # mean immediate reward and count per (closest: me/teammate/opponent, action)
            "reward_by_closest_action": (f[F_DIAG:F_DIAG + 15] / np.maximum(
                f[F_DIAG + 15:F_DIAG + 30], 1.0)).reshape(3, N_ACT).round(3).tolist(),
            "count_by_closest_action": f[F_DIAG + 15:F_DIAG + 30].reshape(3, N_ACT)
            .astype(int).tolist(),
        }


def frozen_team(table: ExperienceTable) -> LearningTeam:
    """The team that plays ``table`` as evaluated: greedy (K = 0) on the values its robots
    act on (:attr:`ExperienceTable.acted`), no learning."""
    return LearningTeam(frozen_config(table.config), table.acted, freeze=True)


def frozen_config(config: LearnerConfig) -> LearnerConfig:
    return config.with_(exploration_k=0.0, policy_average_games=0.0)


@lru_cache(maxsize=1)
def _packaged() -> tuple[LearnerConfig, np.ndarray]:
    table = packaged_table()
    return frozen_config(table.config), table.acted


def make_memory(cfg, side: int, seed: int):
    """Registry hook of ``braitenberg``: the packaged trained table, frozen and greedy."""
    config, acted = _packaged()
    return LearningTeam(config, acted, freeze=True).memory(cfg, side, seed)


def make_fresh_memory(cfg, side: int, seed: int):
    """Registry hook of ``braitenberg-fresh``: a fresh learner (uniform table, default
    config) for one game, learning online."""
    return LearningTeam(_default_config()).memory(cfg, side, seed)


@lru_cache(maxsize=1)
def _default_config() -> LearnerConfig:
    """The default LearnerConfig, built (and validated) once: a registry game makes a fresh
    learner each time, and validating the config is most of that."""
    return LearnerConfig()
