"""What the team learns holds: the fielded average moves little where Q itself swings.

Small and seeded: a table trained with the paper's grid (GD 3x3, each robot drawing its own
action: ``tests/data/braitenberg_3x3.json``, written by ``python -m
antsoccer.experiments.packaged --param GD=3x3 --param shared_choice=false``) trains on
against BrianTeam (the robots act on Q and learn, as in every training game) and every 15
games both tables are frozen and played greedily on the same 10 games.  The floor-alpha
learner's own table (Q, what the paper fields) jumps by more than a goal a game between
some consecutive checkpoints; the running average (P, what the defaults field) stays
within the bound on the same runs.
The full measurement is ``python -m antsoccer.experiments.stability`` (docs/learning.md).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from antsoccer.config import MatchConfig, RulesConfig
from antsoccer.experiments.curriculum import game_seed
from antsoccer.learning.score import score_rate
from antsoccer.learning.table import ExperienceTable
from antsoccer.teams.braitenberg import LearningTeam, frozen_config
from antsoccer.training import play_game

MATCH = MatchConfig(rules=RulesConfig(length_s=120.0))
BOUND = 1.0  #: goals a game (score-rate) between consecutive checkpoints
EVAL = [5_000_000 + s for s in range(10)]
TABLE_3X3 = Path(__file__).parent / "data" / "braitenberg_3x3.json"


def _frozen_score(config, values) -> float:
    team = LearningTeam(frozen_config(config), values.copy(), freeze=True)
    games = [play_game(team, "brian", seed=s, config=MATCH) for s in EVAL]
    return float(np.mean([score_rate(r.west_goals, r.east_goals) for r in games]))


def _curves(seed: int, games: int = 60, every: int = 15):
    table = ExperienceTable.load(TABLE_3X3)
    team = LearningTeam(table.config, table)
    q_curve, p_curve = [], []
    for i in range(games + 1):
        if i % every == 0:
            q_curve.append(_frozen_score(table.config, team.table))
            p_curve.append(_frozen_score(table.config, team.policy))
        if i < games:
            # the game seeds of the calibration run that set BOUND (seeds 0..3, two shown)
            play_game(team, "brian", seed=game_seed("calib3", seed, i), config=MATCH)
    assert team.games_played == table.games_played + games  # it learned on
    return np.array(q_curve), np.array(p_curve)


@pytest.mark.parametrize("seed", [1, 3])
def test_the_fielded_average_holds_where_the_floor_learners_table_swings(seed):
    q, p = _curves(seed)
    assert np.abs(np.diff(q)).max() > BOUND, q  # the paper's fielded table swings ...
    assert np.abs(np.diff(p)).max() < BOUND, p  # ... the average does not


def test_variants_change_the_paper_grid_learner_and_bad_ones_are_refused():
    import subprocess
    import sys

    from antsoccer.errors import ConfigError
    from antsoccer.experiments.stability import variant_config
    from antsoccer.learning.config import LearnerConfig

    assert variant_config(None) == LearnerConfig()
    ranked = variant_config("rank4")
    assert (ranked.state_ranks, ranked.gd, ranked.shared_choice) == (4, "3x3", False)
    assert variant_config("GD=3x3").with_params(["GD=1x1", "shared_choice=true"]) == \
        LearnerConfig()  # the defaults are the base with one cell and the shared choice
    assert variant_config("K=0.5,lambda=0.9").lam == 0.9
    with pytest.raises(ConfigError, match="unknown learner parameter"):
        variant_config("nope=1")
    out = subprocess.run([sys.executable, "-m", "antsoccer.experiments.stability",
                          "--variant", "K=2"], capture_output=True, text=True, timeout=120)
    assert out.returncode == 2 and "Traceback" not in out.stderr
    assert "K (exploration_k) must be in [0, 1]" in out.stderr
