"""``antsoccer train``: play games in sequence with one experience table carried through.

Game i uses seed S+i.  Prints the paper's score-rate (Eq. 1) of every game and, every 10
games, the mean of the last 10 and the running mean; saves the table at the end.  Ctrl-C
saves the table and reports the games done so far.  ``--table FILE`` is loaded first when
it exists (its config is used unless ``--config`` is given; ``--param`` applies on top).
"""

from __future__ import annotations

from pathlib import Path

from antsoccer import limits
from antsoccer.commands.common import (
    add_match_arguments,
    match_config,
    print_json,
    progress,
    seed_argument,
)
from antsoccer.errors import ConfigError
from antsoccer.learning.config import LearnerConfig
from antsoccer.learning.score import score_rate
from antsoccer.learning.table import ExperienceTable
from antsoccer.match import sized_config
from antsoccer.teams.braitenberg import LearningTeam
from antsoccer.teams.registry import get_team
from antsoccer.training import play_game

NAME = "train"
HELP = "train the learning team (braitenberg) against a team, carrying one table through"


def add_arguments(p) -> None:
    p.add_argument("--against", required=True, metavar="TEAM",
                   help="opponent (registry name, e.g. empty, null, brian)")
    p.add_argument("--games", type=limits.games, default=10, help="games to play (default 10)")
    seed_argument(p, "seed of the first game, 0..2**63-1; game i uses seed+i (default 0)")
    p.add_argument("--table", required=True, metavar="FILE",
                   help="experience table (JSON): loaded first if it exists, saved at the end")
    p.add_argument("--config", metavar="FILE", default=None,
                   help="learner config (JSON object of LearnerConfig fields)")
    p.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                   help="override one learner parameter, e.g. K=0.7, GD=3x3, HS=10, alpha=0.1 "
                        "(repeatable)")
    p.add_argument("--freeze", action="store_true",
                   help="play without learning (greedy, the table file is left untouched)")
    p.add_argument("--side", choices=("west", "east"), default="west",
                   help="side of the learning team (default west)")
    add_match_arguments(p)
    p.add_argument("--json", action="store_true", help="print one JSON object instead of text")


def _learner_config(args, table: ExperienceTable | None) -> LearnerConfig:
    if args.config:
        config = LearnerConfig.from_json_file(args.config)
    elif table is not None:
        config = table.config
    else:
        config = LearnerConfig()
    return config.with_params(args.param)


def _can_create(path: Path) -> bool:
    import os

    folder = path.parent if str(path.parent) else Path(".")
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent  # save() creates missing folders under the first existing one
    return folder.is_dir() and os.access(folder, os.W_OK)


def run(args) -> int:
    opponent = get_team(args.against)
    limits.check_seed_range(args.seed, args.games)
    path = Path(args.table)
    if path.is_dir():
        raise ConfigError(f"--table {path} is a directory; give a table file (JSON)")
    # an existing file must be a table (load refuses anything else before any game), and
    # a new one must be writable: found out now, not after the games
    existing = ExperienceTable.load(path) if path.exists() else None
    if not args.freeze and not (path.exists() or _can_create(path)):
        raise ConfigError(f"--table {path}: cannot create a file there (missing or "
                          "unwritable folder)")
    config = _learner_config(args, existing)
    team = LearningTeam(config, existing, freeze=args.freeze)
    learner, other = ("braitenberg", opponent.name)
    pair = (learner, other) if args.side == "west" else (other, learner)
    mcfg = sized_config(match_config(args), *pair)
    games: list[dict] = []
    interrupted = False
    say = None
    try:
        with progress(not args.json) as bar:
            task = bar.add_task(f"training vs {opponent.name}", total=args.games)

            def say(line: str) -> None:
                bar.console.print(line) if bar.live.is_started else print(line, flush=True)

            for i in range(args.games):
                seed = args.seed + i
                result = play_game(team, opponent.name, seed=seed, side=args.side, config=mcfg)
                own, opp = ((result.west_goals, result.east_goals) if args.side == "west"
                            else (result.east_goals, result.west_goals))
                rate = float(score_rate(own, opp))
                games.append({"game": i + 1, "seed": seed, "own_goals": own,
                              "opp_goals": opp, "score_rate": rate})
                if not args.json:
                    say(f"game {i + 1:>4}  seed {seed:>6}  {own} - {opp}  "
                        f"score-rate {rate:+.3f}")
                    if (i + 1) % 10 == 0:
                        last = [g["score_rate"] for g in games[-10:]]
                        every = [g["score_rate"] for g in games]
                        say(f"after {i + 1} games: mean score-rate of the last 10 "
                            f"{sum(last) / 10:+.3f}, running mean {sum(every) / len(every):+.3f}")
                bar.advance(task)
    except KeyboardInterrupt:
        interrupted = True
    saved = None
    if not args.freeze:
        saved = team.save(path)
    summary = {
        "against": opponent.name,
        "side": args.side,
        "table": str(path),
        "saved": saved is not None,
        "interrupted": interrupted,
        "games_played_total": team.games_played,
        "mean_score_rate": (sum(g["score_rate"] for g in games) / len(games)) if games else 0.0,
        "games": games,
    }
    if args.json:
        print_json(summary)
    else:
        what = "interrupted after" if interrupted else "played"
        print(f"{what} {len(games)} games vs {opponent.name}: mean score-rate "
              f"{summary['mean_score_rate']:+.3f}; "
              + (f"table saved to {path} ({team.games_played} games in total)" if saved
                 else "table not saved (--freeze)"))
    return 130 if interrupted else 0
