"""``antsoccer tune market``: tune MarketTeam's parameters with a genetic algorithm.

Fitness is the mean goal difference over seeded games against a panel (every seed on
both sides); evaluations run in ``--workers`` processes; a JSON checkpoint is written
after every generation and the same command resumes from it; the best vector is written
as a MarketTeam parameter file with its provenance.  Needs DEAP (``pip install
"antsoccer[tune]"``).
"""

from __future__ import annotations

import os
import shlex
import time

from antsoccer import limits
from antsoccer.commands.common import print_json
from antsoccer.errors import ConfigError

NAME = "tune"
HELP = "tune MarketTeam's parameters with a genetic algorithm against a panel of teams"


def add_arguments(p) -> None:
    p.add_argument("team", help="the team to tune (only: market)")
    p.add_argument("--against", default="brian,schema,aik", metavar="TEAMS",
                   help="comma-separated panel of opponents (default brian,schema,aik)")
    p.add_argument("--games", type=limits.games, default=2, metavar="N",
                   help="seeds per opponent; each is played on both sides (default 2)")
    p.add_argument("--population", type=limits.bounded_int(2, 10_000, "a population size"),
                   default=16, metavar="P",
                   help="individuals per generation, 2..10,000 (default 16)")
    p.add_argument("--generations", type=limits.bounded_int(1, 100_000, "a number of "
                                                             "generations"),
                   default=10, metavar="G",
                   help="generations after the initial one (default 10)")
    p.add_argument("--seed", type=limits.seed, default=0,
                   help="seed of the run, 0..2**63-1 (default 0)")
    p.add_argument("--workers", type=limits.workers, default=None, metavar="W",
                   help=f"evaluation processes, 1..{limits.max_workers()} (default: the number "
                        "of cores)")
    p.add_argument("--length", type=limits.game_seconds, default=120.0, metavar="SECONDS",
                   help="game length in simulated seconds (default 120)")
    p.add_argument("--start", default=None, metavar="FILE",
                   help="start from this parameter file (default: the hand-set values)")
    p.add_argument("--out", default="market_params.json", metavar="FILE",
                   help="where to write the best parameters (default market_params.json)")
    p.add_argument("--checkpoint", default=None, metavar="FILE",
                   help="checkpoint file: written after every generation, resumed from "
                        "when it exists (default: OUT with .ckpt.json)")
    p.add_argument("--json", action="store_true", help="print a JSON summary at the end")


def command_line(args) -> str:
    """The canonical command of a run (the options that define its result)."""
    parts = ["antsoccer", "tune", "market", "--against", ",".join(args.against_list),
             "--games", str(args.games), "--population", str(args.population),
             "--generations", str(args.generations), "--seed", str(args.seed),
             "--length", f"{args.length:g}"]
    if args.start:
        parts += ["--start", str(args.start)]
    return " ".join(shlex.quote(x) for x in parts)


def checkpoint_path(args) -> str:
    if args.checkpoint:
        return args.checkpoint
    base = args.out[:-5] if args.out.endswith(".json") else args.out
    return base + ".ckpt.json"


def run(args) -> int:
    if args.team.strip().lower() not in ("market", "marketteam"):
        raise ConfigError(f"only MarketTeam can be tuned (team 'market'), got {args.team!r}")
    from antsoccer.experiments import ga
    from antsoccer.teams.market import params as MP

    ga.require_deap()
    args.against_list = limits.names_list(args.against, "--against")
    start = MP.load(args.start) if args.start else MP.HAND_DEFAULTS
    if args.population < 2:
        raise ConfigError(f"--population must be at least 2, got {args.population}")
    cfg = ga.TuneConfig(against=tuple(args.against_list), games=args.games,
                        population=args.population, generations=args.generations,
                        seed=args.seed, length_s=args.length,
                        elite=min(2, args.population - 1), start=tuple(start))
    args.against_list = list(cfg.against)
    workers = args.workers or os.cpu_count() or 1
    ckpt = checkpoint_path(args)
    n_games = len(cfg.against) * cfg.games * 2

    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
    from rich.table import Table

    console = Console(stderr=True)
    quiet = args.json
    progress = Progress(TextColumn("[bold]{task.description}"), BarColumn(),
                        MofNCompleteColumn(), TimeElapsedColumn(), console=console,
                        transient=True, disable=quiet or not console.is_terminal)
    state = {"task": None}
    table = Table(title=f"antsoccer tune market (seed {cfg.seed}, {n_games} games per "
                        f"evaluation, {cfg.length_s:g} s each)")
    for col in ("generation", "best", "mean", "evaluated", "seconds"):
        table.add_column(col, justify="right")

    def on_eval(done, total):
        if state["task"] is None:
            state["task"] = progress.add_task("evaluating", total=total)
        progress.update(state["task"], completed=done, total=total)

    def on_gen(entry):
        if state["task"] is not None:
            progress.remove_task(state["task"])
            state["task"] = None
        table.add_row(str(entry["generation"]), f"{entry['best']:+.3f}",
                      f"{entry['mean']:+.3f}", str(entry["evaluated"]), f"{entry['seconds']:.1f}")
        if not quiet:
            console.print(f"generation {entry['generation']:>3}/{cfg.generations}  best "
                          f"{entry['best']:+.3f}  mean {entry['mean']:+.3f}  "
                          f"({entry['evaluated']} evaluated, {entry['seconds']:.1f} s)")

    if not quiet:
        console.print(f"tune market: {cfg.population} individuals x {cfg.generations} "
                      f"generations, {n_games} games of {cfg.length_s:g} s per evaluation, on "
                      f"{workers} worker(s); checkpoint {ckpt}")
    t0 = time.perf_counter()
    with progress:
        result = ga.run(cfg, workers=workers, checkpoint=ckpt, on_generation=on_gen,
                        on_evaluation=on_eval)
    seconds = time.perf_counter() - t0
    command = command_line(args)
    MP.save(args.out, result.params, result.provenance(command))
    if args.json:
        print_json({"out": args.out, "checkpoint": ckpt, "command": command,
                    "fitness": result.fitness, "best_generation": result.generation,
                    "evaluations": result.evaluations, "resumed_from": result.resumed_from,
                    "seconds": round(seconds, 2), "history": result.history,
                    "params": MP.to_dict(result.params)})
    else:
        if result.resumed_from is not None:
            console.print(f"resumed from {ckpt} after generation {result.resumed_from}")
        console.print(table)
        print(f"best fitness {result.fitness:+.3f} (mean goal difference per game, found in "
              f"generation {result.generation}); {result.evaluations} evaluations, "
              f"{seconds:.1f} s; wrote {args.out}")
    return 0
