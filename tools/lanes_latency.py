"""What one call of the vector-lane trig costs, against the scalar functions, by size.

For n = 1..22 angles (slowly varying, as robots' headings are), times
``sincos_lanes`` / ``atan2_lanes`` (antsoccer.sim.fdlibm_lanes) and a loop of the scalar
``sincos`` / ``atan2`` over the same arguments, in the same process, and prints ns per call
and the ratio scalar / lanes::

    python tools/lanes_latency.py

A lane pass costs about the latency of one whole evaluation, so it pays where many
independent angles are wanted at once (every robot's turn, every pair of a team) and not
for the one to five dependent angles of one robot's decision.
"""

from __future__ import annotations

import time

import numpy as np
from numba import njit

from antsoccer.sim.fdlibm import atan2, sincos
from antsoccer.sim.fdlibm_lanes import atan2_lanes, sincos_lanes

REPS = 200_000


@njit(cache=True)
def _lanes(a, out1, out2, out3, n):
    acc = 0.0
    for r in range(a.shape[0]):
        sincos_lanes(a[r], out1, out2, n)
        atan2_lanes(out1, out2, out3, n)  # (the output must not alias an input)
        acc += out3[0]
    return acc


@njit(cache=True)
def _scalar(a, out1, out2, out3, n):
    acc = 0.0
    for r in range(a.shape[0]):
        for i in range(n):
            out1[i], out2[i] = sincos(a[r, i])
        for i in range(n):
            out3[i] = atan2(out1[i], out2[i])
        acc += out3[0]
    return acc


def best_ns_per_call(fn, *args, repeats: int = 3) -> float:
    fn(*args)
    best = float("inf")
    for _ in range(repeats):
        t = time.perf_counter()
        fn(*args)
        best = min(best, time.perf_counter() - t)
    return best / REPS * 1e9


def main() -> int:
    rng = np.random.default_rng(0)
    start = rng.uniform(0, 2 * np.pi, 24)
    a = (start + np.cumsum(rng.normal(0, 0.01, (REPS, 24)), axis=0)) % (2 * np.pi)
    o1, o2, o3 = np.zeros(24), np.zeros(24), np.zeros(24)
    print("n   scalar ns  lanes ns  scalar/lanes   (one sincos and one atan2 per argument)")
    for n in (1, 2, 5, 8, 10, 16, 20, 22):
        s = best_ns_per_call(_scalar, a, o1, o2, o3, n)
        v = best_ns_per_call(_lanes, a, o1, o2, o3, n)
        print(f"{n:<3d} {s:9.0f} {v:9.0f} {s / v:13.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
