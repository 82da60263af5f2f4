"""The trained team in the box: the packaged table, its provenance, and what plays it."""

from __future__ import annotations

import json

import numpy as np
import pytest

from antsoccer import __version__
from antsoccer.cli import main
from antsoccer.experiments import packaged as P
from antsoccer.learning.config import LearnerConfig
from antsoccer.learning.packaged import packaged_path, packaged_table
from antsoccer.teams.braitenberg import LearningTeam, frozen_team
from antsoccer.teams.registry import get_team
from antsoccer.training import play_game


def test_the_packaged_table_is_the_one_the_documented_command_writes():
    """A short check of the file against :mod:`antsoccer.experiments.packaged` (the full
    regeneration, ``python -m antsoccer.experiments.packaged --check``, is a command)."""
    t = packaged_table()
    p = t.provenance
    assert p["command"] == P.COMMAND == "python -m antsoccer.experiments.packaged"
    assert p["training_seed"] == P.SEED
    assert [tuple(s) for s in p["curriculum"]] == list(P.CURRICULUM)
    assert p["games"] == t.games_played == sum(n for _, n in P.CURRICULUM)
    assert p["package_version"] == __version__
    assert t.config == LearnerConfig()  # trained with today's defaults
    assert t.q.shape == t.acted.shape == (t.config.n_states, 5)
    assert t.policy is not None  # the defaults act on the running average
    assert np.isfinite(t.acted).all() and np.ptp(t.acted) > 0  # trained, not uniform


def test_braitenberg_plays_the_packaged_table_frozen_and_greedy():
    spec, fresh = get_team("braitenberg"), get_team("braitenberg-fresh")
    assert get_team("trained") is spec and get_team("fresh") is fresh
    assert spec.team_id == fresh.team_id
    team = frozen_team(packaged_table())
    r = play_game(team, "brian", seed=11)
    again = json.loads(_play_json(capsys=None, args=["braitenberg", "brian", "--seed", "11"]))
    assert (again["games"][0]["west_goals"], again["games"][0]["east_goals"]) == (
        r.west_goals, r.east_goals)
    assert team.games_played == 0 and team.stats()["explored"] == 0


def _play_json(capsys, args):
    import contextlib
    import io

    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(["play", *args, "--json"]) == 0
    return out.getvalue()


def test_play_with_table_equals_the_packaged_team(tmp_path):
    """``play braitenberg X`` is ``play braitenberg X --table FILE`` with the packaged file;
    another table plays other games; the fresh learner differs from both."""
    args = ["braitenberg", "schema", "--seed", "3", "--games", "3"]
    plain = json.loads(_play_json(None, args))
    with_file = json.loads(_play_json(None, [*args, "--table", str(packaged_path())]))
    assert plain["games"] == with_file["games"]
    other = tmp_path / "attack.json"
    cfg = LearnerConfig()
    q = np.zeros((cfg.n_states, 5))
    q[:, 2] = 1.0  # everyone defends
    LearningTeam(cfg, q).save(other)
    defend = json.loads(_play_json(None, [*args, "--table", str(other)]))
    assert defend["games"] != plain["games"]


def test_play_table_refuses_bad_input(tmp_path, capsys):
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    assert main(["play", "braitenberg", "brian", "--table", str(bad)]) == 2
    assert "not a valid table file" in capsys.readouterr().err
    assert main(["play", "gotoball", "brian", "--table", str(packaged_path())]) == 2
    assert "learning team" in capsys.readouterr().err


@pytest.mark.parametrize("name", ["braitenberg", "braitenberg-fresh"])
def test_both_learning_teams_play_mirror_games(name):
    from antsoccer.match import play_game as play

    r = play(name, name, seed=2)
    assert r.west == r.east == name


def test_watch_shows_the_trained_team_and_the_fresh_one_learns():
    """``antsoccer watch braitenberg brian``'s game: the packaged table, frozen; with
    ``braitenberg-fresh`` the learner starts uniform and its table moves."""
    from antsoccer.live import LiveGame

    trained = LiveGame("braitenberg", "brian", seed=4)
    np.testing.assert_array_equal(trained.q, packaged_table().acted)
    fresh = LiveGame("braitenberg-fresh", "brian", seed=4)
    assert not fresh.q.any()
    for _ in range(600):  # 30 s of play
        trained.step()
        fresh.step()
    np.testing.assert_array_equal(trained.q, packaged_table().acted)
    assert fresh.q.any()
