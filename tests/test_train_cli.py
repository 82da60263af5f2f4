"""`antsoccer train` and `antsoccer table` end to end."""

from __future__ import annotations

import json

import numpy as np
import pytest

from antsoccer.cli import main
from antsoccer.commands import train as train_command
from antsoccer.learning.table import ExperienceTable
from antsoccer.teams import braitenberg as B


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_train_saves_and_reloads_the_table(tmp_path, capsys):
    table = tmp_path / "t.json"
    code, out, err = run(capsys, "train", "--against", "empty", "--games", "3", "--seed", "5",
                         "--table", str(table), "--length", "30")
    assert code == 0, err
    assert "score-rate" in out and "table saved" in out
    t = ExperienceTable.load(table)
    assert t.games_played == 3 and np.any(t.q != 0)
    code, out, err = run(capsys, "train", "--against", "null", "--games", "2", "--table",
                         str(table), "--length", "30", "--json")
    assert code == 0, err
    data = json.loads(out)
    assert data["games_played_total"] == 5
    assert [g["game"] for g in data["games"]] == [1, 2]
    assert set(data["games"][0]) >= {"game", "own_goals", "opp_goals", "score_rate"}


def test_train_prints_running_means_every_10_games(tmp_path, capsys):
    code, out, _ = run(capsys, "train", "--against", "empty", "--games", "10", "--table",
                       str(tmp_path / "t.json"), "--length", "5")
    assert code == 0
    assert "after 10 games: mean score-rate of the last 10" in out
    assert out.count("score-rate") == 12  # 10 games, the block line, the summary


def test_train_json_east_side_params_and_config(tmp_path, capsys):
    cfg = tmp_path / "c.json"
    cfg.write_text(json.dumps({"K": 0.6, "HS": 5}))
    code, out, err = run(capsys, "train", "--against", "null", "--games", "2", "--table",
                         str(tmp_path / "t.json"), "--config", str(cfg), "--param", "D=5",
                         "--side", "east", "--length", "20", "--json")
    assert code == 0, err
    data = json.loads(out)
    assert data["side"] == "east" and len(data["games"]) == 2
    for g in data["games"]:
        own, opp = g["own_goals"], g["opp_goals"]
        assert isinstance(own, int) and isinstance(opp, int)
        assert isinstance(g["score_rate"], float)
    saved = ExperienceTable.load(tmp_path / "t.json")
    c = saved.config
    assert (c.exploration_k, c.history_size, c.delayed_reward) == (0.6, 5, 5.0)


def test_freeze_leaves_the_table_untouched(tmp_path, capsys):
    table = tmp_path / "t.json"
    run(capsys, "train", "--against", "empty", "--games", "1", "--table", str(table),
        "--length", "10")
    before = table.read_text()
    code, out, _ = run(capsys, "train", "--against", "empty", "--games", "1", "--table",
                       str(table), "--length", "10", "--freeze")
    assert code == 0 and "not saved" in out
    assert table.read_text() == before


def test_ctrl_c_saves_the_games_done(tmp_path, capsys, monkeypatch):
    real = train_command.play_game
    calls = {"n": 0}

    def play(*a, **k):
        calls["n"] += 1
        if calls["n"] == 3:
            raise KeyboardInterrupt
        return real(*a, **k)

    monkeypatch.setattr(train_command, "play_game", play)
    table = tmp_path / "t.json"
    code, out, _ = run(capsys, "train", "--against", "empty", "--games", "5", "--table",
                       str(table), "--length", "10", "--json")
    assert code == 130
    data = json.loads(out)
    assert data["interrupted"] is True and len(data["games"]) == 2
    assert ExperienceTable.load(table).games_played == 2


@pytest.mark.parametrize("argv, words", [
    (["--against", "nosuchteam", "--games", "1"], "unknown team 'nosuchteam'"),
    (["--against", "empty", "--games", "0"], "expected a positive integer"),
    (["--against", "empty", "--games", "-2"], "expected a positive integer"),
    (["--against", "empty", "--param", "K=7"], "K (exploration_k) must be in [0, 1]"),
    (["--against", "empty", "--param", "nonsense"], "NAME=VALUE"),
])
def test_bad_inputs_exit_2_with_one_line(tmp_path, capsys, argv, words):
    code = None
    try:
        code = main(["train", *argv, "--table", str(tmp_path / "t.json")])
    except SystemExit as exc:  # argparse errors
        code = exc.code
    _, err = capsys.readouterr()
    assert code == 2
    assert words in err
    assert len(err.strip().splitlines()) == 1


def test_corrupt_or_incompatible_table_exits_2(tmp_path, capsys):
    table = tmp_path / "t.json"
    table.write_text('{"format": "antsoccer-experience-table", "version": 1, "q": [[1, ')
    code, _, err = run(capsys, "train", "--against", "empty", "--games", "1", "--table",
                       str(table))
    assert code == 2 and "corrupt JSON" in err and len(err.strip().splitlines()) == 1
    ExperienceTable.uniform(B.LearnerConfig(grid_rows=4, grid_cols=4)).save(table)
    code, _, err = run(capsys, "train", "--against", "empty", "--games", "1", "--table",
                       str(table), "--param", "GD=3x3")
    assert code == 2 and "GD 4x4 differs" in err


def test_table_command_prints_the_mapping_and_draws_it(tmp_path, capsys):
    table = tmp_path / "t.json"
    run(capsys, "train", "--against", "empty", "--games", "2", "--table", str(table),
        "--length", "30", "--param", "GD=3x3")  # the paper's grid: 81 states
    png = tmp_path / "t.png"
    code, out, err = run(capsys, "table", str(table), "--png", str(png))
    assert code == 0, err
    lines = out.splitlines()
    assert "81 states x 5 actions" in lines[0]
    assert len([x for x in lines if x.strip().split(" ")[0].isdigit()]) == 81
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    code, out, _ = run(capsys, "table", str(table), "--json")
    data = json.loads(out)
    assert len(data["mapping"]) == 81
    probs = data["mapping"][0]["probabilities"]
    assert list(probs) == ["attack", "support", "defend", "pass_closest", "pass_forward"]
    assert sum(probs.values()) == pytest.approx(1.0)
    code, _, err = run(capsys, "table", str(tmp_path / "missing.json"))
    assert code == 2 and "does not exist" in err
