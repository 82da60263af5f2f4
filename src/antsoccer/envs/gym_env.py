"""Gymnasium environments: one agent plays the whole learning side; many games at once.

:class:`SoccerEnv` (``gymnasium.make("antsoccer/Soccer5v5-v0")``) and
:class:`SoccerVectorEnv` (``gymnasium.make_vec("antsoccer/Soccer5v5-v0", num_envs=64)``,
a compiled batch of games with Gymnasium 1.x next-step autoreset).  Both are thin
adapters over :class:`~antsoccer.envs.batch.GameBatch`.
"""

from __future__ import annotations

import numpy as np

from antsoccer.envs import _deps
from antsoccer.envs import kernels as K
from antsoccer.envs.batch import EnvConfig, GameBatch
from antsoccer.envs.common import (
    RENDER_FPS,
    RENDER_MODES,
    Renderer,
    observations,
    step_info,
    team_action_space,
    team_observation_space,
    team_rewards,
    write_actions,
)
from antsoccer.sim.state import I_EAST_SCORE, I_TICK, I_WEST_SCORE

gym = _deps.gymnasium()
from gymnasium.utils import seeding  # noqa: E402
from gymnasium.vector import AutoresetMode, VectorEnv  # noqa: E402
from gymnasium.vector.utils import batch_space  # noqa: E402

SEED_BOUND = 2**31 - 1  # game seeds drawn from np_random lie in [0, SEED_BOUND)


class SoccerEnv(gym.Env):
    """## Description

    SoccerBots 5-a-side robot soccer (the TeamBots simulator, bit-exact) from the paper
    "Soccer Without Intelligence" (Mericli & Akin, ROBIO 2008).  One agent plays the whole
    learning side: it picks, for each of the side's field players (four in 5-a-side), one
    of the paper's five macro actions (attack, support, defend, pass to the closest
    teammate, pass to the teammate closest to the opponent goal), which the robots execute
    with the paper's force-field behaviours ("move towards a point" and "move away from a
    point").  The side's goalie keeps its fixed code, and the other side is any built-in
    team of the registry (default ``brian``, TeamBots' BrianTeam).  Everything is in the
    side's own frame: it always attacks +x, whichever end it plays.

    ## Action Space

    ``control="macro"`` (default): ``MultiDiscrete([5] * n_agents)``, one action per field
    player in player order (player 1, 2, ...): 0 attack, 1 support, 2 defend,
    3 pass_closest, 4 pass_forward.  An action persists for a decision interval of
    ``decision_ticks`` ticks (default 20 = 1 s, the learner's ``decision_interval_s``), or
    until a goal.  With ``decision="learner"`` the step ends as soon as any player would
    decide again under the built-in learner's rule (its state changed, its kick is done,
    a goal, or the interval); ``info["deciding"]`` says which players take a new action
    (the others' entries are ignored).

    ``control="raw"``: ``Box(low=[-pi, 0, 0], high=[pi, 1, 1], shape=(n_agents, 3))``, per
    player the commanded heading (rad, own frame: 0 points at the opponent goal), speed
    (fraction of top speed) and kick (kicks when > 0.5 and the ball is on the kick spot),
    held for ``decision_ticks`` ticks (default 1).

    ## Observation Space

    ``observation="state"`` (default): the paper's three-variable state of each player,
    (ballCell, closest, dominance) on the ``GD`` grid of ``learner_config`` (1 x 1 by
    default; the paper's is 3 x 3):
    ballCell = row * cols + col of the ball's cell (column 0 at the own goal, row 0 at
    y = -half_width); closest = 0 me, 1 a teammate, 2 an opponent; dominance in the ball's
    cell = 0 equal, 1 theirs, 2 ours.  ``state_encoding="discrete"``:
    ``MultiDiscrete([n_states] * n_agents)``, the learner's state index
    ``(ballCell * 3 + closest) * 3 + dominance``; ``"multidiscrete"``:
    ``MultiDiscrete`` of shape (n_agents, 3) with ``[cells, 3, 3]`` per row.

    ``observation="vector"``: ``Box`` of shape (n_agents, 10 + 2 (n - 1) + 2 m), float32,
    per player in metres, own frame, axes of the field (not rotated by the heading): ball
    (dx, dy), opponent goal centre (dx, dy), own goal centre (dx, dy), cos and sin of the
    heading, can_kick (0/1), game time / length, then (dx, dy) to each teammate's centre
    (player order, the goalie last) and to each opponent's centre (scene order); zeros
    where nobody is seen (the first tick of a game).

    ## Rewards

    ``reward="paper"`` (default): the paper's rewards summed over the side: every
    finished action earns the learning team's immediate reward (its
    ``immediate_reward_mode``; by default +I if the ball came >= 0.05 m closer to the
    opponent goal during the action, -I if it went back as far, else 0; I = 1); each
    goal scored +D, each goal conceded -D (D = 10; the tabular learner
    spreads D over its last HS decisions as D / k: here the agent's own credit
    assignment does that).  ``reward="goals"``: +1 per goal scored, -1 per goal conceded.

    ## Starting State

    The TeamBots kick-off: both formations on their spots facing the opponent goal, the
    ball on the centre spot, West kicks off.  Each game's ball noise comes from its seed
    (``reset(seed=s)`` plays game seed ``s``; without a seed a new game seed is drawn from
    ``np_random``).  Same seed, same actions: the same game, bit for bit.

    ## Episode End

    Truncation when the game clock runs out (``length_s``, default 120 s, the paper's
    2-minute games); goals do not end the episode (play restarts with a kick-off).  There
    is no terminal state.

    ## Arguments

    ``gymnasium.make("antsoccer/Soccer5v5-v0", opponent="brian", side="west",
    team_size=5, control="macro", decision="interval", decision_ticks=None,
    observation="state", state_encoding="discrete", reward="paper", length_s=120.0,
    learner_config=LearnerConfig(), match_config=None, render_mode=None)``: see
    :class:`~antsoccer.envs.batch.EnvConfig`.  ``info`` holds ``tick``, ``score``
    (own, opponent), ``goal`` (+1 scored, -1 conceded at this step, else 0),
    ``deciding`` (bool per player) and the game ``seed``.  ``render_mode``:
    ``"rgb_array"`` (uint8[H, W, 3] from the viewer's field painter) or ``"human"``
    (a matplotlib window where a display is available, else every frame is written to the
    PNG file ``$ANTSOCCER_HUMAN_PNG``, default ``antsoccer-env.png`` in the temp folder).

    ## Version History

    * v0: initial version (antsoccer 0.1).
    """

    metadata = {"render_modes": list(RENDER_MODES), "render_fps": RENDER_FPS}

    def __init__(self, render_mode: str | None = None, **kwargs):
        self.config = EnvConfig.from_kwargs(**kwargs)
        self.batch = GameBatch(self.config, 1)
        self.observation_space = team_observation_space(self.config)
        self.action_space = team_action_space(self.config)
        self.render_mode = render_mode
        self._renderer = Renderer(self.batch, render_mode)
        self._seed_arr = np.zeros(1, np.int64)
        self._live = False

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        game_seed = int(seed) if seed is not None else int(
            self.np_random.integers(0, SEED_BOUND))
        self._seed_arr[0] = game_seed
        self.batch.reset(seeds=self._seed_arr)
        self._live = True
        return observations(self.batch)[0], step_info(self.batch, 0)

    def step(self, action):
        if not self._live:
            raise gym.error.ResetNeeded("call reset() before step() (the game is over)")
        write_actions(self.batch, np.asarray(action)[None])
        done = bool(self.batch.step()[0])
        self._live = not done
        obs = observations(self.batch)[0]
        reward = float(team_rewards(self.batch)[0])
        return obs, reward, False, done, step_info(self.batch, 0)

    def render(self):
        return self._renderer.render(0)

    def close(self):
        self._renderer.close()


class SoccerVectorEnv(VectorEnv):
    """Many games of :class:`SoccerEnv` at once, stepped by one compiled batched kernel.

    ``gymnasium.make_vec("antsoccer/Soccer5v5-v0", num_envs=64, **options)`` (or
    ``SoccerVectorEnv(num_envs=64, **options)``); the options are
    :class:`SoccerEnv`'s.  Observations, actions and rewards are batched along a
    leading axis of ``num_envs``.  Autoreset: Gymnasium 1.x **next-step** mode
    (``metadata["autoreset_mode"]``): the step that ends a game returns its final
    observation with ``truncated = True``; the next ``step()`` starts a new game there
    (its action is ignored) and returns the new game's first observation, reward 0.
    ``reset(seed=s)`` plays game seeds ``s, s + 1, ...``; a game started by autoreset
    draws its seed from that sub-env's own generator, exactly as
    ``gymnasium.vector.SyncVectorEnv`` over :class:`SoccerEnv` would (the tests compare
    the two).  ``render()`` draws game 0.
    """

    metadata = {"render_modes": list(RENDER_MODES), "render_fps": RENDER_FPS,
                "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(self, num_envs: int = 1, render_mode: str | None = None, **kwargs):
        kwargs.pop("max_episode_steps", None)  # the game clock ends episodes
        self.config = EnvConfig.from_kwargs(**kwargs)
        self.num_envs = int(num_envs)
        self.batch = GameBatch(self.config, self.num_envs)
        self.single_observation_space = team_observation_space(self.config)
        self.single_action_space = team_action_space(self.config)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.render_mode = render_mode
        self._renderer = Renderer(self.batch, render_mode)
        self._rngs = [None] * self.num_envs
        self._autoreset = np.zeros(self.num_envs, np.bool_)
        self._seeds = np.zeros(self.num_envs, np.int64)
        self._live = False

    def _draw_seed(self, g: int) -> int:
        if self._rngs[g] is None:
            self._rngs[g], _ = seeding.np_random()
        return int(self._rngs[g].integers(0, SEED_BOUND))

    def reset(self, *, seed: int | list | None = None, options: dict | None = None):
        G = self.num_envs
        if seed is None:
            seeds = [None] * G
        elif isinstance(seed, (int, np.integer)):
            seeds = [int(seed) + g for g in range(G)]
        else:
            seeds = list(seed)
            if len(seeds) != G:
                raise ValueError(f"reset(seed=...): expected {G} seeds, got {len(seeds)}")
        super().reset(seed=seeds[0] if seed is not None else None)
        for g, s in enumerate(seeds):
            if s is not None:
                self._rngs[g], _ = seeding.np_random(int(s))
                self._seeds[g] = int(s)
            else:
                self._seeds[g] = self._draw_seed(g)
        self.batch.reset(seeds=self._seeds)
        self._autoreset[:] = False
        self._live = True
        return observations(self.batch), self._infos()

    def step(self, actions):
        if not self._live:
            raise gym.error.ResetNeeded("call reset() before step()")
        b = self.batch
        active = ~self._autoreset
        write_actions(b, np.asarray(actions), where=active)
        done = b.step(active)
        rewards = team_rewards(b)
        truncated = done & active
        if self._autoreset.any():
            rewards[self._autoreset] = 0.0
            for g in np.flatnonzero(self._autoreset):
                self._seeds[g] = self._draw_seed(int(g))
            b.reset(self._autoreset, self._seeds)
        obs = observations(b)
        self._autoreset = truncated.copy()
        terminated = np.zeros(self.num_envs, np.bool_)
        return obs, rewards, terminated, truncated, self._infos()

    def _infos(self) -> dict:
        b = self.batch
        scores = b.W.ints[:, [I_WEST_SCORE, I_EAST_SCORE]]
        own = scores[:, b.side]
        opp = scores[:, 1 - b.side]
        infos = {
            "tick": b.W.ints[:, I_TICK].copy(),
            "score": np.stack([own, opp], axis=1),
            "goal": b.S.gi[:, K.GI_JS].copy(),
            "deciding": b.S.ri[:, :, K.RI_NEED] != 0,
            "seed": b.seeds.copy(),
        }
        mask = np.ones(self.num_envs, np.bool_)
        for key in list(infos):
            infos["_" + key] = mask
        return infos

    def render(self):
        return self._renderer.render(0)

    def close_extras(self, **kwargs):
        self._renderer.close()
