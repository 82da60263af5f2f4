"""Compare the bench cases' speed of two source trees, run alternately on this machine.

On a shared, noisy machine two benchmark runs minutes apart can differ by 2x; running the
old and the new code in turns, several rounds, and keeping each one's best run makes the
comparison fair.  Each round runs every bench case (``antsoccer.bench.measure_case``) in
a fresh process per tree::

    git worktree add /tmp/old HEAD~3          # the code to compare against
    python tools/bench_compare.py /tmp/old/src --rounds 3 --seconds 3

prints, per case, the best simulated seconds per wall second of each tree and their ratio
(new / old; the pure-Python reference world is measured in each run too, as a check that
the machine stayed alike).  ``--breakdown`` compares the parts of a tick instead
(``antsoccer bench --breakdown``'s microseconds of the physics and of each side's
decision, the least of each tree's runs), and ``--cases market:schema,...`` picks cases.
``--setup`` compares a game's set-up instead: milliseconds per one-tick game (least of 5
runs of 300) of the learning team vs BrianTeam by name, of a training game
(``training.play_game``, as the curriculum and ``sweep`` play them) and of GoToBall mirror.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parents[1] / "src"

CHILD = """
import json, sys
from antsoccer.bench import available_cases, measure_case, measure_reference
out = {"reference": measure_reference()["sim_seconds_per_wall_second"]}
for w, e in available_cases():
    out[f"{w} vs {e}"] = measure_case(w, e, min_seconds=float(sys.argv[1]))[
        "sim_seconds_per_wall_second"]
print(json.dumps(out))
"""

BREAKDOWN_CHILD = """
import json, sys
from antsoccer.breakdown import measure_breakdown
out = {}
for case in sys.argv[1].split(","):
    w, e = case.split(":")
    r = measure_breakdown(w, e, repeats=3)
    if r["mismatches"]:
        raise SystemExit(f"{case}: {r['mismatches']} decisions differ from the game's")
    out[f"{w} vs {e}"] = {"game": r["game_us_per_tick"], "physics": r["physics_us_per_tick"],
                          w + " (W)": r["west_us_per_team_tick"],
                          e + " (E)": r["east_us_per_team_tick"]}
print(json.dumps(out))
"""

SETUP_CHILD = """
import json, time
from antsoccer.config import MatchConfig, RulesConfig
from antsoccer.learning.config import LearnerConfig
from antsoccer.match import Game
from antsoccer.teams.braitenberg import LearningTeam
from antsoccer.training import play_game
m = MatchConfig(rules=RulesConfig(length_s=0.05))  # one tick: the set-up is the game
team = LearningTeam(LearnerConfig())
games = {
    "learning v brian, by name": lambda i: Game("braitenberg", "brian", i, m).run(),
    "training game v brian": lambda i: play_game(team, "brian", seed=i, config=m),
    "gotoball v gotoball": lambda i: Game("gotoball", "gotoball", i, m).run(),
}
out = {}
for name, play in games.items():
    play(0)  # compile / load
    runs = []
    for _ in range(5):
        t = time.perf_counter()
        for i in range(300):
            play(i)
        runs.append((time.perf_counter() - t) / 300 * 1e3)
    out[name] = min(runs)
print(json.dumps(out))
"""


def run_tree(src: Path, *args: str, child: str = CHILD):
    env = dict(os.environ, PYTHONPATH=str(src))
    done = subprocess.run([sys.executable, "-c", child, *args], env=env, check=True,
                          capture_output=True, text=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("old_src", type=Path, help="the other tree's src/ folder")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--seconds", type=float, default=3.0, help="wall seconds per case")
    ap.add_argument("--breakdown", action="store_true",
                    help="compare the physics' and each team's microseconds per tick")
    ap.add_argument("--cases", default="gotoball:gotoball,market:schema,braitenberg:brian",
                    help="WEST:EAST,... for --breakdown")
    ap.add_argument("--setup", action="store_true",
                    help="compare a game's set-up (ms per one-tick game) instead")
    args = ap.parse_args(argv)
    if not (args.old_src / "antsoccer" / "__init__.py").is_file():
        ap.error(f"{args.old_src} holds no antsoccer package")
    trees = [("old", args.old_src), ("new", HERE)]
    best: dict[str, dict] = {"old": {}, "new": {}}
    for r in range(args.rounds):
        for name, src in trees if r % 2 == 0 else trees[::-1]:  # each goes first in turn
            print(f"  round {r + 1}/{args.rounds}: {name} ...", file=sys.stderr)
            if args.breakdown:
                for case, parts in run_tree(src, args.cases, child=BREAKDOWN_CHILD).items():
                    mine = best[name].setdefault(case, {})
                    for part, us in parts.items():
                        mine[part] = min(mine.get(part, float("inf")), us)
            elif args.setup:
                for case, ms in run_tree(src, child=SETUP_CHILD).items():
                    best[name][case] = min(best[name].get(case, float("inf")), ms)
            else:
                for case, v in run_tree(src, str(args.seconds)).items():
                    best[name][case] = max(best[name].get(case, 0.0), v)
    if args.breakdown:
        print(f"{'case':24s} {'part (us per tick)':22s} {'old':>7s} {'new':>7s} {'new/old':>8s}")
        for case, parts in best["old"].items():
            for part, old in parts.items():
                new = best["new"][case][part]
                ratio = f"{new / old:8.2f}" if old > 0 else f"{'-':>8s}"  # NullTeam: 0.00
                print(f"{case:24s} {part:22s} {old:7.2f} {new:7.2f} {ratio}")
        return 0
    if args.setup:
        print(f"{'game (one tick)':28s} {'old ms':>8s} {'new ms':>8s} {'new/old':>8s}")
        for case, old in best["old"].items():
            new = best["new"][case]
            print(f"{case:28s} {old:8.3f} {new:8.3f} {new / old:8.2f}")
        return 0
    print(f"{'case':28s} {'old':>10s} {'new':>10s} {'new/old':>8s}")
    for case, old in best["old"].items():
        new = best["new"].get(case, float("nan"))
        print(f"{case:28s} {old:10,.0f} {new:10,.0f} {new / old:8.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
