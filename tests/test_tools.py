"""The measuring tools in tools/ (not part of the package): they count what they claim."""

from __future__ import annotations

import importlib
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

TOOLS = Path(__file__).resolve().parents[1] / "tools"


def _tool(name: str):
    """The module tools/NAME.py (tools/ is on the path only while it is imported)."""
    sys.path.insert(0, str(TOOLS))
    try:
        return importlib.import_module(name)
    finally:
        sys.path.remove(str(TOOLS))


def test_trig_census_counts_every_call_of_a_known_game():
    """GoToBall takes one atan2 per robot per tick (the ball's bearing); the physics turns
    every robot in four lane passes of ten arguments.  The counted game is the compiled one."""
    out = subprocess.run([sys.executable, str(TOOLS / "trig_census.py"), "--seconds", "1",
                          "--cases", "gotoball:gotoball"], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stderr
    rows = [line.split() for line in out.stdout.splitlines() if line.startswith("gotoball v")]
    physics = [r for r in rows if r[3] == "physics"]
    teams = [r for r in rows if r[3] == "gotoball"]
    assert len(physics) == 1 and len(teams) == 2
    assert physics[0][5:7] == ["4.0", "40.0"]  # lane passes and their arguments per tick
    for r in teams:
        assert r[4] == "5.0" and r[5] == "0.0"
        assert " ".join(r[9:]) == "atan2 5.0"
    assert "final state equals the compiled game's" in out.stdout


def test_profile_compiled_demangles_numba_names():
    short_name = _tool("profile_compiled").short_name
    mangled = "_ZN9antsoccer5teams6market6decideB4v284B36c8tJTIeFIjxB2IKSgI4Crv_3dE238World"
    assert short_name(mangled) == "antsoccer.teams.market.decide"
    assert short_name("_ZN9antsoccer3sim6fdlibm6sincosB4v135Ed") == "antsoccer.sim.fdlibm.sincos"
    assert short_name("_PyEval_EvalFrameDefault") == "_PyEval_EvalFrameDefault"


CACHE_IR = """
define i32 @"_ZN9antsoccer5teams8dispatch21_decide_one_team_impl3oneB3v4c8t"(double %a) {
entry:
  %x = call double @_ZN9antsoccer3sim6fdlibm5atan2B3v60B52c8t(double %a, double %a)
  %y = call double @llvm.sqrt.f64(double %x)
  br label %next
next:
  %z = call double @_ZN9antsoccer3sim6fdlibm5atan2B3v73B52c8t(double %y, double %a)
  ret i32 0
}
define i32 @other(double %a) {
entry:
  %w = call double @_ZN9antsoccer3sim6fdlibm6sincosB3v1E(double %a)
  ret i32 0
}
"""


def test_cache_inlining_counts_instructions_and_calls_of_the_kernel_alone():
    """Labels are not instructions, intrinsics are not calls, two copies of atan2 (other
    per-compile ids) are one callee, and a function without the name part is left out."""
    (summary,) = _tool("cache_inlining")._ir_summary(CACHE_IR, "_decide_one_team_impl").values()
    assert summary == {"instructions": 5, "calls": {"antsoccer.sim.fdlibm.atan2": 2}}


ANNOTATE = """
import sys
sys.path.insert(0, sys.argv[1])
from numba import njit
from profile_compiled import annotate, compiled_functions, short_name

@njit
def probe_sum(a, b):
    return a * b + 1.0

probe_sum(2.0, 3.0)
fns = compiled_functions()
addr = [a for a, s in fns if short_name(s) == '__main__.probe_sum'][0]
annotate(fns, [addr] * 3 + [addr + 10 ** 9], '__main__.probe_sum', lines=2)
"""


@pytest.mark.skipif(shutil.which("objdump") is None, reason="objdump (binutils) is not installed")
def test_profile_compiled_annotates_the_hottest_instruction():
    """Samples at a compiled function's first instruction are all that function's (one
    outside it is not counted), disassembled from the live process."""
    out = subprocess.run([sys.executable, "-c", ANNOTATE, str(TOOLS)], capture_output=True,
                         text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert "__main__.probe_sum: 3 samples" in out.stdout
    assert "+00000 100.0 %" in out.stdout


def _ab_inprocess(old_file: Path, *more: str, private: bool = False):
    """The tool on one GoToBall game; numba's usual cache unless `private` (the tool's
    default, which compiles everything afresh: slower to start)."""
    cache = [] if private else ["--shared-cache"]
    return subprocess.run([sys.executable, str(TOOLS / "ab_inprocess.py"), str(old_file),
                           "--case", "gotoball:gotoball", "--games", "1", "--pairs", "4",
                           "--reps", "1", *cache, *more], capture_output=True, text=True,
                          timeout=900)


def test_ab_inprocess_times_an_old_copy_and_checks_it_against_the_game(tmp_path):
    """An unchanged copy of a team's module decides every tick as the recorded game did
    and gets a ratio; a copy that drives at half speed is caught (exit status 1)."""
    src = (Path(__file__).resolve().parents[1] / "src" / "antsoccer" / "teams"
           / "gotoball.py").read_text()
    same = tmp_path / "same" / "antsoccer" / "teams" / "gotoball.py"
    slow = tmp_path / "slow" / "antsoccer" / "teams" / "gotoball.py"
    for path, text in ((same, src), (slow, src.replace("C_SPEED] = 1.0", "C_SPEED] = 0.5"))):
        path.parent.mkdir(parents=True)
        path.write_text(text)
    out = _ab_inprocess(same)
    assert out.returncode == 0, out.stderr
    assert "gotoball:gotoball, gotoball (W): 2401 ticks; differing from the game: old 0, new 0" \
        in out.stdout
    assert "new/old median" in out.stdout and "4 pairs" in out.stdout
    out = _ab_inprocess(slow)
    assert out.returncode == 1, out.stderr
    assert "differing from the game: old 12005, new 0" in out.stdout  # 5 robots x 2401


def test_ab_inprocess_times_whole_games_through_a_copy_of_the_game_loop(tmp_path):
    """A copy of ``match.py`` is timed over whole games: one whose loop takes the recording
    arrays too (as loops before 2026-12-22 did) plays the same game; one that stops 10
    ticks early is caught."""
    src = (Path(__file__).resolve().parents[1] / "src" / "antsoccer" / "match.py").read_text()
    head = "def run_game(st, ph, spots, wid, eid, wf, wi, ef, ei, aux, mates, opps, goals):"
    loop = "    while st.ints[I_TICK] < ph.n_ticks:\n        decide_both("
    assert head in src and loop in src
    old = tmp_path / "old" / "antsoccer" / "match.py"
    short = tmp_path / "short" / "antsoccer" / "match.py"
    for path, text in (
            (old, src.replace(head, head[:-2] + ", r_robots, r_ball, r_score, r_aux, r_cmd):")),
            (short, src.replace(loop, loop.replace("ph.n_ticks", "ph.n_ticks - 10"), 1))):
        path.parent.mkdir(parents=True)
        path.write_text(text)
    out = _ab_inprocess(old, private=True)
    assert out.returncode == 0, out.stderr
    assert "gotoball:gotoball, whole games: 1 games; differing from the game: old 0, new 0" \
        in out.stdout
    assert "new/old median" in out.stdout
    out = _ab_inprocess(short)
    assert out.returncode == 1, out.stderr
    assert "differing from the game: old 1, new 0" in out.stdout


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


def test_ab_inprocess_times_a_helper_modules_copy_through_its_team(tmp_path):
    """With --via, the old copy of a helper module (the sensing) is what the re-executed
    team module calls: a copy that sees the ball 1 cm off is caught."""
    src = (Path(__file__).resolve().parents[1] / "src" / "antsoccer" / "sim"
           / "sensing.py").read_text()
    exact = "return vec(st.ball[BX] - st.robots[k, RX], st.ball[BY] - st.robots[k, RY])"
    assert exact in src
    off = tmp_path / "antsoccer" / "sim" / "sensing.py"
    off.parent.mkdir(parents=True)
    off.write_text(src.replace(exact, exact[:-1] + " + 0.01)"))
    out = _ab_inprocess(off, "--via", "antsoccer.teams.gotoball")
    assert out.returncode == 1, out.stderr
    assert "gotoball (W): 2401 ticks; differing from the game: old 12005, new 0" in out.stdout


def test_game_digest_is_the_games_and_nothing_else():
    """The same games give the same digest; another game (one more seed) another."""
    digest = _tool("game_digest").digest
    pairs = [("gotoball", "gotoball")]
    one = digest(pairs, 1)
    assert len(one) == 64 and digest(pairs, 1) == one
    assert digest(pairs, 2) != one
