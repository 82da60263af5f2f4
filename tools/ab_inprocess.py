"""A/B of one module's old and new code in the same process, timed in tight alternation.

``tools/bench_compare.py`` runs each tree in its own processes, a round at a time; on this
project's shared machine the speed drifts by 10-30 % between rounds, so it cannot see a
gain of a few per cent.  This tool loads an old copy of one module beside the current one
(``importlib``, under another name: every other module is the current tree's), compiles
the same timing loop around each, and times them in turns a few milliseconds apart, many
pairs, so that drift hits both alike.  It prints the median of the pairs' ratios
(new / old) with their interquartile range::

    git worktree add /tmp/old HEAD~1
    python tools/ab_inprocess.py /tmp/old/src/antsoccer/teams/brian.py --case brian:brian
    python tools/ab_inprocess.py /tmp/old/src/antsoccer/sim/physics.py --case brian:schema

A team module (``antsoccer/teams/*.py``; its ``decide`` is timed for ``--side``), the
physics (``antsoccer/sim/physics.py``; ``physics_step``) or the game loop
(``antsoccer/match.py``: whole games, ``game_loop``, from a fresh set-up each, which is not
timed; both copies compiled afresh in this process, alike); a helper module with
``--via``, the modules that import it down to the team's, which are executed afresh
against the old copy (``--via antsoccer.teams.learner_tick,antsoccer.teams.braitenberg``
for ``behaviors/actions.py``).  The ticks are those of ``--games`` recorded games played by
the current code; the loops replay them as ``antsoccer bench --breakdown`` does, state
load included, and count the ticks whose result differs from the game's (0 for both: the
timed code is exact).  ``--control`` times the current file against a second copy of
itself (the noise floor).

Everything is compiled in this process, into a private numba cache (``--shared-cache``
uses numba's usual one, to save the compiling), so that both sides are compiled alike.
(numba caches the bitcode that later code inlines, so the shared cache gives the same
code: ``tools/cache_inlining.py``; a control of ``sim/sensing.py`` through BrianTeam read
1.003 with it and 1.003 without.)  Both sides run in turns milliseconds apart: on this
project's machine the same compiled code runs at full speed or about 1.5 times slower
from one second to the next (README, "Not the cache"), which hits both sides alike.
"""

from __future__ import annotations

import os
import sys
import tempfile

#: this run's own numba cache (None: numba's usual one), set before numba is imported (it
#: reads the variable once)
PRIVATE_CACHE = (tempfile.mkdtemp(prefix="antsoccer-ab-")
                 if __name__ == "__main__" and "--shared-cache" not in sys.argv else None)
if PRIVATE_CACHE:
    os.environ["NUMBA_CACHE_DIR"] = PRIVATE_CACHE

import argparse  # noqa: E402
import importlib  # noqa: E402
import importlib.util  # noqa: E402
import shutil  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
from numba import njit  # noqa: E402

from antsoccer import breakdown as B  # noqa: E402
from antsoccer.breakdown import differing_robots, load_state  # noqa: E402


def load_copy(path: Path, module: str, via: tuple[str, ...] = ()):
    """The module `module` executed afresh from the file `path`, under another name, its
    kernels compiled in this process (numba's cache files name the module they belong to:
    those of the file's own module are not this copy's).

    With `via` (module names, in import order, the last a team module), the copy is a
    helper module's: each of `via` is executed afresh too, from its current file, while
    the modules before it are the copies (in ``sys.modules`` and as attributes of their
    packages, so that both ``import a.b as c`` and ``from a import b`` find them); the
    copy of the last one is returned.  Everything is put back afterwards."""
    from numba.core.caching import NullCache
    from numba.core.dispatcher import Dispatcher

    swapped = []  # (name, the module it replaced)
    try:
        mod = None
        for name, file in ((module, path), *((v, importlib.import_module(v).__file__)
                                              for v in via)):
            spec = importlib.util.spec_from_file_location(name + "__ab_old", file)
            mod = importlib.util.module_from_spec(spec)
            sys.modules[name + "__ab_old"] = mod
            spec.loader.exec_module(mod)
            for obj in vars(mod).values():
                if isinstance(obj, Dispatcher):
                    obj._cache = NullCache()
            if via:  # the next ones import this copy under the module's own name
                parent, _, child = name.rpartition(".")
                swapped.append((name, sys.modules[name]))
                sys.modules[name] = mod
                setattr(sys.modules[parent], child, mod)
        return mod
    finally:
        for name, real in reversed(swapped):
            parent, _, child = name.rpartition(".")
            sys.modules[name] = real
            setattr(sys.modules[parent], child, real)


def module_of(path: Path) -> str:
    """``.../antsoccer/teams/brian.py`` -> ``antsoccer.teams.brian``."""
    parts = path.resolve().with_suffix("").parts
    return ".".join(parts[len(parts) - 1 - parts[::-1].index("antsoccer"):])


def decide_loop(decide):
    """A loop replaying the tape's decisions through `decide` (a team's kernel, inlined as
    the game loop inlines it) `reps` times; returns the robot-ticks whose command differs
    from the game's."""
    decide = njit(inline="always")(decide.py_func)

    @njit(_nrt=False)
    def loop(st, ph, side, fmem, imem, aux, mates, opps, n, robots, ball, ints, before,
             kicked, rng, after, reps, check):
        lo = 0 if side == 0 else ph.n_west
        hi = ph.n_west if side == 0 else ph.n_west + ph.n_east
        bad = 0
        for _ in range(reps):
            for t in range(n):
                load_state(st, t, robots, ball, ints, before, kicked, rng)
                decide(st, ph, side, fmem, imem, aux, mates, opps)
                if check:
                    bad += differing_robots(st, after, t, lo, hi)
        return bad

    return loop


def physics_loop(step):
    """A loop replaying the tape's physics through `step` `reps` times; returns the ticks
    whose resulting robots, ball or counters differ from the next recorded tick's."""

    @njit(_nrt=False)
    def loop(st, ph, spots, n, robots, ball, ints, after, kicked, rng, reps, check):
        bad = 0
        for _ in range(reps):
            for t in range(n):
                load_state(st, t, robots, ball, ints, after, kicked, rng)
                step(st, ph, spots)
                if check and t + 1 < n:
                    same = st.rng[0] == rng[t + 1, 0]
                    for k in range(st.robots.shape[0]):
                        for c in range(st.robots.shape[1]):
                            same = same and st.robots[k, c] == robots[t + 1, k, c]
                    for c in range(st.ball.shape[0]):
                        same = same and st.ball[c] == ball[t + 1, c]
                    for c in range(st.ints.shape[0]):
                        same = same and st.ints[c] == ints[t + 1, c]
                    bad += 0 if same else 1
        return bad

    return loop


class Timed:
    """One variant's loop over every tape; ``run(reps, check)`` -> (us per tick, differing
    results: counted only with `check`, which is not timed as the game runs)."""

    def __init__(self, mod, tapes, side: int, physics: bool):
        self.tapes = tapes
        self.side = side
        self.physics = physics
        self.loop = physics_loop(mod.physics_step) if physics else decide_loop(mod.decide)

    def _args(self, tape, reps: int, check: bool) -> tuple:
        """The loop's arguments for one tape: a fresh state (and fresh team memory)."""
        g = tape.game
        st = B._scratch(tape)
        if self.physics:
            return (st, g.ph, g.spots, tape.n, tape.robots, tape.ball, tape.ints,
                    tape.after, tape.kicked, tape.rng, reps, check)
        f, i = B._fresh_memory(tape, self.side)
        return (st, g.ph, self.side, f, i, np.zeros_like(g.aux), np.zeros_like(g.mates),
                np.zeros_like(g.opps), tape.n, tape.robots, tape.ball, tape.ints,
                tape.before, tape.kicked, tape.rng, tape.after, reps, check)

    def run(self, reps: int, check: bool = False) -> tuple[float, int]:
        calls = [self._args(tape, reps, check) for tape in self.tapes]  # set-up not timed
        start = time.perf_counter()
        bad = sum(self.loop(*args) for args in calls)
        ticks = sum(t.n for t in self.tapes) * reps
        return (time.perf_counter() - start) * 1e6 / ticks, bad


class GameTimed:
    """Whole games through a copy of ``antsoccer.match``'s ``game_loop``: ``run(reps,
    check)`` -> (us per tick, games whose end differs from the current code's game)."""

    def __init__(self, mod, west: str, east: str, seeds):
        from inspect import signature

        from antsoccer.match import Game

        self.mod, self.west, self.east, self.seeds = mod, west, east, list(seeds)
        # older loops took the recording arrays (empty: no recording) after the goals
        self.recording_args = len(signature(mod.run_game.py_func).parameters) > 13
        self.ends = []
        for seed in self.seeds:
            g = Game(west, east, seed)
            g.run()
            self.ends.append((g.st.robots.copy(), g.st.ball.copy(), g.st.ints.copy()))

    def _args(self, g) -> tuple:
        (wf, wi), (ef, ei) = g.mems
        args = (g.st, g.ph, g.spots, g._team_id(0), g._team_id(1), wf, wi, ef, ei, g.aux,
                g.mates, g.opps, g.goals)
        if self.recording_args:
            n = g.st.robots.shape[0]
            args += (np.zeros((0, n, 3), np.float32), np.zeros((0, 2), np.float32),
                     np.zeros((0, 2), np.int16), np.zeros((0, n, 2), np.int16),
                     np.zeros((0, n, 2), np.float32))
        return args

    def run(self, reps: int, check: bool = False) -> tuple[float, int]:
        from antsoccer.match import Game

        games = [Game(self.west, self.east, s) for _ in range(reps) for s in self.seeds]
        calls = [self._args(g) for g in games]  # set-up not timed
        loop = self.mod.game_loop
        start = time.perf_counter()
        for args in calls:
            loop(*args)
        elapsed = time.perf_counter() - start
        bad = 0
        if check:
            for g, (robots, ball, ints) in zip(games, self.ends * reps):
                same = (np.array_equal(g.st.robots, robots) and np.array_equal(g.st.ball, ball)
                        and np.array_equal(g.st.ints, ints))
                bad += 0 if same else 1
        return elapsed * 1e6 / sum(g.ph.n_ticks for g in games), bad


def compare(old, new, pairs: int, reps: int) -> dict:
    """Time the two in turns (`pairs` pairs, the order alternating); the ratios' median and
    quartiles, and each variant's median time."""
    ratios, t_old, t_new = [], [], []
    for p in range(pairs):
        first, second = (old, new) if p % 2 == 0 else (new, old)
        a = first.run(reps)[0]
        b = second.run(reps)[0]
        o, n = (a, b) if first is old else (b, a)
        t_old.append(o)
        t_new.append(n)
        ratios.append(n / o)
    q1, med, q3 = statistics.quantiles(ratios, n=4)
    return {"median": med, "q1": q1, "q3": q3, "old_us": statistics.median(t_old),
            "new_us": statistics.median(t_new)}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("old_file", type=Path, help="the old copy of the module (a .py file)")
    ap.add_argument("--case", default="brian:brian", help="WEST:EAST of the recorded games")
    ap.add_argument("--side", type=int, default=0, choices=(0, 1),
                    help="the team timed: 0 West, 1 East")
    ap.add_argument("--games", type=int, default=3)
    ap.add_argument("--pairs", type=int, default=30)
    ap.add_argument("--reps", type=int, default=8, help="replays of the tapes per timing")
    ap.add_argument("--via", default="",
                    help="for a helper module: the modules that import it, in import order, "
                         "ending with the team's (e.g. antsoccer.teams.learner_tick,"
                         "antsoccer.teams.braitenberg), or with antsoccer.match for whole "
                         "games (e.g. antsoccer.teams.dispatch,antsoccer.match for a team's "
                         "module)")
    ap.add_argument("--control", action="store_true",
                    help="time the current file against a second copy of itself")
    ap.add_argument("--shared-cache", action="store_true",
                    help="use numba's usual cache (faster to start)")
    a = ap.parse_args(argv)
    module = module_of(a.old_file)
    via = tuple(v for v in a.via.split(",") if v)
    timed = via[-1] if via else module
    physics = timed == "antsoccer.sim.physics"
    games = timed == "antsoccer.match"
    if not (physics or games or timed.startswith("antsoccer.teams.")):
        ap.error(f"{timed}: give a team module, antsoccer/sim/physics.py or "
                 "antsoccer/match.py (or a helper module with --via ending in one of them)")
    current = Path(importlib.import_module(module).__file__)
    old_mod = load_copy(current if a.control else a.old_file, module, via)
    west, east = a.case.split(":")
    if games:  # both compiled here, alike
        old = GameTimed(old_mod, west, east, range(a.games))
        new = GameTimed(load_copy(current, module, via), west, east, range(a.games))
        part, what, load = "whole games", f"{a.games} games", ""
    else:
        tapes = [B.record(west, east, seed) for seed in range(a.games)]
        old = Timed(old_mod, tapes, a.side, physics)
        new = Timed(importlib.import_module(timed), tapes, a.side, physics)
        part = "physics" if physics else f"{timed.rsplit('.', 1)[1]} ({'WE'[a.side]})"
        what, load = f"{sum(t.n for t in tapes)} ticks", " (state load included)"
    bad = {"old": old.run(1, check=True)[1], "new": new.run(1, check=True)[1]}
    r = compare(old, new, a.pairs, a.reps)
    print(f"{a.case}, {part}: {what}; differing from the game: "
          f"old {bad['old']}, new {bad['new']}")
    print(f"  us per tick{load}: old {r['old_us']:.3f}, new {r['new_us']:.3f}"
          f"; new/old median {r['median']:.3f} (quartiles {r['q1']:.3f}-{r['q3']:.3f}, "
          f"{a.pairs} pairs)")
    return 1 if any(bad.values()) else 0


if __name__ == "__main__":
    try:
        status = main()
    finally:
        if PRIVATE_CACHE:
            shutil.rmtree(PRIVATE_CACHE, ignore_errors=True)
    sys.exit(status)
