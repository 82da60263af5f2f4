"""Deep-RL baseline: Stable-Baselines3 PPO on the macro-action env, against the tabular learner.

``python -m antsoccer.envs.baseline --games 1000 --opponent brian --seed 0``
(``pip install "antsoccer[rl]"``: stable-baselines3 and torch).

Reads top to bottom:

1. **PPO** (Stable-Baselines3) learns the whole side's macro actions
   (``antsoccer/Soccer5v5-v0``: one MultiDiscrete([5, 5, 5, 5]) choice per decision
   interval of 1 s, the paper's state of each player one-hot encoded, the paper's
   rewards summed over the side) for ``--games`` games against ``--opponent``; games
   run ``--envs`` at a time in one compiled batch (:func:`game_batch_vec_env`), game seeds
   ``seed, seed + 1, ...`` in the order they start.
2. **Tabular Q(lambda)**: the built-in learning team
   (:class:`~antsoccer.teams.braitenberg.LearningTeam`, fresh table) plays the same
   number of games against the same opponent, seeds ``seed, seed + 1, ...``, learning
   online as in the paper.
3. Both are then evaluated frozen on ``--eval-games`` new seeds (PPO deterministic; the
   tabular team greedy: K = 0, no exploration), beside
   a fixed reference policy without learning: every field player attacks.
4. Writes ``config.json``, ``results.json`` (every game's score), ``scorerate.png``
   (score-rate curves, one plot), ``table.md`` and the PPO model ``ppo.zip`` into
   ``--out`` (default ``runs/baseline-<opponent>-<games>g-s<seed>``, with ``-vector``
   appended for the vector observation), and prints the table.

The score-rate is the paper's Eq. 1 (:func:`antsoccer.learning.score.score_rate`).
"""

from __future__ import annotations

import argparse
import functools
import json
import time
from dataclasses import asdict, dataclass, fields
from pathlib import Path

import numpy as np

from antsoccer.envs import _deps
from antsoccer.envs.batch import ACTION_NAMES, EnvConfig, GameBatch
from antsoccer.envs.common import observations, team_action_space, team_observation_space
from antsoccer.envs.common import team_rewards as _team_rewards
from antsoccer.learning.config import LearnerConfig
from antsoccer.learning.score import score_rate

#: the baseline learns on the paper's state (GD 3x3), where docs/baseline.md measured it
PAPER_STATE = LearnerConfig(grid_rows=3, grid_cols=3, shared_choice=False)


@dataclass(frozen=True)
class BaselineConfig:
    """The baseline run; every field is a command-line option (``--games`` ...)."""

    games: int = 300  #: training games of each learner (the paper's stage length)
    opponent: str = "brian"  #: opponent team (the paper's third stage: BrianTeam)
    seed: int = 0  #: first game seed (and PPO's seed)
    envs: int = 8  #: games PPO plays at once (one compiled batch)
    observation: str = "state"  #: PPO's observation: state (as the tabular learner) or vector
    learning_rate: float = 3e-4  #: PPO learning rate
    n_steps: int = 128  #: PPO rollout length per game in flight
    batch_size: int = 256  #: PPO minibatch
    n_epochs: int = 10  #: PPO epochs per rollout
    gamma: float = 0.95  #: discount per decision (1 s)
    ent_coef: float = 0.01  #: entropy bonus
    reward_scale: float = 0.1  #: PPO sees the paper's rewards times this
    eval_games: int = 50  #: frozen evaluation games of each learner
    eval_seed: int = 100_000  #: first evaluation seed
    ppo: int = 1  #: 1: train PPO too; 0: only the tabular learner and the fixed policy
    #: (no stable-baselines3 needed)
    threads: int = 1  #: torch threads
    out: str = ""  #: output folder (default runs/baseline-<opponent>-<games>g-s<seed>[-vector])

    def run_name(self) -> str:
        obs = "" if self.observation == "state" else f"-{self.observation}"
        return f"baseline-{self.opponent}-{self.games}g-s{self.seed}{obs}"


@functools.cache
def _vec_env_class():
    vec_env = _deps.require("stable_baselines3.common.vec_env", _deps.PIP_RL,
                            "the deep-RL baseline").VecEnv

    class GameBatchVecEnv(_GameBatchVecEnvMixin, vec_env):
        """A Stable-Baselines3 VecEnv over a GameBatch (same-step reset, SB3's rule)."""

    return GameBatchVecEnv


def game_batch_vec_env(config: EnvConfig, n_envs: int, first_seed: int = 0,
                       reward_scale: float = 1.0):
    """A Stable-Baselines3 VecEnv over a :class:`GameBatch` of n_envs games.

    Same-step reset (SB3's rule: a finished game's last observation goes to
    ``infos[g]["terminal_observation"]``).  Game seeds come from a counter starting at
    ``first_seed``; every finished game's (seed, own goals, opponent goals) is appended
    to ``.results``.
    """
    return _vec_env_class()(config, n_envs, first_seed, reward_scale)


class _GameBatchVecEnvMixin:
    def __init__(self, config: EnvConfig, n_envs: int, first_seed: int = 0,
                 reward_scale: float = 1.0):
        self.batch = GameBatch(config, n_envs)
        self.render_mode = None
        super().__init__(n_envs, team_observation_space(config), team_action_space(config))
        self.next_seed = int(first_seed)
        self.reward_scale = float(reward_scale)
        self.results: list[tuple[int, int, int]] = []
        self._actions = None

    def _new_seeds(self, which: np.ndarray) -> np.ndarray:
        seeds = self.batch.seeds.copy()
        for g in np.flatnonzero(which):
            seeds[g] = self.next_seed
            self.next_seed += 1
        return seeds

    def reset(self):
        which = np.ones(self.num_envs, np.bool_)
        self.batch.reset(which, self._new_seeds(which))
        return observations(self.batch)

    def step_async(self, actions):
        self._actions = np.asarray(actions).reshape(self.num_envs, -1)

    def step_wait(self):
        b = self.batch
        b.S.act_in[:] = self._actions
        done = b.step().copy()
        rewards = (_team_rewards(b) * self.reward_scale).astype(np.float32)
        obs = observations(b)
        infos = [{} for _ in range(self.num_envs)]
        if done.any():
            for g in np.flatnonzero(done):
                own, opp = b.score(int(g))
                self.results.append((int(b.seeds[g]), own, opp))
                infos[g]["terminal_observation"] = obs[g].copy()
                infos[g]["TimeLimit.truncated"] = True
                infos[g]["episode_score"] = (own, opp)
            b.reset(done, self._new_seeds(done))
            obs = observations(b)
        return obs, rewards, done, infos

    def close(self):
        pass

    def get_attr(self, attr_name, indices=None):
        return [getattr(self, attr_name)] * len(self._indices(indices))

    def set_attr(self, attr_name, value, indices=None):
        setattr(self, attr_name, value)

    def env_method(self, method_name, *args, indices=None, **kwargs):
        return [None] * len(self._indices(indices))

    def env_is_wrapped(self, wrapper_class, indices=None):
        return [False] * len(self._indices(indices))

    def _indices(self, indices):
        if indices is None:
            return range(self.num_envs)
        return [indices] if isinstance(indices, int) else indices


# -- the two learners ---------------------------------------------------------------------


def train_ppo(cfg: BaselineConfig):
    """Train PPO for cfg.games games; returns (model, [(seed, own, opp), ...], seconds)."""
    sb3 = _deps.require("stable_baselines3", _deps.PIP_RL, "the deep-RL baseline")
    torch = _deps.require("torch", _deps.PIP_RL, "the deep-RL baseline")
    from stable_baselines3.common.callbacks import BaseCallback

    torch.set_num_threads(cfg.threads)
    env_cfg = EnvConfig(opponent=cfg.opponent, observation=cfg.observation,
                        learner_config=PAPER_STATE)
    venv = game_batch_vec_env(env_cfg, cfg.envs, cfg.seed, cfg.reward_scale)

    class StopAfterGames(BaseCallback):
        def _on_step(self) -> bool:
            return len(venv.results) < cfg.games

    model = sb3.PPO("MlpPolicy", venv, learning_rate=cfg.learning_rate, n_steps=cfg.n_steps,
                    batch_size=cfg.batch_size, n_epochs=cfg.n_epochs, gamma=cfg.gamma,
                    ent_coef=cfg.ent_coef, seed=cfg.seed, verbose=0, device="cpu")
    t0 = time.perf_counter()
    model.learn(total_timesteps=10**9, callback=StopAfterGames())
    return model, venv.results[: cfg.games], time.perf_counter() - t0


def eval_ppo(model, cfg: BaselineConfig):
    """Frozen, deterministic PPO on cfg.eval_games seeds (one batch of games at once).

    Returns ([(seed, own, opp), ...], share of each macro action among the decisions)."""
    env_cfg = EnvConfig(opponent=cfg.opponent, observation=cfg.observation,
                        learner_config=PAPER_STATE)
    b = GameBatch(env_cfg, cfg.eval_games)
    b.reset(seeds=np.arange(cfg.eval_seed, cfg.eval_seed + cfg.eval_games))
    done = np.zeros(cfg.eval_games, np.bool_)
    counts = np.zeros(len(ACTION_NAMES))
    while not done.all():
        actions, _ = model.predict(observations(b), deterministic=True)
        counts += np.bincount(np.asarray(actions)[~done].ravel(), minlength=len(ACTION_NAMES))
        b.S.act_in[:] = actions
        done |= b.step(~done)
    return [(int(b.seeds[g]), *b.score(g)) for g in range(cfg.eval_games)], counts / counts.sum()


def train_tabular(cfg: BaselineConfig):
    """The built-in learning team for cfg.games games; returns (team, results, seconds)."""
    from antsoccer.teams.braitenberg import LearningTeam
    from antsoccer.training import play_game

    team = LearningTeam(PAPER_STATE)
    out = []
    t0 = time.perf_counter()
    for s in range(cfg.seed, cfg.seed + cfg.games):
        r = play_game(team, cfg.opponent, seed=s)
        out.append((s, r.west_goals, r.east_goals))
    return team, out, time.perf_counter() - t0


def eval_tabular(team, cfg: BaselineConfig, forced_action: int = -1):
    """The table frozen and greedy (K = 0: no exploration, as PPO is evaluated
    deterministically), or with ``forced_action >= 0`` the fixed policy "every field player
    runs that action".

    Returns ([(seed, own, opp), ...], share of each macro action among the decisions)."""
    from antsoccer.teams.braitenberg import LearningTeam
    from antsoccer.training import play_game

    greedy = team.config.with_(exploration_k=0.0)
    if forced_action >= 0:
        frozen = LearningTeam(greedy.with_(forced_action=forced_action), freeze=True)
    else:
        frozen = LearningTeam(greedy, team.table.copy(), freeze=True)
    out = []
    counts = np.zeros(len(ACTION_NAMES))
    for s in range(cfg.eval_seed, cfg.eval_seed + cfg.eval_games):
        r = play_game(frozen, cfg.opponent, seed=s)
        counts += frozen.stats()["action_counts"]
        out.append((s, r.west_goals, r.east_goals))
    return out, counts / counts.sum()


# -- reporting ----------------------------------------------------------------------------


def rates(results) -> np.ndarray:
    return np.array([score_rate(o, p) for _, o, p in results], dtype=np.float64)


def summary(results) -> dict:
    r = rates(results)
    own = np.array([o for _, o, _ in results])
    opp = np.array([p for _, _, p in results])
    return {"games": len(results), "score_rate": float(r.mean()) if len(r) else 0.0,
            "goals_for": float(own.mean()), "goals_against": float(opp.mean()),
            "wins": int((own > opp).sum()), "draws": int((own == opp).sum()),
            "losses": int((own < opp).sum())}


def plot(curves: dict, path: Path, title: str, block: int = 10,
         reference: float | None = None) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 5.4))
    for k, (name, r) in enumerate(curves.items()):
        n = len(r) // block
        if n == 0:
            continue
        means = r[: n * block].reshape(n, block).mean(axis=1)
        x = (np.arange(n) + 1) * block
        c = ("tab:blue", "tab:red", "tab:purple", "tab:orange")[k % 4]
        ax.plot(x, means, "o", ms=3, alpha=0.45, color=c)
        w = min(5, n)
        smooth = np.convolve(means, np.ones(w) / w, mode="valid")
        ax.plot(x[w - 1:], smooth, "-", lw=2, color=c,
                label=f"{name} (dots: mean of {block} games; line: of {w * block})")
    ax.axhline(0.0, color="grey", lw=0.8)
    if reference is not None:
        ax.axhline(reference, color="tab:green", lw=1.2, ls="--",
                   label=f"fixed: everyone attacks, frozen eval ({reference:+.2f})")
    ax.set_xlabel("training games")
    ax.set_ylabel("score-rate (paper's Eq. 1)")
    ax.set_title(title)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=1, fontsize=8,
                  frameon=False)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_runs(run_dirs, path, block: int = 10) -> None:
    """One plot of several runs' training curves (``results.json`` of each run folder);
    a learner that is in several runs with the same curve (the tabular one) is drawn once."""
    curves = {}
    reference = None
    title = ""
    for d in run_dirs:
        data = json.loads((Path(d) / "results.json").read_text())
        c = data["config"]
        title = f"score-rate vs {c['opponent']}, {c['games']} training games each"
        for r in data["rows"]:
            if r["train_games"]:
                curves.setdefault(r["name"], rates(r["train_games"]))
            else:
                reference = r["eval"]["score_rate"]
    plot(curves, Path(path), title, block, reference)


def table(rows: list[dict]) -> str:
    short = ("att", "sup", "def", "pcl", "pfw")
    lines = ["| learner | training games | training wall s | score-rate, all training games "
             "| last 100 | frozen eval score-rate | eval goals for / against | eval W-D-L "
             f"| eval actions ({' / '.join(short)}) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        e = r["eval"]
        tr = r["train"]
        trained = tr is not None
        share = " / ".join(f"{100 * x:.0f}" for x in r["actions"])
        lines.append(
            f"| {r['name']} | {tr['games'] if trained else '-'} | "
            f"{format(r['seconds'], '.0f') if trained else '-'} | "
            f"{format(tr['score_rate'], '+.2f') if trained else '-'} | "
            f"{format(r['last100'], '+.2f') if trained else '-'} | {e['score_rate']:+.2f} | "
            f"{e['goals_for']:.2f} / {e['goals_against']:.2f} | "
            f"{e['wins']}-{e['draws']}-{e['losses']} | {share} % |")
    return "\n".join(lines)


def run(cfg: BaselineConfig) -> dict:
    out = Path(cfg.out or Path("runs") / cfg.run_name())
    out.mkdir(parents=True, exist_ok=True)
    (out / "config.json").write_text(json.dumps(asdict(cfg), indent=2) + "\n")
    learners = []
    if cfg.ppo:
        model, ppo_train, ppo_s = train_ppo(cfg)
        model.save(out / "ppo")
        ppo_eval, ppo_act = eval_ppo(model, cfg)
        learners.append((f"PPO (SB3), {cfg.observation} observation", ppo_train, ppo_eval,
                         ppo_act, ppo_s))
    team, tab_train, tab_s = train_tabular(cfg)
    tab_eval, tab_act = eval_tabular(team, cfg)
    fixed_eval, fixed_act = eval_tabular(team, cfg, forced_action=0)
    learners += [("tabular Q(lambda) (built-in learning team)", tab_train, tab_eval, tab_act,
                  tab_s),
                 ("fixed: everyone attacks (no learning)", None, fixed_eval, fixed_act, 0.0)]
    rows = []
    for name, tr, ev, act, s in learners:
        rows.append({"name": name, "train": summary(tr) if tr else None, "eval": summary(ev),
                     "seconds": s, "last100": float(rates(tr)[-100:].mean()) if tr else None,
                     "actions": [float(x) for x in act], "train_games": tr, "eval_games": ev})
    (out / "results.json").write_text(json.dumps({"config": asdict(cfg), "rows": rows}) + "\n")
    plot({r["name"]: rates(r["train_games"]) for r in rows if r["train_games"]},
         out / "scorerate.png",
         f"score-rate vs {cfg.opponent}, {cfg.games} training games each (seed {cfg.seed})",
         reference=rows[-1]["eval"]["score_rate"])
    md = table(rows)
    (out / "table.md").write_text(md + "\n")
    print(md)
    print(f"wrote {out}/")
    return {"out": str(out), "rows": rows}


def parse(argv=None) -> BaselineConfig:
    p = argparse.ArgumentParser(prog="python -m antsoccer.envs.baseline",
                                description=__doc__.split("\n")[0])
    for f in fields(BaselineConfig):
        typ = {"int": int, "float": float, "str": str}[f.type]
        p.add_argument("--" + f.name.replace("_", "-"), type=typ, default=f.default,
                       help=f"(default {f.default!r})")
    a = p.parse_args(argv)
    cfg = BaselineConfig(**{f.name: getattr(a, f.name) for f in fields(BaselineConfig)})
    if cfg.games < 1 or cfg.envs < 1 or cfg.eval_games < 1:
        p.error("--games, --envs and --eval-games must be positive")
    return cfg


def main(argv=None) -> int:
    run(parse(argv))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
