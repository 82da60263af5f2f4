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

Python side: :class:`LearningTeam` holds the memory; ``team.memory(...)`` goes to
:class:`~antsoccer.match.Game`; ``team.table`` is a live view of the Q table; ``freeze``
plays without learning (the table is not changed; the decision rule, exploration
schedule included, is the same: set K = 0 for purely greedy play).  ``config.forced_action >= 0``
makes every field player run that action (debugging; no learning).

Memory layout (all offsets are also stored in ``imem``'s header, so the kernel and any
reader agree):

fmem float64:
  [0, N_PARAMS)          behaviour parameters, slots ``actions.P_*``
  [F_K ... F_D]          learning parameters (slots ``F_*`` below)
  F_PREV_BX, F_PREV_BY   ball position (own frame) on the previous tick
  F_REWARD_SUM, F_REWARD_N  sum and count of immediate rewards this game (diagnostics)
  [imem[IM_OFF_Q], +S*A)        the Q table, entry s * 5 + a
  [imem[IM_OFF_N], +S*A)        visit counts of the table's entries (count-based step size)
  [imem[IM_OFF_E], +NMAX*S*A)   eligibility traces, one block of S*A per robot
  [imem[IM_OFF_RF], +NMAX*RF)   per-robot floats (slot RF_START: ball distance to their
                                goal when the current action started)
imem int64:
  header slots ``IM_*`` (layout version, sizes, flags, rng state, offsets, counters)
  [imem[IM_OFF_RI], +NMAX*RI)   per-robot ints (slots ``RI_*``)
  [imem[IM_OFF_HIST], +NMAX*HS) per-robot history ring buffers (flat entries s * 5 + a)
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from antsoccer.behaviors import actions as A
from antsoccer.config import MAX_TEAM_SIZE
from antsoccer.errors import ConfigError
from antsoccer.learning import qlambda as QL
from antsoccer.learning.config import DELAYED_MODES, LearnerConfig
from antsoccer.learning.rewards import (
    REWARD_MODES,
    action_reward,
    apply_delayed,
    apply_delayed_once,
    history_push,
    touch_events,
)
from antsoccer.learning.state import state_of
from antsoccer.learning.table import ExperienceTable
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
    time_ms,
)
from antsoccer.sim.state import C_KICK, I_TICK

LAYOUT_VERSION = 1
N_ACT = QL.N_ACTIONS
NMAX = MAX_TEAM_SIZE  # robots a memory can serve (any team size up to this)

# learning parameter slots in fmem (after the behaviour block)
(F_K, F_TAU, F_ALPHA, F_GAMMA, F_LAMBDA, F_REPLACING, F_PROB_EPS, F_INTERVAL_MS,
 F_PROGRESS, F_TOUCH_MARGIN, F_I, F_D, F_PREV_BX, F_PREV_BY, F_REWARD_SUM,
 F_REWARD_N, F_REWARD_MODE, F_ON_CHANGE, F_DELAYED_MODE, F_COUNTED) = range(
    A.N_PARAMS, A.N_PARAMS + 20)
F_DIAG = 64  # 2 x 15 slots: sum and count of immediate rewards per (closest, action)
F_HEADER = 128

# imem header slots
(IM_VERSION, IM_NS, IM_ROWS, IM_COLS, IM_HS, IM_NMAX, IM_FREEZE, IM_FORCED, IM_RNG,
 IM_PREV_LT, IM_GAMES, IM_OFF_Q, IM_OFF_E, IM_OFF_RF, IM_OFF_RI, IM_OFF_HIST,
 IM_DECISIONS, IM_EXPLORED, IM_UPDATES, IM_GOAL_REWARDS) = range(20)
IM_ACTION_COUNT = 24  # 6 slots: decisions per action (5 = goalie, unused) this game
IM_OFF_N = 30
I_HEADER = 32

# per-robot ints
RI_ACTION, RI_STATE, RI_PENDING, RI_LAST_MS, RI_KICKED, RI_SELF_TOUCH, RI_MATE_TOUCH, \
    RI_OPP_TOUCH, RI_HEAD, RI_COUNT = range(10)
RI = 10
# per-robot floats
RF_START = 0
RF = 1

DELAYED_PER_ROBOT, DELAYED_ONCE, DELAYED_TARGET, DELAYED_TERMINAL = range(4)  # DELAYED_MODES
BALL_JUMP = 0.1  # m in one tick: only a reset moves the ball this far (max 0.025 m/tick)


# -- the compiled kernel --------------------------------------------------------------


@njit(cache=True)
def _new_game(fmem, imem):
    """Per-game state: traces, histories, current actions; exploration restarts (t = 0)."""
    ns = imem[IM_NS]
    sa = ns * N_ACT
    nmax = imem[IM_NMAX]
    oe = imem[IM_OFF_E]
    for i in range(nmax * sa):
        fmem[oe + i] = 0.0
    ori = imem[IM_OFF_RI]
    for i in range(nmax):
        b = ori + i * RI
        for j in range(RI):
            imem[b + j] = 0
        imem[b + RI_ACTION] = -1
        imem[b + RI_STATE] = -1
    imem[IM_PREV_LT] = -1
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
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    n = stop - first
    if n == 0:
        return
    if st.ints[I_TICK] == 0:
        _new_game(fmem, imem)
    t_ms = time_ms(st, ph)
    sgn = mirror_sign(ph, first)
    L = ph.half_length
    ns = imem[IM_NS]
    sa = ns * N_ACT
    rows = imem[IM_ROWS]
    cols = imem[IM_COLS]
    hs = imem[IM_HS]
    oq = imem[IM_OFF_Q]
    oe = imem[IM_OFF_E]
    orf = imem[IM_OFF_RF]
    ori = imem[IM_OFF_RI]
    oh = imem[IM_OFF_HIST]
    forced = imem[IM_FORCED]
    learning = imem[IM_FREEZE] == 0 and forced < 0
    q = fmem[oq:oq + sa]
    visits = fmem[imem[IM_OFF_N]:imem[IM_OFF_N] + sa]

    # -- the team's picture, own frame: opponents from the first robot's sensors, every
    #    robot's own position from its own sensor (teammates are seen from tick 1 on)
    n_m, n_o = sense_robot_centres(st, ph, first, mates, opps)
    see = st.ints[I_TICK] > 0
    px, py = position(st, first)
    for j in range(n_o):
        opps[j, 0] = sgn * (px + opps[j, 0])
        opps[j, 1] = sgn * (py + opps[j, 1])
    for i in range(n):
        x, y = position(st, first + i)
        mates[i, 0] = sgn * x
        mates[i, 1] = sgn * y
    ebx, eby = ego_ball_xy(st, first)
    bx = sgn * (px + ebx)
    by = sgn * (py + eby)
    dist_goal = math.hypot(L - bx, by)

    # -- events of the last tick
    rebase = st.ints[I_TICK] == 0
    jx = bx - fmem[F_PREV_BX]
    jy = by - fmem[F_PREV_BY]
    if jx * jx + jy * jy > BALL_JUMP * BALL_JUMP:
        rebase = True  # the ball was re-centred: progress restarts from here
    fmem[F_PREV_BX] = bx
    fmem[F_PREV_BY] = by
    # touches: the last toucher changed, or a robot is in contact with the ball
    lt, new_lt, reach2, n_touching, opp_touch = touch_events(
        st, ph, side, first, n, mates, n_o, opps, see, bx, by, imem[IM_PREV_LT],
        fmem[F_TOUCH_MARGIN])
    imem[IM_PREV_LT] = lt
    js = just_scored(st, ph, first)
    goalie_i = n - 1
    n_field = n - 1

    if js != 0:
        dmode = int(fmem[F_DELAYED_MODE])
        if learning and dmode in (DELAYED_ONCE, DELAYED_TARGET):
            apply_delayed_once(q, imem[oh:oh + n_field * hs].reshape(n_field, hs), hs,
                               imem[ori + RI_HEAD:ori + n_field * RI:RI],
                               imem[ori + RI_COUNT:ori + n_field * RI:RI], n_field,
                               float(js), fmem[F_D], fmem[F_ALPHA], dmode == DELAYED_TARGET)
        for i in range(n_field):
            b = ori + i * RI
            if learning:
                if dmode == DELAYED_PER_ROBOT:
                    apply_delayed(q, imem[oh + i * hs:oh + (i + 1) * hs], hs,
                                  imem[b + RI_HEAD], imem[b + RI_COUNT], float(js), fmem[F_D],
                                  fmem[F_ALPHA])
                elif dmode == DELAYED_TERMINAL and imem[b + RI_PENDING] != 0:
                    QL.watkins_terminal(q, fmem[oe + i * sa:oe + (i + 1) * sa],
                                        imem[b + RI_STATE], imem[b + RI_ACTION],
                                        js * fmem[F_D], fmem[F_ALPHA],
                                        fmem[F_REPLACING] != 0.0, N_ACT, visits,
                                        fmem[F_COUNTED] != 0.0)
                imem[IM_GOAL_REWARDS] += 1
                for e in range(sa):
                    fmem[oe + i * sa + e] = 0.0
            imem[b + RI_COUNT] = 0
            imem[b + RI_HEAD] = 0
            imem[b + RI_PENDING] = 0

    eps = QL.epsilon_at(fmem[F_K], t_ms / 1000.0, fmem[F_TAU])

    for i in range(n):
        k = first + i
        s_now = state_of(bx, by, mates, n, i, see, opps, n_o, L, ph.half_width, rows, cols)
        hdg = mirror_heading(ph, k, heading(st, k))
        if i == goalie_i:
            fx, fy, want = A.goalie(mates[i, 0], mates[i, 1], bx, by, hdg, fmem, ph)
            aux[k, 0] = A.GOALIE
        else:
            b = ori + i * RI
            dx = mates[i, 0] - bx
            dy = mates[i, 1] - by
            me_touch = dx * dx + dy * dy < reach2 or new_lt == k
            if me_touch:
                imem[b + RI_SELF_TOUCH] = 1
            if n_touching > (1 if me_touch else 0):
                imem[b + RI_MATE_TOUCH] = 1
            if opp_touch:
                imem[b + RI_OPP_TOUCH] = 1
            if rebase:
                fmem[orf + i * RF + RF_START] = dist_goal
            act = imem[b + RI_ACTION]
            changed = s_now != imem[b + RI_STATE] and fmem[F_ON_CHANGE] != 0.0
            redecide = (act < 0 or changed or imem[b + RI_KICKED] != 0
                        or t_ms - imem[b + RI_LAST_MS] >= fmem[F_INTERVAL_MS] or js != 0)
            if redecide:
                if forced >= 0:
                    a2 = forced
                    explored = False
                else:
                    a2, explored = QL.choose(q, s_now, N_ACT, eps, imem, IM_RNG)
                if learning:
                    if imem[b + RI_PENDING] != 0:
                        progress = fmem[orf + i * RF + RF_START] - dist_goal
                        r = action_reward(progress, fmem[F_PROGRESS],
                                          imem[b + RI_SELF_TOUCH] != 0,
                                          imem[b + RI_MATE_TOUCH] != 0,
                                          imem[b + RI_OPP_TOUCH] != 0, fmem[F_I],
                                          int(fmem[F_REWARD_MODE]))
                        fmem[F_REWARD_SUM] += r
                        fmem[F_REWARD_N] += 1.0
                        dslot = ((imem[b + RI_STATE] // 3) % 3) * N_ACT + act
                        fmem[F_DIAG + dslot] += r
                        fmem[F_DIAG + 15 + dslot] += 1.0
                        QL.watkins_update(q, fmem[oe + i * sa:oe + (i + 1) * sa],
                                          imem[b + RI_STATE], act, r, s_now, a2,
                                          fmem[F_ALPHA], fmem[F_GAMMA], fmem[F_LAMBDA],
                                          fmem[F_REPLACING] != 0.0, N_ACT, visits,
                                          fmem[F_COUNTED] != 0.0)
                        imem[IM_UPDATES] += 1
                    head, count = history_push(imem[oh + i * hs:oh + (i + 1) * hs], hs,
                                               imem[b + RI_HEAD], imem[b + RI_COUNT],
                                               s_now * N_ACT + a2)
                    imem[b + RI_HEAD] = head
                    imem[b + RI_COUNT] = count
                imem[b + RI_ACTION] = a2
                imem[b + RI_STATE] = s_now
                imem[b + RI_PENDING] = 1
                imem[b + RI_LAST_MS] = t_ms
                imem[b + RI_SELF_TOUCH] = 0
                imem[b + RI_MATE_TOUCH] = 0
                imem[b + RI_OPP_TOUCH] = 0
                fmem[orf + i * RF + RF_START] = dist_goal
                imem[IM_DECISIONS] += 1
                imem[IM_ACTION_COUNT + a2] += 1
                if explored:
                    imem[IM_EXPLORED] += 1
                act = a2
            fx, fy, want = A.field_player(act, i, mates, n, goalie_i, see, opps, n_o, bx, by,
                                          hdg, fmem, ph)
            aux[k, 0] = act
        aux[k, 1] = s_now
        A.drive_along(st, ph, k, fx, fy)
        kick = want and can_kick(st, ph, k)
        st.commands[k, C_KICK] = 1.0 if kick else 0.0
        if i != goalie_i:
            imem[ori + i * RI + RI_KICKED] = 1 if kick else 0


# -- the Python side ------------------------------------------------------------------


def _sizes(config: LearnerConfig):
    ns = config.n_states
    sa = ns * N_ACT
    off_q = F_HEADER
    off_n = off_q + sa
    off_e = off_n + sa
    off_rf = off_e + NMAX * sa
    f_len = off_rf + NMAX * RF
    off_ri = I_HEADER
    off_hist = off_ri + NMAX * RI
    i_len = off_hist + NMAX * config.history_size
    return off_q, off_n, off_e, off_rf, f_len, off_ri, off_hist, i_len


class LearningTeam:
    """The learning team's memory, owned from Python and carried from game to game.

    ``LearningTeam(config=None, table=None, freeze=False)``; ``table`` may be an
    :class:`~antsoccer.learning.table.ExperienceTable`, a q array [n_states, 5] or a path.

    - :meth:`memory` -> (fmem, imem) to pass to :class:`~antsoccer.match.Game`
      (``Game("braitenberg", opp, seed, memories=(team.memory(seed=seed), None))``);
    - :meth:`play` plays one game and counts it;
    - :attr:`table` is a live view of the Q values, :attr:`probabilities` their
      normalisation; :meth:`save` / :meth:`load` write and read table files.
    """

    def __init__(self, config: LearnerConfig | None = None, table=None, freeze: bool = False):
        self.config = config or LearnerConfig()
        self.freeze = bool(freeze)
        self.games_played = 0
        off_q, off_n, off_e, off_rf, f_len, off_ri, off_hist, i_len = _sizes(self.config)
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
        im[IM_OFF_E] = off_e
        im[IM_OFF_RF] = off_rf
        im[IM_OFF_RI] = off_ri
        im[IM_OFF_HIST] = off_hist
        f = self.fmem
        f[: A.N_PARAMS] = A.params_from(c)
        f[F_K] = c.exploration_k
        f[F_TAU] = c.exploration_tau_s
        f[F_ALPHA] = c.alpha
        f[F_GAMMA] = c.gamma
        f[F_LAMBDA] = c.lam
        f[F_REPLACING] = 1.0 if c.replacing_traces else 0.0
        f[F_PROB_EPS] = c.prob_eps
        f[F_INTERVAL_MS] = c.decision_interval_s * 1000.0
        f[F_PROGRESS] = c.progress_threshold
        f[F_TOUCH_MARGIN] = c.touch_margin
        f[F_I] = c.immediate_reward
        f[F_D] = c.delayed_reward
        f[F_REWARD_MODE] = float(REWARD_MODES.index(c.immediate_reward_mode))
        f[F_DELAYED_MODE] = float(DELAYED_MODES.index(c.delayed_reward_mode))
        f[F_COUNTED] = 1.0 if c.step_size == "counted" else 0.0
        f[F_ON_CHANGE] = 1.0 if c.redecide_on_state_change else 0.0
        QL.seed_rng(self.imem, IM_RNG, 0)
        self.table[:] = c.initial_q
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
        """Live view of the entries' visit counts, float64[n_states, 5]."""
        off = int(self.imem[IM_OFF_N])
        return self.fmem[off: off + self.config.n_states * N_ACT].reshape(
            self.config.n_states, N_ACT)

    @property
    def probabilities(self) -> np.ndarray:
        return QL.probabilities(self.table, self.config.prob_eps)

    def experience_table(self) -> ExperienceTable:
        return ExperienceTable(self.config, self.table.copy(), self.games_played)

    def set_table(self, table) -> None:
        if isinstance(table, (str, bytes)) or hasattr(table, "__fspath__"):
            table = ExperienceTable.load(table, expect=self.config)
        if isinstance(table, ExperienceTable):
            table.check_compatible(self.config)
            self.games_played = table.games_played
            q = table.q
        else:
            q = np.asarray(table, dtype=np.float64)
        if q.shape != (self.config.n_states, N_ACT):
            raise ConfigError(f"table shape {q.shape} does not fit GD {self.config.gd} "
                              f"(expected {(self.config.n_states, N_ACT)})")
        self.table[:] = q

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
        self.imem[IM_FORCED] = self.config.forced_action
        self.imem[IM_GAMES] = self.games_played
        QL.seed_rng(self.imem, IM_RNG, int(seed) * 2 + int(side))
        _new_game(self.fmem, self.imem)
        return self.fmem, self.imem

    def play(self, opponent="empty", seed: int = 0, side: str = "west", config=None,
             record: bool = False):
        """Play one game against ``opponent`` (a registry name); returns the GameResult."""
        from antsoccer.match import Game

        s = 0 if side == "west" else 1
        if side not in ("west", "east"):
            raise ConfigError(f"side must be 'west' or 'east', got {side!r}")
        teams = ("braitenberg", opponent) if s == 0 else (opponent, "braitenberg")
        mems = [None, None]
        mems[s] = self.memory(None, s, seed)
        game = Game(teams[0], teams[1], seed, config, memories=tuple(mems))
        result = game.run(record=record)
        if not self.freeze and self.config.forced_action < 0:
            self.games_played += 1
            self.imem[IM_GAMES] = self.games_played
        return result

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


def make_memory(cfg, side: int, seed: int):
    """Registry hook: a fresh learner (uniform table, default config) for one game."""
    return LearningTeam().memory(cfg, side, seed)
