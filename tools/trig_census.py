"""How many fdlibm evaluations a tick needs, part by part, and the time they must take.

Every decision and every physics step is exact to the original's StrictMath (fdlibm)
trigonometry, so its sines, cosines, arc tangents and arc cosines cannot be replaced by
faster approximations.  This tool plays one game per bench case with numba switched off
(the same Python source the kernels are compiled from), counts every call of a fdlibm
function made by the physics and by each team, and prints them per tick (per team-tick
for a team), with the least time those calls can take on this machine, measured in a
fresh process with the compiled functions: ``chain us`` at the latency of one call in a
chain of dependent calls (as within one robot's decision, where each angle comes from
the one before), ``apart us`` at its cost on independent arguments (the best case, as if
every call could overlap the others).  A lane pass costs what one measured pass of its
size costs (two to five calls' latency: ``tools/lanes_latency.py``).

    python tools/trig_census.py [--seconds 30] [--cases aik:schema,brian:schema]

Vector-lane passes (``sincos_lanes`` / ``atan2_lanes``) are counted apart, with the
arguments they hold.  The game is checked against the compiled game of the same seed
(final state bit for bit) in a fresh process, so the counts are those of the real game.
"""

from __future__ import annotations

import os

os.environ["NUMBA_DISABLE_JIT"] = "1"  # before numba is imported

import argparse  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
from collections import Counter  # noqa: E402

import numpy as np  # noqa: E402

CASES = ("gotoball:gotoball", "brian:schema", "aik:schema", "market:schema",
         "braitenberg:brian", "basic:basic")
SCALAR = ("sin", "cos", "sincos", "atan2", "atan", "acos")
LANES = ("sincos_lanes", "atan2_lanes")

_LATENCY = """
import json
import time
import numpy as np
from numba import njit
from antsoccer.sim.fdlibm import atan2, sincos
from antsoccer.sim.fdlibm_lanes import atan2_lanes, sincos_lanes
from antsoccer.teams.aik import acos

@njit  # (no cache: this source has no file)
def chain(x0, n):
    x = x0
    for _ in range(n):
        s, c = sincos(x)          # one sincos, then one atan2 of its result, then acos
        x = atan2(s + 0.25, c) + 0.5
        x = acos(x * 0.3) - 0.4
    return x

@njit
def apart(xs, n):
    acc = 0.0
    for r in range(n):
        for x in xs:              # the same three calls on independent arguments
            s, c = sincos(x + r * 1e-9)
            acc += atan2(s + 0.25, c) + acos(x * 0.3)
    return acc

@njit
def lanes(a, n, reps):
    s = np.zeros(24)
    c = np.zeros(24)
    t = np.zeros(24)
    acc = 0.0
    for r in range(reps):
        a[0] = acc * 1e-300 + 0.1 + r * 1e-9  # each pass waits for the one before
        sincos_lanes(a, s, c, n)
        atan2_lanes(s, c, t, n)
        acc += t[0]
    return acc

xs = np.linspace(-0.9, 0.9, 64)
angles = np.linspace(-3.0, 3.0, 24)
chain(0.3, 10)
apart(xs, 1)
lanes(angles, 8, 10)
n = 1_000_000
dep = ind = 1e9
per_pass = {v: 1e9 for v in (1, 2, 3)}  # by 8-double vectors per pass
for _ in range(5):
    t = time.perf_counter()
    chain(0.3, n)
    dep = min(dep, time.perf_counter() - t)
    t = time.perf_counter()
    apart(xs, n // 64)
    ind = min(ind, time.perf_counter() - t)
    for v in per_pass:
        t = time.perf_counter()
        lanes(angles, 8 * v, n // 4)
        per_pass[v] = min(per_pass[v], (time.perf_counter() - t) / (2 * (n // 4)) * 1e9)
print(json.dumps({"chain": dep / (3 * n) * 1e9, "apart": ind / (3 * (n // 64) * 64) * 1e9,
                  "pass": per_pass}))
"""

_FINAL = """
import hashlib, sys
from antsoccer.config import MatchConfig, RulesConfig
from antsoccer.match import Game
g = Game(sys.argv[1], sys.argv[2], int(sys.argv[3]),
         MatchConfig(rules=RulesConfig(length_s=float(sys.argv[4]))))
g.run()
print(hashlib.sha256(g.st.robots.tobytes() + g.st.ball.tobytes()).hexdigest())
"""


def _fresh(code: str, *args) -> str:
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_DISABLE_JIT"}
    out = subprocess.run([sys.executable, "-c", code, *map(str, args)], env=env,
                         capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit(f"a fresh process failed:\n{out.stderr}")
    return out.stdout.strip().splitlines()[-1]


class Census:
    """Counts per part ("physics", "west", "east") of every fdlibm call."""

    def __init__(self):
        self.part = "physics"
        self.calls = {p: Counter() for p in ("physics", "west", "east")}

    def install(self):
        """Wrap the fdlibm functions wherever an antsoccer module (not fdlibm itself)
        holds them, and give the stack-array builtins real arrays."""
        from antsoccer.sim import fdlibm, fdlibm_lanes, physics
        from antsoccer.teams import aik

        originals = {name: getattr(fdlibm, name) for name in SCALAR if hasattr(fdlibm, name)}
        originals["acos"] = aik.acos
        wrapped = {}
        for name, fn in originals.items():
            wrapped[id(fn)] = self._counting(name, fn)
        lanes = {
            id(fdlibm_lanes.sincos_lanes): self._lanes("sincos_lanes", _sincos_scalar),
            id(fdlibm_lanes.atan2_lanes): self._lanes("atan2_lanes", _atan2_scalar),
        }
        scratch = {
            id(physics._lane_scratch): lambda: np.zeros(physics.LANES),
            id(fdlibm._float_scratch3): lambda: np.zeros(3),
            id(fdlibm._float_scratch20): lambda: np.zeros(20),
            id(fdlibm._int_scratch20): lambda: np.zeros(20, np.int64),
        }
        for mod_name, mod in list(sys.modules.items()):
            if not mod_name.startswith("antsoccer") or mod in (fdlibm, fdlibm_lanes):
                continue
            for attr, value in list(vars(mod).items()):
                repl = wrapped.get(id(value)) or lanes.get(id(value)) or scratch.get(id(value))
                if repl is not None:
                    setattr(mod, attr, repl)

    def _counting(self, name, fn):
        def counted(*args):
            self.calls[self.part][name] += 1
            return fn(*args)
        return counted

    def _lanes(self, name, scalar):
        def counted(a, b, out, n):
            self.calls[self.part][name] += 1
            self.calls[self.part][name + " args"] += int(n)
            scalar(a, b, out, n)
        return counted


def _sincos_scalar(x, s, c, n):
    from antsoccer.sim.fdlibm import sincos

    for i in range(n):
        s[i], c[i] = sincos(x[i])


def _atan2_scalar(y, x, out, n):
    from antsoccer.sim.fdlibm import atan2

    for i in range(n):
        out[i] = atan2(y[i], x[i])


def play_counted(census: Census, west: str, east: str, seed: int, length_s: float):
    """One game stepped from Python, the calls of each part counted; (game, ticks)."""
    from antsoccer.config import MatchConfig, RulesConfig
    from antsoccer.match import Game
    from antsoccer.sim import physics
    from antsoccer.sim.state import I_TICK
    from antsoccer.teams import dispatch

    with np.errstate(all="ignore"):  # Java's IEEE semantics: inf and NaN, no exceptions
        # (and the wrap-around of unsigned integer arithmetic in the seeding)
        g = Game(west, east, seed, MatchConfig(rules=RulesConfig(length_s=length_s)))
        st, ph = g.st, g.ph
        ticks = 0
        while st.ints[I_TICK] < ph.n_ticks:
            for side, (f, i) in enumerate(g.mems):
                census.part = "west" if side == 0 else "east"
                dispatch.decide_team(g._team_id(side), st, ph, side, f, i, g.aux, g.mates,
                                     g.opps)
            census.part = "physics"
            physics.physics_step(st, ph, g.spots)
            ticks += 1
    return g, ticks


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=30.0, help="simulated s per game")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--cases", default=",".join(CASES), help="west:east,... (registry names)")
    args = ap.parse_args(argv)

    import hashlib
    import json
    import math

    import antsoccer.match  # noqa: F401  (every module loaded before the wrapping)
    import antsoccer.teams.dispatch  # noqa: F401

    lat = json.loads(_fresh(_LATENCY))
    latency_ns, apart_ns = lat["chain"], lat["apart"]
    pass_ns = {int(v): ns for v, ns in lat["pass"].items()}
    print(f"one compiled fdlibm call (sincos, atan2, acos) on this machine: {latency_ns:.1f} "
          f"ns in a chain of dependent calls, {apart_ns:.1f} ns on independent arguments;")
    print("one lane pass (sincos_lanes or atan2_lanes): " + ", ".join(
        f"{ns:.0f} ns for {8 * v} arguments" for v, ns in pass_ns.items()))
    census = Census()
    census.install()
    header = (f"{'case':<22} {'part':<12} {'calls/tick':>10} {'lane passes':>11} "
              f"{'lane args':>9} {'chain us':>8} {'apart us':>8}  by function")
    print(header)
    for case in args.cases.split(","):
        west, east = case.split(":")
        for c in census.calls.values():
            c.clear()
        g, ticks = play_counted(census, west, east, args.seed, args.seconds)
        digest = hashlib.sha256(g.st.robots.tobytes() + g.st.ball.tobytes()).hexdigest()
        same = digest == _fresh(_FINAL, west, east, args.seed, args.seconds)
        for part in ("physics", "west", "east"):
            cnt = census.calls[part]
            name = g.names[0] if part == "west" else g.names[1] if part == "east" else "physics"
            scalar = sum(cnt[f] for f in SCALAR)
            passes = sum(cnt[f] for f in LANES)
            lane_args = sum(cnt[f + " args"] for f in LANES)
            # lane passes at the measured cost of a pass of their size (8-double vectors)
            vectors = min(3, max(1, math.ceil(lane_args / passes / 8))) if passes else 1
            lanes_us = passes / ticks * pass_ns[vectors] / 1e3
            chain_us = scalar / ticks * latency_ns / 1e3 + lanes_us
            apart_us = scalar / ticks * apart_ns / 1e3 + lanes_us
            by = ", ".join(f"{f} {cnt[f] / ticks:.1f}" for f in SCALAR + LANES if cnt[f])
            print(f"{west + ' v ' + east:<22} {name:<12} {scalar / ticks:>10.1f} "
                  f"{passes / ticks:>11.1f} {lane_args / ticks:>9.1f} {chain_us:>8.2f} "
                  f"{apart_us:>8.2f}  {by}")
        print(f"{'':<22} ({ticks} ticks; final state {'equals' if same else 'DIFFERS FROM'}"
              f" the compiled game's)")
        if not same:
            return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
