"""``antsoccer sweep --param K=0.3,0.5 --param HS=1,10 ...``: the hyper-parameter study."""

from __future__ import annotations

import shlex
import sys

from antsoccer.commands.common import positive_float, positive_int, progress
from antsoccer.errors import ConfigError
from antsoccer.parallel import default_workers
from antsoccer.teams.registry import get_team

NAME = "sweep"
HELP = ("the paper's hyper-parameter study: every combination of the given values times "
        "seeds, a table and plots that test the paper's findings")


def add_arguments(p) -> None:
    p.add_argument("--param", action="append", required=True, metavar="NAME=V1,V2,...",
                   help="a learner parameter and its values (K, HS, GD, I, D, alpha, ...); "
                        "repeat for several")
    p.add_argument("--seeds", type=positive_int, default=2, help="seeds per combination")
    p.add_argument("--games", type=positive_int, default=300,
                   help="games per stage (default 300, the paper's)")
    p.add_argument("--length", type=positive_float, default=120.0, metavar="SECONDS")
    p.add_argument("--opponents", default="empty,null,brian",
                   help="the stages, comma separated (default: the paper's three teams)")
    p.add_argument("--workers", type=positive_int, default=None)
    p.add_argument("--executor", choices=("local", "ray"), default="local")
    p.add_argument("--address", default=None, help="Ray cluster address")
    p.add_argument("--out", default="runs/sweep", metavar="DIR")


def run(args) -> int:
    from antsoccer.experiments.sweep import SweepConfig, parse_param
    from antsoccer.experiments.sweep import run as run_sweep

    params = [parse_param(p) for p in args.param]
    names = [n for n, _ in params]
    if len(set(names)) != len(names):
        raise ConfigError(f"a parameter is given twice: {', '.join(names)}")
    opponents = tuple(get_team(o.strip()).name for o in args.opponents.split(",") if o.strip())
    cfg = SweepConfig(params=tuple((n, tuple(v)) for n, v in params), seeds=args.seeds,
                      games_per_stage=args.games, length_s=args.length, opponents=opponents)
    total = sum(spec.total_games for _, _, spec in cfg.units())
    command = "antsoccer " + " ".join(shlex.quote(a) for a in sys.argv[1:])
    with progress() as bar:
        task = bar.add_task(f"sweep {len(cfg.combos())} combinations", total=total)

        def on_progress(combo, seed, rows):
            bar.advance(task, len(rows))
            bar.update(task, description=f"{combo} seed {seed}")

        path = run_sweep(cfg, args.out, args.workers or default_workers(), args.executor,
                         args.address, command, on_progress)
    print(f"wrote {path}, {args.out}/sweep.png and {args.out}/results.sqlite")
    print(path.read_text().split("## Every combination")[0].strip())
    return 0
