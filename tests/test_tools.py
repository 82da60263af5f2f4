"""The maintainer's tools in tools/ (not part of the package): they measure what they claim,
and tools/README.md names every one."""

from __future__ import annotations

import importlib
import re
import subprocess
import sys
from pathlib import Path

TOOLS = Path(__file__).resolve().parents[1] / "tools"


def _tool(name: str):
    """The module tools/NAME.py (tools/ is on the path only while it is imported)."""
    sys.path.insert(0, str(TOOLS))
    try:
        return importlib.import_module(name)
    finally:
        sys.path.remove(str(TOOLS))


def test_bench_compare_setup_times_a_games_set_up_in_both_trees():
    """--setup prints each one-tick game's milliseconds in both trees and their ratio
    (here both trees are this one)."""
    src = Path(__file__).resolve().parents[1] / "src"
    out = subprocess.run([sys.executable, str(TOOLS / "bench_compare.py"), str(src),
                          "--setup", "--rounds", "1"], capture_output=True, text=True,
                         timeout=900)
    assert out.returncode == 0, out.stderr
    rows = {line[:28].strip(): line[28:].split() for line in out.stdout.splitlines()[1:]}
    assert set(rows) == {"learning v brian, by name", "training game v brian",
                         "gotoball v gotoball"}
    for old, new, ratio in rows.values():
        old, new, ratio = float(old), float(new), float(ratio)
        assert 0.0 < old < 50.0 and 0.0 < new < 50.0
        # the times are printed to 0.001 ms and the ratio to 0.01: bounds of those roundings
        lo = (new - 0.0005) / (old + 0.0005) - 0.005
        hi = (new + 0.0005) / max(old - 0.0005, 1e-9) + 0.005
        assert lo <= ratio <= hi, (old, new, ratio)


def test_game_digest_is_the_games_and_nothing_else():
    """The same games give the same digest; another game (one more seed) another."""
    digest = _tool("game_digest").digest
    pairs = [("gotoball", "gotoball")]
    one = digest(pairs, 1)
    assert len(one) == 64 and digest(pairs, 1) == one
    assert digest(pairs, 2) != one


def test_learning_fingerprint_is_the_closed_loop_and_nothing_else(monkeypatch):
    """The same curricula give the same fingerprint; another game (one more stage) changes
    it.  (Two settings and three short stages here: the tool's own are longer.)"""
    fp = _tool("learning_fingerprint")
    monkeypatch.setattr(fp, "SETTINGS", {"default": {}, "accum": {"replacing_traces": False}})
    monkeypatch.setattr(fp, "STAGES", ["empty", "null", "brian"])
    one = fp.fingerprint()
    assert set(one) == {"default/0", "default/1", "accum/0", "accum/1"}
    assert fp.fingerprint() == one
    monkeypatch.setattr(fp, "STAGES", ["empty", "null", "brian", "brian"])
    two = fp.fingerprint()
    assert all(two[k] != one[k] for k in one)


def test_the_readme_names_every_tool_and_nothing_else():
    readme = (TOOLS / "README.md").read_text()
    named = set(re.findall(r"^\| `([^`]+)` \|", readme, re.M))
    present = {p.name + ("/" if p.is_dir() else "") for p in TOOLS.iterdir()
               if p.name != "README.md" and not p.name.startswith((".", "__"))}
    assert named == present
