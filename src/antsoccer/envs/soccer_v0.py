"""PettingZoo environment: every field player of the learning side is an agent.

``antsoccer.envs.soccer_parallel_env(opponent="brian")`` (this module's
:func:`parallel_env`) gives a :class:`SoccerParallelEnv`; :func:`env` gives the same game
as an AEC env (PettingZoo's ``parallel_to_aec``).
"""

from __future__ import annotations

import functools

import numpy as np

from antsoccer.envs import _deps
from antsoccer.envs.batch import EnvConfig, GameBatch
from antsoccer.envs.common import (
    RENDER_FPS,
    RENDER_MODES,
    Renderer,
    agent_action_space,
    agent_names,
    agent_observation_space,
    observations,
    step_info,
    write_actions,
)

_deps.pettingzoo()
_deps.gymnasium()
from gymnasium.utils import seeding  # noqa: E402
from pettingzoo import ParallelEnv  # noqa: E402

SEED_BOUND = 2**31 - 1


class SoccerParallelEnv(ParallelEnv):
    """## Description

    SoccerBots 5-a-side robot soccer (the TeamBots simulator, bit-exact) from "Soccer
    Without Intelligence" (Mericli & Akin, ROBIO 2008), as a PettingZoo Parallel env:
    **each field player of the learning side is an agent** (``west_1`` .. ``west_4`` in
    5-a-side: side and player number), the side's goalie keeps its fixed code, and the
    other side is any built-in team of the registry (default ``brian``, TeamBots'
    BrianTeam).  Agents act in the side's own frame (it always attacks +x).  Stigmergy as
    in the paper: agents share no messages, only the field.

    ## Action Space

    Per agent.  ``control="macro"`` (default): ``Discrete(5)``, the paper's macro
    actions executed by its force-field behaviours: 0 attack, 1 support, 2 defend,
    3 pass_closest, 4 pass_forward.  An action persists for ``decision_ticks`` ticks
    (default 20 = 1 s, the learner's decision interval) or until a goal.  With
    ``decision="learner"`` a step ends as soon as any agent would decide again under the
    built-in learner's rule (its state changed, its kick is done, a goal, or the
    interval); ``infos[agent]["deciding"]`` tells which agents take a new action, the
    others keep theirs (their action entries are ignored).  ``control="raw"``:
    ``Box([-pi, 0, 0], [pi, 1, 1])``: heading (rad, own frame), speed (0..1), kick
    (kicks when > 0.5 and the ball is kickable), held for ``decision_ticks`` (default 1).

    ## Observation Space

    Per agent.  ``observation="state"`` (default): the learner's (ballCell, closest,
    dominance) as ``Discrete(n_states)`` (``state_encoding="discrete"``: index
    ``(ballCell * 3 + closest) * 3 + dominance``, the learner's table row) or
    ``MultiDiscrete([cells, 3, 3])`` (``"multidiscrete"``); ballCell on the GD grid of
    ``learner_config`` (column 0 at the own goal): one cell by default, ``Discrete(9)``;
    the paper's 3 x 3, ``Discrete(81)``, with ``LearnerConfig(grid_rows=3, grid_cols=3)``
    (docs/learning.md says why the default has one cell; with ``state_ranks`` R > 1 the
    index is ``paper_index * R + rank`` and the factored form gains the rank); closest
    0 me / 1 teammate / 2 opponent, dominance in the ball's cell 0 equal / 1 theirs /
    2 ours.  ``observation="vector"``:
    ``Box(10 + 2 (n - 1) + 2 m,)`` float32, egocentric in the own frame (m): ball,
    opponent goal, own goal (dx, dy each), cos and sin of the heading, can_kick, game
    time / length, teammates' and opponents' centres (dx, dy each; zeros when unseen).

    ## Rewards

    Per agent.  ``reward="paper"`` (default): the paper's immediate reward of the agent's
    finished action (+I / 0 / -I, I = 1: only for its own ball play; good = the ball got
    >= 0.05 m closer to the opponent goal or a teammate touched it too; bad = it went back
    or an opponent touched it), plus the delayed reward: +D for every goal the side
    scores, -D for every goal it concedes (D = 10).  ``reward="goals"``: +1 / -1 per goal
    scored / conceded, the same for every agent.

    ## Starting State

    TeamBots' kick-off formation, ball on the centre spot, West kicks off.
    ``reset(seed=s)`` plays game seed ``s``; without a seed a game seed is drawn from the
    env's ``np_random``.  The same seed and actions give the same game bit for bit.

    ## Episode End

    All agents are truncated together when the game clock runs out (``length_s``,
    default 120 s); goals restart play and end nothing.  No agent terminates.

    ## Arguments

    ``soccer_parallel_env(opponent="brian", side="west", team_size=5, control="macro",
    decision="interval", decision_ticks=None, observation="state",
    state_encoding="discrete", reward="paper", length_s=120.0,
    learner_config=LearnerConfig(), match_config=None, render_mode=None)``, see
    :class:`~antsoccer.envs.batch.EnvConfig`.  ``infos[agent]``: ``tick``, ``score``
    (own, opponent), ``goal`` (+1 / -1 / 0 this step), ``deciding``, ``seed``.
    ``render_mode``: ``"rgb_array"`` or ``"human"`` (a matplotlib window where a display is
    available, else every frame is written to the PNG file ``$ANTSOCCER_HUMAN_PNG``,
    default ``antsoccer-env.png`` in the temp folder).

    ## Version History

    * v0: initial version (antsoccer 0.1).
    """

    metadata = {"render_modes": list(RENDER_MODES), "render_fps": RENDER_FPS,
                "name": "antsoccer_soccer_v0", "is_parallelizable": True}

    def __init__(self, render_mode: str | None = None, **kwargs):
        self.config = EnvConfig.from_kwargs(**kwargs)
        self.batch = GameBatch(self.config, 1)
        self.possible_agents = agent_names(self.config)
        self.agents: list[str] = []
        self._index = {a: i for i, a in enumerate(self.possible_agents)}
        self._obs_space = agent_observation_space(self.config)
        self._act_space = agent_action_space(self.config)
        self.observation_spaces = {a: self._obs_space for a in self.possible_agents}
        self.action_spaces = {a: self._act_space for a in self.possible_agents}
        self.render_mode = render_mode
        self._renderer = Renderer(self.batch, render_mode)
        self._seed_arr = np.zeros(1, np.int64)
        self._np_random = None
        self._actions = (np.zeros((1, self.config.n_agents), np.int64)
                         if self.config.control == "macro"
                         else np.zeros((1, self.config.n_agents, 3)))

    @functools.cache  # noqa: B019 (one space object per agent, as required)
    def observation_space(self, agent):
        return self.observation_spaces[agent]

    @functools.cache  # noqa: B019
    def action_space(self, agent):
        return self.action_spaces[agent]

    @property
    def np_random(self) -> np.random.Generator:
        if self._np_random is None:
            self._np_random, _ = seeding.np_random()
        return self._np_random

    def reset(self, seed: int | None = None, options: dict | None = None):
        if seed is not None:
            self._np_random, _ = seeding.np_random(int(seed))
            game_seed = int(seed)
        else:
            game_seed = int(self.np_random.integers(0, SEED_BOUND))
        self._seed_arr[0] = game_seed
        self.batch.reset(seeds=self._seed_arr)
        self.agents = list(self.possible_agents)
        return self._obs(), self._infos()

    def _obs(self) -> dict:
        obs = observations(self.batch)[0]
        return {a: obs[i] for i, a in enumerate(self.agents)}

    def _infos(self) -> dict:
        info = step_info(self.batch, 0)
        deciding = info.pop("deciding")
        return {a: {**info, "deciding": bool(deciding[i])} for i, a in enumerate(self.agents)}

    def step(self, actions: dict):
        if not self.agents:
            raise RuntimeError("the game is over: call reset() before step()")
        b = self.batch
        deciding = b.deciding(0)
        for a, i in self._index.items():
            if a in actions:
                self._actions[0, i] = np.asarray(actions[a]).reshape(self._actions.shape[2:])
            elif deciding[i]:
                raise KeyError(f"no action for agent {a!r}, which decides at this step")
        write_actions(b, self._actions)
        done = bool(b.step()[0])
        obs = self._obs()
        rewards = {a: float(b.S.reward[0, i]) for i, a in enumerate(self.agents)}
        terms = {a: False for a in self.agents}
        truncs = {a: done for a in self.agents}
        infos = self._infos()
        if done:
            self.agents = []
        return obs, rewards, terms, truncs, infos

    def render(self):
        return self._renderer.render(0)

    def close(self):
        self._renderer.close()

    def state(self) -> np.ndarray:
        """A global state for centralised critics: every agent's observation, stacked."""
        return observations(self.batch)[0].copy()


def parallel_env(**kwargs) -> SoccerParallelEnv:
    """The PettingZoo Parallel env (keyword arguments: :class:`SoccerParallelEnv`'s)."""
    return SoccerParallelEnv(**kwargs)


def env(**kwargs):
    """The same game as a PettingZoo AEC env (agents act in turn within a step)."""
    from pettingzoo.utils.conversions import parallel_to_aec

    return parallel_to_aec(parallel_env(**kwargs))
