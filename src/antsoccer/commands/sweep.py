"""``antsoccer sweep --param K=0.3,0.5 --param HS=1,10 ...``: the hyper-parameter study."""

from __future__ import annotations

import shlex
import sys

from antsoccer import limits
from antsoccer.commands.common import progress, workers_argument
from antsoccer.errors import ConfigError
from antsoccer.parallel import default_workers
from antsoccer.teams.registry import get_team

NAME = "sweep"
HELP = ("the paper's hyper-parameter study: every combination of the given values times "
        "seeds, a table and plots that test the paper's findings")


def add_arguments(p) -> None:
    p.add_argument("--param", action="append", required=True, metavar="NAME=V1,V2,...",
                   help="a learner parameter and its values (K, HS, GD, I, D, alpha, ...), "
                        "e.g. K=0.3,0.5,0.7; repeat for several: every combination is run")
    p.add_argument("--seeds", type=limits.seeds, default=2,
                   help="seeds per combination (default 2)")
    p.add_argument("--games", type=limits.games, default=300, metavar="N",
                   help="games per stage (default 300, the paper's)")
    p.add_argument("--length", type=limits.game_seconds, default=120.0, metavar="SECONDS",
                   help="game length in simulated seconds (default 120, the paper's)")
    p.add_argument("--opponents", default="empty,null,brian",
                   help="the stages, comma separated (default: empty,null,brian, the paper's "
                        "three teams)")
    workers_argument(p)
    p.add_argument("--executor", choices=("local", "ray"), default="local",
                   help="local process pool (default) or a Ray cluster")
    p.add_argument("--address", default=None,
                   help="Ray cluster address (with --executor ray; default: start Ray here)")
    p.add_argument("--out", default="runs/sweep", metavar="DIR",
                   help="run directory (default runs/sweep); a run there with the same "
                        "options is resumed")


def run(args) -> int:
    from antsoccer.experiments.sweep import SweepConfig, parse_param
    from antsoccer.experiments.sweep import run as run_sweep

    params = [parse_param(p) for p in args.param]
    names = [n for n, _ in params]
    if len(set(names)) != len(names):
        raise ConfigError(f"a parameter is given twice: {', '.join(names)}")
    opponents = tuple(get_team(o).name for o in limits.names_list(args.opponents, "--opponents"))
    cfg = SweepConfig(params=tuple((n, tuple(v)) for n, v in params), seeds=args.seeds,
                      games_per_stage=args.games, length_s=args.length, opponents=opponents)
    from antsoccer.commands.reproduce import InterruptReport
    from antsoccer.fileio import claim_run_dir
    from antsoccer.notice import say

    claim_run_dir(args.out)  # refuses a file or a folder of the user's own before any work
    total = sum(spec.total_games for _, _, spec in cfg.units())
    command = "antsoccer " + " ".join(shlex.quote(a) for a in sys.argv[1:])
    workers = args.workers or default_workers()
    say(f"sweep: {len(cfg.combos())} combinations x {cfg.seeds} seeds, stages "
        f"{', '.join(cfg.opponents)} of {cfg.games_per_stage} games: {total:,} games on "
        f"{workers} worker(s), into {args.out}")
    with InterruptReport(args.out), progress() as bar:
        task = bar.add_task(f"sweep {len(cfg.combos())} combinations", total=total)

        def on_progress(combo, seed, rows):
            bar.advance(task, len(rows))
            bar.update(task, description=f"{combo} seed {seed}")

        path = run_sweep(cfg, args.out, workers, args.executor, args.address, command,
                         on_progress)
    print(f"wrote {path}, {args.out}/sweep.png and {args.out}/results.sqlite")
    print(path.read_text().split("## Every combination")[0].strip())
    return 0
