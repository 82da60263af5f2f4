"""Running units of work in parallel: a local process pool, or a Ray cluster.

The driver alone writes the results store.  Each unit (combo, seed) advances in chunks
of games; a chunk's rows and the learner's checkpoint after it are written in one
transaction when it comes back, and the unit's next chunk is submitted from that
checkpoint.  A killed run, started again, continues every unit from its last checkpoint
and ends with exactly the rows an uninterrupted run would have.
"""

from __future__ import annotations

import multiprocessing as mp
from collections.abc import Callable
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

from antsoccer.errors import AntsoccerError
from antsoccer.experiments.curriculum import UnitSpec, play_chunk
from antsoccer.experiments.store import ResultsStore


class LocalExecutor:
    """A pool of worker processes on this machine (spawned: nothing inherited by fork).

    The workers end when this process dies, even by SIGKILL, and ignore Ctrl-C (the driver
    stops them); see :mod:`antsoccer.workers`."""

    def __init__(self, workers: int):
        from antsoccer.workers import pool_initializer

        self.workers = max(1, int(workers))
        init, initargs = pool_initializer()
        self.pool = ProcessPoolExecutor(max_workers=self.workers,
                                        mp_context=mp.get_context("spawn"),
                                        initializer=init, initargs=initargs)

    def submit(self, fn, *args):
        return self.pool.submit(fn, *args)

    def wait_any(self, handles):
        done, _ = wait(handles, return_when=FIRST_COMPLETED)
        return done

    @staticmethod
    def result(handle):
        return handle.result()

    def shutdown(self, cancel: bool = False) -> None:
        if cancel:  # interrupted: what the workers are computing is not kept
            from antsoccer.workers import stop_pool

            stop_pool(self.pool)
        else:
            self.pool.shutdown()


class RayExecutor:
    """Tasks on a Ray cluster (``--executor ray [--address ADDR]``); Ray is an optional extra."""

    def __init__(self, address: str | None = None, workers: int | None = None):
        try:
            import ray
        except ImportError:
            raise AntsoccerError("the Ray executor needs Ray: pip install 'antsoccer[ray]'"
                                 ) from None
        self.ray = ray
        if not ray.is_initialized():
            kwargs = {"include_dashboard": False, "log_to_driver": False,
                      "ignore_reinit_error": True}
            if address:
                kwargs["address"] = address
            elif workers:
                kwargs["num_cpus"] = int(workers)
            ray.init(**kwargs)
        self.workers = int(ray.available_resources().get("CPU", 1)) if workers is None \
            else int(workers)
        self._remote = {}

    def submit(self, fn, *args):
        if fn not in self._remote:
            self._remote[fn] = self.ray.remote(fn)
        return self._remote[fn].remote(*args)

    def wait_any(self, handles):
        done, _ = self.ray.wait(list(handles), num_returns=1)
        return set(done)

    def result(self, handle):
        return self.ray.get(handle)

    def shutdown(self, cancel: bool = False) -> None:
        if cancel:
            return


class InlineExecutor:
    """One "worker": this process.  A task runs when its result is asked for (so nothing
    is computed ahead of the driver, and Ctrl-C reaches the task at once); no pool to
    spawn, no compiled code loaded twice."""

    workers = 1

    @staticmethod
    def submit(fn, *args):
        return _Deferred(fn, args)

    @staticmethod
    def wait_any(handles):
        return {next(iter(handles))}

    @staticmethod
    def result(handle):
        return handle.fn(*handle.args)

    def shutdown(self, cancel: bool = False) -> None:
        pass


class _Deferred:
    """A task of InlineExecutor: the call, made when its result is asked for."""

    __slots__ = ("fn", "args")

    def __init__(self, fn, args):
        self.fn, self.args = fn, args


def run_jobs(executor, fn, jobs, on_result: Callable, depth: int = 2) -> None:
    """``fn(*job)`` for every job on `executor`, at most `depth` x its workers in flight
    (a worker never waits for the driver); ``on_result(job, result)`` is called in this
    process as each job ends, in the order they end (the driver stores it there).  An
    error or Ctrl-C stops the executor at once: what was in flight is lost, what
    on_result kept is kept.  The executor is shut down at the end either way."""
    pending = iter(jobs)
    in_flight = {}

    def fill():
        while len(in_flight) < depth * executor.workers:
            job = next(pending, None)
            if job is None:
                return
            in_flight[executor.submit(fn, *job)] = job

    try:
        fill()
        while in_flight:
            for handle in executor.wait_any(set(in_flight)):
                job = in_flight.pop(handle)
                on_result(job, executor.result(handle))
            fill()
    except BaseException:
        executor.shutdown(cancel=True)
        raise
    executor.shutdown()


def warm_pair(spec_dict: dict, opponent: str) -> str:
    """Compile (or load from the cache) the learner's game loop against `opponent`: a 0.1 s
    game.  Runs in a worker; returns the opponent."""
    from antsoccer.config import MatchConfig, RulesConfig
    from antsoccer.teams.braitenberg import LearningTeam
    from antsoccer.training import play_game

    spec = UnitSpec.from_dict(spec_dict)
    play_game(LearningTeam(spec.learner_config()), opponent, seed=0, side=spec.side,
              config=MatchConfig(rules=RulesConfig(length_s=0.1)))
    return opponent


def warm_up(executor, units) -> None:
    """Before any unit starts, compile the game loop of every pair the units play, once
    each.  The driver compiles the first pair itself, and with it the code every pair
    shares (physics, sensing, the learner); then the workers compile the other pairs side
    by side, each pair in one worker.  On a first run (an empty numba cache) the workers
    would otherwise all compile the same code at the same time, stage after stage.  Later
    every worker loads the pairs from the cache."""
    pairs = {}
    for _, _, spec in units:
        for opponent, _ in spec.stages:
            pairs.setdefault((opponent, spec.side), spec.to_dict())
    (first, _), first_spec = next(iter(pairs.items()))
    warm_pair(first_spec, first)
    handles = {executor.submit(warm_pair, spec, opponent)
               for (opponent, _), spec in list(pairs.items())[1:]}
    while handles:
        for handle in executor.wait_any(handles):
            handles.discard(handle)
            executor.result(handle)


def make_executor(kind: str, workers: int, address: str | None = None, inline: bool = False):
    """The executor `kind` (local or ray) with `workers`; with `inline`, one local worker
    is this process itself (:class:`InlineExecutor`)."""
    if kind == "local":
        return InlineExecutor() if inline and workers <= 1 else LocalExecutor(workers)
    if kind == "ray":
        return RayExecutor(address, workers if not address else None)
    raise AntsoccerError(f"unknown executor {kind!r}; choose local or ray")


def run_units(store: ResultsStore, units: list[tuple[str, int, UnitSpec]], executor,
              chunk: int = 1, on_progress: Callable | None = None) -> None:
    """Run (or resume) every unit to its end; rows are stored as each chunk comes back.

    on_progress(combo, seed, rows) is called after each stored chunk.
    """
    todo = []
    for combo, seed, spec in units:
        if store.unit_status(combo, seed) == "done":
            continue
        store.start_unit(combo, seed, spec.to_dict(), spec.stages)
        todo.append((combo, seed, spec))
    in_flight = {}
    queue = list(todo)

    def submit(combo, seed, spec, ckpt):
        handle = executor.submit(play_chunk, combo, seed, spec.to_dict(), ckpt, chunk)
        in_flight[handle] = (combo, seed, spec)

    def start_of(combo, seed, spec):
        """(ready, checkpoint): a unit that starts from another's stage table waits for it."""
        ckpt = store.checkpoint(combo, seed)
        if ckpt is None and spec.start_from:
            ckpt = store.stage_table(spec.start_from[0], seed, int(spec.start_from[1]))
            return ckpt is not None, ckpt
        return True, ckpt

    def fill():
        i = 0
        while i < len(queue) and len(in_flight) < executor.workers:
            combo, seed, spec = queue[i]
            ready, ckpt = start_of(combo, seed, spec)
            if not ready:
                i += 1
                continue
            queue.pop(i)
            if ckpt is not None and ckpt.index >= spec.total_games:
                store.finish_unit(combo, seed)
                continue
            submit(combo, seed, spec, ckpt)

    try:
        if todo:
            warm_up(executor, todo)
        fill()
        if queue and not in_flight:
            raise AntsoccerError(f"units waiting for a table no unit makes: {queue[0][:2]}")
        while in_flight:
            for handle in executor.wait_any(set(in_flight)):
                combo, seed, spec = in_flight.pop(handle)
                rows, ckpt, formations = executor.result(handle)
                store.add_games(rows, ckpt, formations)
                if on_progress:
                    on_progress(combo, seed, rows)
                if ckpt.index >= spec.total_games:
                    store.finish_unit(combo, seed)
                else:
                    submit(combo, seed, spec, ckpt)
            fill()
            if queue and not in_flight:
                raise AntsoccerError(f"units waiting for a table no unit makes: "
                                     f"{queue[0][:2]}")
    except BaseException:
        executor.shutdown(cancel=True)
        raise
    executor.shutdown()
