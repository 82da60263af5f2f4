"""Statistics of stored runs: score-rate curves, trends with confidence intervals,
first-vs-last comparisons, goals, action mixes and the formation ("diamond") measure.

Confidence intervals are across seeds (independent units): mean +- t(0.975, n-1) * sd / sqrt(n).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

ACTIONS = ("attack", "support", "defend", "pass_closest", "pass_forward")
ATTACK, SUPPORT, DEFEND = 0, 1, 2

# two-sided 97.5% quantiles of Student's t for small n - 1 (then the normal's 1.96)
_T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306,
         9: 2.262, 10: 2.228, 11: 2.201, 12: 2.179, 13: 2.160, 14: 2.145, 15: 2.131,
         16: 2.120, 17: 2.110, 18: 2.101, 19: 2.093, 20: 2.086, 25: 2.060, 30: 2.042}


def t975(dof: int) -> float:
    if dof <= 0:
        return float("nan")
    if dof in _T975:
        return _T975[dof]
    keys = sorted(k for k in _T975 if k <= dof)
    return _T975[keys[-1]] if dof <= 30 else 1.96


@dataclass(frozen=True)
class Interval:
    mean: float
    low: float
    high: float
    n: int

    @classmethod
    def of(cls, values) -> Interval:
        v = np.asarray(values, dtype=np.float64)
        v = v[np.isfinite(v)]
        n = len(v)
        if n == 0:
            return cls(float("nan"), float("nan"), float("nan"), 0)
        m = float(v.mean())
        if n == 1:
            return cls(m, float("nan"), float("nan"), 1)
        half = t975(n - 1) * float(v.std(ddof=1)) / math.sqrt(n)
        return cls(m, m - half, m + half, n)

    def excludes_zero(self) -> bool:
        return self.n > 1 and (self.low > 0 or self.high < 0)

    def text(self, fmt: str = "{:+.3f}") -> str:
        if self.n < 2:
            return fmt.format(self.mean)
        return f"{fmt.format(self.mean)} [{fmt.format(self.low)}, {fmt.format(self.high)}]"


def by_unit_stage(rows: list[dict]) -> dict[tuple[int, int], list[dict]]:
    """{(seed, stage): rows in game order}."""
    out: dict[tuple[int, int], list[dict]] = {}
    for r in rows:
        out.setdefault((r["seed"], r["stage"]), []).append(r)
    for v in out.values():
        v.sort(key=lambda r: r["game"])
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


def stage_stats(rows: list[dict], stage: int, head: int = 30) -> dict:
    """Claims of one stage, each with its interval across seeds."""
    groups = {seed: g for (seed, s), g in by_unit_stage(rows).items() if s == stage}
    if not groups:
        return {}
    per = {"slope": [], "first": [], "last": [], "gf_first": [], "gf_last": [], "ga_first": [],
           "ga_last": [], "ga_slope": [], "mean": []}
    for g in groups.values():
        sr = column(g, "score_rate")
        gf = column(g, "own_goals")
        ga = column(g, "opp_goals")
        k = min(head, len(g) // 2) or 1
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
        "head": min(head, len(next(iter(groups.values()))) // 2) or 1,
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


def diamond_share(samples: np.ndarray) -> float:
    """Fraction of ticks in a diamond: one attacker (nearest the ball), two supporters on
    either side of the ball, one defender behind it.  samples: float[T, 4, 3] (action,
    dx, dy) of the four field players relative to the ball, in the team's own frame."""
    if samples.size == 0 or samples.shape[1] != 4:
        return float("nan")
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
    return float(ok.mean())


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
                                    "dy_abs": float(np.abs(sel[:, 2]).mean())}
    return out
