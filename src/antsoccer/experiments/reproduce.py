"""The paper's experiment end to end: curriculum x seeds -> store -> Figure 5 -> report.

Units: ``paper`` (the curriculum, one per seed; the first and last game of every stage
recorded with the learner's table, for ``antsoccer view RUN_DIR``), ``fresh/<opponent>``
(a fresh table against each later stage's opponent, for the carry-over comparison) and
``frozen/brian`` (the table as it was after the BrianTeam stage, frozen and greedy, against
BrianTeam on evaluation seeds ``EVAL_SEED_OFFSET + i`` that training never uses).
Everything is written to the run directory: ``results.sqlite``, ``recordings/``,
``figure5.png/.svg``, ``formation.png``, ``report.md`` and ``summary.json``.
"""

from __future__ import annotations

import json
import os
import platform
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from antsoccer import __version__
from antsoccer.errors import ConfigError
from antsoccer.experiments import analysis as A
from antsoccer.experiments import claims as C
from antsoccer.experiments.curriculum import PAPER_STAGES, UnitSpec, game_seed
from antsoccer.experiments.figures import figure5, formation_figure
from antsoccer.experiments.runner import make_executor, run_units
from antsoccer.experiments.store import ResultsStore
from antsoccer.fileio import atomic_write
from antsoccer.learning.score import score_rate

PAPER = "paper"
CARRY_GAMES = 30  # games of the fresh-table baselines (and of the carry-over comparison)
FROZEN = "frozen/brian"  #: the frozen evaluation of the table after the BrianTeam stage
EVAL_SEED_OFFSET = 10**6  #: evaluation game i has seed EVAL_SEED_OFFSET + i (every unit)
UNSEEN = "frozen/unseen"  #: the same tables against every team the curriculum never meets
ATTACK = "attack/unseen"  #: "everyone always attacks" on the same games (one unit)
UNSEEN_SEED_OFFSET = 2 * 10**6  #: their game i has seed UNSEEN_SEED_OFFSET + i
#: what a run needs to resolve the learning goals: their definition's seeds and games
GOAL_SEEDS, GOAL_GAMES, GOAL_EVAL_GAMES = 8, 300, 50


def unseen_teams(opponents) -> tuple[str, ...]:
    """Every compiled registry team a curriculum over ``opponents`` never plays, in team-id
    order (the classic teams, then the TeamBots ladder), the learning team excepted."""
    from antsoccer.teams.dispatch import BRAITENBERG
    from antsoccer.teams.registry import all_teams

    teams = [t for t in all_teams() if t.team_id >= 0 and t.team_id != BRAITENBERG
             and t.robots is None and t.name not in opponents and t.name != "null"]
    return tuple(t.name for t in sorted(teams, key=lambda t: t.team_id))


@dataclass(frozen=True)
class ReproduceConfig:
    seeds: int = 8
    games_per_stage: int = 300
    length_s: float = 120.0
    learner: tuple = ()  #: (NAME=VALUE, ...) changes to the learner's defaults
    opponents: tuple = tuple(o for o, _ in PAPER_STAGES)
    eval_games: int = 50  #: frozen evaluation games after the BrianTeam stage (per seed)
    unseen_games: int = 0  #: frozen games against each team never trained on (per seed)
    brian_games: int | None = None  #: games of the BrianTeam stage (None: games_per_stage)

    @classmethod
    def default(cls) -> ReproduceConfig:
        """The project's run: the paper's curriculum with a BrianTeam stage of 1,500 games
        (where the fielded table settles, docs/learning.md), and the unseen teams."""
        return cls(brian_games=1500, unseen_games=30)

    @classmethod
    def quick(cls, seeds: int | None = None) -> ReproduceConfig:
        # no unseen teams: each would compile a game loop of its own on a first run
        return cls(seeds=seeds or 4, games_per_stage=150, eval_games=20)

    def stage_games(self, opponent: str) -> int:
        if opponent == "brian" and self.brian_games:
            return self.brian_games
        return self.games_per_stage

    @property
    def resolves_goals(self) -> bool:
        """Whether the run has the size the learning goals are defined at."""
        return (self.seeds >= GOAL_SEEDS and self.games_per_stage >= GOAL_GAMES
                and self.eval_games >= GOAL_EVAL_GAMES)

    def unseen_specs(self) -> tuple[UnitSpec, UnitSpec] | None:
        """(the frozen tables, everyone always attacks) against every team never trained
        on, or None without a BrianTeam stage."""
        from antsoccer.learning.config import LearnerConfig

        teams = unseen_teams(self.opponents)
        if "brian" not in self.opponents or not teams or not self.unseen_games:
            return None
        greedy = LearnerConfig().with_params([*self.learner, "K=0"])
        stages = tuple((o, self.unseen_games) for o in teams)
        frozen = UnitSpec(stages=stages, length_s=self.length_s, learner=greedy.to_dict(),
                          freeze=True, seed_offset=UNSEEN_SEED_OFFSET,
                          start_from=(PAPER, self.opponents.index("brian")))
        attack = UnitSpec(stages=stages, length_s=self.length_s,
                          learner=greedy.with_(forced_action=0).to_dict(), freeze=True,
                          seed_offset=UNSEEN_SEED_OFFSET)
        return frozen, attack

    def unit_spec(self) -> UnitSpec:
        from antsoccer.learning.config import LearnerConfig

        learner = LearnerConfig().with_params(list(self.learner)).to_dict() if self.learner \
            else {}
        return UnitSpec(stages=tuple((o, self.stage_games(o)) for o in self.opponents),
                        length_s=self.length_s, learner=learner, record=True)

    def frozen_spec(self) -> UnitSpec | None:
        """The frozen, greedy (K = 0) evaluation of the table after the BrianTeam stage, or
        None when the curriculum has no BrianTeam stage."""
        from antsoccer.learning.config import LearnerConfig

        if "brian" not in self.opponents:
            return None
        greedy = LearnerConfig().with_params([*self.learner, "K=0"]).to_dict()
        return UnitSpec(stages=(("brian", self.eval_games),), length_s=self.length_s,
                        learner=greedy, record=True, freeze=True,
                        seed_offset=EVAL_SEED_OFFSET,
                        start_from=(PAPER, self.opponents.index("brian")))

    def units(self) -> list[tuple[str, int, UnitSpec]]:
        spec = self.unit_spec()
        units = [(PAPER, s, spec) for s in range(self.seeds)]
        head = min(CARRY_GAMES, self.games_per_stage)
        for opp in self.opponents[1:]:
            fresh = UnitSpec(stages=((opp, head),), length_s=spec.length_s,
                             learner=spec.learner)
            units += [(f"fresh/{opp}", s, fresh) for s in range(self.seeds)]
        frozen = self.frozen_spec()
        if frozen is not None:
            self.check_eval_seeds(units)
            units += [(FROZEN, s, frozen) for s in range(self.seeds)]
        unseen = self.unseen_specs()
        if unseen is not None:
            units += [(UNSEEN, s, unseen[0]) for s in range(self.seeds)]
            units.append((ATTACK, 0, unseen[1]))
        return units

    def check_eval_seeds(self, units) -> None:
        """The evaluation seeds are never a training game's seed (a ConfigError if so)."""
        evals = set(range(EVAL_SEED_OFFSET, EVAL_SEED_OFFSET + self.eval_games))
        unseen = self.unseen_specs()
        if unseen is not None:
            evals |= set(range(UNSEEN_SEED_OFFSET,
                               UNSEEN_SEED_OFFSET + unseen[0].total_games))
        for combo, seed, spec in units:
            clash = evals.intersection(game_seed(combo, seed, i)
                                       for i in range(spec.total_games))
            if clash:
                raise ConfigError(f"evaluation seed {min(clash)} is also a training seed of "
                                  f"{combo}/{seed}")

    def to_dict(self) -> dict:
        d = {"kind": "reproduce", "seeds": self.seeds,
             "games_per_stage": self.games_per_stage, "length_s": self.length_s,
             **({"brian_games": self.brian_games} if self.brian_games else {}),
             "learner": list(self.learner), "opponents": list(self.opponents),
             "unit": self.unit_spec().to_dict()}
        frozen = self.frozen_spec()
        if frozen is not None:
            d["frozen"] = frozen.to_dict()
        unseen = self.unseen_specs()
        if unseen is not None:
            d["unseen"] = unseen[0].to_dict()
        return d


def run(cfg: ReproduceConfig, out_dir: str | Path, workers: int, executor: str = "local",
        address: str | None = None, command: str = "", on_progress=None) -> dict:
    """Run (or resume) the reproduction into out_dir and write every output."""
    out = Path(out_dir)
    t0 = time.perf_counter()
    with ResultsStore(out / "results.sqlite", cfg.to_dict(), command) as store:
        ex = make_executor(executor, workers, address)
        run_units(store, cfg.units(), ex, chunk=1, on_progress=on_progress)
        wall = time.perf_counter() - t0
        return write_outputs(store, out, cfg, wall, ex.workers, executor)


def write_outputs(store: ResultsStore, out: Path, cfg: ReproduceConfig, wall: float,
                  workers: int, executor: str) -> dict:
    rows = store.games(PAPER)
    stages = cfg.unit_spec().stages
    fresh = {opp: store.games(f"fresh/{opp}") for opp in cfg.opponents[1:]}
    frozen = store.games(FROZEN)
    formations = store.formations(PAPER)
    figure5(rows, stages, out)
    formation_figure(formations, stages, out / "formation.png")
    stats = [A.stage_stats(rows, s) for s in range(len(stages))]
    goals = C.goal_claims(rows, stages, frozen)
    if not cfg.resolves_goals:
        goals = [C.unresolved_at_size(c, SIZE_VERDICT) for c in goals]
    unseen = unseen_rows(store.games(UNSEEN), store.games(ATTACK))
    boxed = packaged_vs_brian(cfg) if frozen else []
    units_wall = {f"{c}/{s}": w for c, s, status, w in store.units() if c == PAPER}
    summary = {
        "package_version": __version__,
        "config": cfg.to_dict(),
        "wall_time_s": wall,
        "workers": workers,
        "executor": executor,
        "unit_wall_s": units_wall,
        "interval_method": A.METHOD,
        "stages": [],
        "goals": [{"claim": f"({c.key}) {c.stage}: {c.claim}", "measured": c.measured,
                   "holds": c.verdict} for c in goals],
        "recordings": [p.relative_to(out).as_posix() for p in store.recordings()],
        "unseen": [{"opponent": o, "tables": iv.mean, "low": iv.low, "high": iv.high,
                    "worst_seed": worst, "always_attack": att}
                   for o, iv, worst, att in unseen],
        "packaged_vs_brian": {"games": len(boxed),
                              "mean_score_rate": float(np.mean(boxed)) if boxed else None},
        "fresh_vs_brian": {"mean_score_rate": float(np.mean(A.column(frozen, "score_rate")))
                           if frozen else None},
    }
    for s, (opp, games) in enumerate(stages):
        per_seed = []
        for (seed, st), g in sorted(A.by_unit_stage(rows).items()):
            if st != s:
                continue
            k = A.head_size(len(g))
            sr = A.column(g, "score_rate")
            per_seed.append({
                "seed": seed, "games": len(g), "head": k,
                # names kept for readers of older summaries: the means of the first and last
                # `head` games (30, or half a shorter stage)
                "first30_mean_score_rate": float(sr[:k].mean()),
                "last30_mean_score_rate": float(sr[-k:].mean()),
                "goals_for": int(A.column(g, "own_goals").sum()),
                "goals_against": int(A.column(g, "opp_goals").sum()),
            })
        summary["stages"].append({"stage": s, "opponent": opp, "games": games,
                                  "seeds": per_seed})
    report = report_text(cfg, stages, stats, rows, fresh, formations, wall, workers,
                         executor, goals, len(summary["recordings"]), unseen, boxed, frozen)
    for name, text in (("summary.json", json.dumps(summary, indent=2) + "\n"),
                       ("report.md", report)):
        atomic_write(out / name, lambda fh, text=text: fh.write(text), binary=False)
    return summary


SIZE_VERDICT = "not judged at this size"


def size_note(cfg: ReproduceConfig) -> str:
    """Why a run too small for the learning goals shows them without verdicts."""
    return (f"This run ({_seeds(cfg.seeds)}, {cfg.games_per_stage} games a stage, "
            f"{cfg.eval_games} evaluation games) is smaller than the goals' definition "
            f"({GOAL_SEEDS} seeds, {GOAL_GAMES} games a stage, {GOAL_EVAL_GAMES} evaluation "
            "games): it measures them but does not judge them. `antsoccer reproduce` (8 "
            "seeds, 300 games a stage and 1,500 against BrianTeam; about 5 minutes on 2 "
            "cores once compiled) resolves them; the paper's claims below are judged at any "
            "size, by their intervals.")


def unseen_rows(rows: list[dict], attack: list[dict]):
    """[(opponent, Interval over seeds of the frozen tables' mean score-rate, worst seed's
    mean, everyone-always-attacks' mean on the same games)] in stage order."""
    out = []
    for opp in dict.fromkeys(r["opponent"] for r in rows):
        by_seed = A.score_rates_by_seed([r for r in rows if r["opponent"] == opp])
        means = [float(np.mean(v)) for v in by_seed.values()]
        att = [r["score_rate"] for r in attack if r["opponent"] == opp]
        out.append((opp, A.Interval.of(means), min(means),
                    float(np.mean(att)) if att else float("nan")))
    return out


def packaged_vs_brian(cfg: ReproduceConfig) -> list[float]:
    """The trained team in the box (``braitenberg``: the packaged table, frozen and greedy)
    against BrianTeam on the run's evaluation games: their score-rates."""
    from antsoccer.config import MatchConfig, RulesConfig
    from antsoccer.match import Game

    match = MatchConfig(rules=RulesConfig(length_s=cfg.length_s))
    out = []
    for i in range(cfg.eval_games):
        r = Game("braitenberg", "brian", EVAL_SEED_OFFSET + i, match).run()
        out.append(score_rate(r.west_goals, r.east_goals))
    return out


def _verdict(iv: A.Interval, sign: int = +1) -> str:
    """'yes' if the interval lies on the claimed side of zero, 'no' if on the other,
    'not resolved' if it contains zero (or there is a single seed)."""
    if iv.n < 2 or iv.low != iv.low:  # NaN: no interval
        return "not resolved (one seed)"
    if (iv.low > 0) if sign > 0 else (iv.high < 0):
        return "yes"
    if (iv.high < 0) if sign > 0 else (iv.low > 0):
        return "no"
    return "not resolved"


def _seeds(n: int) -> str:
    return f"{n} seed" if n == 1 else f"{n} seeds"


SCORE_RATE_DEFINITION = (
    "Score-rate (the paper's Eq. 1) of a game with G_for goals for and G_against goals "
    "against: SR = G_for (G_for - G_against) / (G_for + G_against) if G_for > G_against, "
    "SR = G_against (G_for - G_against) / (G_for + G_against) if G_for < G_against, and "
    "SR = 0 for a draw (0-0 included). It is positive for a win and grows with the goals "
    "scored: a 3-1 win is +1.5, a 0-4 loss is -4.")


def report_text(cfg, stages, stats, rows, fresh, formations, wall, workers, executor,
                goals=(), n_recordings: int = 0, unseen=(), boxed=(), frozen=()) -> str:
    L = []
    L.append("# Soccer Without Intelligence: reproduction report\n")
    changes = ", ".join(cfg.learner) or ("none (the project's defaults; --param preset=paper"
                                         " is the paper as written)")
    sizes = ", ".join(f"{o} {n}" for o, n in stages)
    L.append(f"antsoccer {__version__}; {_seeds(cfg.seeds)} x {len(stages)} stages "
             f"({sizes} games) of {cfg.length_s:g} s; learner changes: {changes}.\n")
    L.append(f"Wall time {wall:.1f} s on {workers} {executor} worker(s), "
             f"{platform.machine()} with {os.cpu_count()} cores, Python "
             f"{platform.python_version()}.\n")
    L.append(f"{SCORE_RATE_DEFINITION}\n")
    L.append(f"Intervals: {A.METHOD}, of the mean over seeds (one value per seed) unless a "
             "row says \"per seed\", where each seed's interval resamples that seed's games. "
             "A claim holds (\"yes\") only where its whole interval is on the claimed side; "
             "with one seed there is no interval and nothing is resolved. With few seeds a "
             "percentile interval is narrow (with two it spans the two values): read "
             "verdicts of small runs with that in mind.\n")
    L.append("![Figure 5](figure5.png)\n")
    if goals:
        L.append("## The learning goals\n")
        if any(c.key.startswith("c") and c.measured for c in goals):
            L.append(f"(c) plays the table each seed had at the end of the BrianTeam stage, "
                     f"frozen (no learning) and greedy (K = 0: no exploration), "
                     f"against BrianTeam on the {cfg.eval_games} evaluation "
                     f"seeds {EVAL_SEED_OFFSET} + i, i < {cfg.eval_games}, which no training "
                     "game uses; its games are the store's unit "
                     f"\"{FROZEN}\".\n")
        if not cfg.resolves_goals:
            L.append(size_note(cfg) + "\n")
        L.extend(C.claims_table(list(goals)))
        L.append("")
    if boxed:
        fr = A.Interval.of([np.mean(v) for v in A.score_rates_by_seed(frozen).values()])
        box = A.Interval.of(boxed)
        L.append("## The trained team in the box\n")
        L.append(f"`braitenberg` plays the packaged table (trained once by the default "
                 f"curriculum, frozen and greedy) against BrianTeam on the same "
                 f"{len(boxed)} evaluation games: mean score-rate {box.text('{:+.2f}')} "
                 f"(interval over games); this run's freshly trained tables, frozen the same "
                 f"way: {fr.text('{:+.2f}')} (interval over seeds).\n")
    if unseen:
        L.append("## Against teams it never trained on\n")
        L.append(f"The tables after the BrianTeam stage, frozen and greedy, against every "
                 f"built-in team the curriculum never plays ({cfg.unseen_games} games each, "
                 f"seeds {UNSEEN_SEED_OFFSET} + i), beside everyone always attacking on the "
                 "same games (the unit \"attack/unseen\").\n")
        L.append("| opponent | frozen tables (interval over seeds) | worst seed | everyone "
                 "always attacks | tables at least as good? |")
        L.append("|---|---|---|---|---|")
        for opp, iv, worst, att in unseen:
            verdict = C.above(iv, att) if att == att else "not measured"
            L.append(f"| {opp} | {iv.text('{:+.2f}')} | {worst:+.2f} | {att:+.2f} | "
                     f"{verdict} |")
        L.append("")
    L.append("## The paper's claims beside our measurements\n")
    L.append("| stage | claim | measured | holds? |")
    L.append("|---|---|---|---|")
    for s in range(len(stages)):
        if not stats[s]:
            continue
        x = stats[s]
        opp = x["opponent"]
        k = x["head"]
        slope = x["slope_per_100_games"]
        L.append(f"| ({'abcd'[s] if s < 4 else s}) {opp} | score-rate trends upwards "
                 f"(least-squares slope) | slope {slope.text()} per 100 games | "
                 f"{_verdict(slope)} |")
        d = x["last_minus_first"]
        L.append(f"| | last {k} games better than first {k} | "
                 f"{x['first'].text()} -> {x['last'].text()} (difference {d.text()}) | "
                 f"{_verdict(d)} |")
        if opp == "market":
            ga = x["goals_against_slope_per_100"]
            L.append(f"| | mostly negative or zero score-rate | mean {x['mean_score_rate'].text()}"
                     f" | {'yes' if x['mean_score_rate'].mean <= 0 else 'no'} |")
            L.append(f"| | fewer goals received as training goes on | goals against per game "
                     f"{x['goals_against_first'].text('{:.2f}')} -> "
                     f"{x['goals_against_last'].text('{:.2f}')}; slope {ga.text()} per 100 games"
                     f" | {_verdict(ga, -1)} |")
    L.append("")
    L.append("## Goals per game, first and last games of each stage\n")
    L.append("| stage | games compared | goals for (first -> last) | "
             "goals against (first -> last) |")
    L.append("|---|---|---|---|")
    for s in range(len(stages)):
        if stats[s]:
            x = stats[s]
            L.append(f"| {x['opponent']} | first {x['head']} / last {x['head']} | "
                     f"{x['goals_for_first'].text('{:.2f}')} -> "
                     f"{x['goals_for_last'].text('{:.2f}')} | "
                     f"{x['goals_against_first'].text('{:.2f}')} -> "
                     f"{x['goals_against_last'].text('{:.2f}')} |")
    L.append("")
    carry = min(CARRY_GAMES, cfg.games_per_stage)
    L.append("## Carry-over between stages\n")
    L.append(f"Mean score-rate of the first {carry} games against each new opponent with "
             "the table carried from the previous stages, beside a fresh (uniform) table "
             "learning against the same opponent from scratch.\n")
    L.append("| stage | carried table | fresh table | difference | carried helps? |")
    L.append("|---|---|---|---|---|")
    for s in range(1, len(stages)):
        c = A.carry_over(rows, fresh, s, carry)
        if c:
            L.append(f"| {c['opponent']} | {c['carried'].text()} | {c['fresh'].text()} | "
                     f"{c['difference'].text()} | "
                     f"{_verdict(c['difference'])} |")
    L.append("")
    L.append("## Action mix\n")
    L.append("Share of the field players' decisions per action, by stage:\n")
    L.append("| stage | " + " | ".join(A.ACTIONS) + " |")
    L.append("|---|" + "---|" * len(A.ACTIONS))
    for s, (opp, _) in enumerate(stages):
        mix = A.action_mix(rows, s)
        L.append(f"| {opp} | " + " | ".join(f"{v:.2f}" for v in mix) + " |")
    L.append("")
    L.append("## Formation\n")
    L.append("![formation](formation.png)\n")
    L.append("Diamond share: the fraction of ticks (last game of each stage) with exactly one "
             "attacker, the player nearest the ball, two supporters on opposite sides of the "
             "ball and one defender behind it. Positions are relative to the ball in the "
             "team's own frame (it attacks +x; dy > 0 is to its left).\n")
    L.append("| stage | diamond share | mean position by action (dx, dy), m |")
    L.append("|---|---|---|")
    for s, (opp, _) in enumerate(stages):
        f = A.formation_summary(formations, s)
        if f:
            pos = "; ".join(f"{a} ({fmt2(v['dx'])}, {fmt2(v['dy'])})"
                            for a, v in f["actions"].items())
            L.append(f"| {opp} | {f['diamond'].text('{:.3f}')} | {pos} |")
    L.append("")
    if n_recordings:
        L.append("## Recorded games\n")
        L.append(f"{n_recordings} games are recorded in `recordings/` (the first and last game "
                 "of every stage and seed, and of the frozen evaluation), each with the "
                 "learner's table at every tick: `antsoccer view RUN_DIR` lists and plays "
                 "them with the learner's state, action and table overlays.\n")
    return "\n".join(L) + "\n"


def fmt2(x: float) -> str:
    return A.fmt(x, "{:+.2f}")
