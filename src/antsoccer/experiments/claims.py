"""The learning issue's goals as claims of a reproduction run, each with its interval.

A claim says "yes" only where its interval resolves it: the whole interval on the claimed
side of the threshold.  "no" when the whole interval is on the other side, otherwise
"not resolved" (one seed: no interval, never "yes").  The four goals (issue 11):

(a) empty field: goals for per game over the last N games >= 10;
(b) BrianTeam stage: the last N games better than the first N on every seed, and the mean
    online score-rate of the last N above +1.0;
(c) the table after the BrianTeam stage, frozen and greedy, against BrianTeam on evaluation
    seeds never used in training: mean score-rate >= +2.5 and positive on every seed;
(d) MarketTeam stage: goals against in the last N games at most half those of the first N.

Intervals across seeds come from one value per seed; "on every seed" claims use each
seed's own interval over its games (see :mod:`antsoccer.experiments.analysis`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from antsoccer.experiments import analysis as A

GOALS_FOR_EMPTY = 10.0
BRIAN_LAST = 1.0
FROZEN_MEAN = 2.5


@dataclass(frozen=True)
class Claim:
    key: str  #: "a", "b1", ...
    stage: str  #: what it is about, e.g. "empty field"
    claim: str  #: the claim in words
    measured: str  #: the measurement with its interval
    verdict: str  #: "yes", "no", "not resolved", "not measured (...)"


def above(iv: A.Interval, threshold: float, strict: bool = False) -> str:
    """Verdict of "mean >= threshold" (or > with strict) from an interval."""
    if iv.n == 0:
        return "not measured"
    if iv.n < 2 or iv.low != iv.low:
        return "not resolved (one seed)"
    if iv.low > threshold or (not strict and iv.low == threshold):
        return "yes"
    if iv.high < threshold or (strict and iv.high == threshold):
        return "no"
    return "not resolved"


def at_most(iv: A.Interval, threshold: float) -> str:
    """Verdict of "mean <= threshold" from an interval."""
    if iv.n == 0:
        return "not measured"
    if iv.n < 2 or iv.low != iv.low:
        return "not resolved (one seed)"
    if iv.high <= threshold:
        return "yes"
    if iv.low > threshold:
        return "no"
    return "not resolved"


def every(ivs: list[A.Interval], threshold: float = 0.0) -> str:
    """Verdict of "above threshold on every seed": yes if every seed's interval is above,
    no if some seed's interval is wholly at or below it."""
    if not ivs:
        return "not measured"
    verdicts = [above(iv, threshold, strict=True) for iv in ivs]
    if all(v == "yes" for v in verdicts):
        return "yes"
    if any(v == "no" for v in verdicts):
        return "no"
    return "not resolved"


def _stage_index(stages, opponent: str) -> int | None:
    names = [o for o, _ in stages]
    return names.index(opponent) if opponent in names else None


def _seed_list(ivs: dict[int, A.Interval], spec: str = "{:+.2f}") -> str:
    return "; ".join(f"seed {s}: {iv.text(spec)}" for s, iv in sorted(ivs.items()))


def goal_claims(rows: list[dict], stages, frozen_rows: list[dict], head: int = 30
                ) -> list[Claim]:
    """The four goals measured on a run's curriculum rows and its frozen-evaluation rows."""
    out = []
    s = _stage_index(stages, "empty")
    if s is None:
        out.append(Claim("a", "empty field", f"goals for per game >= {GOALS_FOR_EMPTY:g}",
                         "", "not measured (no empty-field stage)"))
    else:
        x = A.stage_stats(rows, s, head)
        k = x["head"]
        out.append(Claim("a", "empty field",
                         f"goals for per game over the last {k} games >= {GOALS_FOR_EMPTY:g}",
                         x["goals_for_last"].text("{:.2f}"),
                         above(x["goals_for_last"], GOALS_FOR_EMPTY)))
    s = _stage_index(stages, "brian")
    if s is None:
        out.append(Claim("b", "BrianTeam", "last games better than first", "",
                         "not measured (no BrianTeam stage)"))
    else:
        x = A.stage_stats(rows, s, head)
        k = x["head"]
        diffs = A.per_seed_last_minus_first(rows, s, head)
        out.append(Claim("b1", "BrianTeam",
                         f"last {k} games better than the first {k} on every seed "
                         "(score-rate difference per seed)", _seed_list(diffs), every(
                             list(diffs.values()))))
        out.append(Claim("b2", "BrianTeam",
                         f"mean online score-rate of the last {k} games > {BRIAN_LAST:+.1f}",
                         x["last"].text("{:+.2f}"), above(x["last"], BRIAN_LAST,
                                                          strict=True)))
    if not frozen_rows:
        out.append(Claim("c", "frozen table v BrianTeam", "frozen greedy evaluation", "",
                         "not measured (no BrianTeam stage)"))
    else:
        by_seed = A.score_rates_by_seed(frozen_rows)
        n_games = min(len(v) for v in by_seed.values())
        means = A.Interval.of([np.mean(v) for v in by_seed.values()])
        per = {seed: A.Interval.of(v) for seed, v in by_seed.items()}
        out.append(Claim("c1", "frozen table v BrianTeam",
                         f"mean score-rate over {n_games} evaluation games >= "
                         f"{FROZEN_MEAN:+.1f}", means.text("{:+.2f}"),
                         above(means, FROZEN_MEAN)))
        out.append(Claim("c2", "frozen table v BrianTeam",
                         "mean score-rate positive on every training seed", _seed_list(per),
                         every(list(per.values()))))
    s = _stage_index(stages, "market")
    if s is None:
        out.append(Claim("d", "MarketTeam", "goals against halved", "",
                         "not measured (no MarketTeam stage)"))
    else:
        x = A.stage_stats(rows, s, head)
        k = x["head"]
        per = x["per_seed"]
        excess = A.Interval.of(np.array(per["ga_last"]) - 0.5 * np.array(per["ga_first"]))
        verdict = at_most(excess, 0.0)
        out.append(Claim("d", "MarketTeam",
                         f"goals against per game in the last {k} games <= half the first "
                         f"{k} (last - first / 2 <= 0)",
                         f"{x['goals_against_first'].text('{:.2f}')} -> "
                         f"{x['goals_against_last'].text('{:.2f}')}; last - first / 2 = "
                         f"{excess.text('{:+.2f}')}", verdict))
    return out


def unresolved_at_size(claim: Claim, note: str) -> Claim:
    """The claim as measured, its verdict replaced by ``note``: a run smaller than the
    goals' definition shows the figures without judging them."""
    if claim.verdict.startswith("not measured"):
        return claim
    return Claim(claim.key, claim.stage, claim.claim, claim.measured, note)


def claims_table(claims: list[Claim]) -> list[str]:
    """Markdown lines of the goals table."""
    lines = ["| | stage | claim | measured | holds? |", "|---|---|---|---|---|"]
    for c in claims:
        lines.append(f"| ({c.key}) | {c.stage} | {c.claim} | {c.measured or '-'} | "
                     f"{c.verdict} |")
    return lines
