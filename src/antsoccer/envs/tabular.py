"""The paper's tabular Q(lambda) learner as an agent *outside* the simulator, over the env.

:class:`TabularAgent` drives the PettingZoo env (``decision="learner"``, paper state and
rewards) with the same decisions as the built-in learning team
(:class:`~antsoccer.teams.braitenberg.LearningTeam`): epsilon-greedy on one shared Q
table with epsilon = K ** (t / tau), ties and explorations drawn from the learner's own
generator seeded with ``seed * 2 + side``; and, unless frozen, the same learning: Watkins
Q(lambda) with one trace per agent on each finished action's immediate reward, and a
goal's delayed reward D / k on each agent's last HS (state, action) entries.  It reuses
the learner's functions (:mod:`antsoccer.learning.qlambda`, :mod:`antsoccer.learning.rewards`).

Driven this way the env replays the built-in team's games exactly: the same decisions,
the same goals, the same final table (``tests/test_envs.py``).  It is the reference the
deep-RL baseline is compared with, and an example of an agent on the env's API.
"""

from __future__ import annotations

import numpy as np

from antsoccer.learning import qlambda as QL
from antsoccer.learning.config import LearnerConfig
from antsoccer.learning.rewards import apply_delayed, apply_delayed_once, history_push
from antsoccer.learning.score import score_rate

N_ACT = QL.N_ACTIONS


class TabularAgent:
    """Q(lambda) over a shared table (float64[n_states, 5]); ``freeze`` plays without learning."""

    def __init__(self, config: LearnerConfig | None = None, table=None, freeze: bool = False):
        self.config = c = config or LearnerConfig()
        self.freeze = bool(freeze)
        self.q = np.full(c.n_states * N_ACT, c.initial_q)
        self.visits = np.zeros(c.n_states * N_ACT)
        if table is not None:
            self.q[:] = np.asarray(table, dtype=np.float64).ravel()
        #: the values a frozen agent acts on: Q itself, or its running average over games
        #: (as the team: a learning agent acts on Q)
        self.policy = self.q.copy() if c.policy_average_games > 0 else self.q
        self.rng = np.zeros(1, np.int64)
        self.games_played = 0

    @property
    def table(self) -> np.ndarray:
        return self.q.reshape(self.config.n_states, N_ACT)

    def play(self, env, seed: int) -> tuple[int, int]:
        """Play one game of the PettingZoo env with this seed; returns (own, opponent) goals."""
        c = self.config
        ec = env.config
        if ec.decision != "learner" or ec.observation != "state" or ec.reward != "paper" \
                or ec.state_encoding != "discrete" or ec.control != "macro":
            raise ValueError("TabularAgent needs the env options decision='learner', "
                             "control='macro', observation='state', state_encoding='discrete', "
                             "reward='paper'")
        side = ec.side_index
        QL.seed_rng(self.rng, 0, int(seed) * 2 + side)
        nf = ec.n_agents
        hs = c.history_size
        sa = c.n_states * N_ACT
        traces = np.zeros((nf, sa))
        hist = np.zeros((nf, hs), np.int64)
        head = np.zeros(nf, np.int64)
        count = np.zeros(nf, np.int64)
        pending = np.zeros(nf, np.bool_)
        s_prev = np.zeros(nf, np.int64)
        a_prev = np.zeros(nf, np.int64)
        started = np.full(nf, -1, np.int64)  # ms of game time of each agent's action start
        interval_ms = c.decision_interval_s * 1000.0
        learning = not self.freeze
        dt_ms = env.batch.ph.dt * 1000.0
        obs, infos = env.reset(seed=int(seed))
        agents = list(env.possible_agents)
        rewards = dict.fromkeys(agents, 0.0)
        actions = dict.fromkeys(agents, 0)
        while True:
            info = infos[agents[0]]
            js = info["goal"]
            if js != 0:  # a goal: delayed reward, traces and histories reset (as the team)
                mode = c.delayed_reward_mode
                if learning and mode in ("once", "target"):
                    apply_delayed_once(self.q, hist, hs, head, count, nf, float(js),
                                       c.delayed_reward, c.alpha, mode == "target")
                for i in range(nf):
                    if learning:
                        if mode in ("per_robot", "per_robot_target"):
                            apply_delayed(self.q, hist[i], hs, head[i], count[i], float(js),
                                          c.delayed_reward, c.alpha, mode == "per_robot_target")
                        elif mode == "terminal" and pending[i]:
                            QL.watkins_terminal(self.q, traces[i], s_prev[i], a_prev[i],
                                                js * c.delayed_reward, c.alpha,
                                                c.replacing_traces, N_ACT, self.visits,
                                                c.step_size == "counted")
                        traces[i] = 0.0
                    count[i] = 0
                    head[i] = 0
                    pending[i] = False
            t_ms = int(round(info["tick"] * dt_ms))
            eps = QL.epsilon_at(c.exploration_k, t_ms / 1000.0, c.exploration_tau_s,
                                c.exploration_floor)
            for i, a in enumerate(agents):
                if not infos[a]["deciding"]:
                    continue
                s = int(obs[a])
                a2 = -1
                if c.shared_choice:  # as the team: a teammate's action started in this state
                    for j in range(nf):
                        if (j != i and started[j] >= 0 and s_prev[j] == s
                                and t_ms - started[j] < interval_ms):
                            a2 = int(a_prev[j])
                            break
                if a2 < 0:
                    a2, _ = QL.choose(self.q if learning else self.policy, s, N_ACT, eps,
                                      self.rng, 0)
                if learning:
                    if pending[i]:
                        QL.watkins_update(self.q, traces[i], s_prev[i], a_prev[i],
                                          rewards[a], s, a2, c.alpha, c.gamma, c.lam,
                                          c.replacing_traces, N_ACT, self.visits,
                                          c.step_size == "counted", c.action_gap,
                                          c.negative_step, c.td_rule == "sarsa")
                    head[i], count[i] = history_push(hist[i], hs, head[i], count[i],
                                                     s * N_ACT + a2)
                pending[i] = True
                started[i] = t_ms
                s_prev[i] = s
                a_prev[i] = a2
                actions[a] = int(a2)
            obs, rewards, _, truncs, infos = env.step(actions)
            if any(truncs.values()):
                break
        if learning:
            self.games_played += 1
            if c.policy_average_games > 0:
                self.policy += (self.q - self.policy) / min(self.games_played,
                                                             c.policy_average_games)
        return info_score(infos[agents[0]])


def info_score(info: dict) -> tuple[int, int]:
    own, opp = info["score"]
    return int(own), int(opp)


def play_games(agent: TabularAgent, env, seeds) -> np.ndarray:
    """Score-rates of one game per seed (the agent learns between games unless frozen)."""
    return np.array([score_rate(*agent.play(env, s)) for s in seeds])
