"""The learner's reward and update rules do what docs/learning.md says (seeded, statistical)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from antsoccer.errors import FileFormatError
from antsoccer.learning import rewards as RW
from antsoccer.learning.config import LearnerConfig
from antsoccer.learning.table import UNKNOWN_VISITS, ExperienceTable
from antsoccer.teams.braitenberg import LearningTeam
from antsoccer.training import play_game

ATTACK, SUPPORT = 0, 1


def _reward_per_decision(action: int, seeds) -> float:
    team = LearningTeam(LearnerConfig(forced_action=action))
    total = n = 0.0
    for s in seeds:
        play_game(team, "brian", seed=s)
        st = team.stats()
        total += st["mean_immediate_reward"] * st["decisions"]
        n += st["decisions"]
    return total / n


def test_immediate_reward_ranks_attack_above_support():
    """Against BrianTeam, "everyone attacks" wins (+4.6 score-rate over 50 games) and
    "everyone supports" loses (-3.9): the default immediate reward must rank them so, per
    decision, over seeded games (the first implementation's own-touch reward did not)."""
    seeds = range(700, 706)
    attack = _reward_per_decision(ATTACK, seeds)
    support = _reward_per_decision(SUPPORT, seeds)
    assert attack > support + 0.05, (attack, support)


def test_delayed_reward_target_is_bounded():
    """Mode "target": however many goals follow the same entries, their values stay within
    +-D (mode "once" adds alpha * D / k each time, without bound)."""
    hs = 3
    hists = np.array([[4, 7, 9]], np.int64)
    heads = np.array([0], np.int64)
    counts = np.array([3], np.int64)
    bounded, unbounded = np.zeros(12), np.zeros(12)
    for _ in range(5000):
        RW.apply_delayed_once(bounded, hists, hs, heads, counts, 1, 1.0, 10.0, 0.05, True)
        RW.apply_delayed_once(unbounded, hists, hs, heads, counts, 1, 1.0, 10.0, 0.05, False)
    assert bounded.max() <= 10.0 + 1e-9
    assert bounded[9] == pytest.approx(10.0)  # the latest entry (k = 1) converges to D
    assert unbounded.max() > 100.0


def test_visit_counts_travel_with_the_table(tmp_path):
    team = LearningTeam(LearnerConfig(step_size="counted"))
    for s in range(2):
        play_game(team, "empty", seed=s)
    assert team.visits.sum() > 0
    path = team.save(tmp_path / "t.json")
    back = LearningTeam(team.config, path)
    np.testing.assert_array_equal(back.visits, team.visits)
    np.testing.assert_array_equal(back.table, team.table)
    # a file without visit counts (older files) is taken as fully visited
    data = json.loads(path.read_text())
    del data["visits"]
    path.write_text(json.dumps(data))
    assert (LearningTeam(team.config, path).visits == UNKNOWN_VISITS).all()
    # negative or misshapen counts are refused
    data["visits"] = [[-1.0] * 5] * len(data["q"])
    path.write_text(json.dumps(data))
    with pytest.raises(FileFormatError, match="visits"):
        ExperienceTable.load(path)


def test_a_new_table_has_no_visits_and_the_initial_value():
    cfg = LearnerConfig(initial_q=2.5)
    team = LearningTeam(cfg)
    assert (team.table == 2.5).all() and not team.visits.any()
    t = ExperienceTable.uniform(cfg)
    assert (t.q == 2.5).all() and not t.visits.any()
    np.testing.assert_allclose(t.probabilities, 0.2)


def test_paper_preset_is_one_param_away():
    cfg = LearnerConfig().with_params(["preset=paper", "K=0.9"])
    assert cfg.exploration_k == 0.9
    assert cfg.immediate_reward_mode == "team_touch"
    assert cfg.redecide_on_state_change and cfg.alpha == 0.1
    assert cfg.delayed_reward_mode == "per_robot" and cfg.step_size == "constant"
    with pytest.raises(Exception, match="unknown preset"):
        LearnerConfig().with_params(["preset=nope"])


def _frozen_score_rate(team_table, config, seeds) -> float:
    from antsoccer.learning.score import score_rate

    frozen = LearningTeam(config.with_(exploration_k=0.0), team_table, freeze=True)
    games = [play_game(frozen, "brian", seed=s) for s in seeds]
    return float(np.mean([score_rate(g.west_goals, g.east_goals) for g in games]))


@pytest.mark.parametrize("seed", [0, 1])
def test_learning_works_against_brian_team(seed):
    """A short curriculum (100 games on the empty field, 100 against NullTeam, 200 against
    BrianTeam, learning online), then the table frozen and greedy against BrianTeam on 20
    games of seeds never used in training, beside the uniform table on the same games
    (-2.27: it mostly supports and passes).  Measured on training seeds 0-5: learned -0.78
    to +2.22, a margin of 1.5 to 4.5 over the uniform table; seeds 0 and 1: 3.3 and 4.5."""
    cfg = LearnerConfig()
    team = LearningTeam(cfg)
    for i, (opponent, n) in enumerate((("empty", 100), ("null", 100), ("brian", 200))):
        for g in range(n):
            play_game(team, opponent, seed=seed * 100_000 + i * 1000 + g)
    evaluation = range(800_000, 800_020)
    learned = _frozen_score_rate(team.table.copy(), cfg, evaluation)
    uniform = _frozen_score_rate(np.zeros_like(team.table), cfg, evaluation)
    assert learned > uniform + 1.5, (learned, uniform)


def test_the_study_measures_the_shipped_defaults():
    """docs/learning.md's ablation "defaults" row is trained with LearnerConfig()'s values
    on the paper's grid with each robot drawing its own action (the study predates those
    two defaults), and each variant's config is fixed whatever the defaults become
    (STUDY_BASE + its changes)."""
    from antsoccer.experiments import ablation as A

    assert A._config(A.DEFAULT) == LearnerConfig().with_params(["GD=3x3",
                                                                 "shared_choice=false"])
    names = [v.name for v in A.VARIANTS]
    assert len(names) == len(set(names))
    assert A._config(A.VARIANTS[0].changes).alpha == 0.05  # the first implementation
    assert set(A.EVAL_SEEDS).isdisjoint(
        A.game_seed("ablation", s, i) for s in range(8) for i in range(1200))


def test_study_refuses_bad_input_in_one_line():
    import subprocess
    import sys

    for args in (["--seeds", "0"], ["--workers", "100000"],
                 ["--only", "none", "--variant", "x:nope:K=1"]):
        out = subprocess.run([sys.executable, "-m", "antsoccer.experiments.ablation", *args],
                             capture_output=True, text=True, timeout=120)
        assert out.returncode == 2, out.stderr
        assert "Traceback" not in out.stderr
        assert len(out.stderr.strip().splitlines()) == 1, out.stderr


def test_study_doc_tables_come_from_the_stored_units(tmp_path):
    """write_doc fills the marked blocks from unit files (synthetic here: no games)."""
    from antsoccer.experiments import ablation as A

    units = tmp_path / "units"
    units.mkdir()
    rng = np.random.default_rng(0)
    for s in range(3):
        games = []
        for _opp, n in A.STAGES:
            games += [[int(rng.integers(0, 12)), int(rng.integers(0, 4))] for _ in range(n)]
        u = {"variant": "defaults", "seed": s, "changes": A.DEFAULT, "games": games,
             "eval_brian": [[3, 1]] * len(A.EVAL_SEEDS)}
        (units / f"defaults-{s}.json").write_text(json.dumps(u))
    doc = tmp_path / "learning.md"
    doc.write_text("intro\n<!-- study:goals -->\nold\n<!-- /study:goals -->\n"
                   "<!-- study:path -->\n<!-- /study:path -->\nend\n")
    A.write_doc(doc, tmp_path, 3)
    text = doc.read_text()
    assert "old" not in text and text.startswith("intro\n") and text.endswith("end\n")
    assert "| empty field: >= 10 goals per game over the last 30 |" in text
    assert "+1.50 [+1.50, +1.50]" in text  # the frozen games: 3-1, score-rate 1.5
    assert "`defaults` (3 seeds)" not in text and "`defaults`" in text
