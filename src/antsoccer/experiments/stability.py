"""Does what the team learns hold? The frozen score along training, over seeds.

``python -m antsoccer.experiments.stability [--seeds 8] [--final] [--out runs/stability]
[--brian-games 1500] [--doc docs/learning.md]`` trains the package's default learner on
each training seed through the curriculum empty field 300 -> NullTeam 300 -> BrianTeam B ->
MarketTeam 300 (two-minute games, one table, learning online, the robots acting on Q).
Every 100 games of the BrianTeam stage (and at its start and end) it evaluates each way of
choosing the table to field (:data:`FIELDED`: Q itself, running averages of Q over games,
and the best checkpoint on validation games), frozen and greedy (K = 0), against BrianTeam
on 50 evaluation games.  After the BrianTeam stage each fielded table plays 30 games against
every team it never trained on, beside "everyone always attacks" on the same games.

Two seed sets, fixed before any result was seen: the *study* set (training seeds 0..N-1,
evaluation seeds :data:`STUDY_EVAL`, :data:`STUDY_UNSEEN`) chooses; the *final* set
(``--final``: training seeds 1000.., evaluation seeds :data:`FINAL_EVAL`,
:data:`FINAL_UNSEEN`, every compiled team it never trained on) reports.  Units are stored
as JSON as they end (an interrupted run resumes); intervals are 95 % bootstrap intervals
over training seeds.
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
from antsoccer.errors import ConfigError
from antsoccer.experiments.ablation import MATCH, _Parser, bootstrap, fmt, stage_metrics
from antsoccer.experiments.curriculum import game_seed
from antsoccer.learning.score import score_rate
from antsoccer.training import play_game

STUDY_EVAL = tuple(700_000_000 + i for i in range(50))
FINAL_EVAL = tuple(710_000_000 + i for i in range(50))
STUDY_UNSEEN = tuple(720_000_000 + i for i in range(30))
#: validation games of the variants that keep their best checkpoint (neither training nor
#: any evaluation uses them)
VALIDATION = tuple(750_000_000 + i for i in range(50))
FINAL_UNSEEN = tuple(730_000_000 + i for i in range(30))
FINAL_FIRST_SEED = 1000
UNSEEN = ("gotoball", "basic", "schema", "aik")
EVERY = 100  #: games between checkpoints of the BrianTeam stage
DEFAULT_FIELDED = "avg300"  #: the package's default (policy_average_games = 300)

#: ``--variant NAME``: learner changes tried on top of :data:`VARIANT_BASE`, each trained
#: and evaluated as the defaults are; ``--variant K=0.5,lambda=0.9`` tries any ``--param``
#: values the same way
VARIANTS = {
    "rank4": ({"state_ranks": 4}, "the state also holds the robot's rank by distance to the "
              "ball among the four field players"),
    "rank3": ({"state_ranks": 3}, "the state also holds the robot's rank by distance to the "
              "ball: nearest, second or farther among the field players"),
    "rank2": ({"state_ranks": 2}, "the state also holds whether the robot is the nearest "
              "field player to the ball"),
    "shared": ({"shared_choice": True}, "a robot deciding in the state in which a teammate "
               "started its action less than 1 s ago takes that action"),
    "own_progress": ({"immediate_reward_mode": "own_progress"}, "the ball's progress "
                     "rewards only the robots that touched the ball during the action"),
}
#: the learner the variants change: the defaults with the paper's grid, GD 3x3, and each
#: robot drawing its own action (the defaults when the variants were measured; ``--variant
#: GD=3x3`` is that learner itself)
VARIANT_BASE = ("GD=3x3", "shared_choice=false")


@dataclass(frozen=True)
class Fielded:
    """One way to choose the table the team fields from one training run."""

    name: str
    average: float  #: H of the running average of Q over games (0: Q itself)
    select: bool  #: keep the checkpoint that scores best on the validation games
    why: str


#: every unit trains once (the robots act on Q, the paper's on-policy learner, so the
#: training games do not depend on what is fielded) and evaluates each of these
FIELDED = (
    Fielded("floor", 0.0, False, "Q as it is (step size floored at alpha; the paper's way)"),
    Fielded("avg100", 100.0, False, "the running average of Q over about 100 games"),
    Fielded("avg300", 300.0, False, "the running average of Q over about 300 games"),
    Fielded("floor_best", 0.0, True, "the checkpoint of Q best on 50 validation games"),
    Fielded("avg100_best", 100.0, True, "the checkpoint of avg100 best on the validation games"),
)


def _config(changes: dict):
    from antsoccer.learning.config import LearnerConfig

    return LearnerConfig().with_(**changes)


def variant_config(variant: str | None):
    """The learner a unit trains: the defaults, or :data:`VARIANT_BASE` changed by a
    :data:`VARIANTS` entry or by ``NAME=VALUE`` changes separated by commas (ConfigError
    when they are not valid)."""
    from antsoccer.learning.config import LearnerConfig

    if not variant:
        return LearnerConfig()
    base = LearnerConfig().with_params(VARIANT_BASE)
    if variant in VARIANTS:
        return base.with_(**VARIANTS[variant][0])
    return base.with_params(variant.split(","))


def _games(team, opponent: str, seeds) -> list:
    out = []
    for s in seeds:
        r = play_game(team, opponent, seed=s, config=MATCH)
        out.append((int(r.west_goals), int(r.east_goals)))
    return out


def _frozen(cfg, acted: np.ndarray):
    from antsoccer.teams.braitenberg import LearningTeam, frozen_config

    return LearningTeam(frozen_config(cfg), acted, freeze=True)


def _unseen(final: bool) -> tuple[str, ...]:
    """The teams the learner never trains on: the four classic ones for the study; for the
    final set every compiled registry team but the curriculum's and the learning team."""
    if not final:
        return UNSEEN
    from antsoccer.experiments.reproduce import unseen_teams

    return unseen_teams(("empty", "null", "brian", "market"))


def always_attack(unseen_seeds, eval_seeds, final: bool) -> dict:
    """"Everyone always attacks" on the evaluation games: {opponent: [(for, against)]}."""
    from antsoccer.teams.braitenberg import LearningTeam

    team = LearningTeam(_config({"exploration_k": 0.0, "forced_action": 0}), freeze=True)
    out = {o: _games(team, o, unseen_seeds) for o in _unseen(final)}
    out["brian"] = _games(team, "brian", eval_seeds)
    return out


def run_unit(seed: int, final: bool, brian_games: int, variant: str | None = None) -> dict:
    """Train one seed through the curriculum (the package's default learner, or a
    variant: :func:`variant_config`), evaluating every :data:`FIELDED` table at each
    checkpoint; plain data."""
    from antsoccer.teams.braitenberg import LearningTeam

    eval_seeds, unseen_seeds = (FINAL_EVAL, FINAL_UNSEEN) if final else (STUDY_EVAL,
                                                                          STUDY_UNSEEN)
    cfg = variant_config(variant)
    team = LearningTeam(cfg.with_(policy_average_games=0.0))
    t0 = time.perf_counter()
    averages = {h: team.table.copy() for h in {f.average for f in FIELDED if f.average}}
    kept = {f.name: (None, -np.inf) for f in FIELDED if f.select}
    curves = {f.name: [] for f in FIELDED}
    games, index, unseen = [], 0, {}

    def fielded(f: Fielded) -> np.ndarray:
        return averages[f.average] if f.average else team.table

    def checkpoint() -> dict:
        tables = {}
        for f in FIELDED:
            acted = fielded(f).copy()
            if f.select:
                score = _sr(_games(_frozen(cfg, acted), "brian", VALIDATION))
                if score > kept[f.name][1]:
                    kept[f.name] = (acted, score)
                acted = kept[f.name][0]
            tables[f.name] = acted
            curves[f.name].append(_games(_frozen(cfg, acted), "brian", eval_seeds))
        return tables

    for opponent, n in (("empty", 300), ("null", 300), ("brian", brian_games),
                        ("market", 300)):
        for i in range(n):
            if opponent == "brian" and i % EVERY == 0:
                checkpoint()
            games.extend(_games(team, opponent, [game_seed("stability", seed, index)]))
            index += 1
            for h, p in averages.items():  # as LearningTeam.game_done averages
                p += (team.table - p) / min(team.games_played, h)
        if opponent == "brian":
            after = checkpoint()
            unseen = {name: {o: _games(_frozen(cfg, table), o, unseen_seeds)
                             for o in _unseen(final)} for name, table in after.items()}
            tables = {name: table.tolist() for name, table in after.items()}
    return {"seed": seed, "final": final, "brian_games": brian_games, "variant": variant,
            "config": cfg.to_dict(), "games": games,
            "checkpoints": curves, "unseen": unseen, "tables": tables,
            "wall_s": time.perf_counter() - t0}


# -- statistics ------------------------------------------------------------------------


def _sr(games) -> float:
    g = np.asarray(games, dtype=np.float64)
    return float(score_rate(g[:, 0], g[:, 1]).mean())


def unit_metrics(u: dict, name: str) -> dict:
    """One unit's figures for the fielded table ``name``."""
    out = stage_metrics(u["games"], (("empty", 300), ("null", 300),
                                     ("brian", u["brian_games"]), ("market", 300)))
    curve = [_sr(c) for c in u["checkpoints"][name]]
    out["curve"] = curve
    out["frozen"] = curve[-1]
    out["swing"] = max(curve[-3:]) - min(curve[-3:])
    out["unseen"] = {o: _sr(v) for o, v in u["unseen"][name].items()}
    return out


def _unit_path(out: Path, seed: int) -> Path:
    return out / "units" / f"seed-{seed}.json"


def _seeds(final: bool, n: int) -> list[int]:
    return list(range(FINAL_FIRST_SEED, FINAL_FIRST_SEED + n) if final else range(n))


def load_units(out: Path, seeds: list[int]) -> list[dict]:
    return [json.loads(p.read_text()) for s in seeds if (p := _unit_path(out, s)).exists()]


def _attack(out: Path) -> dict:
    base = out / "always_attack.json"
    return json.loads(base.read_text()) if base.exists() else {}


def summary_markdown(out: Path, seeds: list[int]) -> str:
    """One row per fielded table: the issue's goals with intervals over training seeds."""
    attack, units = _attack(out), load_units(out, seeds)
    if not units:
        return "(no units stored)"
    n = len(units)
    m0 = unit_metrics(units[0], FIELDED[0].name)
    brian = [unit_metrics(u, FIELDED[0].name)["brian"] for u in units]
    better = sum(b["last_sr"] > b["first_sr"] for b in brian)
    head = [f"{n} training seeds ({', '.join(str(u['seed']) for u in units)}), "
            f"{units[0]['brian_games']} BrianTeam games; the same training games for every "
            f"row. Online, BrianTeam stage, first 30 → last 30: "
            f"{np.mean([b['first_sr'] for b in brian]):+.2f} → "
            f"{fmt(bootstrap([b['last_sr'] for b in brian]))} (better on {better}/{n} seeds). "
            "Frozen: 50 evaluation games; the others 30 games each.", ""]
    shown = [o for o in UNSEEN if o in m0["unseen"]]  # the classic four (all: the unseen block)
    lines = ["| fielded table | frozen vs BrianTeam after the stage (worst seed) | swing of the "
             "last 3 checkpoints, mean (worst seed) | "
             + " | ".join(f"vs {o}" for o in shown) + " |",
             "|---|---|---|" + "---|" * len(shown)]
    if attack:
        lines.append("| everyone always attacks | " + f"{_sr(attack['brian']):+.2f} | | "
                     + " | ".join(f"{_sr(attack[o]):+.2f}" for o in shown) + " |")
    for f in (f for f in FIELDED if f.name in units[0]["checkpoints"]):
        m = [unit_metrics(u, f.name) for u in units]
        lines.append(
            f"| `{f.name}`: {f.why} | {fmt(bootstrap([x['frozen'] for x in m]))} "
            f"({min(x['frozen'] for x in m):+.2f}) | "
            f"{np.mean([x['swing'] for x in m]):.2f} ({max(x['swing'] for x in m):.2f}) | "
            + " | ".join(fmt(bootstrap([x["unseen"][o] for x in m])) for o in shown) + " |")
    return "\n".join(head + lines)


def variants_markdown(root: Path, seeds: list[int]) -> str:
    """The study seeds' default beside every variant stored under ``root`` (directories
    ``study-VARIANT``), one row each, fielding ``avg300``: the figures that decide whether
    a change meets the unseen-teams goal."""
    rows = [("the defaults (one cell, shared choice)", root / "study")] + [
        (d.name.removeprefix("study-"), d) for d in sorted(root.glob("study-*"))]
    attack = _attack(root / "study")
    lines = ["| variant (study seeds, `avg300`) | frozen vs BrianTeam (worst seed) | swing, "
             "worst seed | online, last 30 | " + " | ".join(f"vs {o}" for o in UNSEEN) + " |",
             "|---|---|---|---|" + "---|" * len(UNSEEN)]
    if attack:
        lines.append(f"| everyone always attacks | {_sr(attack['brian']):+.2f} | | | "
                     + " | ".join(f"{_sr(attack[o]):+.2f}" for o in UNSEEN) + " |")
    for label, d in rows:
        units = load_units(d, seeds)
        if len(units) < len(seeds):
            continue
        m = [unit_metrics(u, DEFAULT_FIELDED) for u in units]
        b = units[0]["brian_games"]
        label = label.removesuffix(f"-b{b}")
        name = label if d.name == "study" else f"`{label}`"
        if b != 1500:
            name += f" ({b} BrianTeam games)"
        lines.append(
            f"| {name} | {fmt(bootstrap([x['frozen'] for x in m]))} "
            f"({min(x['frozen'] for x in m):+.2f}) | {max(x['swing'] for x in m):.2f} | "
            f"{np.mean([x['brian']['last_sr'] for x in m]):+.2f} | "
            + " | ".join(fmt(bootstrap([x["unseen"][o] for x in m])) for o in UNSEEN) + " |")
    return "\n".join(lines)


def unseen_markdown(out: Path, name: str, seeds: list[int]) -> str:
    """Every team the learner never trained on, one row each: the fielded tables'
    score-rate (interval over training seeds, worst seed) beside everyone always
    attacking on the same games."""
    attack, units = _attack(out), load_units(out, seeds)
    if not units:
        return "(no units stored)"
    m = [unit_metrics(u, name) for u in units]
    lines = [f"| opponent | the trained tables (`{name}`, {len(m)} seeds; worst seed) "
             "| everyone always attacks | at least as good? |", "|---|---|---|---|"]
    for o in m[0]["unseen"]:
        values = [x["unseen"][o] for x in m]
        mean, lo, hi = bootstrap(values)
        att = _sr(attack[o]) if o in attack else float("nan")
        verdict = "yes" if lo >= att else ("no" if hi < att else "not resolved")
        lines.append(f"| {o} | {fmt((mean, lo, hi))} ({min(values):+.2f}) | {att:+.2f} | "
                     f"{verdict} |")
    return "\n".join(lines)


def draw(out: Path, seeds: list[int], path: Path, names=("floor", "avg100", "avg300")
         ) -> None:
    """Frozen score-rate vs BrianTeam along the BrianTeam stage: one thin line per seed,
    the mean in bold, one panel per fielded table."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    units = load_units(out, seeds)
    shown = [f for f in FIELDED if f.name in names and f.name in units[0]["checkpoints"]]
    fig, axes = plt.subplots(1, len(shown), figsize=(4.2 * len(shown), 3.6), sharey=True,
                             squeeze=False)
    for ax, f in zip(axes[0], shown):
        curves = np.array([unit_metrics(u, f.name)["curve"] for u in units])
        x = np.arange(curves.shape[1]) * EVERY
        for c in curves:
            ax.plot(x, c, lw=0.8, alpha=0.6)
        ax.plot(x, curves.mean(axis=0), lw=2.4, color="black", label="mean")
        ax.axhline(0, color="grey", lw=0.6)
        ax.set_title(f"{f.name}: {f.why}", fontsize=8, wrap=True)
        ax.set_xlabel("games against BrianTeam")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("frozen greedy score-rate vs BrianTeam\n(50 evaluation games)")
    fig.suptitle(f"{len(units)} training seeds, one line each", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _job(args):
    seed, final, brian_games, variant, out = args
    u = run_unit(seed, final, brian_games, variant)
    path = _unit_path(out, seed)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(u))
    os.replace(tmp, path)
    return seed, u["wall_s"]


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
    ap.add_argument("--variant", help="train this change of the defaults instead: one of "
                    f"{', '.join(sorted(VARIANTS))}, or NAME=VALUE[,NAME=VALUE] "
                    "(units in OUT/KIND-VARIANT)")
    ap.add_argument("--out", default="runs/stability", help="unit files go here")
    ap.add_argument("--workers", type=limits.workers, default=limits.cpu_count())
    ap.add_argument("--doc", help="rewrite the generated blocks of this file "
                    "(docs/learning.md: the run's table; a study also the variants stored "
                    "under --out; a final run also its unseen teams and figure)")
    a = ap.parse_args(argv)
    try:
        variant_config(a.variant)
    except ConfigError as exc:
        ap.error(f"--variant: {exc}")
    kind = "final" if a.final else "study"
    name = "-".join([kind] + ([a.variant] if a.variant else [])
                    + ([f"b{a.brian_games}"] if a.brian_games != 1500 else []))
    out = Path(a.out) / name
    (out / "units").mkdir(parents=True, exist_ok=True)
    seeds = _seeds(a.final, a.seeds)
    jobs = [(s, a.final, a.brian_games, a.variant, out) for s in seeds
            if not _unit_path(out, s).exists()]
    print(f"stability: {len(jobs)} units to run", file=sys.stderr, flush=True)
    with get_context("spawn").Pool(a.workers) as pool:
        base = out / "always_attack.json"
        pending = None if base.exists() else pool.apply_async(
            always_attack, ((FINAL_UNSEEN, FINAL_EVAL, True) if a.final
                            else (STUDY_UNSEEN, STUDY_EVAL, False)))
        for seed, wall in pool.imap_unordered(_job, jobs):
            print(f"  seed {seed}: {wall:.0f} s", file=sys.stderr, flush=True)
        if pending is not None:
            base.write_text(json.dumps(pending.get()))
    text = summary_markdown(out, seeds)
    print(text)
    draw(out, seeds, out / "stability.png")
    if a.doc:  # blocks stability:KIND[-VARIANT], unseen[-VARIANT]; a study: the variants
        suffix = f"-{a.variant}" if a.variant else ""
        blocks = {name: text}
        if a.final:
            blocks[f"unseen{suffix}"] = unseen_markdown(out, DEFAULT_FIELDED, seeds)
        else:
            blocks["variants"] = variants_markdown(Path(a.out), seeds)
        write_doc(Path(a.doc), blocks)
        if a.final:  # the figure the docs show
            draw(out, seeds, Path(a.doc).parent / f"stability-{name}.png")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
