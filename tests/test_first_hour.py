"""A user's first hour (issue 12): nothing of theirs overwritten, nothing unbounded, no
tracebacks, a first run that talks, and the README's promises (users' teams, the
head-to-head table, the help texts).  Each test runs the real command line."""

from __future__ import annotations

import json
import os
import signal
import sqlite3
import stat
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from antsoccer.cli import build_parser, main
from antsoccer.fileio import RUN_MARKER, claim_run_dir, is_run_dir
from antsoccer.recording import Recording

TINY_REPRODUCE = ["--seeds", "1", "--games", "2", "--length", "5", "--opponents", "empty",
                  "--workers", "1"]


def cli(*args: str, env: dict | None = None, timeout: float = 600,
        cwd: str | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "antsoccer", *args], capture_output=True,
                          text=True, timeout=timeout, env=env, cwd=cwd)


def one_line(out: subprocess.CompletedProcess, code: int = 2) -> str:
    """The process's stderr, checked to be one line without a traceback and `code`."""
    assert out.returncode == code, (out.returncode, out.stderr[-2000:])
    assert "Traceback" not in out.stderr, out.stderr
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1, out.stderr
    return lines[0]


def snapshot(folder: Path) -> dict:
    """Every file under folder: its bytes and mtime (to show nothing was touched)."""
    return {p.relative_to(folder).as_posix(): (p.read_bytes(), p.stat().st_mtime_ns)
            for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def recording(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("rec") / "g.npz"
    assert main(["play", "gotoball", "empty", "--length", "4", "--record", str(path)]) == 0
    return path


def users_folder(tmp_path: Path) -> Path:
    d = tmp_path / "mine"
    d.mkdir()
    (d / "report.md").write_text("my own report\n")
    (d / "figure5.png").write_bytes(b"\x89PNG\r\n\x1a\nmine")
    (d / "summary.json").write_text('{"mine": true}\n')
    return d


# -- data safety ------------------------------------------------------------------------

@pytest.mark.parametrize("command", [
    ["reproduce", *TINY_REPRODUCE],
    ["sweep", "--param", "K=0.3", "--seeds", "1", "--games", "2", "--length", "5",
     "--opponents", "empty", "--workers", "1"],
])
def test_run_commands_refuse_a_users_folder_and_touch_nothing(tmp_path, command):
    d = users_folder(tmp_path)
    before = snapshot(d)
    line = one_line(cli(*command, "--out", str(d)))
    assert "not empty and not an antsoccer run directory" in line and str(d) in line
    assert snapshot(d) == before


def test_reproduce_out_an_existing_file_or_an_impossible_path(tmp_path):
    f = tmp_path / "notes.txt"
    f.write_text("mine\n")
    assert "existing file" in one_line(cli("reproduce", *TINY_REPRODUCE, "--out", str(f)))
    assert f.read_text() == "mine\n"
    line = one_line(cli("reproduce", *TINY_REPRODUCE, "--out", "/proc/antsoccer-nope"))
    assert "cannot create a run directory" in line


def test_run_directories_are_recognised_as_ours(tmp_path):
    empty = tmp_path / "empty"
    empty.mkdir()
    assert claim_run_dir(empty) == empty and (empty / RUN_MARKER).is_file()
    (empty / "report.md").write_text("ours: written by a run\n")
    assert claim_run_dir(empty) == empty  # the marker makes it ours
    # an older run: a results database, no marker
    from antsoccer.experiments.store import ResultsStore

    old = tmp_path / "old"
    with ResultsStore(old / "results.sqlite", {"kind": "x"}):
        pass
    (old / "report.md").write_text("ours\n")
    assert is_run_dir(old) and claim_run_dir(old) == old
    # a database of someone else's is not ours
    other = tmp_path / "other"
    other.mkdir()
    sqlite3.connect(other / "results.sqlite").execute("CREATE TABLE meta (key, value)")
    assert not is_run_dir(other)


def test_train_refuses_a_table_file_that_is_not_a_table(tmp_path):
    f = tmp_path / "notes.json"
    f.write_text('{"my": "notes"}\n')
    before = snapshot(tmp_path)
    line = one_line(cli("train", "--against", "null", "--games", "1", "--length", "2",
                        "--table", str(f)))
    assert str(f) in line
    assert snapshot(tmp_path) == before


def test_render_and_export_refuse_a_users_file(tmp_path, recording):
    mine = tmp_path / "picture.png"
    mine.write_text("not a picture: my notes\n")
    before = snapshot(tmp_path)
    line = one_line(cli("render", str(recording), "--out", str(mine)))
    assert "not a file antsoccer wrote" in line
    csv = tmp_path / "games.csv"
    csv.write_text("name,phone\nme,123\n")
    before = snapshot(tmp_path)
    run = tmp_path / "run"
    assert main(["reproduce", *TINY_REPRODUCE, "--out", str(run)]) == 0
    line = one_line(cli("export", str(run), "--csv", "--out", str(csv)))
    assert "not a file antsoccer wrote" in line
    assert {k: v for k, v in snapshot(tmp_path).items() if not k.startswith("run/")} == before
    # what we wrote ourselves is replaced without fuss
    assert main(["render", str(recording), "--out", str(tmp_path / "ok.png")]) == 0
    assert main(["render", str(recording), "--out", str(tmp_path / "ok.png")]) == 0
    assert main(["export", str(run), "--csv", "--out", str(tmp_path / "ok.csv")]) == 0
    assert main(["export", str(run), "--csv", "--out", str(tmp_path / "ok.csv")]) == 0


def test_export_reads_a_run_that_is_still_going(tmp_path, capsys):
    from antsoccer.experiments.store import ResultsStore

    run = tmp_path / "run"
    assert main(["reproduce", *TINY_REPRODUCE, "--out", str(run)]) == 0
    capsys.readouterr()
    # the driver of a run holds the directory's lock and the database open
    with ResultsStore.open_existing(run):
        assert main(["export", str(run), "--csv"]) == 0
    rows = capsys.readouterr().out.strip().splitlines()
    assert rows[0].startswith("combo,seed,stage,game") and len(rows) == 1 + 2  # 2 games


@pytest.mark.parametrize("mask", [0o022, 0o077, 0o002])
def test_files_we_write_keep_the_umask(tmp_path, mask):
    old = os.umask(mask)
    try:
        rec, table = tmp_path / "g.npz", tmp_path / "t.json"
        assert main(["play", "gotoball", "empty", "--length", "2", "--record", str(rec)]) == 0
        assert main(["train", "--against", "empty", "--games", "1", "--length", "2",
                     "--table", str(table)]) == 0
        assert main(["render", str(rec), "--out", str(tmp_path / "g.png")]) == 0
    finally:
        os.umask(old)
    for p in (rec, table, tmp_path / "g.png"):
        assert stat.S_IMODE(p.stat().st_mode) == 0o666 & ~mask, p


def test_a_rewritten_table_keeps_its_mode(tmp_path):
    table = tmp_path / "t.json"
    assert main(["train", "--against", "empty", "--games", "1", "--length", "2",
                 "--table", str(table)]) == 0
    os.chmod(table, 0o640)
    assert main(["train", "--against", "empty", "--games", "1", "--length", "2",
                 "--table", str(table)]) == 0
    assert stat.S_IMODE(table.stat().st_mode) == 0o640


def _children(pid: int) -> set[int]:
    """Every descendant of pid (from /proc)."""
    parents: dict[int, int] = {}
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                fields = (d / "stat").read_text().rsplit(")", 1)[1].split()
                parents[int(d.name)] = int(fields[1])
            except (OSError, IndexError, ValueError):
                continue
    out, todo = set(), [pid]
    while todo:
        p = todo.pop()
        kids = {c for c, pp in parents.items() if pp == p}
        out |= kids
        todo += list(kids)
    return out


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def _start_reproduce(tmp_path, *extra):
    """A reproduce run in its own process group, as a terminal starts it.  Far more games
    than the tests wait for: 200 short games can all end within one poll of the store."""
    out = tmp_path / "run"
    # A process started with SIGINT ignored (pytest run in the background of a shell,
    # under nohup) passes that on, and Python then keeps ignoring it: give the child a
    # caught SIGINT to inherit, which exec turns back into the default (Ctrl-C works).
    ignored = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        proc = subprocess.Popen([sys.executable, "-m", "antsoccer", "reproduce", "--seeds",
                                 "2", "--games", "5000", "--length", "20", "--opponents",
                                 "empty", "--workers", "2", "--out", str(out), *extra],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                start_new_session=True)
    finally:
        signal.signal(signal.SIGINT, ignored)
    return proc, out


def _wait_for_games(proc, out: Path, n: int, timeout: float = 400) -> None:
    from antsoccer.experiments.store import ResultsStore

    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        assert proc.poll() is None, proc.communicate()
        if (out / "results.sqlite").is_file():
            try:
                with ResultsStore.open_reader(out) as st:
                    if len(st.games()) >= n:
                        return
            except Exception:
                pass
        time.sleep(0.3)
    raise AssertionError("the run stored no games in time")


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_no_worker_outlives_a_killed_reproduce(tmp_path):
    proc, out = _start_reproduce(tmp_path)
    try:
        _wait_for_games(proc, out, 1)
        workers = _children(proc.pid)
        assert len(workers) >= 2  # two workers (and the resource tracker)
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(30)
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and any(_alive(p) for p in workers):
            time.sleep(0.2)
        assert not [p for p in workers if _alive(p)], "orphaned workers"
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()


def test_ctrl_c_during_reproduce_saves_and_says_one_line(tmp_path):
    from antsoccer.experiments.store import ResultsStore

    proc, out = _start_reproduce(tmp_path)
    try:
        _wait_for_games(proc, out, 2)
        os.killpg(proc.pid, signal.SIGINT)  # a terminal sends it to the whole group
        _, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.communicate()
    assert proc.returncode == 130, err
    assert "Traceback" not in err and "KeyboardInterrupt" not in err, err
    last = err.strip().splitlines()[-1]
    assert "interrupted" in last and "resume" in last
    with ResultsStore.open_reader(out) as st:
        assert len(st.games()) >= 2


# -- bounded inputs ---------------------------------------------------------------------

@pytest.mark.parametrize(("args", "limit"), [
    (["render", "REC", "--out", "OUT/x.png", "--width", "100000"], "7,680"),
    (["tournament", "null", "gotoball", "--workers", "1000"], "4 per core"),
    (["play", "null", "gotoball", "--length", "1e9"], "3600"),
    (["play", "null", "gotoball", "--games", "100000000"], "1,000,000"),
    (["reproduce", "--opponents", "", "--out", "OUT/run"], "--opponents is empty"),
    (["reproduce", "--workers", "1000", "--out", "OUT/run"], "4 per core"),
    (["sweep", "--param", "K=0.3", "--opponents", " , ", "--out", "OUT/run"],
     "--opponents is empty"),
    (["tune", "market", "--against", "", "--out", "OUT/p.json"], "--against is empty"),
    (["render", "REC", "--out", "OUT/x.gif", "--width", "7680", "--fps", "20"],
     "GiB in memory"),
])
def test_unbounded_inputs_are_refused_before_any_work(tmp_path, recording, args, limit):
    args = [a.replace("REC", str(recording)).replace("OUT", str(tmp_path)) for a in args]
    line = one_line(cli(*args))
    assert limit in line
    assert list(tmp_path.iterdir()) == []  # nothing created


def _npz_with(path: Path, meta: dict, arrays: dict[str, tuple], fill_bytes: int) -> None:
    """A recording-like zip whose members declare the given shapes (float32) but hold
    `fill_bytes` zero bytes each: small on disk, large when inflated."""
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        buf = np.frombuffer(json.dumps(meta).encode(), np.uint8)
        with z.open("meta.npy", "w") as fh:
            np.lib.format.write_array(fh, buf)
        for name, shape in arrays.items():
            with z.open(f"{name}.npy", "w", force_zip64=True) as fh:
                np.lib.format.write_array_header_1_0(
                    fh, {"descr": "<f4", "fortran_order": False, "shape": shape})
                chunk = bytes(1 << 20)
                for _ in range(fill_bytes >> 20):
                    fh.write(chunk)


def test_a_recording_that_inflates_is_refused_from_its_headers(tmp_path, recording):
    meta = Recording.load(recording).meta
    bomb = tmp_path / "bomb.npz"
    ticks = 10_000_000  # the 4 s game has 81 ticks
    _npz_with(bomb, meta, {"robots": (ticks, 5, 3), "ball": (ticks, 2), "score": (ticks, 2),
                           "aux": (ticks, 5, 2)}, fill_bytes=300 << 20)
    assert bomb.stat().st_size < 3 << 20
    # the peak RSS of the process, before and after (Linux keeps the forking parent's
    # peak across exec, so compare the two)
    code = ("import resource, sys\n"
            "from antsoccer.errors import FileFormatError\n"
            "from antsoccer.recording import Recording\n"
            "peak = lambda: resource.getrusage(resource.RUSAGE_SELF).ru_maxrss // 1024\n"
            "before = peak()\n"
            "try:\n    Recording.load(sys.argv[1])\n"
            "except FileFormatError as e:\n    print(e)\n"
            "print(before, peak())\n")
    out = subprocess.run([sys.executable, "-c", code, str(bomb)], capture_output=True,
                         text=True, timeout=300)
    message, peaks = out.stdout.strip().splitlines()
    assert "beyond what a game of 81 ticks" in message and "'robots'" in message
    before, after = map(int, peaks.split())
    assert after - before < 100  # reading the member would take 600 MB


def test_a_recording_holding_nan_is_refused(tmp_path, recording):
    rec = Recording.load(recording)
    rec.robots[5, 0, 0] = np.nan
    bad = rec.save(tmp_path / "nan.npz")
    line = one_line(cli("render", str(bad), "--out", str(tmp_path / "x.png")))
    assert "NaN" in line
    assert not (tmp_path / "x.png").exists()


# -- no tracebacks ----------------------------------------------------------------------

@pytest.mark.parametrize(("args", "expect"), [
    (["play", "brian", "schema", "--seed", "1180591620717411303424"], "seed must be in 0..2**63-1"),
    (["play", "null", "null", "--seed", str(2**63 - 1), "--games", "2"], "largest seed"),
    (["train", "--against", "null", "--seed", "9223372036854775808", "--table", "OUT/t.json"],
     "seed must be in 0..2**63-1"),
    (["table", "TABLE", "--png", "OUT/missing/dir/x.png"], "does not exist"),
    (["play", "null", "null", "--length", "1e9", "--record", "OUT/x.npz"], "3600"),
    (["play", "nosuch", "null", "--team-module", "OUT/none.py:Team"], "existing Python file"),
])
def test_one_line_not_a_traceback(tmp_path, args, expect):
    table = tmp_path / "t.json"
    from antsoccer.learning.config import LearnerConfig
    from antsoccer.learning.table import ExperienceTable

    ExperienceTable.uniform(LearnerConfig()).save(table)
    args = [a.replace("OUT", str(tmp_path)).replace("TABLE", str(table)) for a in args]
    assert expect in one_line(cli(*args))


# -- a first run that talks -------------------------------------------------------------

def test_a_cold_first_game_says_it_is_compiling(tmp_path):
    """With an empty numba cache the first line comes long before the first result."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "cache"))
    proc = subprocess.Popen([sys.executable, "-m", "antsoccer", "play", "brian", "schema",
                             "--games", "1"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env=env)
    try:
        line = proc.stderr.readline()  # blocks until the first line
        assert proc.poll() is None  # still compiling: nothing else was said before
    finally:
        proc.kill()
        proc.communicate()
    assert line.startswith("compiling the game loop for brian v schema (first run only")


def test_a_cold_replay_says_it_is_compiling(tmp_path):
    """replay-teambots with an empty numba cache says so (with a warm one it says nothing:
    tests/test_cli.py::test_replay_teambots_json)."""
    from conftest import log_path

    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "cache"))
    proc = subprocess.Popen([sys.executable, "-m", "antsoccer", "replay-teambots",
                             str(log_path("bs1")), "--seed", "1"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env)
    try:
        line = proc.stderr.readline()
        assert proc.poll() is None
    finally:
        proc.kill()
        proc.communicate()
    assert line.startswith("compiling the physics to replay ")
    assert "(first run only, about a minute; later runs load it from the cache)" in line


def test_long_commands_print_progress_lines_when_piped(tmp_path):
    env = dict(os.environ, ANTSOCCER_PROGRESS_S="0.05")
    out = cli("reproduce", "--seeds", "1", "--games", "20", "--length", "10", "--opponents",
              "empty", "--workers", "1", "--out", str(tmp_path / "run"), env=env)
    assert out.returncode == 0, out.stderr
    lines = out.stderr.strip().splitlines()
    assert lines[0].startswith("reproduce: 1 seeds x 1 stages (empty 20 games)")
    progress = [ln for ln in lines if ln.startswith("reproduce -> ") and "/20 (" in ln]
    assert progress, out.stderr


# -- promises the README makes ----------------------------------------------------------

TEAM_FILE = '''
import numpy as np
from antsoccer import Team


class Chasers(Team):
    """Everyone drives at the ball."""

    name = "chasers"
    mirrored = True

    def decide(self, view):
        return np.arctan2(view.ball[:, 1], view.ball[:, 0]), np.ones(view.n), view.can_kick
'''


def test_a_users_team_file_plays_from_the_command_line(tmp_path):
    f = tmp_path / "myteam.py"
    f.write_text(TEAM_FILE)
    out = cli("play", "chasers", "null", "--length", "5", "--team-module", f"{f}:Chasers",
              "--json")
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["west"] == "chasers"
    out = cli("tournament", "chasers", "null", "--games", "1", "--length", "3",
              "--workers", "2", "--team-module", str(f), "--json")
    assert out.returncode == 0, out.stderr
    assert {r["team"] for r in json.loads(out.stdout)["table"]} == {"chasers", "null"}
    line = one_line(cli("play", "chasers", "null", "--team-module", f"{f}:Nobody"))
    assert "defines no 'Nobody'" in line and "Chasers" in line


def test_an_installed_package_team_plays_by_name(tmp_path):
    pkg = tmp_path / "mypkg_teams"
    pkg.mkdir()
    (pkg / "__init__.py").write_text(TEAM_FILE.replace('"chasers"', '"runners"'))
    dist = tmp_path / "mypkg_teams-0.1.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: mypkg-teams\nVersion: 0.1\n")
    (dist / "entry_points.txt").write_text("[antsoccer.teams]\nrunners = mypkg_teams:Chasers\n")
    env = dict(os.environ, PYTHONPATH=str(tmp_path))
    out = cli("play", "runners", "null", "--length", "3", "--json", env=env)
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["west"] == "runners"
    out = cli("teams", env=env)
    assert any(ln.startswith("runners ") for ln in out.stdout.splitlines())


def test_tournament_prints_the_head_to_head_table(tmp_path, capsys):
    csv = tmp_path / "t.csv"
    assert main(["tournament", "null", "gotoball", "basic", "--games", "2", "--length", "10",
                 "--workers", "2", "--json", "--out", str(csv)]) == 0
    doc = json.loads(capsys.readouterr().out)
    # played round robin, written in pair order: each ordered pair's seeds 0, 1 in turn
    rows = [r.split(",") for r in csv.read_text().split()[1:]]
    pairs = [(a, b) for a in ("null", "gotoball", "basic")
             for b in ("null", "gotoball", "basic") if a != b]
    assert [(w, e, int(s)) for w, e, s, *_ in rows] == [(a, b, s) for a, b in pairs
                                                         for s in (0, 1)]
    assert main(["tournament", "null", "gotoball", "basic", "--games", "2", "--length", "10",
                 "--workers", "1"]) == 0
    text = capsys.readouterr().out
    head = text.split("head to head")[1].splitlines()
    order = [r["team"] for r in doc["table"]]
    assert head[1].split()[3:] == order  # "row vs column" then the teams
    for line, a in zip(head[2:], order):
        assert line.split()[0] == a
        for b in order:
            if a == b:
                continue
            c = doc["head_to_head"][a][b]
            assert f"{c['mean_goal_diff']:+.1f} ({c['wins']}-{c['draws']}-{c['losses']})" \
                in line


@settings(max_examples=50, deadline=None)
@given(st.lists(st.tuples(st.sampled_from("abc"), st.sampled_from("abc"),
                          st.integers(0, 9), st.integers(0, 9)), max_size=30))
def test_head_to_head_is_antisymmetric(games):
    from antsoccer.commands.tournament import head_to_head

    rows = [{"west": w, "east": e, "west_goals": x, "east_goals": y}
            for w, e, x, y in games if w != e]
    h = head_to_head(rows, ["a", "b", "c"])
    for a in h:
        for b, c in h[a].items():
            d = h[b][a]
            assert c["games"] == d["games"]
            assert c["wins"] == d["losses"] and c["draws"] == d["draws"]
            assert c["mean_goal_diff"] == pytest.approx(-d["mean_goal_diff"])
    assert sum(c["games"] for row in h.values() for c in row.values()) == 2 * len(rows)


def test_help_texts():
    parser = build_parser()
    text = parser.format_help()
    assert ":mod:" not in text and "``" not in text
    assert "antsoccer reproduce --quick" in text
    sub = next(a for a in parser._actions if hasattr(a, "choices") and a.choices)
    sweep = sub.choices["sweep"]
    for action in sweep._actions:
        if action.dest == "help":
            continue
        assert action.help, action.dest
        assert action.required or "default" in action.help, action.dest


# -- compiling once, side by side -------------------------------------------------------

def test_numba_cache_saves_hold_the_index_lock(tmp_path):
    """A save's read-modify-write of the index happens under an exclusive flock, so two
    workers saving different game loops at once cannot mix their entries."""
    import errno
    import fcntl

    from numba.core.caching import IndexDataCacheFile

    import antsoccer.specialise  # noqa: F401  (installs the lock)

    cache = IndexDataCacheFile(str(tmp_path), "fn-1.py311", ("stamp", 1))
    seen = []
    original = IndexDataCacheFile._save_index

    def probe(self, overloads):
        with open(self._index_path + ".lock", "a") as fh:
            try:
                fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
                seen.append("free")
            except OSError as exc:
                assert exc.errno in (errno.EWOULDBLOCK, errno.EAGAIN)
                seen.append("held")
        return original(self, overloads)

    IndexDataCacheFile._save_index = probe
    try:
        cache.save(("sig", 1), b"one")
        cache.save(("sig", 2), b"two")
    finally:
        IndexDataCacheFile._save_index = original
    assert seen == ["held", "held"]
    assert cache.load(("sig", 1)) == b"one" and cache.load(("sig", 2)) == b"two"


class _InlineExecutor:
    """Runs each task at once in this process, recording what was submitted."""

    workers = 2

    def __init__(self):
        self.calls = []

    def submit(self, fn, *args):
        self.calls.append((fn.__name__, args))
        handle = type("Handle", (), {})()  # hashable, by identity
        handle.value = fn(*args)
        return handle

    def wait_any(self, handles):
        return set(list(handles)[:1])

    @staticmethod
    def result(handle):
        return handle.value

    def shutdown(self, cancel=False):
        pass


def test_every_pair_is_warmed_once_before_the_units_start(tmp_path):
    from antsoccer.experiments.curriculum import UnitSpec
    from antsoccer.experiments.runner import run_units
    from antsoccer.experiments.store import ResultsStore

    spec = UnitSpec(stages=(("empty", 1), ("null", 1)), length_s=1.0)
    units = [("paper", s, spec) for s in range(2)]
    ex = _InlineExecutor()
    with ResultsStore(tmp_path / "results.sqlite", {"kind": "t"}) as store:
        run_units(store, units, ex)
    # the driver compiled the first pair (and the shared code); the workers the others
    names = [n for n, _ in ex.calls]
    assert names[:1] == ["warm_pair"] and "warm_pair" not in names[1:]
    assert [args[1] for n, args in ex.calls if n == "warm_pair"] == ["null"]
    assert names.count("play_chunk") == 4  # 2 units x 2 games


def test_the_driver_compiles_the_shared_code_first(tmp_path, monkeypatch):
    from antsoccer.experiments import runner
    from antsoccer.experiments.curriculum import UnitSpec

    order = []
    monkeypatch.setattr(runner, "warm_pair", lambda spec, opp: order.append(opp) or opp)
    spec = UnitSpec(stages=(("empty", 1), ("null", 1), ("brian", 1)), length_s=1.0)
    ex = _InlineExecutor()
    runner.warm_up(ex, [("paper", 0, spec), ("paper", 1, spec)])
    assert order[0] == "empty"  # in the driver, before any worker task
    assert sorted(args[1] for n, args in ex.calls) == ["brian", "null"]
