"""``antsoccer tournament TEAM...``: every pair of teams, on both sides, seeded games."""

from __future__ import annotations

import csv
import itertools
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
from antsoccer.experiments.ladder import head_to_head
from antsoccer.fileio import check_output_file
from antsoccer.learning.score import score_rate
from antsoccer.match import sized_config
from antsoccer.parallel import default_workers, play_many
from antsoccer.teams.registry import get_team

NAME = "tournament"
HELP = ("play every pair of teams on both sides; print the standings and the "
        "head-to-head table")


def add_arguments(p) -> None:
    p.add_argument("teams", nargs="+", metavar="TEAM", help="two or more registry names")
    p.add_argument("--games", type=limits.games, default=10,
                   help="games per pair and side (default 10)")
    seed_argument(p, "seed of each pairing's first game, 0..2**63-1 (default 0)")
    add_match_arguments(p, default_length=120.0)
    workers_argument(p)
    team_module_argument(p)
    p.add_argument("--out", metavar="FILE", default=None, help="write one CSV row per game")
    p.add_argument("--json", action="store_true", help="print one JSON object")


CSV_COLUMNS = ("west", "east", "seed", "west_goals", "east_goals")


def pair_rows(games: list[dict]) -> list[dict]:
    """One row per ordered pair (team_a West, team_b East)."""
    rows = {}
    for g in games:
        key = (g["west"], g["east"])
        r = rows.setdefault(key, {"team_a": key[0], "team_b": key[1], "games": 0,
                                  "a_goals": 0, "b_goals": 0, "a_wins": 0, "draws": 0,
                                  "b_wins": 0})
        r["games"] += 1
        r["a_goals"] += g["west_goals"]
        r["b_goals"] += g["east_goals"]
        if g["west_goals"] > g["east_goals"]:
            r["a_wins"] += 1
        elif g["west_goals"] < g["east_goals"]:
            r["b_wins"] += 1
        else:
            r["draws"] += 1
    return list(rows.values())


def team_table(games: list[dict], teams: list[str]) -> list[dict]:
    """Per team over all its games: goals for/against, W-D-L, mean score-rate."""
    out = []
    for t in teams:
        gf = ga = w = d = lo = 0
        rates = []
        for g in games:
            if t not in (g["west"], g["east"]) or g["west"] == g["east"]:
                continue
            own, opp = ((g["west_goals"], g["east_goals"]) if g["west"] == t
                        else (g["east_goals"], g["west_goals"]))
            gf, ga = gf + own, ga + opp
            w, d, lo = w + (own > opp), d + (own == opp), lo + (own < opp)
            rates.append(score_rate(own, opp))
        n = w + d + lo
        out.append({"team": t, "games": n, "goals_for": gf, "goals_against": ga, "wins": w,
                    "draws": d, "losses": lo,
                    "mean_score_rate": sum(rates) / n if n else 0.0})
    return sorted(out, key=lambda r: (-(r["wins"] - r["losses"]), -r["mean_score_rate"]))


def head_to_head_lines(h: dict, order: list[str]) -> list[str]:
    """The head-to-head table (docs/teams.md) as text: row team vs column team."""
    def cell(a, b):
        c = h.get(a, {}).get(b)
        if a == b or c is None:
            return "-"
        return f"{c['mean_goal_diff']:+.1f} ({c['wins']}-{c['draws']}-{c['losses']})"

    cells = [[cell(a, b) for b in order] for a in order]
    first = max(len("row vs column"), *(len(t) for t in order)) + 2
    widths = [max(len(order[j]), *(len(row[j]) for row in cells)) + 2
              for j in range(len(order))]
    lines = ["head to head: the row team's mean goal difference per game against the column "
             "team, and its wins-draws-losses",
             "row vs column".ljust(first) + "".join(t.rjust(w) for t, w in zip(order, widths))]
    for a, row in zip(order, cells):
        lines.append(a.ljust(first) + "".join(c.rjust(w) for c, w in zip(row, widths)))
    return lines


def run(args) -> int:
    from antsoccer.teams.user import load_team_modules

    load_user_teams(args)
    teams = [get_team(t).name for t in args.teams]
    if len(set(teams)) < 2:
        raise ConfigError("a tournament needs at least two different teams")
    limits.check_seed_range(args.seed, args.games)
    if args.out:
        check_output_file(args.out, "--out", csv_header=CSV_COLUMNS, make_folder=True)
    cfg = match_config(args)
    jobs = []
    for a, b in itertools.permutations(dict.fromkeys(teams), 2):
        pair_cfg = sized_config(cfg, a, b).to_dict()
        jobs += [(a, b, args.seed + i, pair_cfg) for i in range(args.games)]
    workers = args.workers or default_workers()
    # play the pairs round robin (every pair's first game, then every pair's second, ...):
    # on a first run the workers then compile different pairs side by side instead of all
    # compiling the first pair at once; the results are put back in pair order
    order = sorted(range(len(jobs)), key=lambda k: (k % args.games, k // args.games))
    games: list = [None] * len(jobs)
    with progress(not args.json) as bar:
        task = bar.add_task("tournament", total=len(jobs))
        # workers load the user's team files too (a spawned worker inherits nothing)
        played = play_many([jobs[k] for k in order], workers, load_team_modules,
                           (args.team_module,))
        for k, g in zip(order, played):
            games[k] = g
            bar.advance(task)
    if args.out:
        path = Path(args.out)
        path.parent.mkdir(parents=True, exist_ok=True)
        with path.open("w", newline="") as fh:
            writer = csv.writer(fh)
            writer.writerow(CSV_COLUMNS)
            for g in games:
                writer.writerow([g["west"], g["east"], g["seed"], g["west_goals"],
                                 g["east_goals"]])
    table = team_table(games, list(dict.fromkeys(teams)))
    h2h = head_to_head(games, [r["team"] for r in table])
    if args.json:
        print_json({"length_s": cfg.rules.length_s, "games_per_pair_and_side": args.games,
                    "results": pair_rows(games), "table": table, "head_to_head": h2h})
        return 0
    print(f"{'team':<12}{'games':>6}{'GF':>6}{'GA':>6}{'W':>5}{'D':>5}{'L':>5}"
          f"{'score-rate':>12}")
    for r in table:
        print(f"{r['team']:<12}{r['games']:>6}{r['goals_for']:>6}{r['goals_against']:>6}"
              f"{r['wins']:>5}{r['draws']:>5}{r['losses']:>5}{r['mean_score_rate']:>12.2f}")
    print()
    for line in head_to_head_lines(h2h, [r["team"] for r in table]):
        print(line)
    if args.out:
        print(f"wrote {args.out} ({len(games)} games)")
    return 0
