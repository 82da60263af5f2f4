"""End-to-end tests of the command line: real entry point, real files, real exit codes."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
from conftest import log_path

from antsoccer.cli import main
from antsoccer.recording import Recording


def cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "antsoccer", *args], capture_output=True,
                          text=True, timeout=600)


def test_play_prints_scores_and_summary():
    out = cli("play", "gotoball", "null", "--games", "2", "--seed", "5")
    assert out.returncode == 0, out.stderr
    lines = out.stdout.strip().splitlines()
    assert lines[0].startswith("game    1  seed      5  gotoball")
    assert "2 games: mean goals gotoball" in lines[-1]


def test_play_json(capsys):
    assert main(["play", "GoToBall", "NullTeam", "--games", "3", "--seed", "2", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert [g["seed"] for g in data["games"]] == [2, 3, 4]
    assert set(data["games"][0]) == {"seed", "west_goals", "east_goals"}
    s = data["summary"]
    assert s["west_wins"] + s["draws"] + s["east_wins"] == 3
    assert s["west_mean_goals"] == sum(g["west_goals"] for g in data["games"]) / 3


def test_play_is_reproducible(capsys):
    main(["play", "gotoball", "gotoball", "--games", "2", "--seed", "9", "--json"])
    first = capsys.readouterr().out
    main(["play", "gotoball", "gotoball", "--games", "2", "--seed", "9", "--json"])
    assert capsys.readouterr().out == first


def test_record_and_render(tmp_path, capsys):
    rec = tmp_path / "g.npz"
    assert main(["play", "gotoball", "empty", "--length", "20", "--record", str(rec)]) == 0
    r = Recording.load(rec)
    assert r.n_ticks == 401 and r.robots.shape == (401, 5, 3)
    assert r.meta["teams"] == ["gotoball", "empty"]
    for out in ("g.png", "g.gif"):
        assert main(["render", str(rec), "--out", str(tmp_path / out), "--from", "2",
                     "--to", "6"]) == 0
        assert (tmp_path / out).stat().st_size > 1000
    from PIL import Image

    img = Image.open(tmp_path / "g.png")
    assert img.size[0] == 640
    # the field is green and the robots are drawn in the West colour
    import numpy as np

    pixels = np.asarray(img.convert("RGB")).reshape(-1, 3)
    assert np.all(pixels == (34, 120, 52), axis=1).sum() > len(pixels) // 3
    assert np.all(pixels == (40, 110, 230), axis=1).any()


def test_replay_teambots_json():
    path = log_path("g_GoToBall_BasicTeam")
    cli("replay-teambots", str(path), "--seed", "2", "--json")  # the cache is warm after it
    out = cli("replay-teambots", str(path), "--seed", "2", "--json")
    assert out.returncode == 0, out.stderr
    assert out.stderr == ""  # a warm cache compiles nothing: no compile notice
    data = json.loads(out.stdout)
    assert data["ticks_compared"] == 12001
    assert data["first_divergent_tick"] is None
    assert data["max_position_error"] == 0.0
    assert data["final_score"] == data["logged_final_score"] == [11, 9]


def test_replay_with_the_wrong_seed_diverges(capsys):
    path = log_path("g_GoToBall_BasicTeam")
    assert main(["replay-teambots", str(path), "--seed", "3", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["first_divergent_tick"] is not None and data["max_position_error"] > 0


@pytest.mark.parametrize(("args", "message"), [
    (["play", "nosuchteam", "null"], "unknown team 'nosuchteam'"),
    (["play", "null", "null", "--games", "0"], "expected a positive integer, got 0"),
    (["play", "null", "null", "--games", "-3"], "expected a positive integer"),
    (["play", "null", "null", "--length", "0"], "expected a positive number"),
    (["play", "null", "null", "--length", "-5"], "expected a positive number"),
    (["play", "null", "null", "--team-size", "12"], "team size must be in 1..11, got 12"),
    (["play", "null", "null", "--team-size", "0"], "team size must be in 1..11"),
    (["play", "null", "null", "--field", "1.0x0.8"], "field too small for the formation"),
    (["play", "null", "null", "--field", "big"], "--field must look like"),
    (["render", "missing.npz", "--out", "x.png"], "no such file"),
    (["replay-teambots", "missing.log.gz", "--seed", "1"], "no such file"),
])
def test_bad_input_is_refused_with_one_line(args, message):
    out = cli(*args)
    assert out.returncode == 2
    err = out.stderr.strip()
    assert message in err
    assert len(err.splitlines()) == 1 and "Traceback" not in err


def test_malformed_files_are_refused(tmp_path):
    bad_log = tmp_path / "bad.log"
    bad_log.write_text("0 0 0 0 1 2 3\n")
    out = cli("replay-teambots", str(bad_log), "--seed", "1")
    assert out.returncode == 2 and "malformed TeamBots log" in out.stderr
    bad_rec = tmp_path / "bad.npz"
    bad_rec.write_bytes(b"PK\x03\x04 this is not a zip")
    out = cli("render", str(bad_rec), "--out", str(tmp_path / "x.png"))
    assert out.returncode == 2 and "not an antsoccer recording" in out.stderr
    assert not (tmp_path / "x.png").exists()


def test_teams_lists_the_registry(capsys):
    assert main(["teams"]) == 0
    out = capsys.readouterr().out
    for name in ("empty", "null", "gotoball"):
        assert name in out


def test_replay_decisions_and_closed_loop_json(capsys):
    path = str(log_path("g_GoToBall_BasicTeam"))
    assert main(["replay-teambots", path, "--seed", "2", "--teams", "GoToBall", "BasicTeam",
                 "--decisions", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["decisions_compared"] == 12001 * 10
    assert data["decision_mismatches"] == {"heading": 0, "speed": 0, "kick": 0}
    assert main(["replay-teambots", path, "--seed", "2", "--teams", "gotoball", "basic",
                 "--closed-loop", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["first_divergent_tick"] is None
    assert data["final_score"] == data["logged_final_score"] == [11, 9]


def test_decisions_need_teams():
    out = cli("replay-teambots", "x.log", "--seed", "1", "--decisions")
    assert out.returncode == 2 and "need --teams" in out.stderr


def test_tournament_table_csv_and_json(tmp_path, capsys):
    csv_path = tmp_path / "r.csv"
    assert main(["tournament", "gotoball", "null", "brian", "--games", "2", "--length", "30",
                 "--workers", "2", "--out", str(csv_path), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    pairs = {(r["team_a"], r["team_b"]) for r in data["results"]}
    assert len(pairs) == 6 and ("null", "gotoball") in pairs and ("gotoball", "null") in pairs
    for r in data["results"]:
        assert r["games"] == 2 == r["a_wins"] + r["draws"] + r["b_wins"]
    rows = csv_path.read_text().strip().splitlines()
    assert rows[0] == "west,east,seed,west_goals,east_goals" and len(rows) == 1 + 12
    # the same games again, sequentially: identical results
    assert main(["tournament", "gotoball", "null", "brian", "--games", "2", "--length", "30",
                 "--workers", "1", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["results"] == data["results"]


def test_ctrl_c_while_parsing_is_one_line(monkeypatch, capsys):
    """Ctrl-C before the command starts (building the parser, reading arguments): one
    line and exit 130, no traceback."""
    import antsoccer.cli as cli_module

    def interrupted():
        raise KeyboardInterrupt

    monkeypatch.setattr(cli_module, "build_parser", interrupted)
    assert main(["play", "null", "null"]) == 130
    assert capsys.readouterr().err == "antsoccer: interrupted\n"
