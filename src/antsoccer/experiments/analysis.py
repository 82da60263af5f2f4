"""Statistics of stored runs: score-rate curves, trends with confidence intervals,
first-vs-last comparisons, goals, action mixes and the formation ("diamond") measure.

Intervals (:class:`Interval`) are 95% *bootstrap percentile* intervals of a mean: the
values (one per seed, or one per game within a seed) are resampled with replacement
``BOOTSTRAP_RESAMPLES`` times with a fixed seed, and the 2.5% and 97.5% quantiles of the
resampled means are the bounds.  Unlike mean +- t * sd / sqrt(n) they never leave the
range of the data (a count's interval is never negative) and they are reproducible.
Proportions of independent trials use the Wilson score interval (:meth:`Interval.wilson`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

ACTIONS = ("attack", "support", "defend", "pass_closest", "pass_forward")
ATTACK, SUPPORT, DEFEND = 0, 1, 2

BOOTSTRAP_RESAMPLES = 10_000
BOOTSTRAP_SEED = 2008  # fixed: the same data always gives the same interval
#: how the report names its intervals
METHOD = (f"95% bootstrap percentile intervals ({BOOTSTRAP_RESAMPLES:,} resamples with "
          f"replacement, fixed seed {BOOTSTRAP_SEED})")


def fmt(x: float, spec: str = "{:+.3f}") -> str:
    """x formatted by spec, with a value that rounds to zero written as 0 (no "-0.000")."""
    text = spec.format(x)
    if x == x and float(text.replace("+", "")) == 0.0:
        text = spec.format(0.0).replace("+", "")
    return text


def bootstrap_means(values, resamples: int = BOOTSTRAP_RESAMPLES,
                    seed: int = BOOTSTRAP_SEED) -> np.ndarray:
    """float64[resamples]: means of `values` resampled with replacement (seeded)."""
    v = np.asarray(values, dtype=np.float64)
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, len(v), size=(resamples, len(v)))
    return v[idx].mean(axis=1)


@dataclass(frozen=True)
class Interval:
    """A mean with its 95% interval [low, high] over n values (NaN bounds when n < 2)."""

    mean: float
    low: float
    high: float
    n: int

    @classmethod
    def of(cls, values) -> Interval:
        """The mean of `values` with its bootstrap percentile interval."""
        v = np.asarray(values, dtype=np.float64)
        v = v[np.isfinite(v)]
        n = len(v)
        if n == 0:
            return cls(float("nan"), float("nan"), float("nan"), 0)
        m = float(v.mean())
        if n == 1:
            return cls(m, float("nan"), float("nan"), 1)
        lo, hi = np.percentile(bootstrap_means(v), [2.5, 97.5])
        return cls(m, float(lo), float(hi), n)

    @classmethod
    def difference(cls, a, b) -> Interval:
        """mean(a) - mean(b) of two independent samples, each resampled on its own."""
        a = np.asarray(a, dtype=np.float64)
        b = np.asarray(b, dtype=np.float64)
        if len(a) == 0 or len(b) == 0:
            return cls(float("nan"), float("nan"), float("nan"), 0)
        m = float(a.mean() - b.mean())
        n = min(len(a), len(b))
        if n < 2:
            return cls(m, float("nan"), float("nan"), n)
        d = bootstrap_means(a) - bootstrap_means(b, seed=BOOTSTRAP_SEED + 1)
        lo, hi = np.percentile(d, [2.5, 97.5])
        return cls(m, float(lo), float(hi), n)

    @classmethod
    def wilson(cls, successes: int, trials: int, z: float = 1.96) -> Interval:
        """A proportion successes / trials with its Wilson score interval (within [0, 1])."""
        if trials <= 0:
            return cls(float("nan"), float("nan"), float("nan"), 0)
        p = successes / trials
        denom = 1 + z * z / trials
        centre = (p + z * z / (2 * trials)) / denom
        half = z * math.sqrt(p * (1 - p) / trials + z * z / (4 * trials * trials)) / denom
        # the interval always holds p; at p = 0 or 1 rounding could leave it 1e-17 outside
        return cls(p, min(p, max(0.0, centre - half)), max(p, min(1.0, centre + half)), trials)

    def excludes_zero(self) -> bool:
        return self.n > 1 and (self.low > 0 or self.high < 0)

    def text(self, spec: str = "{:+.3f}") -> str:
        if self.n < 2 or self.low != self.low:
            return fmt(self.mean, spec)
        return f"{fmt(self.mean, spec)} [{fmt(self.low, spec)}, {fmt(self.high, spec)}]"


def by_unit_stage(rows: list[dict]) -> dict[tuple[int, int], list[dict]]:
    """{(seed, stage): rows in game order}."""
    out: dict[tuple[int, int], list[dict]] = {}
    for r in rows:
        out.setdefault((r["seed"], r["stage"]), []).append(r)
    for v in out.values():
        v.sort(key=lambda r: r["game"])
    return out


def score_rates_by_seed(rows: list[dict]) -> dict[int, list[float]]:
    """{seed: the score-rates of its rows, in row order}."""
    out: dict[int, list[float]] = {}
    for r in rows:
        out.setdefault(r["seed"], []).append(r["score_rate"])
    return out


def column(rows: list[dict], key: str) -> np.ndarray:
    return np.array([r[key] for r in rows], dtype=np.float64)


def block_means(values: np.ndarray, every: int = 10) -> np.ndarray:
    n = len(values) // every
    return values[: n * every].reshape(n, every).mean(axis=1) if n else np.zeros(0)


def slope(values: np.ndarray) -> float:
    """Least-squares slope per game."""
    if len(values) < 2:
        return float("nan")
    x = np.arange(len(values), dtype=np.float64)
    return float(np.polyfit(x, values, 1)[0])


def head_size(n_games: int, head: int = 30) -> int:
    """How many games "first N" and "last N" compare: `head`, or half a shorter stage."""
    return max(1, min(head, n_games // 2))


def stage_stats(rows: list[dict], stage: int, head: int = 30) -> dict:
    """Claims of one stage, each with its interval across seeds (one value per seed)."""
    groups = {seed: g for (seed, s), g in by_unit_stage(rows).items() if s == stage}
    if not groups:
        return {}
    k = head_size(min(len(g) for g in groups.values()), head)
    per = {"slope": [], "first": [], "last": [], "gf_first": [], "gf_last": [], "ga_first": [],
           "ga_last": [], "ga_slope": [], "mean": []}
    for g in groups.values():
        sr = column(g, "score_rate")
        gf = column(g, "own_goals")
        ga = column(g, "opp_goals")
        per["slope"].append(slope(sr))
        per["first"].append(sr[:k].mean())
        per["last"].append(sr[-k:].mean())
        per["gf_first"].append(gf[:k].mean())
        per["gf_last"].append(gf[-k:].mean())
        per["ga_first"].append(ga[:k].mean())
        per["ga_last"].append(ga[-k:].mean())
        per["ga_slope"].append(slope(ga))
        per["mean"].append(sr.mean())
    first_last = np.array(per["last"]) - np.array(per["first"])
    return {
        "opponent": next(iter(groups.values()))[0]["opponent"],
        "games": len(next(iter(groups.values()))),
        "seeds": len(groups),
        "head": k,
        "per_seed": per,
        "slope_per_100_games": Interval.of(np.array(per["slope"]) * 100),
        "first": Interval.of(per["first"]),
        "last": Interval.of(per["last"]),
        "last_minus_first": Interval.of(first_last),
        "goals_for_first": Interval.of(per["gf_first"]),
        "goals_for_last": Interval.of(per["gf_last"]),
        "goals_against_first": Interval.of(per["ga_first"]),
        "goals_against_last": Interval.of(per["ga_last"]),
        "goals_against_slope_per_100": Interval.of(np.array(per["ga_slope"]) * 100),
        "mean_score_rate": Interval.of(per["mean"]),
    }


def per_seed_last_minus_first(rows: list[dict], stage: int, head: int = 30
                              ) -> dict[int, Interval]:
    """{seed: mean score-rate of the last N games minus the first N}, each with a
    bootstrap interval over that seed's games (the two blocks resampled separately)."""
    out = {}
    for (seed, s), g in sorted(by_unit_stage(rows).items()):
        if s == stage:
            sr = column(g, "score_rate")
            k = head_size(len(sr), head)
            out[seed] = Interval.difference(sr[-k:], sr[:k])
    return out


def carry_over(rows: list[dict], fresh_rows: dict[str, list[dict]], stage: int,
               head: int = 30) -> dict | None:
    """First games of a stage with the carried table vs a fresh table against the same team."""
    groups = {seed: g for (seed, s), g in by_unit_stage(rows).items() if s == stage}
    if not groups:
        return None
    opponent = next(iter(groups.values()))[0]["opponent"]
    fresh = fresh_rows.get(opponent)
    if not fresh:
        return None
    carried = [column(g, "score_rate")[:head].mean() for g in groups.values()]
    fresh_g = by_unit_stage(fresh)
    base = [column(g, "score_rate")[:head].mean() for g in fresh_g.values()]
    paired = [c - b for c, b in zip(carried, base)]
    return {"opponent": opponent, "carried": Interval.of(carried), "fresh": Interval.of(base),
            "difference": Interval.of(paired)}


def action_mix(rows: list[dict], stage: int) -> np.ndarray:
    """Share of each action among the decisions of a stage (float[5])."""
    counts = np.zeros(len(ACTIONS))
    for r in rows:
        if r["stage"] == stage:
            counts += np.asarray(r["action_counts"][: len(ACTIONS)], dtype=np.float64)
    total = counts.sum()
    return counts / total if total else counts


def diamond_ticks(samples: np.ndarray) -> np.ndarray:
    """bool[T]: the ticks in a diamond: one attacker (nearest the ball), two supporters on
    either side of the ball, one defender behind it.  samples: float[T, 4, 3] (action,
    dx, dy) of the four field players relative to the ball, in the team's own frame."""
    act = samples[:, :, 0].astype(int)
    dx, dy = samples[:, :, 1], samples[:, :, 2]
    dist = np.hypot(dx, dy)
    ok = np.zeros(len(samples), dtype=bool)
    for t in range(len(samples)):
        a = act[t]
        if (np.sum(a == ATTACK) != 1 or np.sum(a == SUPPORT) != 2 or np.sum(a == DEFEND) != 1):
            continue
        att = int(np.flatnonzero(a == ATTACK)[0])
        sup = np.flatnonzero(a == SUPPORT)
        dfd = int(np.flatnonzero(a == DEFEND)[0])
        ok[t] = (dist[t, att] == dist[t].min() and dy[t, sup[0]] * dy[t, sup[1]] < 0
                 and dx[t, dfd] < 0)
    return ok


def diamond_share(samples: np.ndarray) -> float:
    """Fraction of ticks in a diamond (see :func:`diamond_ticks`); NaN if not 4 players."""
    if samples.size == 0 or samples.shape[1] != 4:
        return float("nan")
    return float(diamond_ticks(samples).mean())


def formation_summary(formations: list[tuple[int, int, int, np.ndarray]], stage: int) -> dict:
    """Per action: mean (dx, dy) relative to the ball and sample count; the diamond share."""
    data = [f for seed, s, g, f in formations if s == stage]
    if not data:
        return {}
    allf = np.concatenate(data, axis=0).reshape(-1, 3)
    out = {"diamond": Interval.of([diamond_share(f) for f in data]), "actions": {}}
    for i, name in enumerate(ACTIONS):
        sel = allf[allf[:, 0] == i]
        if len(sel):
            out["actions"][name] = {"n": int(len(sel)), "dx": float(sel[:, 1].mean()),
                                    "dy": float(sel[:, 2].mean()),
                                    "dy_abs": float(np.abs(sel[:, 2]).mean())}
    return out
