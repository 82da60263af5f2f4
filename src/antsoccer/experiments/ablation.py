"""The learning study behind the learner's defaults: every cause, measured over seeds.

``python -m antsoccer.experiments.ablation [--seeds 8] [--out runs/ablation]
[--only NAME ...] [--doc docs/learning.md]`` trains each *variant* (a set of
:class:`~antsoccer.learning.config.LearnerConfig` changes) through the paper's curriculum
(300 two-minute games on the empty field, against NullTeam, BrianTeam and MarketTeam, one
table, learning online) on training seeds ``0 .. N-1``, then evaluates the table as it was
after the BrianTeam stage, frozen and greedy (K = 0), against BrianTeam on 50 evaluation
games whose seeds (:data:`EVAL_SEEDS`) are fixed here and never used in training.
Fixed policies (every field player always runs one action; the uniform table) are
evaluated on the same games: the ceiling and the floor.

Every unit (variant, seed) is written to ``OUT/units/VARIANT-SEED.json`` as it ends, so an
interrupted study started again resumes; ``--doc`` rewrites the generated section of
``docs/learning.md`` from the stored units.  Intervals are 95 % percentile-bootstrap
intervals over training seeds (seeded, 10,000 resamples).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path

import numpy as np

from antsoccer.config import MatchConfig, RulesConfig
from antsoccer.experiments.curriculum import game_seed
from antsoccer.learning.score import score_rate
from antsoccer.training import play_game

STAGES = (("empty", 300), ("null", 300), ("brian", 300), ("market", 300))
#: evaluation game seeds: fixed before any result was seen, disjoint from training seeds
EVAL_SEEDS = tuple(900_000_000 + i for i in range(50))
WINDOW = 30  #: games at each end of a stage compared (first vs last)


@dataclass(frozen=True)
class Variant:
    name: str
    changes: dict
    why: str


PAPER = {"immediate_reward_mode": "own_touch", "delayed_reward_mode": "per_robot",
         "redecide_on_state_change": True, "alpha": 0.05, "exploration_k": 0.7,
         "exploration_tau_s": 10.0, "delayed_reward": 10.0}

#: cumulative steps from the first implementation to the defaults, then single departures
VARIANTS = (
    Variant("v0_first", dict(PAPER), "the first implementation (issue 5's defaults)"),
    Variant("v1_interval", {**PAPER, "redecide_on_state_change": False},
            "decide on a fixed 1 s interval (and after a kick, a goal), not on every state "
            "change"),
    Variant("v2_progress", {**PAPER, "redecide_on_state_change": False,
                            "immediate_reward_mode": "progress"},
            "+ immediate reward = the ball's progress to their goal (+I/0/-I), no touch terms"),
    Variant("v3_alpha", {**PAPER, "redecide_on_state_change": False,
                         "immediate_reward_mode": "progress", "alpha": 0.01},
            "+ alpha 0.01 (four robots update one shared table)"),
    Variant("v4_k", {**PAPER, "redecide_on_state_change": False,
                     "immediate_reward_mode": "progress", "alpha": 0.01, "exploration_k": 0.6},
            "+ K = 0.6"),
    Variant("v5_once", {**PAPER, "redecide_on_state_change": False,
                        "immediate_reward_mode": "progress", "alpha": 0.01,
                        "exploration_k": 0.6, "delayed_reward_mode": "once"},
            "+ a goal's delayed reward reaches each shared entry once"),
)

BASE5 = {**PAPER, "redecide_on_state_change": False, "immediate_reward_mode": "progress",
         "alpha": 0.01, "exploration_k": 0.6, "delayed_reward_mode": "once"}
VARIANTS += (
    Variant("x_d0", {**BASE5, "delayed_reward": 0.0}, "v5 + no goal reward (D = 0)"),
    Variant("x_tau3", {**BASE5, "exploration_tau_s": 3.0}, "v5 + exploration decays 3x faster "
            "(tau 3 s)"),
    Variant("x_alpha005", {**BASE5, "alpha": 0.005}, "v5 + alpha 0.005"),
    Variant("x_linear", {**BASE5, "immediate_reward_mode": "progress_linear"},
            "v5 + reward I per metre of progress"),
    Variant("x_opt3", {**BASE5, "initial_q": 3.0}, "v5 + optimistic initial Q = 3"),
    Variant("x_ownprog", {**BASE5, "immediate_reward_mode": "own_progress"},
            "v5 + progress rewarded only to robots that touched the ball"),
    Variant("x_counted", {**BASE5, "step_size": "counted"},
            "v5 + count-based step size max(alpha, 1/n)"),
)


def parse_variant(text: str) -> Variant:
    """``NAME:BASE:key=value,key=value`` -> a Variant (BASE: another variant's name)."""
    from antsoccer.learning.config import _normalise_keys

    name, base, changes = (text.split(":", 2) + ["", ""])[:3]
    known = {v.name: v for v in VARIANTS}
    if base not in known:
        raise SystemExit(f"unknown base variant {base!r}; known: {', '.join(known)}")
    d = dict(known[base].changes)
    for item in filter(None, changes.split(",")):
        k, _, v = item.partition("=")
        d.update(_normalise_keys({k.strip(): v.strip()}, from_text=True))
    return Variant(name, d, f"{base} + {changes}")


def _config(changes: dict):
    from antsoccer.learning.config import LearnerConfig

    return LearnerConfig().with_(**changes)


def _play(team, opponent: str, seed: int, match: MatchConfig):
    r = play_game(team, opponent, seed=seed, config=match)
    return int(r.west_goals), int(r.east_goals)


def run_unit(variant: Variant, seed: int) -> dict:
    """Train one seed through the curriculum, then the frozen evaluation. Plain data."""
    from antsoccer.teams.braitenberg import LearningTeam

    cfg = _config(variant.changes)
    match = MatchConfig(rules=RulesConfig(length_s=120.0))
    team = LearningTeam(cfg)
    t0 = time.perf_counter()
    games = []
    index = 0
    after = {}
    mix = {}
    for opponent, n in STAGES:
        counts = np.zeros(5, np.int64)
        for _ in range(n):
            games.append(_play(team, opponent, game_seed("ablation", seed, index), match))
            counts += team.stats()["action_counts"]
            index += 1
        after[opponent] = team.table.copy()
        mix[opponent] = counts.tolist()
    frozen = LearningTeam(cfg.with_(exploration_k=0.0), after["brian"], freeze=True)
    evaluation = [_play(frozen, "brian", s, match) for s in EVAL_SEEDS]
    return {"variant": variant.name, "seed": seed, "changes": variant.changes,
            "games": games, "eval_brian": evaluation, "wall_s": time.perf_counter() - t0,
            "action_counts": mix, "tables": {k: v.tolist() for k, v in after.items()}}


def fixed_policy(action: int | None) -> list:
    """Greedy games vs BrianTeam on the evaluation seeds: every field player always runs
    ``action`` (0..4), or the uniform table (None: ties broken at random)."""
    from antsoccer.teams.braitenberg import LearningTeam

    match = MatchConfig(rules=RulesConfig(length_s=120.0))
    cfg = _config({"exploration_k": 0.0, "forced_action": -1 if action is None else action})
    team = LearningTeam(cfg, freeze=True)
    return [_play(team, "brian", s, match) for s in EVAL_SEEDS]


def closest_policy(actions: tuple) -> tuple[str, list]:
    """Greedy games vs BrianTeam on the evaluation seeds with the table that runs
    actions[closest] in every state (closest: me, teammate, opponent), e.g. (0, 2, 0):
    attack when I or an opponent is closest to the ball, defend when a teammate is."""
    from antsoccer.learning.state import decode
    from antsoccer.teams.braitenberg import LearningTeam

    cfg = _config({"exploration_k": 0.0})
    q = np.zeros((cfg.n_states, 5))
    for s in range(cfg.n_states):
        q[s, actions[decode(s)[1]]] = 1.0
    team = LearningTeam(cfg, q, freeze=True)
    match = MatchConfig(rules=RulesConfig(length_s=120.0))
    return "".join("ASDCF"[a] for a in actions), [_play(team, "brian", s, match)
                                                  for s in EVAL_SEEDS]


# -- statistics ------------------------------------------------------------------------


def bootstrap(values, n: int = 10_000, seed: int = 0) -> tuple[float, float, float]:
    """(mean, low, high): 95 % percentile-bootstrap interval of the mean."""
    v = np.asarray(values, dtype=np.float64)
    rng = np.random.default_rng(seed)
    means = v[rng.integers(0, len(v), (n, len(v)))].mean(axis=1)
    lo, hi = np.percentile(means, [2.5, 97.5])
    return float(v.mean()), float(lo), float(hi)


def unit_metrics(u: dict) -> dict:
    g = np.asarray(u["games"], dtype=np.float64)
    sr = score_rate(g[:, 0], g[:, 1])
    out = {}
    start = 0
    for opponent, n in STAGES:
        own, opp, rate = g[start:start + n, 0], g[start:start + n, 1], sr[start:start + n]
        out[opponent] = {"first_sr": rate[:WINDOW].mean(), "last_sr": rate[-WINDOW:].mean(),
                         "last_for": own[-WINDOW:].mean(), "first_against": opp[:WINDOW].mean(),
                         "last_against": opp[-WINDOW:].mean()}
        start += n
    e = np.asarray(u["eval_brian"], dtype=np.float64)
    out["eval_sr"] = float(score_rate(e[:, 0], e[:, 1]).mean())
    return out


def summarise(units: list[dict]) -> dict:
    m = [unit_metrics(u) for u in units]

    def col(f):
        return [f(x) for x in m]

    return {
        "seeds": len(m),
        "empty_last_for": bootstrap(col(lambda x: x["empty"]["last_for"])),
        "brian_first": bootstrap(col(lambda x: x["brian"]["first_sr"])),
        "brian_last": bootstrap(col(lambda x: x["brian"]["last_sr"])),
        "brian_gain": bootstrap(col(lambda x: x["brian"]["last_sr"] - x["brian"]["first_sr"])),
        "brian_improved": sum(x["brian"]["last_sr"] > x["brian"]["first_sr"] for x in m),
        "eval": bootstrap(col(lambda x: x["eval_sr"])),
        "eval_min": min(col(lambda x: x["eval_sr"])),
        "eval_positive": sum(x["eval_sr"] > 0 for x in m),
        "market_first_against": bootstrap(col(lambda x: x["market"]["first_against"])),
        "market_last_against": bootstrap(col(lambda x: x["market"]["last_against"])),
        "market_ratio": bootstrap(col(lambda x: x["market"]["last_against"]
                                      / max(x["market"]["first_against"], 1e-9))),
    }


# -- driver ----------------------------------------------------------------------------


def warm_cache() -> None:
    """Compile every game loop the study plays once, here, before the workers start, so
    they load machine code from numba's cache instead of each compiling it again."""
    from antsoccer.teams.braitenberg import LearningTeam

    short = MatchConfig(rules=RulesConfig(length_s=0.5))
    team = LearningTeam()
    for opponent, _ in STAGES:
        play_game(team, opponent, seed=0, config=short)


def _unit_path(out: Path, name: str, seed: int) -> Path:
    return out / "units" / f"{name}-{seed}.json"


def _job(args):
    variant, seed, out = args
    u = run_unit(variant, seed)
    path = _unit_path(out, variant.name, seed)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(u))
    os.replace(tmp, path)
    return variant.name, seed, u["wall_s"]


def load_units(out: Path, name: str, seeds: int) -> list[dict]:
    units = []
    for s in range(seeds):
        p = _unit_path(out, name, s)
        if p.exists():
            units.append(json.loads(p.read_text()))
    return units


def fmt(t) -> str:
    m, lo, hi = t
    return f"{m:+.2f} [{lo:+.2f}, {hi:+.2f}]"


def table_markdown(out: Path, variants, seeds: int) -> str:
    lines = ["| variant | change | empty: goals for, last 30 | BrianTeam: first 30 → last 30 "
             "(seeds improved) | frozen vs BrianTeam, 50 new games (min seed) | MarketTeam: "
             "goals against first 30 → last 30 |",
             "|---|---|---|---|---|---|"]
    for v in variants:
        units = load_units(out, v.name, seeds)
        if not units:
            continue
        s = summarise(units)
        lines.append(
            f"| `{v.name}` | {v.why} | {fmt(s['empty_last_for'])} | {s['brian_first'][0]:+.2f}"
            f" → {fmt(s['brian_last'])} ({s['brian_improved']}/{s['seeds']}) | "
            f"{fmt(s['eval'])} ({s['eval_min']:+.2f}) | {s['market_first_against'][0]:.2f} → "
            f"{s['market_last_against'][0]:.2f} (ratio {fmt(s['market_ratio'])}) |")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m antsoccer.experiments.ablation",
                                 description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", type=int, default=8, help="training seeds 0..N-1 (default 8)")
    ap.add_argument("--out", default="runs/ablation", help="unit files go here")
    ap.add_argument("--only", nargs="*", help="variant names to run (default: all)")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--fixed", action="store_true", help="also the fixed-policy ceiling")
    ap.add_argument("--variant", action="append", default=[], metavar="NAME:BASE:K=V,...",
                    help="an extra variant: BASE's changes plus these")
    a = ap.parse_args(argv)
    out = Path(a.out)
    (out / "units").mkdir(parents=True, exist_ok=True)
    extra = [parse_variant(t) for t in a.variant]
    variants = [v for v in VARIANTS if not a.only or v.name in a.only] + extra
    jobs = [(v, s, out) for v in variants for s in range(a.seeds)
            if not _unit_path(out, v.name, s).exists()]
    print(f"ablation: {len(jobs)} units to run ({len(variants)} variants x {a.seeds} seeds)",
          file=sys.stderr, flush=True)
    warm_cache()
    with get_context("spawn").Pool(a.workers) as pool:
        for name, seed, wall in pool.imap_unordered(_job, jobs):
            print(f"  {name} seed {seed}: {wall:.0f} s", file=sys.stderr, flush=True)
    if a.fixed:
        fp = out / "fixed.json"
        if not fp.exists():
            names = ["attack", "support", "defend", "pass_closest", "pass_forward", None]
            with get_context("spawn").Pool(a.workers) as pool:
                res = pool.map(fixed_policy, [0, 1, 2, 3, 4, None])
            fp.write_text(json.dumps({str(n): r for n, r in zip(names, res)}))
        pp = out / "closest_policies.json"
        if not pp.exists():
            import itertools

            grid = list(itertools.product(range(3), repeat=3))  # attack, support, defend
            with get_context("spawn").Pool(a.workers) as pool:
                pp.write_text(json.dumps(dict(pool.map(closest_policy, grid))))
    print(table_markdown(out, variants, a.seeds))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
