"""The paper's study at the paper's size by default, and on a real two-node Ray cluster."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

from antsoccer.cli import build_parser
from antsoccer.experiments.store import RESULT_COLUMNS, ResultsStore
from antsoccer.experiments.sweep import SweepConfig

HERE = Path(__file__).parent


def test_sweep_plays_the_papers_300_games_per_stage_by_default():
    args = build_parser().parse_args(["sweep", "--param", "K=0.3,0.7"])
    assert args.games == 300
    assert SweepConfig(params=(("K", ("0.3",)),)).games_per_stage == 300


def rows(out: Path) -> list[tuple]:
    with ResultsStore.open_existing(out) as st:
        return [tuple(json.dumps(r[c]) for c in RESULT_COLUMNS) for r in st.games()]


def _private_network() -> str | None:
    """Why a private network namespace cannot be had here (None if it can)."""
    if not shutil.which("unshare") or not shutil.which("ip"):
        return "needs unshare and ip (util-linux, iproute2)"
    probe = subprocess.run(["unshare", "--net", "ip", "link", "set", "lo", "up"],
                           capture_output=True, text=True)
    if probe.returncode != 0:
        return f"cannot make a private network namespace: {probe.stderr.strip()}"
    return None


def test_sweep_on_a_two_node_ray_cluster_gives_the_local_rows(tmp_path):
    pytest.importorskip("ray", reason="Ray is optional: pip install 'antsoccer[ray]'")
    why = _private_network()
    if why:
        pytest.skip(f"the cluster must stay on loopback; {why}")
    sweep = ["sweep", "--param", "K=0.3,0.7", "--seeds", "1", "--games", "1", "--length",
             "5", "--opponents", "empty,null"]
    local = subprocess.run([sys.executable, "-m", "antsoccer", *sweep, "--workers", "2",
                            "--out", str(tmp_path / "local")], capture_output=True, text=True,
                           timeout=300)
    assert local.returncode == 0, local.stderr
    port = 47000 + (hash(str(tmp_path)) % 2000) * 4
    # Ray's sockets need a short path; the cluster runs in a private network namespace,
    # where this machine has no address but 127.0.0.1 (Ray would otherwise pick eth0's)
    with tempfile.TemporaryDirectory(prefix="asray", dir="/tmp") as temp:
        run = subprocess.run(
            ["unshare", "--net", sys.executable, str(HERE / "ray_cluster_run.py"), temp,
             str(port), "--", sys.executable, "-m", "antsoccer", *sweep, "--executor", "ray",
             "--address", f"127.0.0.1:{port}", "--out", str(tmp_path / "ray")],
            capture_output=True, text=True, timeout=600)
        logs = "".join(p.read_text() for p in Path(temp).glob("*.log"))
    assert run.returncode == 0, run.stderr[-3000:] + logs[-3000:]
    got = rows(tmp_path / "ray")
    assert len(got) == 2 * 2  # two units of two one-game stages
    assert got == rows(tmp_path / "local")
