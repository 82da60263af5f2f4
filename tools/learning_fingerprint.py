"""A fingerprint of the learning team's closed loop, to show that a speed-up changed nothing.

Plays a short curriculum (3 empty, 3 NullTeam, 6 BrianTeam, 3 MarketTeam games of 60 s,
sides alternating) for two seeds of four learner settings (the defaults, the paper's
re-decisions with a constant step, terminal delayed rewards, accumulating traces) and
writes, per run, a hash of the final Q table and visit counts, every score and the
decision count, as JSON.  Run it before and after a change and compare the files::

    python tools/learning_fingerprint.py before.json   # on the old code
    python tools/learning_fingerprint.py after.json    # on the new code
    cmp before.json after.json
"""

from __future__ import annotations

import hashlib
import json
import sys

from antsoccer.config import MatchConfig, RulesConfig
from antsoccer.learning.config import LearnerConfig
from antsoccer.teams.braitenberg import LearningTeam
from antsoccer.training import play_game

SETTINGS = {
    "default": {},
    "paper": {"redecide_on_state_change": True, "step_size": "constant"},
    "terminal": {"delayed_reward_mode": "terminal"},
    "accum": {"replacing_traces": False},
}
STAGES = ["empty"] * 3 + ["null"] * 3 + ["brian"] * 6 + ["market"] * 3


def fingerprint() -> dict:
    match = MatchConfig(rules=RulesConfig(length_s=60.0))
    out = {}
    for name, changes in SETTINGS.items():
        for seed in range(2):
            team = LearningTeam(LearnerConfig(**changes))
            scores = []
            for g, opponent in enumerate(STAGES):
                side = "west" if g % 2 == 0 else "east"
                r = play_game(team, opponent, seed=seed * 1000 + g, side=side, config=match)
                scores.append((r.west_goals, r.east_goals))
            digest = hashlib.sha256(team.table.tobytes() + team.visits.tobytes())
            out[f"{name}/{seed}"] = [digest.hexdigest()[:16], scores,
                                     team.stats()["decisions"]]
    return out


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: python tools/learning_fingerprint.py OUT.json")
    with open(sys.argv[1], "w") as f:
        json.dump(fingerprint(), f, indent=0)
