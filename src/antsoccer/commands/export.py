"""``antsoccer export RUN --csv``: a run's games as CSV (one row per game)."""

from __future__ import annotations

import csv
import sys

from antsoccer.experiments.store import GAME_COLUMNS, ResultsStore
from antsoccer.fileio import atomic_write, check_output_file

NAME = "export"
HELP = "export a run directory's games as CSV"


def add_arguments(p) -> None:
    p.add_argument("run", help="a run directory (holding results.sqlite); a run that is "
                               "still going can be read")
    p.add_argument("--csv", action="store_true", required=True, help="write CSV")
    p.add_argument("--out", default=None, help="output file (default: standard output)")


def run(args) -> int:
    if args.out:  # refuse a file of the user's before reading anything
        check_output_file(args.out, "--out", csv_header=GAME_COLUMNS)
    with ResultsStore.open_reader(args.run) as store:
        rows = store.games()

    def write(fh):
        w = csv.writer(fh)
        w.writerow(GAME_COLUMNS)
        for r in rows:
            w.writerow([" ".join(map(str, r[c])) if isinstance(r[c], list) else r[c]
                        for c in GAME_COLUMNS])

    if args.out:
        atomic_write(args.out, write, binary=False)
    else:
        write(sys.stdout)
    return 0
