"""Reports and pictures a reader understands: intervals, wording, the goals' claims, Figure 5
and the formation picture (synthetic rows: no games are played here)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from antsoccer.experiments import analysis as A
from antsoccer.experiments import claims as C
from antsoccer.experiments.figures import (
    ACTION_COLOURS,
    BALL,
    figure5_figure,
    formation_plot,
    trend_line,
)
from antsoccer.experiments.reproduce import ReproduceConfig, report_text
from antsoccer.learning.score import score_rate


def make_rows(stages, seeds, goals, combo="paper"):
    """Rows of a made-up run: goals(seed, stage, game) -> (goals for, goals against)."""
    rows = []
    for seed in range(seeds):
        for s, (opp, n) in enumerate(stages):
            for g in range(n):
                own, against = goals(seed, s, g)
                rows.append({"combo": combo, "seed": seed, "stage": s, "game": g,
                             "opponent": opp, "game_seed": g, "own_goals": own,
                             "opp_goals": against, "score_rate": float(score_rate(own, against)),
                             "own_goal_ticks": [], "opp_goal_ticks": [],
                             "action_counts": [5, 4, 3, 2, 1], "decisions": 15,
                             "explored": 1, "wall_s": 0.0})
    return rows


# -- intervals ------------------------------------------------------------------------------

@settings(max_examples=60, deadline=None)
@given(st.lists(st.integers(0, 20), min_size=2, max_size=12))
def test_interval_of_counts_stays_within_their_range(values):
    iv = A.Interval.of(values)
    assert min(values) <= iv.low <= iv.mean <= iv.high <= max(values)


def test_interval_of_a_rare_count_is_never_negative():
    # one goal in 40 games: a t interval goes below zero, the bootstrap cannot
    iv = A.Interval.of([0] * 39 + [1])
    assert iv.low == 0.0 and iv.high > 0 and "-" not in iv.text("{:.2f}")


def test_interval_is_reproducible():
    v = np.random.default_rng(1).normal(size=7)
    assert A.Interval.of(v) == A.Interval.of(v)


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 50), st.integers(1, 50))
def test_wilson_interval_is_a_proportion_interval(k, extra):
    n = k + extra
    iv = A.Interval.wilson(k, n)
    assert 0.0 <= iv.low <= iv.mean <= iv.high <= 1.0


@pytest.mark.parametrize("x", [-0.0, -0.0004, -1e-9, 0.0004])
def test_no_negative_zero(x):
    assert A.fmt(x) == "0.000" and A.fmt(x, "{:.2f}") == "0.00"
    assert "-0.000" not in A.Interval(x, x - 1e-5, x + 1e-5, 3).text()


def test_difference_interval_resolves_a_clear_difference():
    iv = A.Interval.difference([3, 4, 3, 4, 3, 4], [0, 1, 0, 1, 0, 1])
    assert iv.low > 0 and iv.mean == pytest.approx(3.0)


# -- the goals' claims ----------------------------------------------------------------------

STAGES = (("empty", 40), ("null", 40), ("brian", 40), ("market", 40))


def learns(seed, s, g):
    """A learner that meets every goal: 12-13 goals on the empty field, wins more and more
    against BrianTeam, concedes 8 -> 2 against MarketTeam."""
    if s == 0:
        return 12 + (g + seed) % 2, 0
    if s == 2:
        return (3, 1) if g >= 20 else (0, 1)
    if s == 3:
        return 0, 8 if g < 20 else 2
    return 1, 0


def stalls(seed, s, g):
    return (1, 0) if s == 0 else (0, 3)


def frozen_rows(own, against, seeds=3, games=10):
    return make_rows((("brian", games),), seeds, lambda *_: (own, against),
                     combo="frozen/brian")


def verdicts(claims):
    return {c.key: c.verdict for c in claims}


def test_goals_hold_for_a_learner_that_meets_them():
    rows = make_rows(STAGES, 3, learns)
    got = verdicts(C.goal_claims(rows, STAGES, frozen_rows(4, 0)))
    assert got == {"a": "yes", "b1": "yes", "b2": "yes", "c1": "yes", "c2": "yes",
                   "d": "yes"}


def test_goals_fail_for_a_learner_that_does_not():
    rows = make_rows(STAGES, 3, stalls)
    got = verdicts(C.goal_claims(rows, STAGES, frozen_rows(0, 2)))
    assert got["a"] == got["b2"] == got["c1"] == got["c2"] == got["d"] == "no"
    assert got["b1"] != "yes"


def test_a_goal_is_unresolved_when_its_interval_straddles_the_threshold():
    # goals for 6 or 14 on alternate seeds: mean 10, interval on both sides of it
    rows = make_rows(STAGES[:1], 4, lambda seed, s, g: (6 if seed % 2 else 14, 0))
    assert verdicts(C.goal_claims(rows, STAGES[:1], []))["a"] == "not resolved"


def test_one_seed_never_says_yes():
    rows = make_rows(STAGES, 1, learns)
    got = verdicts(C.goal_claims(rows, STAGES, frozen_rows(4, 0, seeds=1)))
    assert got["a"] == got["b2"] == got["c1"] == "not resolved (one seed)"


def test_every_seed_claim_fails_when_one_seed_gets_worse():
    def one_worse(seed, s, g):
        if seed == 2 and s == 2:
            return (0, 1) if g >= 20 else (3, 1)
        return learns(seed, s, g)

    rows = make_rows(STAGES, 3, one_worse)
    assert verdicts(C.goal_claims(rows, STAGES, []))["b1"] == "no"


# -- the report's wording -------------------------------------------------------------------

def short_report(games=10, seeds=1):
    stages = tuple((o, games) for o, _ in STAGES)
    rows = make_rows(stages, seeds, learns)
    cfg = ReproduceConfig(seeds=seeds, games_per_stage=games, length_s=20.0)
    stats = [A.stage_stats(rows, s) for s in range(len(stages))]
    goals = C.goal_claims(rows, stages, frozen_rows(4, 0, seeds=seeds))
    return report_text(cfg, stages, stats, rows, {}, [], 1.0, 1, "local", goals, 3)


def test_report_defines_score_rate_and_its_intervals():
    text = short_report()
    assert "Eq. 1" in text and "G_for (G_for - G_against) / (G_for + G_against)" in text
    assert "bootstrap percentile" in text and "fixed seed" in text


def test_report_says_goals_for_and_first_n_of_a_short_stage():
    text = short_report(games=10)
    assert "goals for" in text and "own goals" not in text
    assert "first 30" not in text and "last 30" not in text
    assert "last 5 games" in text and "first 5" in text


def test_report_counts_seeds_in_good_english():
    assert "1 seeds" not in short_report(seeds=1) and "1 seed x" in short_report(seeds=1)
    assert "2 seeds" in short_report(seeds=2)


def test_report_lists_the_goals_and_the_recordings():
    text = short_report(games=40, seeds=3)
    assert "## The learning goals" in text and "| (c1) |" in text
    assert "evaluation seeds 1000000 + i" in text
    assert "antsoccer view RUN_DIR" in text


# -- Figure 5 -------------------------------------------------------------------------------

def panel_rows():
    """Stage 0 scores about 5, stage 1 about -0.2: their y ranges differ."""
    stages = (("empty", 60), ("brian", 60))
    return stages, make_rows(stages, 3, lambda seed, s, g: ((5 + g % 3, 0) if s == 0 else
                                                            ((1, 0) if g % 5 == 0 else (0, 1))))


def test_figure5_panels_have_their_own_y_range():
    import matplotlib.pyplot as plt

    stages, rows = panel_rows()
    fig = figure5_figure(rows, stages)
    a, b = fig.axes[:2]
    assert a.get_ylim()[1] > 4 and b.get_ylim()[1] < 1.5
    plt.close(fig)


def test_figure5_legend_names_the_seeds_and_the_tested_line():
    import matplotlib.pyplot as plt

    stages, rows = panel_rows()
    fig = figure5_figure(rows, stages)
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert any(lab.startswith("each seed") for lab in labels)
    assert any("least-squares line" in lab for lab in labels)
    for ax in fig.axes[:2]:
        line = next(ln for ln in ax.get_lines() if "least-squares" in str(ln.get_label()))
        y = np.asarray(line.get_ydata(), dtype=float)
        assert np.allclose(np.diff(y, 2), 0, atol=1e-9)  # straight, not a quadratic
    plt.close(fig)


def test_trend_line_slope_is_the_mean_of_the_seeds_slopes():
    rng = np.random.default_rng(3)
    games = [rng.normal(size=50) + 0.02 * np.arange(50) * k for k in range(4)]
    _, _, b = trend_line(games)
    assert b == pytest.approx(np.mean([A.slope(g) for g in games]))


# -- the formation picture ------------------------------------------------------------------

def diamond_samples(T=50):
    """Four players in a diamond around the ball, the supporters left and right."""
    f = np.zeros((T, 4, 3), np.float32)
    f[:, 0] = (A.ATTACK, -0.05, 0.0)
    f[:, 1] = (A.SUPPORT, -0.3, 0.4)
    f[:, 2] = (A.SUPPORT, -0.3, -0.4)
    f[:, 3] = (A.DEFEND, -0.7, 0.0)
    return f


def test_formation_plot_keys_the_ball_and_draws_signed_dy_and_the_diamond():
    import matplotlib.pyplot as plt

    f = diamond_samples()
    f[:, 3, 2] = -0.3  # the defender stands to the right: its mean dy must be negative
    fig = formation_plot([(0, 0, 0, f)], (("brian", 1),))
    fig.canvas.draw()
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert "ball (origin)" in labels and "mean diamond (its ticks)" in labels
    assert BALL["color"] not in ACTION_COLOURS
    ax = fig.axes[0]
    defend = [ln for ln in ax.get_lines() if ln.get_marker() == "o"
              and ln.get_color() == ACTION_COLOURS[A.DEFEND] and len(ln.get_xdata()) == 1]
    assert defend and float(defend[0].get_ydata()[0]) == pytest.approx(-0.3)
    outline = [ln for ln in ax.get_lines() if ln.get_linestyle() == "-" and
               len(ln.get_xdata()) == 5]
    assert outline and max(outline[0].get_ydata()) == pytest.approx(0.4)
    # the x label is inside the picture
    box = ax.xaxis.label.get_window_extent()
    assert box.y0 >= 0 and box.x1 <= fig.bbox.width
    plt.close(fig)


def test_formation_plot_draws_the_counted_shape_when_no_tick_is_a_diamond():
    import matplotlib.pyplot as plt

    f = diamond_samples()
    f[:, :, 0] = A.ATTACK  # everyone attacks: no diamond
    fig = formation_plot([(0, 0, 0, f)], (("brian", 1),))
    dashed = [ln for ln in fig.axes[0].get_lines() if ln.get_linestyle() == "--"]
    assert dashed
    plt.close(fig)


# -- the frozen evaluation unit -------------------------------------------------------------

def test_frozen_evaluation_follows_the_brian_stage():
    from antsoccer.experiments import reproduce as R

    cfg = ReproduceConfig(seeds=2, games_per_stage=5, opponents=("empty", "brian", "market"),
                          eval_games=7)
    frozen = [(c, s, u) for c, s, u in cfg.units() if c == R.FROZEN]
    assert [s for _, s, _ in frozen] == [0, 1]
    spec = frozen[0][2]
    assert spec.freeze and spec.start_from == (R.PAPER, 1) and spec.stages == (("brian", 7),)
    assert spec.seed_offset == 10**6 and spec.learner["exploration_k"] == 0.0
    paper = next(u for c, _, u in cfg.units() if c == R.PAPER)
    assert paper.record and {k: v for k, v in spec.learner.items() if k != "exploration_k"} \
        == {k: v for k, v in R.ReproduceConfig(seeds=2).frozen_spec().learner.items()
            if k != "exploration_k"}
    assert ReproduceConfig(opponents=("empty", "null")).frozen_spec() is None
    assert ReproduceConfig.quick().eval_games < ReproduceConfig().eval_games


def test_evaluation_seeds_never_repeat_a_training_seed(monkeypatch):
    from antsoccer.errors import ConfigError
    from antsoccer.experiments import reproduce as R
    from antsoccer.experiments.curriculum import game_seed

    cfg = ReproduceConfig(seeds=1, games_per_stage=5, opponents=("brian",), eval_games=3)
    cfg.units()  # the default offset clashes with nothing
    monkeypatch.setattr(R, "EVAL_SEED_OFFSET", game_seed(R.PAPER, 0, 3) - 1)
    with pytest.raises(ConfigError, match="also a training seed"):
        cfg.units()


# -- sweep.md -------------------------------------------------------------------------------

def test_sweep_report_says_goals_for_and_keeps_count_intervals_non_negative(tmp_path):
    import re

    from antsoccer.experiments.curriculum import Checkpoint
    from antsoccer.experiments.store import ResultsStore
    from antsoccer.experiments.sweep import SweepConfig, write_outputs

    cfg = SweepConfig(params=(("K", ("0.3", "0.7")),), seeds=2, games_per_stage=4,
                      opponents=("empty",))
    with ResultsStore(tmp_path / "results.sqlite", cfg.to_dict()) as st:
        for combo in ("K=0.3", "K=0.7"):
            for seed in range(2):
                # rare goals: a t interval of these goals-for goes below zero
                rows = make_rows((("empty", 4),), 1,
                                 lambda s, st_, g, seed=seed: (1 if (g == 3 and seed) else 0, 0),
                                 combo=combo)
                for r in rows:
                    r["seed"] = seed
                st.add_games(rows, Checkpoint(4, 4, np.zeros((81, 5))))
        text = write_outputs(st, cfg, tmp_path, 1.0).read_text()
    assert "goals for" in text and "own goals" not in text and "bootstrap" in text
    row = next(line for line in text.splitlines() if line.startswith("| 0.7 |"))
    goals = row.split("|")[3]
    assert not re.search(r"-\d", goals), row  # no negative bound on goals for
