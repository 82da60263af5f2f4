"""``antsoccer replay-teambots LOG --seed S``: replay an original TeamBots game.

Three modes: the logged commands through our physics (default); our teams deciding on
the logged state of every tick (``--teams W E --decisions``); our teams playing the
whole game from the seed (``--teams W E --closed-loop``).
"""

from __future__ import annotations

from antsoccer.commands.common import print_json
from antsoccer.errors import ConfigError
from antsoccer.sim.replay import replay_physics
from antsoccer.teams.registry import get_team

NAME = "replay-teambots"
HELP = ("replay a game recorded in the original TeamBots through our physics (and teams) "
        "and report where it leaves the original")


def add_arguments(p) -> None:
    p.add_argument("log", help="a TeamBots log (see shared/data/teambots/README.md)")
    p.add_argument("--seed", type=int, required=True, help="the original game's seed")
    p.add_argument("--teams", nargs=2, metavar=("WEST", "EAST"), default=None,
                   help="our teams for the two sides (for --decisions / --closed-loop)")
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--decisions", action="store_true",
                      help="give each team the logged state of every tick; count commands "
                           "that differ from the logged ones")
    mode.add_argument("--closed-loop", action="store_true",
                      help="play the two teams from the seed; compare with the logged game")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def _verdict(first) -> str:
    return ("identical to the original in every value of every tick" if first is None
            else f"first divergent tick {first}")


def run(args) -> int:
    if (args.decisions or args.closed_loop) and not args.teams:
        raise ConfigError("--decisions and --closed-loop need --teams WEST EAST")
    if args.teams:
        west, east = (get_team(t).name for t in args.teams)
    from antsoccer.match import COLD_COMPILE_HINT
    from antsoccer.notice import CompileNotice
    from antsoccer.sim.teambots_log import read_log

    log = read_log(args.log)  # a bad log is refused before the notice below
    # an empty numba cache compiles the physics (and the teams): say so, only then (a warm
    # cache loads in a second and says nothing, however slow the machine)
    with CompileNotice(f"compiling the physics to replay {args.log} (first run only, "
                       f"{COLD_COMPILE_HINT}; later runs load it from the cache)"):
        return _run(args, log, west if args.teams else None, east if args.teams else None)


def _run(args, log, west, east) -> int:
    if args.decisions:
        from antsoccer.verify import replay_decisions

        rep = replay_decisions(log, args.seed, west, east)
        out = {
            "log": rep.log, "seed": rep.seed, "teams": [west, east],
            "ticks_compared": rep.ticks_compared,
            "first_divergent_tick": rep.first_divergent_tick,
            "max_position_error": rep.max_position_error,
            "decisions_compared": rep.decisions_compared,
            "decision_mismatches": rep.decision_mismatches,
            "by_side": rep.by_side,
        }
        if args.json:
            print_json(out)
        else:
            m = rep.decision_mismatches
            print(f"{rep.log}: {rep.decisions_compared} robot-ticks compared for {west} vs "
                  f"{east}; mismatches: heading {m['heading']}, speed {m['speed']}, "
                  f"kick {m['kick']}")
        return 0
    if args.closed_loop:
        from antsoccer.verify import replay_closed_loop

        report = replay_closed_loop(log, args.seed, west, east)
    else:
        report = replay_physics(log, args.seed)
    if args.json:
        out = report.to_dict()
        if args.teams:
            out["teams"] = [west, east]
        print_json(out)
        return 0
    print(f"{report.log}: {report.ticks_compared} ticks compared; "
          f"{_verdict(report.first_divergent_tick)}; "
          f"max position error {report.max_position_error:.3g} m; "
          f"final score {report.final_score[0]}-{report.final_score[1]} "
          f"(logged {report.logged_final_score[0]}-{report.logged_final_score[1]})")
    return 0
