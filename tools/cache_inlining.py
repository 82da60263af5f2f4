"""Does a team's kernel compile to other code when its helpers come from numba's cache?

numba caches a function as object code *and* the LLVM bitcode of its module, kept "for
further inlining with other libraries" (``numba.core.codegen``), so a kernel compiled
after its helpers were loaded from the cache can inline them as if they were compiled
beside it.  This checks that on the project's own kernels: the decision kernel of
``antsoccer bench --breakdown`` for one team is compiled in a fresh process (its own
numba cache, so everything compiled there) under three orders, and the optimised LLVM IR
of the team's inlined decision is summarised for each:

- ``fresh``: an empty cache, the kernel and every helper compiled in that process;
- ``helpers-cached``: other pairs played first, each in a process of its own (their
  helpers, sensing and vectors among them, cached), then the kernel compiled in a new
  process that loads those helpers from the cache;
- ``all-cached``: the ``fresh`` cache reused: the kernel itself loaded from the cache.

The same instruction count and the same calls (by callee, however many copies of it the
cache holds) mean the order did not change what was inlined::

    python tools/cache_inlining.py --case brian:brian --side 0 --first gotoball:schema,aik:null

Each order also reports its decision's thread-CPU time (µs per team-tick, best of
``--repeats``), and then each cache's kernel is loaded in ``--loads`` more processes in
turns (``--pin``: each pinned to one processor, the processors in turn), to tell a
difference in the code from one between processes.  ``--watch SECONDS`` times the
kernel in one process every half second instead: on this project's machine the same
code, in the same process on the same processor, runs at full speed or about 1.5 times
slower for seconds at a time (README, "Not the cache").
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from collections import Counter

from profile_compiled import short_name  # this folder's: numba's mangled names demangled


def _ir_summary(module_ir: str, name_part: str) -> dict:
    """Instructions and calls (by callee's demangled name, intrinsics left out: numba's
    symbols carry a per-compile id, so copies of one function count as one) of the
    defined functions whose symbol holds `name_part`, in textual LLVM IR."""
    out = {}
    current = None
    for line in module_ir.splitlines():
        if line.startswith("define "):
            m = re.search(r'@"?([^"(\s]+)"?\(', line)
            sym = m.group(1) if m else "?"
            current = {"instructions": 0, "calls": Counter()} if name_part in sym else None
            if current is not None:
                out[sym] = current
        elif line.startswith("}"):
            current = None
        elif current is not None and line.startswith("  ") and not line.strip().endswith(":"):
            current["instructions"] += 1
            m = re.search(r'\bcall\b[^@]*@"?([^"(\s]+)"?\(', line)
            if m and not m.group(1).startswith("llvm."):
                current["calls"][short_name(m.group(1))] += 1
    return {s: {"instructions": v["instructions"], "calls": dict(sorted(v["calls"].items()))}
            for s, v in out.items()}


def _best_us(tape, side: int, repeats: int) -> float:
    """Least thread-CPU time of `repeats` replays of the tape's decisions, us per tick
    (the breakdown's own measure)."""
    from antsoccer import breakdown as B

    return B._best_us_per_tick(lambda t: B.run_decisions(t, side), tape, repeats)


def child(case: str, side: int, repeats: int) -> dict:
    """In this process: record one game of `case`, compile (or load) the decision kernel
    of team `side`, time it and summarise its IR."""
    from antsoccer import breakdown as B

    tape = B.record(*case.split(":"), 0)
    assert B.verify_decisions(tape, side) == 0
    us = _best_us(tape, side, repeats)
    (cres,) = [c for c in B.decide_kernel.overloads.values()
               if c.signature.args[2].literal_value == tape.game._team_id(side)]
    # the module other code links and inlines from: a cached library holds only it (and
    # object code), a fresh one makes it from its optimised module
    linked = str(cres.library._get_module_for_linking())
    return {"us_per_team_tick": us, "ir": _ir_summary(linked, "_decide_one_team_impl")}


def watch(case: str, side: int, seconds: float) -> int:
    """In this process: time the decision kernel (best of 5 replays) every half second for
    `seconds` and print each reading with the processor it ran on; a speed that changes
    within one process, on one processor, is the machine's, not the code's."""
    import ctypes
    import time

    from antsoccer import breakdown as B

    cpu_of = getattr(ctypes.CDLL(None), "sched_getcpu", lambda: -1)
    tape = B.record(*case.split(":"), 0)
    readings = []
    end = time.time() + seconds
    while time.time() < end:
        readings.append((_best_us(tape, side, 5), cpu_of()))
        time.sleep(0.5)
    least = min(us for us, _ in readings)
    print(" ".join(f"{us:.2f}@{cpu}" for us, cpu in readings))
    slow = sum(us > 1.3 * least for us, _ in readings)
    print(f"{len(readings)} readings (us per team-tick @ processor), least {least:.2f}; "
          f"{slow} over 1.3 x the least")
    return 0


def _run(cache: str, argv: list[str], cpu: int | None = None) -> str:
    """This script in a new process with numba's cache at `cache` (pinned to `cpu`)."""
    env = dict(os.environ, NUMBA_CACHE_DIR=cache)
    pin = None if cpu is None else (lambda: os.sched_setaffinity(0, {cpu}))
    r = subprocess.run([sys.executable, __file__, *argv], env=env, capture_output=True,
                       text=True, check=True, preexec_fn=pin)
    return r.stdout


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--case", default="brian:brian", help="WEST:EAST of the recorded game")
    ap.add_argument("--side", type=int, default=0, choices=(0, 1))
    ap.add_argument("--first", default="gotoball:schema,aik:null",
                    help="the pairs played first (each in its own process) for helpers-cached")
    ap.add_argument("--repeats", type=int, default=20)
    ap.add_argument("--loads", type=int, default=4,
                    help="processes per cache that load its kernel, in turns, for timing")
    ap.add_argument("--pin", action="store_true",
                    help="pin each loading process to one processor, the processors in turn")
    ap.add_argument("--watch", type=float, default=0.0, metavar="SECONDS",
                    help="instead: time the kernel in this process every half second")
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--play", default="", help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.play:
        from antsoccer.match import play_game

        west, east = a.play.split(":")
        play_game(west, east, seed=0)
        return 0
    if a.watch:
        return watch(a.case, a.side, a.watch)
    if a.child:
        print(json.dumps(child(a.case, a.side, a.repeats)))
        return 0
    me = ["--case", a.case, "--side", str(a.side), "--repeats", str(a.repeats), "--child"]
    fresh = tempfile.mkdtemp(prefix="antsoccer-cache-fresh-")
    helpers = tempfile.mkdtemp(prefix="antsoccer-cache-helpers-")
    try:
        results = {"fresh": json.loads(_run(fresh, me))}
        for pair in a.first.split(","):
            _run(helpers, ["--play", pair])
        results["helpers-cached"] = json.loads(_run(helpers, me))
        results["all-cached"] = json.loads(_run(fresh, me))
        # the two caches' kernels, each loaded afresh in turns: is a difference in speed
        # the kernel's (it stays) or the machine's (it moves)?
        # (--pin: each load on one processor, the processors in turn)
        cpus = sorted(os.sched_getaffinity(0)) if a.pin else [None]
        loads = {}
        for i in range(a.loads):
            cpu = cpus[i % len(cpus)]
            for order, cache in (("fresh", fresh), ("helpers-cached", helpers)):
                where = f"{order} cache" + ("" if cpu is None else f" on CPU {cpu}")
                us = json.loads(_run(cache, me, cpu))["us_per_team_tick"]
                loads.setdefault(where, []).append(us)
    finally:
        shutil.rmtree(fresh, ignore_errors=True)
        shutil.rmtree(helpers, ignore_errors=True)
    print(f"{a.case}, {'WE'[a.side]}'s decision kernel (LLVM IR of the inlined decision):")
    shapes = set()
    for order, r in results.items():
        for s in r["ir"].values():
            calls = ", ".join(f"{k} x{v}" for k, v in s["calls"].items()) or "none"
            shapes.add((s["instructions"], tuple(s["calls"].items())))
            print(f"  {order:15s} {s['instructions']:6d} instructions; calls: {calls}; "
                  f"{r['us_per_team_tick']:.2f} us per team-tick")
    for where, times in loads.items():
        print(f"  loaded from the {where}, {len(times)} processes: "
              + ", ".join(f"{t:.2f}" for t in times) + " us per team-tick")
    print("  the same code in every order" if len(shapes) == 1
          else "  the code differs between orders")
    return 0 if len(shapes) == 1 else 1


if __name__ == "__main__":
    sys.exit(main())
