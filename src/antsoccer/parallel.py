"""Playing many independent games on a local process pool (one game per task)."""

from __future__ import annotations

import os
from collections.abc import Iterable, Iterator
from concurrent.futures import ProcessPoolExecutor

from antsoccer.config import MatchConfig


def play_one(job: tuple) -> dict:
    """job = (west, east, seed, match config dict) -> the game's result as a dict."""
    from antsoccer.match import Game

    west, east, seed, cfg = job
    result = Game(west, east, seed, MatchConfig.from_dict(cfg)).run()
    return {"west": west, "east": east, "seed": seed, "west_goals": result.west_goals,
            "east_goals": result.east_goals, "goals": result.goals}


def default_workers() -> int:
    return max(1, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity")
               else os.cpu_count() or 1)


def play_many(jobs: Iterable[tuple], workers: int = 1, setup=None,
              setup_args: tuple = ()) -> Iterator[dict]:
    """Results in job order; with workers > 1 the games run in parallel processes, which
    call ``setup(*setup_args)`` first (e.g. to register a user's teams), end with this
    process and ignore Ctrl-C (see :mod:`antsoccer.workers`)."""
    from antsoccer.workers import pool_initializer, stop_pool

    jobs = list(jobs)
    if workers <= 1 or len(jobs) <= 1:
        for job in jobs:
            yield play_one(job)
        return
    init, initargs = pool_initializer(setup, *setup_args)
    pool = ProcessPoolExecutor(max_workers=workers, initializer=init, initargs=initargs)
    try:
        yield from pool.map(play_one, jobs, chunksize=max(1, len(jobs) // (8 * workers)))
    except BaseException:
        stop_pool(pool)
        raise
    pool.shutdown()
