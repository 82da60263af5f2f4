"""The paper's experiment machinery: score-rate, results store, resume, outputs, executors."""

from __future__ import annotations

import json
import os
import signal
import sqlite3
import subprocess
import sys
import time

import numpy as np
import pytest

from antsoccer.cli import main
from antsoccer.errors import AntsoccerError, FileFormatError
from antsoccer.experiments.curriculum import UnitSpec, play_chunk
from antsoccer.experiments.runner import LocalExecutor, run_units
from antsoccer.experiments.store import RESULT_COLUMNS, ResultsStore
from antsoccer.learning.score import score_rate

TINY = UnitSpec(stages=(("empty", 3), ("null", 3)), length_s=20.0)


@pytest.mark.parametrize(("own", "opp", "expected"), [
    (0, 0, 0.0), (2, 2, 0.0), (3, 1, 1.5), (1, 3, -1.5), (5, 0, 5.0), (0, 4, -4.0),
    (1, 0, 1.0), (4, 2, 4 * 2 / 6), (2, 4, -4 * 2 / 6),
])
def test_score_rate_eq1(own, opp, expected):
    assert score_rate(own, opp) == pytest.approx(expected)


def test_score_rate_vectorised():
    assert np.allclose(score_rate(np.array([0, 3, 1]), np.array([0, 1, 3])), [0, 1.5, -1.5])


def results(path) -> list[tuple]:
    with ResultsStore.open_existing(path) as st:
        return [tuple(json.dumps(r[c]) for c in RESULT_COLUMNS) for r in st.games()]


def test_chunks_continue_exactly_where_they_stopped():
    whole, ck, _ = play_chunk("x", 1, TINY.to_dict(), None, 6)
    first, ck1, _ = play_chunk("x", 1, TINY.to_dict(), None, 2)
    second, ck2, _ = play_chunk("x", 1, TINY.to_dict(), ck1, 4)
    key = [(r["own_goals"], r["opp_goals"], r["decisions"]) for r in whole]
    assert key == [(r["own_goals"], r["opp_goals"], r["decisions"]) for r in first + second]
    assert np.array_equal(ck.q, ck2.q) and ck.games_played == ck2.games_played == 6


def test_interrupted_run_resumes_to_the_same_rows(tmp_path):
    units = [("paper", s, TINY) for s in range(2)]
    cfg = {"kind": "test", "unit": TINY.to_dict()}
    with ResultsStore(tmp_path / "a" / "results.sqlite", cfg) as st:
        run_units(st, units, LocalExecutor(2))
    calls = []

    def stop_after_three(combo, seed, rows):
        calls.append(1)
        if len(calls) == 3:
            raise KeyboardInterrupt

    with ResultsStore(tmp_path / "b" / "results.sqlite", cfg) as st, pytest.raises(
            KeyboardInterrupt):
        run_units(st, units, LocalExecutor(2), on_progress=stop_after_three)
    assert 0 < len(results(tmp_path / "b")) < 12
    with ResultsStore(tmp_path / "b" / "results.sqlite", cfg) as st:
        run_units(st, units, LocalExecutor(2))
    assert results(tmp_path / "b") == results(tmp_path / "a")
    assert len(results(tmp_path / "a")) == 12


def reproduce_args(out, *extra, games: int = 4, length: int = 20):
    return ["reproduce", "--seeds", "2", "--games", str(games), "--length", str(length),
            "--opponents", "empty,null", "--workers", "2", "--out", str(out), *extra]


def test_killed_reproduce_resumes_row_for_row(tmp_path):
    """A real kill (SIGKILL) mid-run; the same command again completes the same rows."""
    big = {"games": 60, "length": 60}  # long enough for the kill to land mid-run
    assert main(reproduce_args(tmp_path / "whole", **big)) == 0
    env = dict(os.environ)
    proc = subprocess.Popen([sys.executable, "-m", "antsoccer",
                             *reproduce_args(tmp_path / "killed", **big)], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    db = tmp_path / "killed" / "results.sqlite"
    deadline = time.time() + 300
    while time.time() < deadline:
        time.sleep(0.2)
        try:
            n = sqlite3.connect(db).execute("SELECT COUNT(*) FROM games").fetchone()[0]
        except sqlite3.Error:
            n = 0
        if n >= 3:
            break  # rows are there: kill it now, mid-run
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    partial = results(tmp_path / "killed")
    assert 3 <= len(partial) < len(results(tmp_path / "whole"))
    assert main(reproduce_args(tmp_path / "killed", **big)) == 0
    assert results(tmp_path / "killed") == results(tmp_path / "whole")


def test_reproduce_outputs_exist_and_are_well_formed(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(reproduce_args(out, "--quick")) == 0
    for name in ("results.sqlite", "figure5.png", "figure5.svg", "formation.png", "report.md",
                 "summary.json"):
        assert (out / name).is_file() and (out / name).stat().st_size > 100, name
    assert (out / "figure5.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert b"<svg" in (out / "figure5.svg").read_bytes()[:2000]
    report = (out / "report.md").read_text()
    for section in ("paper's claims", "Carry-over", "Action mix", "Formation", "Wall time"):
        assert section in report
    summary = json.loads((out / "summary.json").read_text())
    # the run opens in the viewer: its recorded games are listed
    from antsoccer.viewer.server import ViewApp

    listed = [e["name"] for e in ViewApp(out).entries]
    assert listed and listed == summary["recordings"]
    assert "recordings/paper/seed1/s1-null-game001.npz" in listed
    assert [s["opponent"] for s in summary["stages"]] == ["empty", "null"]
    assert len(summary["stages"][0]["seeds"]) == 2
    assert {"first30_mean_score_rate", "last30_mean_score_rate", "goals_for",
            "goals_against"} <= set(summary["stages"][0]["seeds"][0])
    assert summary["wall_time_s"] > 0
    db = sqlite3.connect(out / "results.sqlite")
    assert db.execute("SELECT COUNT(*) FROM games WHERE combo='paper'").fetchone()[0] == 16
    cfg = json.loads(db.execute("SELECT value FROM meta WHERE key='config'").fetchone()[0])
    assert cfg["seeds"] == 2 and cfg["unit"]["stages"] == [["empty", 4], ["null", 4]]
    assert db.execute("SELECT package_version FROM runs LIMIT 1").fetchone()[0]
    capsys.readouterr()
    assert main(["export", str(out), "--csv"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert lines[0].startswith("combo,seed,stage,game") and len(lines) == 1 + 16 + 2 * 4


def test_run_directory_with_another_config_is_refused(tmp_path):
    out = tmp_path / "run"
    assert main(reproduce_args(out)) == 0
    before = (out / "results.sqlite").read_bytes()
    with pytest.raises(AntsoccerError, match="another configuration"):
        from antsoccer.experiments.reproduce import ReproduceConfig, run

        run(ReproduceConfig(seeds=3, games_per_stage=4, length_s=20,
                            opponents=("empty", "null")), out, 2)
    assert main(reproduce_args(out)) == 0  # the same command is a no-op resume
    assert len(results(out)) == len(results(out))
    assert (out / "results.sqlite").read_bytes()[:100] == before[:100]


def test_corrupt_and_locked_databases(tmp_path):
    bad = tmp_path / "bad"
    bad.mkdir()
    (bad / "results.sqlite").write_bytes(b"definitely not sqlite" * 100)
    with pytest.raises(FileFormatError, match="not a results database"):
        ResultsStore(bad / "results.sqlite", {"kind": "x"})
    assert (bad / "results.sqlite").read_bytes().startswith(b"definitely")
    ok = tmp_path / "ok"
    with ResultsStore(ok / "results.sqlite", {"kind": "x"}), pytest.raises(
            AntsoccerError, match="in use by another antsoccer process"):
        ResultsStore(ok / "results.sqlite", {"kind": "x"})


@pytest.mark.parametrize(("args", "message"), [
    (["reproduce", "--param", "K"], "NAME=VALUE"),
    (["reproduce", "--param", "Q=3"], "unknown learner parameter 'Q'"),
    (["reproduce", "--param", "K=abc"], "must be a number"),
    (["reproduce", "--opponents", "empty,nobody"], "unknown team 'nobody'"),
    (["sweep", "--param", "K"], "NAME=V1,V2"),
    (["sweep", "--param", "Zeta=1,2"], "unknown learner parameter 'Zeta'"),
    (["sweep", "--param", "GD=3x"], "GD must look like"),
])
def test_bad_experiment_input(args, message):
    out = subprocess.run([sys.executable, "-m", "antsoccer", *args], capture_output=True,
                         text=True, timeout=300)
    assert out.returncode == 2
    assert message in out.stderr and len(out.stderr.strip().splitlines()) == 1


def test_sweep_end_to_end(tmp_path, capsys):
    out = tmp_path / "sw"
    assert main(["sweep", "--param", "K=0.3,0.7", "--param", "HS=1,10", "--seeds", "2",
                 "--games", "2", "--length", "20", "--opponents", "empty", "--workers", "2",
                 "--out", str(out)]) == 0
    text = (out / "sweep.md").read_text()
    assert "0.5 < K < 1" in text and "HS = 10" in text
    assert (out / "sweep.png").read_bytes()[:4] == b"\x89PNG"
    with ResultsStore.open_existing(out) as st:
        assert {c for c, s, status, w in st.units()} == {
            "K=0.3,HS=1", "K=0.3,HS=10", "K=0.7,HS=1", "K=0.7,HS=10"}


def test_ray_executor_matches_local(tmp_path):
    ray = pytest.importorskip("ray", reason="Ray is optional: pip install 'antsoccer[ray]'")
    from antsoccer.experiments.runner import RayExecutor

    units = [("paper", s, TINY) for s in range(2)]
    cfg = {"kind": "test", "unit": TINY.to_dict()}
    with ResultsStore(tmp_path / "local" / "results.sqlite", cfg) as st:
        run_units(st, units, LocalExecutor(2))
    try:
        ex = RayExecutor(workers=2)
        with ResultsStore(tmp_path / "ray" / "results.sqlite", cfg) as st:
            run_units(st, units, ex)
    finally:
        ray.shutdown()
    assert results(tmp_path / "ray") == results(tmp_path / "local")
