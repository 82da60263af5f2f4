"""``antsoccer bench``: measured simulation speed and start-up time on this machine."""

from __future__ import annotations

import platform

from antsoccer.commands.common import positive_float, print_json

NAME = "bench"
HELP = ("measure simulated seconds per wall second (one core) of two-minute games, "
        "against the pure-Python reference in the same process, and start-up times")


def add_arguments(p) -> None:
    p.add_argument("--seconds", type=positive_float, default=1.0,
                   help="minimum wall time per case (default 1)")
    p.add_argument("--no-startup", action="store_true",
                   help="skip the cold/warm start measurements (fresh processes)")
    p.add_argument("--breakdown", action="store_true",
                   help="also time the physics and each team's decision apart (us per tick)")
    p.add_argument("--ladder", action="store_true",
                   help="also each TeamBots ladder team v BrianTeam in 600-s games (sim s per "
                        "second of thread CPU; the goal is 8,000)")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def run(args) -> int:
    import sys

    from antsoccer.bench import run_bench

    def note(msg):
        if not args.json:
            print(f"  measuring {msg} ...", file=sys.stderr)

    result = run_bench(args.seconds, startup=not args.no_startup, progress=note,
                       breakdown=args.breakdown, ladder=args.ladder)
    result["machine"] = {"python": platform.python_version(), "cpu": platform.processor()
                         or platform.machine()}
    if args.json:
        print_json(result)
        return 0
    ref = result["reference"]["sim_seconds_per_wall_second"]
    print(f"{'case':<24}{'sim s / wall s':>16}{'2-min games/s':>15}{'x reference':>13}"
          f"{'x original':>12}")
    for c in result["cases"]:
        orig = c["original_java_sim_seconds_per_wall_second"]
        ratio = f"{c['sim_seconds_per_wall_second'] / orig:.1f}" if orig else "-"
        print(f"{c['west'] + ' vs ' + c['east']:<24}{c['sim_seconds_per_wall_second']:>16,.0f}"
              f"{c['games_per_second']:>15.1f}{c['ratio_to_reference']:>13,.0f}{ratio:>12}")
    print(f"reference (pure Python) gotoball vs gotoball: {ref:,.1f} sim s / wall s")
    if result["cold_start_s"] is not None:
        print(f"cold start (compile included): {result['cold_start_s']:.1f} s; "
              f"warm start (numba cache): {result['warm_start_s']:.2f} s")
    print("'x original': against the original Java TeamBots on this machine, as reported "
          "(GoToBall mirror ~2,000, BrianTeam vs SchemaDemo ~650 sim s / wall s)")
    if "breakdown" in result:
        print_breakdown(result["breakdown"])
    if "ladder" in result:
        print_ladder(result["ladder"])
    return 0


def print_ladder(rows: list[dict]) -> None:
    """Each ladder team v BrianTeam: sim s per CPU second against the 8,000 goal."""
    from antsoccer.bench import LADDER_GOAL

    width = max([len("team v opponent"), *(len(f"{r['west']} v {r['east']}") for r in rows)])
    print()
    print(f"ladder teams, 600-s games, simulated s per second of thread CPU "
          f"(goal {LADDER_GOAL:,.0f})")
    print(f"{'team v opponent':<{width}}{'sim s / CPU s':>15}{'games':>7}  goal")
    for r in rows:
        print(f"{r['west'] + ' v ' + r['east']:<{width}}"
              f"{r['sim_seconds_per_wall_second']:>15,.0f}{r['games']:>7}  "
              f"{'met' if r['meets_goal'] else 'MISSED'}")


def print_breakdown(bd: dict) -> None:
    """The breakdown as two tables: per game, and each team's dearest decision."""
    ref = bd["reference_us_per_tick"]
    print()
    print(f"breakdown (us per tick, {bd['clock']}; one recorded two-minute game each; "
          f"reference (pure Python) {ref:,.0f} us per tick)")
    cw = max([24, *(len(f"{r['west']} vs {r['east']}") + 2 for r in bd["cases"])])
    print(f"{'case':<{cw}}{'game':>8}{'physics':>9}{'west':>8}{'east':>8}{'rest':>7}"
          f"{'game x ref':>12}{'phys x ref':>12}")
    for r in bd["cases"]:
        print(f"{r['west'] + ' vs ' + r['east']:<{cw}}{r['game_us_per_tick']:>8.2f}"
              f"{r['physics_us_per_tick']:>9.2f}{r['west_us_per_team_tick']:>8.2f}"
              f"{r['east_us_per_team_tick']:>8.2f}{r['rest_us_per_tick']:>7.2f}"
              f"{r['game_x_reference']:>12,.0f}{r['physics_x_reference']:>12,.0f}")
    print("west / east: that team's decision, us per team-tick (all its robots, one tick); "
          "rest: the loop itself")
    bad = [r for r in bd["cases"] if r["mismatches"]]
    for r in bad:
        print(f"warning: {r['west']} vs {r['east']}: {r['mismatches']} replayed decisions "
              "differ from the game's (their timing is not the game's)")
    tw = max([14, *(len(t["team"]) + 2 for t in bd["teams"])])
    print(f"{'team':<{tw}}{'us per team-tick':>18}{'x reference':>13}  dearest in")
    for t in bd["teams"]:
        x = f"{t['x_reference']:,.0f}" if t["x_reference"] else "-"
        print(f"{t['team']:<{tw}}{t['us_per_team_tick']:>18.2f}{x:>13}  {t['case']}")
