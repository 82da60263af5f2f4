"""``antsoccer replay-teambots LOG --seed S``: replay an original TeamBots game."""

from __future__ import annotations

from antsoccer.commands.common import print_json
from antsoccer.sim.replay import replay_physics

NAME = "replay-teambots"
HELP = ("replay a game recorded in the original TeamBots through our physics and report "
        "the first divergent tick")


def add_arguments(p) -> None:
    p.add_argument("log", help="a TeamBots log (see shared/data/teambots/README.md)")
    p.add_argument("--seed", type=int, required=True, help="the original game's seed")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def run(args) -> int:
    report = replay_physics(args.log, args.seed)
    if args.json:
        print_json(report.to_dict())
        return 0
    first = report.first_divergent_tick
    print(f"{report.log}: {report.ticks_compared} ticks compared; "
          + ("identical to the original in every value of every tick" if first is None
             else f"first divergent tick {first}")
          + f"; max position error {report.max_position_error:.3g} m; "
          f"kick mismatches {report.kick_mismatches}; "
          f"final score {report.final_score[0]}-{report.final_score[1]} "
          f"(logged {report.logged_final_score[0]}-{report.logged_final_score[1]})")
    return 0
