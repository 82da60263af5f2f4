"""``antsoccer reproduce``: the paper's curriculum, Figure 5 and the report."""

from __future__ import annotations

import shlex
import sys
from pathlib import Path

from antsoccer import limits
from antsoccer.commands.common import progress, workers_argument
from antsoccer.experiments.curriculum import PAPER_STAGES
from antsoccer.parallel import default_workers
from antsoccer.teams.registry import get_team

NAME = "reproduce"
HELP = ("the paper's experiment: empty field -> NullTeam -> BrianTeam -> MarketTeam, one "
        "experience table carried through, N seeds in parallel; Figure 5 and a report")


def add_arguments(p) -> None:
    p.add_argument("--quick", action="store_true",
                   help="a smaller run (4 seeds x 150 games per stage) with every output")
    p.add_argument("--seeds", type=limits.seeds, default=None,
                   help=f"independent seeds, 1..{limits.MAX_SEEDS} (default 8; 4 with --quick)")
    p.add_argument("--games", type=limits.games, default=None, metavar="N",
                   help="games per stage, every stage (default: 300, the paper's, with 1,500 "
                        "against BrianTeam; 150 with --quick); --games 300 is the paper's "
                        "budget")
    p.add_argument("--brian-games", type=limits.games, default=None, metavar="N",
                   help="games of the BrianTeam stage (overrides --games for it)")
    p.add_argument("--length", type=limits.game_seconds, default=120.0, metavar="SECONDS",
                   help=f"game length, at most {limits.MAX_GAME_SECONDS:g} (default 120, the "
                        "paper's)")
    p.add_argument("--opponents", default=",".join(o for o, _ in PAPER_STAGES),
                   help="the curriculum's stages, comma separated (default: the paper's)")
    p.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                   help="change a learner parameter (K, GD, HS, I, D, alpha, ...); repeatable")
    workers_argument(p)
    p.add_argument("--executor", choices=("local", "ray"), default="local",
                   help="local process pool (default) or a Ray cluster")
    p.add_argument("--address", default=None, help="Ray cluster address (with --executor ray)")
    p.add_argument("--out", default=None, metavar="DIR",
                   help="run directory (default runs/paper or runs/quick)")


def config_from(args):
    from antsoccer.experiments.reproduce import ReproduceConfig
    from antsoccer.learning.config import LearnerConfig

    opponents = tuple(get_team(o).name for o in limits.names_list(args.opponents, "--opponents"))
    LearnerConfig().with_params(args.param)  # validate now: a clear error before any work
    base = ReproduceConfig.quick() if args.quick else ReproduceConfig.default()
    brian = args.brian_games or (None if args.games else base.brian_games)
    return ReproduceConfig(seeds=args.seeds or base.seeds,
                           games_per_stage=args.games or base.games_per_stage,
                           length_s=args.length, learner=tuple(args.param),
                           opponents=opponents or base.opponents, eval_games=base.eval_games,
                           unseen_games=base.unseen_games, brian_games=brian)


class InterruptReport:
    """Ctrl-C: one line saying what is kept and how to go on, then exit code 130.  A full
    disk (or a file-size limit): one line naming the file, saying what is kept and how to
    go on, then exit code 2."""

    def __init__(self, out: str):
        self.out = out

    def __enter__(self):
        return self

    def __exit__(self, kind, exc, tb):
        from antsoccer.errors import DiskFullError, Interrupted

        db = f"{self.out}/results.sqlite"
        if kind is KeyboardInterrupt:
            raise Interrupted(f"interrupted; the games played so far are saved in {db}: run "
                              "the same command again to resume") from None
        if isinstance(exc, DiskFullError):
            where = "" if Path(exc.path) == Path(db) else f" in {db}"
            raise exc.with_hint(f"the games stored so far are kept{where}: free some space "
                                "(or raise the limit) and run the same command again to "
                                "resume") from None
        return False


def run(args) -> int:
    from antsoccer.experiments import reproduce
    from antsoccer.fileio import claim_run_dir
    from antsoccer.notice import say

    cfg = config_from(args)
    out = args.out or ("runs/quick" if args.quick else "runs/paper")
    claim_run_dir(out)  # refuses a file or a folder of the user's own before any work
    total = sum(spec.total_games for _, _, spec in cfg.units())
    command = "antsoccer " + " ".join(shlex.quote(a) for a in sys.argv[1:])
    workers = args.workers or default_workers()
    say(f"reproduce: {cfg.seeds} seeds x {len(cfg.opponents)} stages "
        f"({', '.join(f'{o} {cfg.stage_games(o)}' for o in cfg.opponents)} games) of "
        f"{cfg.length_s:g} s, "
        f"{total:,} games in all on {workers} worker(s), into {out}")
    with InterruptReport(out), progress() as bar:
        task = bar.add_task(f"reproduce -> {out}", total=total)
        done_units = set()

        def on_progress(combo, seed, rows):
            last = rows[-1]
            bar.advance(task, len(rows))
            bar.update(task, description=f"{combo} seed {seed}: {last['opponent']} game "
                                         f"{last['game'] + 1}")
            done_units.add((combo, seed))

        from antsoccer.experiments.store import ResultsStore

        # count the games already stored (a resumed run)
        try:
            with ResultsStore(f"{out}/results.sqlite", cfg.to_dict()) as st:
                bar.advance(task, len(st.games()))
        except FileNotFoundError:
            pass
        summary = reproduce.run(cfg, out, workers, args.executor, args.address, command,
                                on_progress)
    print(f"wrote {out}/results.sqlite, figure5.png, figure5.svg, formation.png, report.md, "
          f"summary.json, {len(summary['recordings'])} recorded games in recordings/ "
          f"({summary['wall_time_s']:.1f} s; `antsoccer view {out}` plays them)")
    for st in summary["stages"]:
        first = [s["first30_mean_score_rate"] for s in st["seeds"]]
        last = [s["last30_mean_score_rate"] for s in st["seeds"]]
        if first:
            k = min(s["head"] for s in st["seeds"])
            n = len(first)
            print(f"  {st['opponent']:<10} score-rate first {k} games "
                  f"{sum(first) / n:+.2f}  last {k} games {sum(last) / n:+.2f}  "
                  f"({n} seed{'s' if n != 1 else ''})")
    box, fresh = summary["packaged_vs_brian"], summary["fresh_vs_brian"]
    if box["games"]:
        print(f"  frozen v BrianTeam on {box['games']} evaluation games: the trained team in "
              f"the box (braitenberg) {box['mean_score_rate']:+.2f}, this run's tables "
              f"{fresh['mean_score_rate']:+.2f}")
    if summary["unseen"]:
        better = sum(u["tables"] >= u["always_attack"] for u in summary["unseen"])
        print(f"  against the {len(summary['unseen'])} teams it never trained on, the tables "
              f"score at least what everyone-always-attacks scores against {better} of them "
              "(report.md)")
    if cfg.resolves_goals:
        for g in summary["goals"]:
            print(f"  goal {g['claim']}: {g['holds']}")
    else:
        print(f"  the learning goals are measured in report.md but not judged at this size "
              f"({cfg.seeds} seeds x {cfg.games_per_stage} games a stage); `antsoccer "
              f"reproduce` (8 seeds, 300 games a stage and 1,500 against BrianTeam, about 5 "
              f"minutes on 2 cores) resolves them")
    return 0
