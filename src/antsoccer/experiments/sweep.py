"""The paper's hyper-parameter study: every combination of the given values x seeds.

Each (combination, seed) is a unit playing a short curriculum (default: empty field,
NullTeam, BrianTeam, the paper's "three teams").  Outputs in the run directory:
``results.sqlite``, ``sweep.md`` (a table per combination and the paper's three findings
tested), ``sweep.png`` (each parameter's effect, averaged over the others).
"""

from __future__ import annotations

import itertools
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from antsoccer.errors import ConfigError
from antsoccer.experiments.analysis import METHOD, Interval, by_unit_stage, column
from antsoccer.experiments.curriculum import UnitSpec
from antsoccer.experiments.runner import make_executor, run_units
from antsoccer.experiments.store import ResultsStore


def parse_param(text: str) -> tuple[str, list[str]]:
    """``K=0.3,0.5`` -> ("K", ["0.3", "0.5"]); names are checked against the learner's."""
    from antsoccer.learning.config import LearnerConfig

    if "=" not in text:
        raise ConfigError(f"--param must look like NAME=V1,V2,..., got {text!r}")
    name, _, values = text.partition("=")
    name = name.strip()
    vals = [v.strip() for v in values.split(",") if v.strip()]
    if not name or not vals:
        raise ConfigError(f"--param must look like NAME=V1,V2,..., got {text!r}")
    for v in vals:  # validates the name and each value
        LearnerConfig().with_params([f"{name}={v}"])
    return name, vals


@dataclass(frozen=True)
class SweepConfig:
    params: tuple  #: ((name, (values...)), ...)
    seeds: int = 2
    games_per_stage: int = 300  #: the paper's 300 games per stage
    length_s: float = 120.0
    opponents: tuple = ("empty", "null", "brian")

    def combos(self) -> list[tuple[tuple[str, str], ...]]:
        names = [n for n, _ in self.params]
        return [tuple(zip(names, vals)) for vals in
                itertools.product(*(v for _, v in self.params))]

    @staticmethod
    def combo_name(combo) -> str:
        return ",".join(f"{n}={v}" for n, v in combo)

    def units(self) -> list[tuple[str, int, UnitSpec]]:
        from antsoccer.learning.config import LearnerConfig

        out = []
        for combo in self.combos():
            learner = LearnerConfig().with_params([f"{n}={v}" for n, v in combo]).to_dict()
            spec = UnitSpec(stages=tuple((o, self.games_per_stage) for o in self.opponents),
                            length_s=self.length_s, learner=learner)
            out += [(self.combo_name(combo), s, spec) for s in range(self.seeds)]
        return out

    def to_dict(self) -> dict:
        return {"kind": "sweep", "params": [[n, list(v)] for n, v in self.params],
                "seeds": self.seeds, "games_per_stage": self.games_per_stage,
                "length_s": self.length_s, "opponents": list(self.opponents)}


def unit_metrics(rows: list[dict]) -> dict[tuple[str, int], dict]:
    """Per unit: mean score-rate and goals for per game over the second half of each stage."""
    out = {}
    units: dict[tuple[str, int], list[dict]] = {}
    for r in rows:
        units.setdefault((r["combo"], r["seed"]), []).append(r)
    for key, rs in units.items():
        sr, gf = [], []
        for (_, _), g in by_unit_stage(rs).items():
            half = g[len(g) // 2:]
            sr.append(column(half, "score_rate").mean())
            gf.append(column(half, "own_goals").mean())
        out[key] = {"score_rate": float(np.mean(sr)), "own_goals": float(np.mean(gf))}
    return out


def effect(cfg: SweepConfig, metrics, name: str, metric: str) -> dict[str, Interval]:
    """The metric for each value of parameter `name`, averaged over the other parameters
    (an interval over all units with that value)."""
    out = {}
    idx = [n for n, _ in cfg.params].index(name)
    for v in dict(cfg.params)[name]:
        vals = [m[metric] for (combo, seed), m in metrics.items()
                if combo.split(",")[idx] == f"{name}={v}"]
        out[v] = Interval.of(vals)
    return out


def findings(cfg: SweepConfig, metrics) -> list[str]:
    """The paper's three findings, each tested where the sweep covers it."""
    names = [n for n, _ in cfg.params]
    lines = []

    def compare(label, name, inside):
        idx = names.index(name)
        a = [m["own_goals"] for (c, s), m in metrics.items()
             if inside(c.split(",")[idx].split("=", 1)[1])]
        b = [m["own_goals"] for (c, s), m in metrics.items()
             if not inside(c.split(",")[idx].split("=", 1)[1])]
        if not a or not b:
            return
        ia, ib = Interval.of(a), Interval.of(b)
        d = Interval.difference(a, b)  # each group resampled on its own
        verdict = ("not resolved (one unit)" if d.n < 2 else "supported" if d.low > 0
                   else "contradicted" if d.high < 0 else "not resolved")
        lines.append(f"| {label} | {ia.text('{:.2f}')} | {ib.text('{:.2f}')} | "
                     f"{d.text('{:+.2f}')} | {verdict} |")

    if "K" in names:
        compare("0.5 < K < 1 scores more than K outside it", "K",
                lambda v: 0.5 < float(v) < 1.0)
    if "HS" in names:
        compare("HS = 10 scores more than other history sizes", "HS", lambda v: int(v) == 10)
    if "GD" in names:
        compare("GD = 3x3 scores more than other grids", "GD",
                lambda v: v.lower() in ("3x3", "3"))
    return lines


def write_outputs(store: ResultsStore, cfg: SweepConfig, out: Path, wall: float) -> Path:
    rows = store.games()
    metrics = unit_metrics(rows)
    names = [n for n, _ in cfg.params]
    L = ["# Hyper-parameter sweep\n",
         f"{len(cfg.combos())} combinations x {cfg.seeds} seeds; stages "
         f"{', '.join(cfg.opponents)} with {cfg.games_per_stage} games of {cfg.length_s:g} s "
         f"each; wall time {wall:.1f} s.  Metrics over the second half of each stage.  "
         f"Intervals: {METHOD}, over units (one value per unit). Score-rate is the paper's "
         "Eq. 1; goals for: goals the learning team scored.\n",
         "## The paper's findings\n",
         "| finding | goals for per game (these values) | (the others) | difference | verdict |",
         "|---|---|---|---|---|", *findings(cfg, metrics), "",
         "## Every combination\n",
         "| " + " | ".join(names) + " | score-rate | goals for per game |",
         "|" + "---|" * (len(names) + 2)]
    for combo in cfg.combos():
        cname = SweepConfig.combo_name(combo)
        ms = [m for (c, s), m in metrics.items() if c == cname]
        if ms:
            L.append("| " + " | ".join(v for _, v in combo) + " | "
                     f"{Interval.of([m['score_rate'] for m in ms]).text('{:+.2f}')} | "
                     f"{Interval.of([m['own_goals'] for m in ms]).text('{:.2f}')} |")
    L.append("\n![sweep](sweep.png)\n")
    (out / "sweep.md").write_text("\n".join(L) + "\n")
    plot(cfg, metrics, out / "sweep.png")
    return out / "sweep.md"


def plot(cfg: SweepConfig, metrics, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = [n for n, _ in cfg.params]
    fig, axes = plt.subplots(1, len(names), figsize=(4 * len(names), 3.4), squeeze=False)
    for i, name in enumerate(names):
        ax = axes[0, i]
        for metric, colour in (("own_goals", "#2ca02c"), ("score_rate", "#1f77b4")):
            eff = effect(cfg, metrics, name, metric)
            vals = list(eff)
            x = np.arange(len(vals))
            m = np.array([eff[v].mean for v in vals])
            lo = np.array([eff[v].low for v in vals])
            hi = np.array([eff[v].high for v in vals])
            ax.errorbar(x, m, yerr=[m - lo, hi - m] if np.all(np.isfinite(lo)) else None,
                        fmt="o-", color=colour, capsize=3,
                        label="goals for per game" if metric == "own_goals" else "score-rate")
            ax.set_xticks(x, vals)
        ax.set_xlabel(name)
        ax.axhline(0, color="#999", lw=0.7)
        if i == 0:
            ax.legend(fontsize=7)
    fig.suptitle("Each parameter's effect, averaged over the others (95% bootstrap intervals)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def run(cfg: SweepConfig, out_dir, workers: int, executor: str = "local",
        address: str | None = None, command: str = "", on_progress=None) -> Path:
    out = Path(out_dir)
    t0 = time.perf_counter()
    with ResultsStore(out / "results.sqlite", cfg.to_dict(), command) as store:
        run_units(store, cfg.units(), make_executor(executor, workers, address), chunk=5,
                  on_progress=on_progress)
        return write_outputs(store, cfg, out, time.perf_counter() - t0)
