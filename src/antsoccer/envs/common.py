"""What the environments share: spaces, observations, team rewards and rendering.

Spaces are built from an :class:`~antsoccer.envs.batch.EnvConfig`; observations and
rewards are read off a :class:`~antsoccer.envs.batch.GameBatch` (no physics here).
"""

from __future__ import annotations

import math
import os
import tempfile
import warnings
from pathlib import Path

import numpy as np

from antsoccer.envs import _deps
from antsoccer.envs import kernels as K
from antsoccer.envs.batch import ACTION_NAMES, EnvConfig, GameBatch
from antsoccer.learning.state import split_index

RENDER_MODES = ("rgb_array", "human")
RENDER_FPS = 20  # one frame per tick at dt = 0.05 s


# -- spaces -----------------------------------------------------------------------------


def _vector_bounds(c: EnvConfig) -> tuple[np.ndarray, np.ndarray]:
    f = c.match().field
    ex = 2.0 * f.half_length + 0.5
    ey = 2.0 * f.half_width + 0.5
    lo = np.empty(c.vector_size, np.float32)
    hi = np.empty(c.vector_size, np.float32)
    lo[0:K.O_COS:2], hi[0:K.O_COS:2] = -ex, ex  # x components of ball and goals
    lo[1:K.O_COS:2], hi[1:K.O_COS:2] = -ey, ey
    lo[K.O_COS:K.O_SIN + 1], hi[K.O_COS:K.O_SIN + 1] = -1.0, 1.0
    lo[K.O_CAN_KICK], hi[K.O_CAN_KICK] = 0.0, 1.0
    lo[K.O_TIME], hi[K.O_TIME] = 0.0, 1.0
    lo[K.O_FIXED::2], hi[K.O_FIXED::2] = -ex, ex
    lo[K.O_FIXED + 1::2], hi[K.O_FIXED + 1::2] = -ey, ey
    return lo, hi


def _factors(lc) -> np.ndarray:
    """The factored state's sizes: (ballCell, closest, dominance[, rank])."""
    sizes = [lc.grid_rows * lc.grid_cols, 3, 3]
    return np.array(sizes + ([lc.state_ranks] if lc.state_ranks > 1 else []), np.int64)


def agent_observation_space(c: EnvConfig):
    """One agent's observation space."""
    spaces = _deps.gymnasium().spaces
    lc = c.learner_config
    if c.observation == "vector":
        lo, hi = _vector_bounds(c)
        return spaces.Box(lo, hi, dtype=np.float32)
    if c.state_encoding == "discrete":
        return spaces.Discrete(c.n_states)
    return spaces.MultiDiscrete(_factors(lc))


def agent_action_space(c: EnvConfig):
    """One agent's action space."""
    spaces = _deps.gymnasium().spaces
    if c.control == "macro":
        return spaces.Discrete(len(ACTION_NAMES))
    return spaces.Box(np.array([-math.pi, 0.0, 0.0], np.float32),
                      np.array([math.pi, 1.0, 1.0], np.float32), dtype=np.float32)


def team_observation_space(c: EnvConfig):
    """The whole side's observation space (one row per agent)."""
    spaces = _deps.gymnasium().spaces
    nf = c.n_agents
    lc = c.learner_config
    if c.observation == "vector":
        lo, hi = _vector_bounds(c)
        return spaces.Box(np.tile(lo, (nf, 1)), np.tile(hi, (nf, 1)), dtype=np.float32)
    if c.state_encoding == "discrete":
        return spaces.MultiDiscrete(np.full(nf, c.n_states, np.int64))
    return spaces.MultiDiscrete(np.tile(_factors(lc), (nf, 1)))


def team_action_space(c: EnvConfig):
    """The whole side's action space (one entry / row per agent)."""
    spaces = _deps.gymnasium().spaces
    nf = c.n_agents
    if c.control == "macro":
        return spaces.MultiDiscrete(np.full(nf, len(ACTION_NAMES), np.int64))
    return spaces.Box(np.tile(np.array([-math.pi, 0.0, 0.0], np.float32), (nf, 1)),
                      np.tile(np.array([math.pi, 1.0, 1.0], np.float32), (nf, 1)),
                      dtype=np.float32)


# -- observations, actions, rewards --------------------------------------------------------


def observations(b: GameBatch) -> np.ndarray:
    """Every game's observations, [G, NF] (discrete), [G, NF, 3] (factored; 4 with state
    ranks) or [G, NF, D] (vector); copies."""
    c = b.config
    if c.observation == "vector":
        return b.S.obs_vec.copy()
    s = b.S.obs_state
    if c.state_encoding == "discrete":
        return s.copy()
    ranks = c.learner_config.state_ranks
    parts = split_index(s, ranks)
    return np.stack(parts if ranks > 1 else parts[:3], axis=-1)


def write_actions(b: GameBatch, actions: np.ndarray, where=None) -> None:
    """Write a [G, NF] (macro) or [G, NF, 3] (raw) array of actions into the batch inputs."""
    c = b.config
    a = np.asarray(actions)
    if c.control == "macro":
        want = (b.n_games, b.n_agents)
        if a.shape != want:
            raise ValueError(f"actions: expected shape {want} (one macro action 0..4 per "
                             f"agent), got {a.shape}")
        if not np.issubdtype(a.dtype, np.integer) and not np.all(np.mod(a, 1) == 0):
            raise ValueError("macro actions must be integers 0..4")
        a = a.astype(np.int64)
        if a.size and (a.min() < 0 or a.max() >= len(ACTION_NAMES)):
            raise ValueError(f"macro actions must be in 0..4, got values {np.unique(a)}")
        if where is None:
            b.S.act_in[:] = a
        else:
            b.S.act_in[where] = a[where]
    else:
        want = (b.n_games, b.n_agents, 3)
        if a.shape != want:
            raise ValueError(f"actions: expected shape {want} (heading rad, speed 0..1, kick "
                             f"0..1 per agent), got {a.shape}")
        a = a.astype(np.float64)
        if not np.all(np.isfinite(a)):
            raise ValueError("raw actions must be finite numbers")
        if where is None:
            b.S.raw_in[:] = a
        else:
            b.S.raw_in[where] = a[where]


def team_rewards(b: GameBatch) -> np.ndarray:
    """float64[G]: the side's reward of the last step (each goal counted once)."""
    c = b.config
    goals = (b.S.gi[:, K.GI_FOR] - b.S.gi[:, K.GI_AGAINST]).astype(np.float64)
    if c.reward == "goals":
        return goals
    nf = b.n_agents
    return b.S.reward.sum(axis=1) - (nf - 1) * c.learner_config.delayed_reward * goals


def agent_names(c: EnvConfig) -> list[str]:
    """PettingZoo agent ids: ``west_1`` .. ``west_4`` (side and player number)."""
    return [f"{c.side}_{i + 1}" for i in range(c.n_agents)]


def step_info(b: GameBatch, g: int = 0) -> dict:
    """The info of game g after a step (or reset)."""
    own, opp = b.score(g)
    return {"tick": b.tick(g), "score": (own, opp), "goal": int(b.S.gi[g, K.GI_JS]),
            "deciding": b.deciding(g).copy(), "seed": int(b.seeds[g])}


# -- rendering ----------------------------------------------------------------------------


class Renderer:
    """Draws game g of a batch with the viewer's :class:`~antsoccer.viewer.draw.FieldPainter`.

    ``rgb_array``: ``render()`` returns uint8[H, W, 3].  ``human``: a window is shown when
    matplotlib has an interactive backend and a display; otherwise every frame is written
    to ``human_path`` (default: ``$ANTSOCCER_HUMAN_PNG``, else ``antsoccer-env.png`` in the
    temp folder; open it in an image viewer that reloads), and the path is announced once.
    """

    def __init__(self, b: GameBatch, mode: str | None, width: int = 640,
                 human_path: str | os.PathLike | None = None):
        if mode is not None and mode not in RENDER_MODES:
            raise ValueError(f"render_mode must be one of {RENDER_MODES} or None, got {mode!r}")
        self.b = b
        self.mode = mode
        self.width = width
        human_path = human_path or os.environ.get("ANTSOCCER_HUMAN_PNG")
        self.human_path = Path(human_path) if human_path else (
            Path(tempfile.gettempdir()) / "antsoccer-env.png")
        self._painter = None
        self._rec = None
        self._fig = None
        self._announced = False

    def _setup(self):
        from antsoccer.recording import Recording
        from antsoccer.viewer.draw import FieldPainter

        b = self.b
        n = b.n_robots
        names = ["agents", b.opponent.name]
        if b.side == 1:
            names.reverse()
        lc = b.config.learner_config
        info = {"kind": "braitenberg", "grid": [lc.grid_rows, lc.grid_cols],
                "ranks": lc.state_ranks,
                "actions": list(ACTION_NAMES) + ["goalie"]}
        infos = [None, None]
        infos[b.side] = info
        self._rec = Recording.from_arrays(
            b.cfg, names, int(b.seeds[0]), np.zeros((1, n, 3), np.float32),
            np.zeros((1, 2), np.float32), np.zeros((1, 2), np.int16),
            np.zeros((1, n, 2), np.int16), [], b.players,
            commands=np.zeros((1, n, 2), np.float32), team_info=infos)
        self._painter = FieldPainter(self._rec, width=self.width, overlays=("actions",))

    def image(self, g: int = 0):
        if self._painter is None:
            self._setup()
        fr = self.b.frame(g)
        rec = self._rec
        rec.robots[0] = fr["robots"]
        rec.ball[0] = fr["ball"]
        rec.score[0] = fr["score"]
        rec.aux[0] = fr["aux"]
        rec.commands[0] = fr["commands"]
        t = fr["t"] * self.b.ph.dt  # the game's clock (frame 0 of the painter's recording)
        return self._painter.frame(0, overlays=("actions",) if self.b.config.control == "macro"
                                   else (), clock_s=t)

    def render(self, g: int = 0):
        if self.mode is None:
            warnings.warn("render() called without a render_mode (make the env with "
                          "render_mode='rgb_array' or 'human')", stacklevel=3)
            return None
        img = self.image(g)
        if self.mode == "rgb_array":
            return np.asarray(img, dtype=np.uint8).copy()
        self._show(img)
        return None

    def _show(self, img) -> None:
        if os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"):
            try:
                import matplotlib
                import matplotlib.pyplot as plt

                if matplotlib.get_backend().lower() not in ("agg", "pdf", "svg", "ps"):
                    if self._fig is None:
                        self._fig, ax = plt.subplots()
                        ax.axis("off")
                        self._im = ax.imshow(np.asarray(img))
                    else:
                        self._im.set_data(np.asarray(img))
                    plt.pause(1.0 / RENDER_FPS)
                    return
            except Exception:  # no usable window: fall back on the file
                pass
        img.save(self.human_path)
        if not self._announced:
            self._announced = True
            print(f"antsoccer: no display for render_mode='human'; frames are written to "
                  f"{self.human_path}")

    def close(self) -> None:
        if self._fig is not None:
            import matplotlib.pyplot as plt

            plt.close(self._fig)
            self._fig = None
