"""Does what the team learns hold? The frozen score along training, over seeds.

``python -m antsoccer.experiments.stability [--seeds 8] [--final] [--out runs/stability]
[--only NAME ...] [--brian-games 1500] [--doc docs/learning.md]`` trains each *variant* (a set
of :class:`~antsoccer.learning.config.LearnerConfig` changes to the package's defaults)
through the curriculum empty field 300 -> NullTeam 300 -> BrianTeam B -> MarketTeam 300 (two
minute games, one table, learning online), and every 100 games of the BrianTeam stage (and
at its start) evaluates the table the robots act on, frozen and greedy (K = 0), against
BrianTeam on 50 evaluation games.  After the BrianTeam stage the same frozen table plays 30
games against each team it never trained on, beside "everyone always attacks" on the same
games.

Two seed sets, fixed before any result was seen: the *study* set (training seeds 0..N-1,
evaluation seeds :data:`STUDY_EVAL`, :data:`STUDY_UNSEEN`) chooses; the *final* set
(``--final``: training seeds 1000.., evaluation seeds :data:`FINAL_EVAL`,
:data:`FINAL_UNSEEN`) reports.  Units are stored as JSON as they end (an interrupted run
resumes); intervals are 95 % bootstrap intervals over training seeds.
"""

from __future__ import annotations

import json
import os
import sys
import time
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path

import numpy as np

from antsoccer import limits
from antsoccer.experiments.ablation import MATCH, WINDOW, _Parser, bootstrap, fmt
from antsoccer.experiments.curriculum import game_seed
from antsoccer.learning.score import score_rate
from antsoccer.training import play_game

STUDY_EVAL = tuple(700_000_000 + i for i in range(50))
FINAL_EVAL = tuple(710_000_000 + i for i in range(50))
STUDY_UNSEEN = tuple(720_000_000 + i for i in range(30))
FINAL_UNSEEN = tuple(730_000_000 + i for i in range(30))
FINAL_FIRST_SEED = 1000
UNSEEN = ("gotoball", "basic", "schema", "aik")
EVERY = 100  #: games between checkpoints of the BrianTeam stage


@dataclass(frozen=True)
class Variant:
    name: str
    changes: dict
    why: str


VARIANTS = (
    Variant("floor", {"policy_average_games": 0.0},
            "act on Q as it is updated, step size floored at alpha (the paper's way)"),
    Variant("avg100", {"policy_average_games": 100.0},
            "act on the running average of Q over about 100 games (Polyak)"),
    Variant("avg300", {"policy_average_games": 300.0},
            "act on the running average of Q over about 300 games"),
)


def _config(changes: dict):
    from antsoccer.learning.config import LearnerConfig

    return LearnerConfig().with_(**changes)


def _games(team, opponent: str, seeds) -> list:
    out = []
    for s in seeds:
        r = play_game(team, opponent, seed=s, config=MATCH)
        out.append((int(r.west_goals), int(r.east_goals)))
    return out


def _frozen(cfg, acted: np.ndarray):
    from antsoccer.teams.braitenberg import LearningTeam

    plain = cfg.with_(exploration_k=0.0, policy_average_games=0.0)
    return LearningTeam(plain, acted, freeze=True)


def always_attack(unseen_seeds, eval_seeds) -> dict:
    """"Everyone always attacks" on the evaluation games: {opponent: [(for, against)]}."""
    from antsoccer.teams.braitenberg import LearningTeam

    team = LearningTeam(_config({"exploration_k": 0.0, "forced_action": 0}), freeze=True)
    out = {o: _games(team, o, unseen_seeds) for o in UNSEEN}
    out["brian"] = _games(team, "brian", eval_seeds)
    return out


def run_unit(variant: Variant, seed: int, final: bool, brian_games: int) -> dict:
    """Train one seed through the curriculum with checkpoints; plain data."""
    from antsoccer.teams.braitenberg import LearningTeam

    eval_seeds, unseen_seeds = (FINAL_EVAL, FINAL_UNSEEN) if final else (STUDY_EVAL,
                                                                          STUDY_UNSEEN)
    cfg = _config(variant.changes)
    team = LearningTeam(cfg)
    t0 = time.perf_counter()
    games, checkpoints, index = [], [], 0
    unseen = {}
    for opponent, n in (("empty", 300), ("null", 300), ("brian", brian_games),
                        ("market", 300)):
        for i in range(n):
            if opponent == "brian" and i % EVERY == 0:
                checkpoints.append(_games(_frozen(cfg, team.policy), "brian", eval_seeds))
            games.extend(_games(team, opponent, [game_seed("stability", seed, index)]))
            index += 1
        if opponent == "brian":
            checkpoints.append(_games(_frozen(cfg, team.policy), "brian", eval_seeds))
            after_brian = team.policy.copy()
            unseen = {o: _games(_frozen(cfg, after_brian), o, unseen_seeds) for o in UNSEEN}
    return {"variant": variant.name, "seed": seed, "changes": variant.changes, "final": final,
            "brian_games": brian_games, "games": games, "checkpoints": checkpoints,
            "unseen": unseen, "table": after_brian.tolist(),
            "wall_s": time.perf_counter() - t0}


# -- statistics ------------------------------------------------------------------------


def _sr(games) -> float:
    g = np.asarray(games, dtype=np.float64)
    return float(score_rate(g[:, 0], g[:, 1]).mean())


def unit_metrics(u: dict) -> dict:
    g = np.asarray(u["games"], dtype=np.float64)
    sr = score_rate(g[:, 0], g[:, 1])
    sizes = (("empty", 300), ("null", 300), ("brian", u["brian_games"]), ("market", 300))
    out, start = {}, 0
    for opponent, n in sizes:
        own, opp, rate = g[start:start + n, 0], g[start:start + n, 1], sr[start:start + n]
        out[opponent] = {"first_sr": rate[:WINDOW].mean(), "last_sr": rate[-WINDOW:].mean(),
                         "last_for": own[-WINDOW:].mean(), "first_against": opp[:WINDOW].mean(),
                         "last_against": opp[-WINDOW:].mean()}
        start += n
    curve = [_sr(c) for c in u["checkpoints"]]
    out["curve"] = curve
    out["frozen"] = curve[-1]
    out["swing"] = max(curve[-3:]) - min(curve[-3:])
    out["unseen"] = {o: _sr(v) for o, v in u["unseen"].items()}
    return out


def _unit_path(out: Path, name: str, seed: int) -> Path:
    return out / "units" / f"{name}-{seed}.json"


def _seeds(final: bool, n: int) -> list[int]:
    return list(range(FINAL_FIRST_SEED, FINAL_FIRST_SEED + n) if final else range(n))


def load_units(out: Path, name: str, seeds: list[int]) -> list[dict]:
    return [json.loads(p.read_text()) for s in seeds
            if (p := _unit_path(out, name, s)).exists()]


def summary_markdown(out: Path, variants, seeds: list[int]) -> str:
    """One row per variant: the issue's goals with intervals over training seeds."""
    base = out / "always_attack.json"
    attack = json.loads(base.read_text()) if base.exists() else {}
    lines = ["| variant | frozen vs BrianTeam after the stage (worst seed) | swing of the last "
             "3 checkpoints (worst seed) | BrianTeam online first 30 → last 30 (seeds better) | "
             + " | ".join(f"vs {o}" for o in UNSEEN) + " |",
             "|---|---|---|---|" + "---|" * len(UNSEEN)]
    if attack:
        lines.append("| everyone always attacks | " + f"{_sr(attack['brian']):+.2f} | | | "
                     + " | ".join(f"{_sr(attack[o]):+.2f}" for o in UNSEEN) + " |")
    for v in variants:
        units = load_units(out, v.name, seeds)
        if not units:
            continue
        m = [unit_metrics(u) for u in units]
        n = "" if len(m) == len(seeds) else f" ({len(m)} seeds)"
        better = sum(x["brian"]["last_sr"] > x["brian"]["first_sr"] for x in m)
        lines.append(
            f"| `{v.name}`{n} | {fmt(bootstrap([x['frozen'] for x in m]))} "
            f"({min(x['frozen'] for x in m):+.2f}) | "
            f"{np.mean([x['swing'] for x in m]):.2f} ({max(x['swing'] for x in m):.2f}) | "
            f"{np.mean([x['brian']['first_sr'] for x in m]):+.2f} → "
            f"{fmt(bootstrap([x['brian']['last_sr'] for x in m]))} ({better}/{len(m)}) | "
            + " | ".join(fmt(bootstrap([x["unseen"][o] for x in m])) for o in UNSEEN) + " |")
    return "\n".join(lines)


def draw(out: Path, variants, seeds: list[int], path: Path) -> None:
    """Frozen score-rate vs BrianTeam along the BrianTeam stage: one thin line per seed,
    the mean in bold, one panel per variant."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    have = [(v, load_units(out, v.name, seeds)) for v in variants]
    have = [(v, us) for v, us in have if us]
    fig, axes = plt.subplots(1, len(have), figsize=(4.2 * len(have), 3.4), sharey=True,
                             squeeze=False)
    for ax, (v, units) in zip(axes[0], have):
        curves = np.array([unit_metrics(u)["curve"] for u in units])
        x = np.arange(curves.shape[1]) * EVERY
        for c in curves:
            ax.plot(x, c, lw=0.8, alpha=0.5)
        ax.plot(x, curves.mean(axis=0), lw=2.4, color="black", label="mean")
        ax.axhline(0, color="grey", lw=0.6)
        ax.set_title(f"{v.name}: {v.why}", fontsize=8, wrap=True)
        ax.set_xlabel("games against BrianTeam")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("frozen greedy score-rate vs BrianTeam\n(50 evaluation games)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _job(args):
    variant, seed, final, brian_games, out = args
    u = run_unit(variant, seed, final, brian_games)
    path = _unit_path(out, variant.name, seed)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(u))
    os.replace(tmp, path)
    return variant.name, seed, u["wall_s"]


def write_doc(path: Path, blocks: dict) -> None:
    """Rewrite the generated blocks ``<!-- stability:NAME -->`` of ``path``."""
    text = path.read_text()
    for name, body in blocks.items():
        begin, end = f"<!-- stability:{name} -->", f"<!-- /stability:{name} -->"
        if begin in text:
            head, rest = text.split(begin, 1)
            text = f"{head}{begin}\n{body}\n{end}{rest.split(end, 1)[1]}"
    path.write_text(text)


def main(argv=None) -> int:
    ap = _Parser(prog="python -m antsoccer.experiments.stability",
                 description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", type=limits.bounded_int(1, limits.MAX_SEEDS, "a seed count"),
                    default=8, help="training seeds (default 8)")
    ap.add_argument("--final", action="store_true", help="the final seed set (1000..) and its "
                    "evaluation games, instead of the study set")
    ap.add_argument("--brian-games", type=limits.bounded_int(EVERY, 100_000, "a game count"),
                    default=1500, help="games of the BrianTeam stage (default 1500)")
    ap.add_argument("--out", default="runs/stability", help="unit files go here")
    ap.add_argument("--only", nargs="*", help="variant names to run (default: all)")
    ap.add_argument("--workers", type=limits.workers, default=limits.cpu_count())
    ap.add_argument("--doc", help="rewrite the generated blocks of this file")
    a = ap.parse_args(argv)
    out = Path(a.out) / ("final" if a.final else "study")
    (out / "units").mkdir(parents=True, exist_ok=True)
    variants = [v for v in VARIANTS if not a.only or v.name in a.only]
    seeds = _seeds(a.final, a.seeds)
    jobs = [(v, s, a.final, a.brian_games, out) for s in seeds for v in variants
            if not _unit_path(out, v.name, s).exists()]
    print(f"stability: {len(jobs)} units to run", file=sys.stderr, flush=True)
    with get_context("spawn").Pool(a.workers) as pool:
        base = out / "always_attack.json"
        pending = None if base.exists() else pool.apply_async(
            always_attack, ((FINAL_UNSEEN, FINAL_EVAL) if a.final
                            else (STUDY_UNSEEN, STUDY_EVAL)))
        for name, seed, wall in pool.imap_unordered(_job, jobs):
            print(f"  {name} seed {seed}: {wall:.0f} s", file=sys.stderr, flush=True)
        if pending is not None:
            base.write_text(json.dumps(pending.get()))
    text = summary_markdown(out, variants, seeds)
    print(text)
    draw(out, variants, seeds, out / "stability.png")
    if a.doc:
        write_doc(Path(a.doc), {("final" if a.final else "study"): text})
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
