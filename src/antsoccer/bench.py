"""Throughput and start-up benchmarks (``antsoccer bench``), outside the test suite.

Every figure is measured here, on this machine, in this process, on one core:
simulated seconds per wall second of two-minute games between built-in teams, and,
as the in-process baseline, the same GoToBall mirror stepped by the pure-Python
reference world (:mod:`antsoccer.sim.reference`).  Start-up is measured in fresh
processes: *cold* with an empty numba cache (compilation included), *warm* reusing it.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time

from antsoccer.config import MatchConfig
from antsoccer.teams.registry import get_team, team_names

#: (west, east) pairs measured, in order; those whose teams are not registered are skipped.
CASES = (
    ("gotoball", "gotoball"),
    ("null", "gotoball"),
    ("brian", "schema"),
    ("aik", "schema"),
    ("market", "schema"),
    ("braitenberg-fresh", "brian"),  # the learner learning (braitenberg plays frozen)
)
#: The original Java simulator's speed on this machine (simulated s per wall s), as
#: measured by the issue's authors; printed for comparison only.
ORIGINAL_SPEED = {("gotoball", "gotoball"): 2000.0, ("brian", "schema"): 650.0}


def available_cases():
    names = set(team_names())
    return [c for c in CASES if c[0] in names and c[1] in names]


def measure_case(west: str, east: str, min_seconds: float = 1.0, length_s: float = 120.0,
                 seed: int = 0, clock=time.perf_counter) -> dict:
    """Play two-minute games for at least `min_seconds` of `clock` time (after a warm-up;
    wall time by default, ``time.thread_time`` for this thread's CPU time)."""
    from antsoccer.match import Game

    cfg = MatchConfig().with_(rules=MatchConfig().rules.__class__(length_s=length_s))
    Game(west, east, seed, cfg).run()  # compile / warm up
    games = 0
    start = clock()
    while True:
        Game(west, east, seed + games, cfg).run()
        games += 1
        wall = clock() - start
        if wall >= min_seconds and games >= 3:
            break
    sim = games * length_s
    return {
        "west": get_team(west).name,
        "east": get_team(east).name,
        "games": games,
        "wall_s": wall,
        "sim_seconds_per_wall_second": sim / wall,
        "games_per_second": games / wall,
    }


def measure_reference(ticks: int = 400, clock=time.perf_counter) -> dict:
    """The pure-Python reference world stepping the GoToBall mirror (the in-process baseline).

    `clock` is the timer (wall time by default; the breakdown uses this thread's CPU time)."""
    from antsoccer.sim.reference import ReferenceWorld, atan2

    world = ReferenceWorld(MatchConfig(), seed=0)
    start = clock()
    for _ in range(ticks):
        b = world.ball.pos
        headings = [atan2(b.y - r.pos.y, b.x - r.pos.x) for r in world.robots]
        kicks = [world.can_kick(r) for r in world.robots]
        world.step(headings, [1.0] * len(world.robots), kicks)
    wall = clock() - start
    return {"ticks": ticks, "sim_seconds_per_wall_second": ticks * world.dt / wall,
            "us_per_tick": wall * 1e6 / ticks}


_STARTUP = (
    "import time; t = time.perf_counter(); "
    "from antsoccer.match import play_game; play_game('gotoball', 'gotoball', 0); "
    "print(time.perf_counter() - t)"
)


def measure_startup(cache_dir: str) -> float:
    """Seconds from import to the end of one game in a fresh process with this numba cache."""
    env = dict(os.environ, NUMBA_CACHE_DIR=cache_dir)
    out = subprocess.run([sys.executable, "-c", _STARTUP], env=env, capture_output=True,
                         text=True, check=True)
    return float(out.stdout.strip().splitlines()[-1])


def run_breakdown(progress=None, repeats: int = 5) -> dict:
    """:func:`antsoccer.breakdown.measure_breakdown` of every bench case (plus a mirror
    game of each team that plays in none), with the reference's cost per tick on the
    same clock (this thread's CPU time) and every part's ratio to it."""
    from antsoccer.breakdown import breakdown_cases, measure_breakdown, team_costs

    ref = measure_reference(clock=time.thread_time)
    ref_us = ref["us_per_tick"]
    rows = []
    for west, east in breakdown_cases(available_cases()):
        if progress:
            progress(f"breakdown {west} vs {east}")
        row = measure_breakdown(west, east, repeats=repeats)
        for part in ("game_us_per_tick", "physics_us_per_tick"):
            row[part.replace("_us_per_tick", "_x_reference")] = ref_us / row[part]
        rows.append(row)
    teams = team_costs(rows)
    for t in teams:
        t["x_reference"] = ref_us / t["us_per_team_tick"] if t["us_per_team_tick"] else None
    return {"clock": "thread CPU time", "reference_us_per_tick": ref_us, "cases": rows,
            "teams": teams}


#: the ladder teams' goal against BrianTeam (issue 24: ten times the original Java)
LADDER_GOAL = 8000.0


def measure_ladder(min_seconds: float = 1.0, against: str = "brian", length_s: float = 600.0,
                   progress=None) -> list[dict]:
    """Every registered TeamBots ladder team (as West) against `against` in TeamBots'
    standard 600-s games: simulated seconds per second of this thread's CPU time (on a
    shared machine, what one quiet core would do)."""
    from antsoccer.teams.registry import ladder_team_names

    rows = []
    for team in ladder_team_names():
        if progress:
            progress(f"ladder {team} vs {against}")
        row = measure_case(team, against, min_seconds, length_s, clock=time.thread_time)
        row["clock"] = "thread CPU time"
        row["meets_goal"] = row["sim_seconds_per_wall_second"] >= LADDER_GOAL
        rows.append(row)
    return rows


def run_bench(min_seconds: float = 1.0, startup: bool = True, progress=None,
              breakdown: bool = False, ladder: bool = False) -> dict:
    result = {"cases": [], "reference": None, "cold_start_s": None, "warm_start_s": None}
    if startup:
        with tempfile.TemporaryDirectory(prefix="antsoccer-numba-") as cache:
            if progress:
                progress("cold start (compiling into an empty numba cache)")
            result["cold_start_s"] = measure_startup(cache)
            if progress:
                progress("warm start (reusing that cache)")
            result["warm_start_s"] = measure_startup(cache)
    if progress:
        progress("reference world (pure Python baseline)")
    result["reference"] = measure_reference()
    base = result["reference"]["sim_seconds_per_wall_second"]
    for west, east in available_cases():
        if progress:
            progress(f"{west} vs {east}")
        case = measure_case(west, east, min_seconds=min_seconds)
        case["ratio_to_reference"] = case["sim_seconds_per_wall_second"] / base
        original = ORIGINAL_SPEED.get((west, east))
        case["original_java_sim_seconds_per_wall_second"] = original
        result["cases"].append(case)
    if breakdown:
        result["breakdown"] = run_breakdown(progress)
    if ladder:
        result["ladder"] = measure_ladder(min_seconds, progress=progress)
    return result
