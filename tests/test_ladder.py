"""``antsoccer ladder``: the round robin, its store and resume, and the rating."""

from __future__ import annotations

import json
import sqlite3

import numpy as np
import pytest

from antsoccer.cli import main
from antsoccer.experiments import ladder
from antsoccer.experiments.runner import InlineExecutor, LocalExecutor
from antsoccer.experiments.store import PAIR_RESULT_COLUMNS, ResultsStore
from antsoccer.teams.registry import ladder_team_names

TEAMS = ("brian", "gotoball", "null")
TINY = ["--teams", "brian,gotoball,null", "--games", "2", "--length", "5", "--workers", "1",
        "--bootstrap", "50"]


def results(store) -> list[tuple]:
    return [tuple(g[c] for c in PAIR_RESULT_COLUMNS) for g in store.pair_games()]


def tiny_config(games: int = 2, length: float = 5.0, teams=TEAMS) -> ladder.LadderConfig:
    from antsoccer.config import MatchConfig, RulesConfig

    return ladder.LadderConfig(teams=tuple(sorted(teams)), games=games, seed=0,
                               match=MatchConfig(rules=RulesConfig(length_s=length)))


def test_cli_end_to_end(tmp_path, capsys):
    out = tmp_path / "lad"
    assert main(["ladder", *TINY, "--out", str(out), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["games"] == 6 and data["played_now"] == 6  # 3 pairs x 2 games
    assert sorted(r["team"] for r in data["ratings"]) == sorted(TEAMS)
    assert [r["rank"] for r in data["ratings"]] == [1, 2, 3]
    for r in data["ratings"]:
        assert r["games"] == 4 and r["wins"] + r["draws"] + r["losses"] == 4
        assert r["low"] <= r["rating"] <= r["high"]
    assert abs(sum(r["rating"] for r in data["ratings"])) < 1e-6  # mean 0
    assert (out / "ladder.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert json.loads((out / "ladder.json").read_text())["ratings"] == data["ratings"]
    db = sqlite3.connect(out / "results.sqlite")
    rows = db.execute("SELECT west, east, game FROM pair_games").fetchall()
    assert sorted(rows) == sorted((a, b, 0) for a in TEAMS for b in TEAMS if a != b)
    # both sides of a pair play the same seed
    seeds = dict(((w, e), s) for w, e, s in
                 db.execute("SELECT west, east, game_seed FROM pair_games"))
    assert seeds["brian", "null"] == seeds["null", "brian"]
    assert seeds["brian", "null"] != seeds["brian", "gotoball"]
    # the same command again plays nothing and prints the table and the matrix
    assert main(["ladder", *TINY, "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "0 games played now" in text
    assert "head to head" in text and "95% interval" in text
    table = text.splitlines()[1:4]
    assert [line.split()[1] for line in table] == [r["team"] for r in data["ratings"]]


def test_interrupted_run_resumes_to_the_same_rows(tmp_path):
    cfg = tiny_config(games=4)
    with ResultsStore(tmp_path / "a" / "results.sqlite", cfg.to_dict()) as st:
        assert ladder.run(cfg, st, InlineExecutor()) == 12
        whole = results(st)
    calls = []

    def stop_after_two(rows):
        calls.append(rows)
        if len(calls) == 2:
            raise KeyboardInterrupt

    with ResultsStore(tmp_path / "b" / "results.sqlite", cfg.to_dict()) as st, \
            pytest.raises(KeyboardInterrupt):
        ladder.run(cfg, st, InlineExecutor(), on_progress=stop_after_two)
    with ResultsStore(tmp_path / "b" / "results.sqlite", cfg.to_dict()) as st:
        kept = len(st.pair_games())
        assert 0 < kept < 12  # the chunks stored before Ctrl-C are kept
        assert ladder.run(cfg, st, InlineExecutor()) == 12 - kept
        assert results(st) == whole


def test_worker_pool_plays_the_same_games(tmp_path):
    cfg = tiny_config()
    with ResultsStore(tmp_path / "a" / "results.sqlite", cfg.to_dict()) as st:
        ladder.run(cfg, st, InlineExecutor())
        inline = results(st)
    with ResultsStore(tmp_path / "b" / "results.sqlite", cfg.to_dict()) as st:
        ladder.run(cfg, st, LocalExecutor(2))
        assert results(st) == inline


def test_another_configuration_in_the_same_directory_is_refused(tmp_path, capsys):
    out = str(tmp_path / "lad")
    assert main(["ladder", *TINY, "--out", out, "--json"]) == 0
    capsys.readouterr()
    assert main(["ladder", *TINY, "--seed", "1", "--out", out]) == 2
    assert "another configuration" in capsys.readouterr().err


def test_stronger_team_is_rated_above_weaker():
    """BrianTeam beats NullTeam (five robots that never move) in every 60 s game."""
    from antsoccer.parallel import play_one

    cfg = tiny_config(games=8, length=60.0, teams=("brian", "null"))
    games = []
    for job in cfg.jobs():
        games += ladder.play_pair_games(*job)
    assert len(games) == 8
    r = {x.team: x for x in ladder.rate(games, list(cfg.teams), resamples=200, seed=0)}
    assert r["brian"].rank == 1 and r["null"].rank == 2
    assert r["brian"].low > r["null"].high
    assert r["brian"].wins == 8  # so the virtual draw alone keeps the rating finite
    assert np.isfinite(r["brian"].rating) and r["brian"].rating < 1000
    assert play_one(("brian", "null", games[0]["game_seed"], cfg.match.to_dict()))[
        "west_goals"] == next(g for g in games if g["west"] == "brian")["west_goals"]


def _synthetic_games(strength: dict, per_pair: int, seed: int, draw: float = 0.0):
    """Outcomes drawn from a Bradley-Terry model with the given log-strengths."""
    rng = np.random.default_rng(seed)
    games = []
    teams = sorted(strength)
    for a in teams:
        for b in teams:
            if a == b:
                continue
            p = 1 / (1 + np.exp(strength[b] - strength[a]))
            for i in range(per_pair):
                u = rng.random()
                w, e = ((1, 1) if u < draw else (1, 0) if u < draw + (1 - draw) * p
                        else (0, 1))
                games.append({"west": a, "east": b, "game": i, "west_goals": w,
                              "east_goals": e})
    return games


def test_rating_recovers_a_known_order():
    strength = {"a": 2.0, "b": 1.0, "c": 0.0, "d": -1.5}
    games = _synthetic_games(strength, per_pair=200, seed=3)
    r = ladder.rate(games, sorted(strength), resamples=100, seed=1)
    assert [x.team for x in r] == ["a", "b", "c", "d"]
    fitted = {x.team: x.rating / ladder.ELO for x in r}
    truth = {k: v - np.mean(list(strength.values())) for k, v in strength.items()}
    for k in strength:
        assert abs(fitted[k] - truth[k]) < 0.25
        x = next(y for y in r if y.team == k)
        assert x.low < x.rating < x.high


def test_draws_count_half_a_win():
    # a drew all its games with b; b and c beat each other equally often
    games = [{"west": "a", "east": "b", "west_goals": 1, "east_goals": 1}] * 10 + \
        [{"west": "b", "east": "a", "west_goals": 0, "east_goals": 0}] * 10
    r = {x.team: x for x in ladder.rate(games, ["a", "b"], resamples=20)}
    assert r["a"].rating == pytest.approx(0.0, abs=1e-6)
    assert r["b"].rating == pytest.approx(0.0, abs=1e-6)
    assert r["a"].draws == 20 and r["a"].score == 0.5
    wins = [{"west": "a", "east": "b", "west_goals": 1, "east_goals": 0}] * 10 + \
        [{"west": "b", "east": "a", "west_goals": 1, "east_goals": 1}] * 10
    r = {x.team: x for x in ladder.rate(wins, ["a", "b"], resamples=0)}
    # a scores 15 of 20 points: with the virtual draw 15.5 : 5.5
    assert (r["a"].rating - r["b"].rating) / ladder.ELO == pytest.approx(np.log(15.5 / 5.5))


@pytest.mark.parametrize("args, message", [
    (["--teams", "brian,nosuchteam"], "unknown team 'nosuchteam'"),
    (["--teams", "brian,BrianTeam"], "at least two different teams"),
    (["--teams", "brian,empty"], "fields no robots"),
    (["--teams", "brian,null", "--games", "3"], "even number"),
])
def test_bad_input_is_one_clear_line(tmp_path, capsys, args, message):
    assert main(["ladder", *args, "--out", str(tmp_path / "x")]) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "x" / "results.sqlite").exists()


def test_default_teams_are_every_built_in_team_with_robots():
    from antsoccer.teams import registry

    teams = ladder.default_teams()
    assert "empty" not in teams and {"null", "market", "braitenberg", "brian"} <= set(teams)
    assert set(ladder_team_names()) <= set(teams)
    compiled = [s for s in registry._REGISTRY.values() if s.python_class is None and
                s.robots != 0]
    assert len(teams) == len({s.team_id for s in compiled})  # each kernel once
    assert ladder.origin("DoogHomoG") == "ladder" and ladder.origin("aik") == "classic"
    assert ladder.origin("market") == "paper"


# -- the graded opponent set: every ladder team plays wherever an opponent is named ----------
def test_every_ladder_team_is_a_valid_opponent_by_any_case():
    import argparse

    from antsoccer.commands import reproduce
    from antsoccer.envs.batch import EnvConfig
    from antsoccer.teams.registry import get_team

    teams = ladder_team_names()
    assert len(teams) >= 12
    p = argparse.ArgumentParser()
    reproduce.add_arguments(p)
    for t in teams:
        mixed = t[0].upper() + t[1:-1] + t[-1].upper()  # e.g. DooghomoG
        assert get_team(mixed).name == get_team(t.upper()).name == t
        assert EnvConfig(opponent=mixed).opponent == mixed  # validated: a compiled team
        cfg = reproduce.config_from(p.parse_args(["--opponents", f"null,{mixed}"]))
        assert cfg.opponents == ("null", t)


def test_a_ladder_team_plays_train_reproduce_tournament_and_the_envs(tmp_path, capsys):
    """DoogHomoG (by its TeamBots class name) through every consumer, in short games."""
    from antsoccer.experiments.curriculum import UnitSpec, play_chunk

    assert main(["train", "--against", "DoogHomoG", "--games", "1", "--length", "2",
                 "--table", str(tmp_path / "t.json"), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["against"] == "dooghomog"
    assert main(["tournament", "DoogHomoG", "brian", "--games", "1", "--length", "2",
                 "--workers", "1", "--json"]) == 0
    assert {r["team"] for r in json.loads(capsys.readouterr().out)["table"]} == {
        "dooghomog", "brian"}
    rows, _, _ = play_chunk("c", 0, UnitSpec(stages=(("dooghomog", 1),), length_s=2.0
                                             ).to_dict(), None, 1)
    assert rows[0]["opponent"] == "dooghomog"
    pytest.importorskip("gymnasium")
    pytest.importorskip("pettingzoo")
    import gymnasium as gym

    import antsoccer.envs as E

    env = gym.make("antsoccer/Soccer5v5-v0", opponent="DoogHomoG", length_s=2.0)
    env.reset(seed=1)
    done = False
    while not done:
        _, _, term, trunc, _ = env.step(env.action_space.sample())
        done = term or trunc
    par = E.soccer_parallel_env(opponent="DoogHomoG", length_s=2.0)
    par.reset(seed=2)
    steps = 0
    while par.agents:
        par.step({a: par.action_space(a).sample() for a in par.agents})
        steps += 1
    assert steps > 0


def test_breakdown_and_bench_cover_every_ladder_team(capsys):
    from antsoccer import breakdown
    from antsoccer.bench import available_cases
    from antsoccer.commands.bench import print_ladder

    cases = breakdown.breakdown_cases(available_cases())
    assert set(ladder_team_names()) <= {n for c in cases for n in c}
    rows = [{"west": t, "east": "brian", "games": 3, "meets_goal": k % 2 == 0,
             "sim_seconds_per_wall_second": 9000.0 - 2000 * (k % 2)}
            for k, t in enumerate(ladder_team_names())]
    print_ladder(rows)
    lines = capsys.readouterr().out.strip().splitlines()
    assert len(lines) == 2 + len(rows)
    assert lines[2].split()[:3] == [rows[0]["west"], "v", "brian"]
    assert lines[2].endswith("met") and lines[3].endswith("MISSED")
    assert len({line.rfind("  ") for line in lines[1:]}) == 1  # columns aligned


def test_the_published_ladder_orders_registered_teams_bottom_up():
    from antsoccer.errors import ConfigError
    from antsoccer.teams.registry import get_team

    for length in (120.0, 600.0):
        order = ladder.ladder_order(length)
        lad = next(x for x in ladder.published() if x["length_s"] == length)
        ratings = [r["rating"] for r in lad["ratings"]]
        assert ratings == sorted(ratings, reverse=True)
        assert order == [r["team"] for r in lad["ratings"]][::-1]  # weakest first
        assert ladder.ladder_order(length, weakest_first=False) == order[::-1]
        assert all(get_team(t).name == t for t in order)
        assert lad["games_per_pair"] >= 20 and lad["command"].startswith("antsoccer ladder")
    with pytest.raises(ConfigError, match="no published ladder"):
        ladder.ladder_order(30.0)
