"""``antsoccer export RUN --csv``: a run's games as CSV (one row per game)."""

from __future__ import annotations

import csv
import sys

from antsoccer.experiments.store import GAME_COLUMNS, ResultsStore

NAME = "export"
HELP = "export a run directory's games as CSV"


def add_arguments(p) -> None:
    p.add_argument("run", help="a run directory (holding results.sqlite)")
    p.add_argument("--csv", action="store_true", required=True, help="write CSV")
    p.add_argument("--out", default=None, help="output file (default: standard output)")


def run(args) -> int:
    with ResultsStore.open_existing(args.run) as store:
        rows = store.games()
    fh = open(args.out, "w", newline="") if args.out else sys.stdout  # noqa: SIM115
    try:
        w = csv.writer(fh)
        w.writerow(GAME_COLUMNS)
        for r in rows:
            w.writerow([" ".join(map(str, r[c])) if isinstance(r[c], list) else r[c]
                        for c in GAME_COLUMNS])
    finally:
        if args.out:
            fh.close()
    return 0
