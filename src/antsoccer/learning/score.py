"""The paper's score-rate (Eq. 1), pure and vectorised.

``own * (own - opp) / (own + opp)`` if own > opp, ``opp * (own - opp) / (own + opp)`` if
own < opp, 0 otherwise (0-0 included).  Works on scalars and on numpy arrays alike.
"""

from __future__ import annotations

import numpy as np


def score_rate(own, opp):
    """Score-rate of a game (or an array of games) from the own and opponent goals."""
    own_a = np.asarray(own, dtype=np.float64)
    opp_a = np.asarray(opp, dtype=np.float64)
    total = own_a + opp_a
    safe = np.where(total > 0, total, 1.0)
    diff = (own_a - opp_a) / safe
    out = np.where(own_a > opp_a, own_a * diff, np.where(own_a < opp_a, opp_a * diff, 0.0))
    if out.ndim == 0:
        return float(out)
    return out


def running_means(rates, every: int = 10) -> list[float]:
    """Mean score-rate of each completed block of ``every`` games (the paper's Fig. 5 dots)."""
    r = np.asarray(rates, dtype=np.float64)
    n = len(r) // every
    return [float(r[i * every:(i + 1) * every].mean()) for i in range(n)]
