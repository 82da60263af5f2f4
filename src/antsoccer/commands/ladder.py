"""``antsoccer ladder``: every team against every other on both sides, rated.

A seeded round robin stored in ``OUT/results.sqlite`` as it is played (run the same
command again to resume), a Bradley-Terry rating with bootstrap intervals (see
:mod:`antsoccer.experiments.ladder`), printed as a ranked table and a head-to-head
matrix, and drawn as ``OUT/ladder.png``; ``OUT/ladder.json`` holds the same as --json.
"""

from __future__ import annotations

import shlex
import sys
import time
from pathlib import Path

from antsoccer import limits
from antsoccer.commands.common import (
    add_match_arguments,
    load_user_teams,
    match_config,
    print_json,
    progress,
    seed_argument,
    team_module_argument,
    workers_argument,
)
from antsoccer.errors import ConfigError

NAME = "ladder"
HELP = ("the TeamBots ladder: a seeded round robin on both sides over any set of teams "
        "(default: every built-in team), rated (Bradley-Terry, bootstrap intervals), stored "
        "and resumable")

resamples = limits.bounded_int(0, 100_000, "a number of bootstrap resamples")


def add_arguments(p) -> None:
    p.add_argument("--teams", default=None, metavar="T1,T2,...",
                   help="comma-separated registry names (default: every built-in team with "
                        "robots, each kernel once: the twenty TeamBots teams, null, market "
                        "and braitenberg)")
    p.add_argument("--games", type=limits.games, default=20, metavar="N",
                   help="games per pair, half with each team as West (even; default 20)")
    seed_argument(p, "the ladder's seed: every game's seed derives from it (default 0)")
    add_match_arguments(p, default_length=600.0)
    workers_argument(p)
    p.add_argument("--executor", choices=("local", "ray"), default="local",
                   help="local process pool (default) or a Ray cluster")
    p.add_argument("--address", default=None, help="Ray cluster address (with --executor ray)")
    team_module_argument(p)
    p.add_argument("--bootstrap", type=resamples, default=None, metavar="N",
                   help="bootstrap resamples of the rating's intervals (default 1000)")
    p.add_argument("--out", default="runs/ladder", metavar="DIR",
                   help="run directory (default runs/ladder); the same command there resumes")
    p.add_argument("--json", action="store_true", help="print the ladder as one JSON object")


def config_from(args):
    from antsoccer.experiments.ladder import LadderConfig, default_teams
    from antsoccer.teams.registry import get_team

    names = (limits.names_list(args.teams, "--teams") if args.teams is not None
             else default_teams())
    teams = []
    for t in names:
        spec = get_team(t)  # an unknown name: one line listing the known ones
        if spec.robots == 0:
            raise ConfigError(f"--teams: {spec.name!r} fields no robots and cannot be rated")
        teams.append(spec.name)
    teams = tuple(sorted(set(teams)))
    if len(teams) < 2:
        raise ConfigError("a ladder needs at least two different teams")
    return LadderConfig(teams=teams, games=args.games, seed=args.seed,
                        match=match_config(args))


def run(args) -> int:
    from antsoccer.commands.reproduce import InterruptReport
    from antsoccer.experiments import ladder
    from antsoccer.experiments.runner import make_executor
    from antsoccer.experiments.store import ResultsStore
    from antsoccer.fileio import atomic_write, claim_run_dir
    from antsoccer.notice import say
    from antsoccer.parallel import default_workers

    load_user_teams(args)
    cfg = config_from(args)
    modules = tuple(_absolute_module(m) for m in args.team_module)
    out = claim_run_dir(args.out)
    workers = args.workers or default_workers()
    command = "antsoccer " + " ".join(shlex.quote(a) for a in sys.argv[1:])
    t0 = time.perf_counter()
    with ResultsStore(out / "results.sqlite", cfg.to_dict(), command) as store:
        stored = len(store.stored_pair_games())
        if not args.json:
            say(f"ladder: {len(cfg.teams)} teams, {cfg.games} games per pair of "
                f"{cfg.match.rules.length_s:g} s ({cfg.total_games:,} games, {stored:,} "
                f"stored) on {workers} {args.executor} worker(s), into {out}")
        with InterruptReport(str(out)), progress(not args.json) as bar:
            task = bar.add_task(f"ladder -> {out}", total=cfg.total_games, completed=stored)

            def on_progress(rows):
                bar.advance(task, len(rows))
                bar.update(task, description=f"{rows[-1]['west']} v {rows[-1]['east']}")

            ex = make_executor(args.executor, workers, args.address, inline=True)
            played = ladder.run(cfg, store, ex, modules, on_progress)
        wall = time.perf_counter() - t0
        games = store.pair_games()
    n_boot = ladder.BOOTSTRAP_RESAMPLES if args.bootstrap is None else args.bootstrap
    ratings = ladder.rate(games, list(cfg.teams), n_boot, cfg.seed)
    result = ladder.summary(cfg, ratings, games)
    result.update({"bootstrap_resamples": n_boot, "played_now": played,
                   "wall_time_s": round(wall, 1), "command": command})
    import json

    atomic_write(out / "ladder.json", lambda fh: fh.write(json.dumps(result, indent=2) + "\n"),
                 binary=False)
    title = (f"antsoccer ladder: {len(cfg.teams)} teams, {cfg.games} games per pair (both "
             f"sides) of {cfg.match.rules.length_s:g} s, seed {cfg.seed}: {len(games):,} games")
    ladder.draw(ratings, games, out / "ladder.png", title)
    if args.json:
        print_json(result)
        return 0
    for line in ladder.table_lines(ratings):
        print(line)
    print()
    for line in ladder.matrix_lines(games, [r.team for r in ratings]):
        print(line)
    print(f"\nrating: Bradley-Terry on wins, draws (half a win) and losses, Elo scale, mean 0; "
          f"95% intervals from {n_boot} bootstrap resamples of each pair's games")
    print(f"wrote {out}/results.sqlite, ladder.png, ladder.json ({played:,} games played now "
          f"in {wall:.1f} s)")
    return 0


def _absolute_module(text: str) -> str:
    """FILE.py[:Class] with FILE made absolute (workers may start elsewhere)."""
    file, sep, cls = text.rpartition(":") if ":" in text else (text, "", "")
    return str(Path(file).resolve()) + sep + cls
