"""One hash of recorded games: the same code (or a change that keeps every game bit for
bit) prints the same digest.

Run it in each tree to check that a change altered no game::

    python tools/game_digest.py --pairs market:schema,market:brian --seeds 4
    PYTHONPATH=OLD/src python tools/game_digest.py --pairs market:schema,market:brian --seeds 4

Each game is played with its recorder on (every tick's robots, ball, score, commands and
the teams' aux, e.g. MarketTeam's roles), and the digest covers those arrays, the score
and the goals, in order.
"""

from __future__ import annotations

import argparse
import hashlib
import sys

import numpy as np


def digest(pairs: list[tuple[str, str]], seeds: int) -> str:
    """SHA-256 over every recorded game of `pairs` x seeds 0 .. seeds-1."""
    from antsoccer.match import play_game

    h = hashlib.sha256()
    for west, east in pairs:
        for seed in range(seeds):
            r = play_game(west, east, seed=seed, record=True)
            h.update(repr((west, east, seed, r.west_goals, r.east_goals, r.goals)).encode())
            rec = r.recording
            for a in (rec.robots, rec.ball, rec.score, rec.aux, rec.commands):
                h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pairs", default="market:schema,market:brian,braitenberg:market,"
                                       "market:market", help="WEST:EAST,...")
    ap.add_argument("--seeds", type=int, default=4, help="games per pair (seeds 0, 1, ...)")
    a = ap.parse_args(argv)
    pairs = [tuple(p.split(":")) for p in a.pairs.split(",") if p]
    print(digest(pairs, a.seeds))
    return 0


if __name__ == "__main__":
    sys.exit(main())
