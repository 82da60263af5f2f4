"""``antsoccer play WEST EAST``: play seeded games and print their scores and a summary."""

from __future__ import annotations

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
)
from antsoccer.errors import ConfigError
from antsoccer.fileio import check_output_file
from antsoccer.learning.table import ExperienceTable
from antsoccer.match import Game, sized_config
from antsoccer.teams.braitenberg import frozen_team
from antsoccer.teams.dispatch import BRAITENBERG
from antsoccer.teams.registry import get_team

NAME = "play"
HELP = "play seeded games between two teams and print the scores"


def add_arguments(p) -> None:
    p.add_argument("west", help="West team (registry name, see `antsoccer teams`)")
    p.add_argument("east", help="East team")
    p.add_argument("--games", type=limits.games, default=1,
                   help=f"number of games, 1..{limits.MAX_GAMES:,} (default 1)")
    seed_argument(p, "seed of the first game, 0..2**63-1; game i uses seed+i (default 0)")
    add_match_arguments(p)
    team_module_argument(p)
    p.add_argument("--table", metavar="FILE", default=None,
                   help="the learning team (braitenberg) plays this experience table, frozen "
                        "and greedy, instead of the packaged one")
    p.add_argument("--record", metavar="FILE", default=None,
                   help="record the game to FILE (.npz); with several games, FILE-<i>.npz")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of text")


def learner_table(path, west, east) -> ExperienceTable | None:
    """The --table file, read and checked before any game (None without --table)."""
    if path is None:
        return None
    if BRAITENBERG not in (west.team_id, east.team_id):
        raise ConfigError(f"--table is for the learning team (braitenberg); neither "
                          f"{west.name} nor {east.name} plays a table")
    return ExperienceTable.load(path)


def record_path(base: str, i: int, n: int) -> Path:
    p = Path(base)
    if p.suffix != ".npz":
        p = p.with_name(p.name + ".npz")
    return p if n == 1 else p.with_name(f"{p.stem}-{i}{p.suffix}")


def summarize(games: list[dict]) -> dict:
    n = len(games)
    w = sum(g["west_goals"] > g["east_goals"] for g in games)
    e = sum(g["west_goals"] < g["east_goals"] for g in games)
    return {
        "games": n,
        "west_mean_goals": sum(g["west_goals"] for g in games) / n,
        "east_mean_goals": sum(g["east_goals"] for g in games) / n,
        "west_wins": w,
        "draws": n - w - e,
        "east_wins": e,
    }


def run(args) -> int:
    load_user_teams(args)
    west, east = get_team(args.west), get_team(args.east)
    limits.check_seed_range(args.seed, args.games)
    cfg = sized_config(match_config(args), west.name, east.name)
    if args.record:  # refuse a foreign file before playing anything
        for i in range(args.games):
            check_output_file(record_path(args.record, i, args.games), "--record",
                              make_folder=True)
    table = learner_table(args.table, west, east)
    # one frozen team per side that plays the table (its memory is reset every game)
    frozen = {s: frozen_team(table) for s, spec in enumerate((west, east))
              if table is not None and spec.team_id == BRAITENBERG}
    games = []
    with progress(not args.json and args.games > 1) as bar:
        task = bar.add_task(f"{west.name} vs {east.name}", total=args.games)
        for i in range(args.games):
            seed = args.seed + i
            memories = tuple(frozen[s].memory(cfg, s, seed) if s in frozen else None
                             for s in (0, 1))
            result = Game(west.name, east.name, seed, cfg, memories=memories).run(
                record=bool(args.record))
            if args.record:
                path = result.recording.save(record_path(args.record, i, args.games))
            games.append(result.to_dict())
            if not args.json:
                line = (f"game {i + 1:>4}  seed {seed:>6}  {west.name} {result.west_goals} - "
                        f"{result.east_goals} {east.name}")
                if args.record:
                    line += f"  recorded {path}"
                bar.console.print(line) if bar.live.is_started else print(line)
            bar.advance(task)
    summary = summarize(games)
    if args.json:
        print_json({"west": west.name, "east": east.name, "length_s": cfg.rules.length_s,
                    "games": games, "summary": summary})
    else:
        print(f"{summary['games']} games: mean goals {west.name} "
              f"{summary['west_mean_goals']:.2f} - {summary['east_mean_goals']:.2f} {east.name}; "
              f"{west.name} won {summary['west_wins']}, drew {summary['draws']}, "
              f"lost {summary['east_wins']}")
    return 0
