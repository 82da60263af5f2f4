"""The MarketTeam tuner: a genetic algorithm (DEAP) over the parameter vector.

- **Genes**: the :mod:`~antsoccer.teams.market.params` vector scaled to [0, 1] per slot
  (``lower + g * (upper - lower)``), so the bounded operators act alike on every slot.
- **Fitness**: the mean goal difference (MarketTeam minus opponent) over seeded games
  against a panel of teams, every seed played once on each side, with the same seeds for
  every individual of a run (common random numbers: a fair comparison).  Evaluation is
  deterministic, so an individual that survives unchanged is not played again.
- **Generation**: ``elite`` best kept as they are; the rest chosen by tournament
  (``tournament`` contestants), paired for simulated-binary crossover (probability
  ``cx_prob``) and polynomial mutation (probability ``mut_prob``, each gene with 1/n..);
  the initial population is the start vector plus Gaussian perturbations of it.
- **Randomness**: DEAP's operators draw from :mod:`random`; each generation reseeds it
  from (seed, generation) and restores the caller's state afterwards, so a run depends
  on its seed only, and a run resumed from its checkpoint continues exactly as an
  uninterrupted one would.
- **Parallelism**: individuals are evaluated in ``workers`` processes
  (:class:`concurrent.futures.ProcessPoolExecutor`, spawn context; the worker function
  is importable at module level), or in this process when ``workers`` is 1.
- **Checkpoint**: JSON (``antsoccer-ga-checkpoint`` version 1), written atomically after
  every generation: the run's config, the population's genes and fitnesses, the best so
  far and the per-generation history.  Restarting with the same config continues from it;
  a checkpoint of another config is refused, naming the keys that differ.

DEAP is an optional dependency (the ``tune`` extra), imported only when a run starts.
"""

from __future__ import annotations

import json
import os
import random
import tempfile
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path

import numpy as np

from antsoccer import __version__
from antsoccer.errors import ConfigError, FileFormatError
from antsoccer.teams.market import params as MP

CHECKPOINT_FORMAT = "antsoccer-ga-checkpoint"
CHECKPOINT_VERSION = 1
INSTALL_HINT = 'pip install "antsoccer[tune]"   (or: pip install deap)'
#: games of a run use seeds SEED_BASE * (seed + 1) + i, away from the small seeds of tests
SEED_BASE = 100_000


def require_deap():
    """Import DEAP, or explain how to install it (a user error, exit code 2)."""
    try:
        from deap import base, creator, tools  # noqa: F401
    except ImportError:
        raise ConfigError(f"the tuner needs the DEAP library, which is not installed; "
                          f"install it with: {INSTALL_HINT}") from None
    return base, creator, tools


@dataclass(frozen=True)
class TuneConfig:
    """Everything that defines a tuning run (a checkpoint is resumable only by the same)."""

    against: tuple[str, ...] = ("brian", "schema", "aik")
    games: int = 2  #: seeds per opponent; each is played on both sides
    population: int = 16
    generations: int = 10
    seed: int = 0
    length_s: float = 120.0
    elite: int = 2
    tournament: int = 3
    cx_prob: float = 0.7
    mut_prob: float = 0.5
    cx_eta: float = 15.0
    mut_eta: float = 20.0
    init_sigma: float = 0.15  #: spread (in gene units) of the initial perturbations
    start: tuple[float, ...] = field(default_factory=lambda: tuple(MP.HAND_DEFAULTS))

    def __post_init__(self):
        from antsoccer.teams.registry import get_team

        if not self.against:
            raise ConfigError("--against needs at least one team")
        object.__setattr__(self, "against",
                           tuple(get_team(t).name for t in self.against))
        for name in ("games", "population", "generations"):
            v = getattr(self, name)
            if not isinstance(v, int) or v < (0 if name == "generations" else 1):
                raise ConfigError(f"{name} must be a positive integer, got {v!r}")
        if self.population < 2:
            raise ConfigError(f"population must be at least 2, got {self.population}")
        if not (0 <= self.elite < self.population):
            raise ConfigError(f"elite must be in 0..population-1, got {self.elite}")
        if not self.length_s > 0:
            raise ConfigError(f"length must be positive, got {self.length_s}")
        object.__setattr__(self, "start", tuple(float(x) for x in MP.check_vector(self.start)))

    def to_dict(self) -> dict:
        d = asdict(self)
        d["against"] = list(self.against)
        d["start"] = list(self.start)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> TuneConfig:
        known = {f.name for f in fields(cls)}
        bad = sorted(set(d) - known)
        if bad:
            raise FileFormatError(f"checkpoint config has unknown keys: {', '.join(bad)}")
        d = dict(d)
        d["against"] = tuple(d.get("against", ()))
        d["start"] = tuple(d.get("start", MP.HAND_DEFAULTS))
        return cls(**d)

    def game_seeds(self) -> list[int]:
        return [SEED_BASE * (self.seed + 1) + i for i in range(self.games)]


# -- genes <-> parameters ---------------------------------------------------------------------


def to_params(genes) -> np.ndarray:
    g = np.clip(np.asarray(genes, dtype=np.float64), 0.0, 1.0)
    return MP.clip_vector(MP.LOWER + g * (MP.UPPER - MP.LOWER))


def to_genes(params) -> list[float]:
    v = MP.check_vector(params)
    return [float(x) for x in (v - MP.LOWER) / (MP.UPPER - MP.LOWER)]


# -- fitness ------------------------------------------------------------------------------------


def play_panel(params, against, seeds, length_s: float) -> list[dict]:
    """Every (opponent, seed, side) game of MarketTeam with these parameters."""
    from antsoccer.config import MatchConfig, RulesConfig
    from antsoccer.match import Game
    from antsoccer.teams import market

    cfg = MatchConfig(rules=RulesConfig(length_s=float(length_s)))
    v = MP.check_vector(params)
    out = []
    for opp in against:
        for seed in seeds:
            for side in (0, 1):
                mem = market.memory(v, cfg, side)
                if side == 0:
                    r = Game("market", opp, seed, cfg, memories=(mem, None)).run()
                    mine, theirs = r.west_goals, r.east_goals
                else:
                    r = Game(opp, "market", seed, cfg, memories=(None, mem)).run()
                    mine, theirs = r.east_goals, r.west_goals
                out.append({"opponent": opp, "seed": int(seed), "side": side,
                            "for": int(mine), "against": int(theirs)})
    return out


def fitness_of(params, against, seeds, length_s: float) -> float:
    games = play_panel(params, against, seeds, length_s)
    return float(sum(g["for"] - g["against"] for g in games) / len(games))


def _evaluate_task(task) -> float:
    """Worker entry point (module level, so spawned processes can import it)."""
    genes, against, seeds, length_s = task
    return fitness_of(to_params(genes), against, seeds, length_s)


class _Evaluator:
    """Evaluate gene vectors in this process or in a pool of spawned processes."""

    def __init__(self, workers: int):
        self.workers = max(1, int(workers))
        self.pool = None

    def __enter__(self):
        if self.workers > 1:
            import multiprocessing as mp
            from concurrent.futures import ProcessPoolExecutor

            from antsoccer.workers import pool_initializer

            init, initargs = pool_initializer()  # workers end with us, ignore Ctrl-C
            self.pool = ProcessPoolExecutor(self.workers, mp_context=mp.get_context("spawn"),
                                            initializer=init, initargs=initargs)
        return self

    def __exit__(self, *exc):
        if self.pool is not None:
            if exc[0] is not None:  # interrupted or failed: end the workers now
                from antsoccer.workers import stop_pool

                stop_pool(self.pool)
            else:
                self.pool.shutdown(wait=True, cancel_futures=True)
        return False

    def map(self, tasks, done: Callable[[], None] | None = None) -> list[float]:
        if self.pool is None:
            out = []
            for t in tasks:
                out.append(_evaluate_task(t))
                if done:
                    done()
            return out
        futures = [self.pool.submit(_evaluate_task, t) for t in tasks]
        out = []
        for f in futures:
            out.append(f.result())
            if done:
                done()
        return out


# -- checkpoints --------------------------------------------------------------------------------


def _atomic_write_json(path: Path, doc: dict) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            json.dump(doc, fh, indent=1)
            fh.write("\n")
        from antsoccer.fileio import ordinary_mode

        os.chmod(tmp, ordinary_mode(path))  # mkstemp makes it 0600; keep umask / old mode
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def load_checkpoint(path) -> dict:
    path = Path(path)
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise FileFormatError(f"cannot read checkpoint {str(path)!r}: {exc.strerror or exc}"
                              ) from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise FileFormatError(f"{path}: not a JSON checkpoint ({exc})") from None
    if not isinstance(doc, dict) or doc.get("format") != CHECKPOINT_FORMAT:
        raise FileFormatError(f"{path}: not an {CHECKPOINT_FORMAT} file")
    if doc.get("version") != CHECKPOINT_VERSION:
        raise FileFormatError(f"{path}: checkpoint version {doc.get('version')!r} is not "
                              f"supported (this package reads {CHECKPOINT_VERSION})")
    for key in ("config", "generation", "population", "fitness", "best", "history",
                "evaluations"):
        if key not in doc:
            raise FileFormatError(f"{path}: checkpoint has no {key!r}")
    return doc


def _check_same_config(doc: dict, cfg: TuneConfig, path) -> None:
    mine = cfg.to_dict()
    theirs = doc["config"]
    diff = sorted(k for k in set(mine) | set(theirs) if mine.get(k) != theirs.get(k))
    if diff:
        raise ConfigError(f"checkpoint {path} belongs to another run (differs in: "
                          f"{', '.join(diff)}); use another --checkpoint or the same options")


# -- the run ------------------------------------------------------------------------------------


@dataclass
class TuneResult:
    params: np.ndarray
    fitness: float
    generation: int  #: the generation in which the best was first found
    history: list
    evaluations: int
    config: TuneConfig
    resumed_from: int | None = None  #: the generation a resumed run started after

    def provenance(self, command: str) -> dict:
        return {"command": command, "seed": self.config.seed, "fitness": self.fitness,
                "fitness_definition": "mean goal difference (MarketTeam - opponent) per game",
                "package_version": __version__, "tuner": "DEAP genetic algorithm",
                "against": list(self.config.against), "games_per_opponent_side":
                self.config.games, "game_seeds": self.config.game_seeds(),
                "length_s": self.config.length_s, "population": self.config.population,
                "generations": self.config.generations, "best_generation": self.generation,
                "evaluations": self.evaluations}


class _Seeded:
    """Reseed :mod:`random` for one step of the run; restore the caller's state after."""

    def __init__(self, seed: int, step: int):
        self.value = (int(seed) * 1_000_003 + int(step) + 7) & 0xFFFFFFFFFFFF

    def __enter__(self):
        self.saved = random.getstate()
        random.seed(self.value)

    def __exit__(self, *exc):
        random.setstate(self.saved)
        return False


def run(cfg: TuneConfig, workers: int = 1, checkpoint=None,
        on_generation: Callable[[dict], None] | None = None,
        on_evaluation: Callable[[int, int], None] | None = None) -> TuneResult:
    """Run (or resume from ``checkpoint``) the GA; returns the best vector found.

    ``on_generation(entry)`` is called after each generation's checkpoint is written, with
    its history entry ({"generation", "best", "mean", "evaluated", "seconds"});
    ``on_evaluation(done, total)`` after each evaluation.
    """
    base, creator, tools = require_deap()
    if not hasattr(creator, "AntsoccerMarketFitness"):
        creator.create("AntsoccerMarketFitness", base.Fitness, weights=(1.0,))
        creator.create("AntsoccerMarketIndividual", list,
                       fitness=creator.AntsoccerMarketFitness)
    Individual = creator.AntsoccerMarketIndividual
    n = MP.N_PARAMS
    seeds = cfg.game_seeds()
    ckpath = Path(checkpoint) if checkpoint else None

    def make(genes, value=None):
        ind = Individual(float(x) for x in genes)
        if value is not None:
            ind.fitness.values = (float(value),)
        return ind

    def evaluate_invalid(evaluator, individuals) -> int:
        todo = [ind for ind in individuals if not ind.fitness.valid]
        tasks = [(list(ind), list(cfg.against), seeds, cfg.length_s) for ind in todo]
        count = [0]

        def done():
            count[0] += 1
            if on_evaluation:
                on_evaluation(count[0], len(tasks))

        for ind, value in zip(todo, evaluator.map(tasks, done)):
            ind.fitness.values = (value,)
        return len(todo)

    resumed_from = None
    with _Evaluator(workers) as evaluator:
        if ckpath is not None and ckpath.exists():
            doc = load_checkpoint(ckpath)
            _check_same_config(doc, cfg, ckpath)
            if len(doc["population"]) != cfg.population or len(doc["fitness"]) != cfg.population \
                    or any(len(g) != n for g in doc["population"]):
                raise FileFormatError(f"{ckpath}: population does not fit the config")
            pop = [make(g, f) for g, f in zip(doc["population"], doc["fitness"])]
            gen = int(doc["generation"])
            best = {"genes": list(map(float, doc["best"]["genes"])),
                    "fitness": float(doc["best"]["fitness"]),
                    "generation": int(doc["best"]["generation"])}
            history = list(doc["history"])
            evaluations = int(doc["evaluations"])
            resumed_from = gen
        else:
            t0 = time.perf_counter()
            start = to_genes(cfg.start)
            with _Seeded(cfg.seed, 0):
                pop = [make(start)] + [
                    make(min(1.0, max(0.0, x + random.gauss(0.0, cfg.init_sigma))) for x in start)
                    for _ in range(cfg.population - 1)]
            evaluations = evaluate_invalid(evaluator, pop)
            gen = 0
            top = _best_of(pop)
            best = {"genes": list(top), "fitness": top.fitness.values[0], "generation": 0}
            history = [_entry(0, pop, evaluations, time.perf_counter() - t0)]
            _save(ckpath, cfg, gen, pop, best, history, evaluations)
            if on_generation:
                on_generation(history[-1])

        while gen < cfg.generations:
            gen += 1
            t0 = time.perf_counter()
            with _Seeded(cfg.seed, gen):
                elites = [make(ind, ind.fitness.values[0])
                          for ind in tools.selBest(pop, cfg.elite)]
                chosen = tools.selTournament(pop, cfg.population - cfg.elite, cfg.tournament)
                kids = [make(ind, ind.fitness.values[0]) for ind in chosen]
                for a in range(0, len(kids) - 1, 2):
                    if random.random() < cfg.cx_prob:
                        tools.cxSimulatedBinaryBounded(kids[a], kids[a + 1], eta=cfg.cx_eta,
                                                       low=0.0, up=1.0)
                        del kids[a].fitness.values, kids[a + 1].fitness.values
                for kid in kids:
                    if random.random() < cfg.mut_prob:
                        tools.mutPolynomialBounded(kid, eta=cfg.mut_eta, low=0.0, up=1.0,
                                                   indpb=min(1.0, 3.0 / n))
                        del kid.fitness.values
            evaluated = evaluate_invalid(evaluator, kids)
            evaluations += evaluated
            pop = elites + kids
            top = _best_of(pop)
            if top.fitness.values[0] > best["fitness"]:
                best = {"genes": list(top), "fitness": top.fitness.values[0], "generation": gen}
            history.append(_entry(gen, pop, evaluated, time.perf_counter() - t0))
            _save(ckpath, cfg, gen, pop, best, history, evaluations)
            if on_generation:
                on_generation(history[-1])
    return TuneResult(to_params(best["genes"]), float(best["fitness"]), int(best["generation"]),
                      history, evaluations, cfg, resumed_from)


def _best_of(pop):
    """The fittest individual, ties to the first."""
    return max(pop, key=lambda ind: ind.fitness.values[0])


def _entry(gen: int, pop, evaluated: int, seconds: float) -> dict:
    fit = [ind.fitness.values[0] for ind in pop]
    return {"generation": gen, "best": max(fit), "mean": sum(fit) / len(fit),
            "evaluated": evaluated, "seconds": round(seconds, 3)}


def _save(path, cfg, gen, pop, best, history, evaluations) -> None:
    if path is None:
        return
    _atomic_write_json(path, {
        "format": CHECKPOINT_FORMAT, "version": CHECKPOINT_VERSION,
        "package_version": __version__, "config": cfg.to_dict(), "generation": gen,
        "population": [list(ind) for ind in pop],
        "fitness": [ind.fitness.values[0] for ind in pop], "best": best,
        "history": history, "evaluations": evaluations})
