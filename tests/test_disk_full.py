"""A full disk or a file-size limit: one line naming the file and what to do, exit code 2,
and the run resumes with exactly the rows (and recordings) of a run that never stopped."""

from __future__ import annotations

import errno
import json
import resource
import sqlite3
import subprocess
import sys
from pathlib import Path

import pytest

from antsoccer.cli import main
from antsoccer.errors import DiskFullError
from antsoccer.experiments.store import RESULT_COLUMNS, ResultsStore
from antsoccer.fileio import atomic_write, no_room, writing


def test_no_room_knows_the_os_and_sqlite_words_for_it():
    assert "ulimit" in no_room(OSError(errno.EFBIG, "File too large"))
    assert "no space" in no_room(OSError(errno.ENOSPC, "No space left on device"))
    assert no_room(OSError(errno.EDQUOT, "Disk quota exceeded"))
    assert no_room(sqlite3.OperationalError("disk I/O error"))
    assert no_room(sqlite3.OperationalError("database or disk is full"))
    assert no_room(OSError(errno.EACCES, "Permission denied")) is None
    assert no_room(sqlite3.OperationalError("database is locked")) is None
    assert no_room(ValueError("disk I/O error")) is None


def test_writing_names_the_file_and_leaves_other_errors_alone(tmp_path):
    with pytest.raises(DiskFullError, match=r"cannot write .*x\.npz: no space left"), \
            writing(tmp_path / "x.npz"):
        raise OSError(errno.ENOSPC, "No space left on device")
    with pytest.raises(PermissionError) as info, writing(tmp_path / "y"):
        raise PermissionError(errno.EACCES, "Permission denied")
    assert info.value.filename == str(tmp_path / "y")  # given the name it lacked
    err = DiskFullError("/a/b", "why", "do this")
    import pickle

    back = pickle.loads(pickle.dumps(err))  # from a worker to the driver
    assert str(back) == str(err) == "cannot write /a/b: why; do this"


def test_atomic_write_out_of_room_names_the_file_and_leaves_nothing(tmp_path):
    def write(fh):
        fh.write(b"half")
        raise OSError(errno.EFBIG, "File too large")  # what a write past ulimit -f gives

    target = tmp_path / "out" / "game.npz"
    with pytest.raises(DiskFullError, match=r"cannot write .*game\.npz: the file-size limit"):
        atomic_write(target, write)
    assert list(target.parent.iterdir()) == []  # no temporary file left behind


def test_cli_prints_one_line_for_a_bare_os_error_out_of_room(monkeypatch, capsys):
    import antsoccer.commands.teams as teams_cmd

    def full(args):
        raise OSError(errno.ENOSPC, "No space left on device", "/some/file")

    monkeypatch.setattr(teams_cmd, "run", full)
    assert main(["teams"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["antsoccer teams: error: cannot write /some/file: no space left on the "
                   "device; free some space (or raise the limit) and run the command again"]


class _FullAtCommit:
    """A connection whose `n`-th COMMIT fails as SQLite does on a full disk."""

    def __init__(self, db, n: int):
        self.db, self.n = db, n

    def execute(self, sql, *args):
        if sql == "COMMIT":
            self.n -= 1
            if self.n == 0:
                raise sqlite3.OperationalError("database or disk is full")
        return self.db.execute(sql, *args)

    def __getattr__(self, name):
        return getattr(self.db, name)


ARGS = ["--seeds", "1", "--games", "3", "--length", "10", "--opponents", "empty,null",
        "--workers", "1"]


def rows(run: Path) -> list[tuple]:
    with ResultsStore.open_existing(run) as st:
        return [tuple(json.dumps(r[c]) for c in RESULT_COLUMNS) for r in st.games()]


def recordings(run: Path) -> dict[str, bytes]:
    return {p.relative_to(run).as_posix(): p.read_bytes()
            for p in sorted((run / "recordings").rglob("*.npz"))}


@pytest.fixture(scope="module")
def whole(tmp_path_factory):
    """A run that never stopped (it also fills numba's cache for the runs below)."""
    out = tmp_path_factory.mktemp("whole") / "run"
    assert main(["reproduce", *ARGS, "--out", str(out)]) == 0
    return out


def test_full_disk_mid_run_is_one_line_and_the_run_resumes(whole, tmp_path, monkeypatch,
                                                           capsys):
    out = tmp_path / "full"
    real = ResultsStore.__init__

    def init(self, *a, **k):
        real(self, *a, **k)
        self.db = _FullAtCommit(self.db, 6)  # meta and start_unit commit first: rows are in

    monkeypatch.setattr(ResultsStore, "__init__", init)
    assert main(["reproduce", *ARGS, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    last = err.strip().splitlines()[-1]  # the lines before it say what the run is doing
    assert "Traceback" not in err and last.count("error") == 1
    assert last.startswith(f"antsoccer reproduce: error: cannot write {out}/results.sqlite: "
                           "the disk is full"), last
    assert last.endswith("run the same command again to resume"), last
    monkeypatch.setattr(ResultsStore, "__init__", real)
    partial = rows(out)
    assert 0 < len(partial) < len(rows(whole))
    assert main(["reproduce", *ARGS, "--out", str(out)]) == 0
    assert rows(out) == rows(whole)
    assert recordings(out) == recordings(whole)


def _limit(nbytes: int):
    def set_limit():
        resource.setrlimit(resource.RLIMIT_FSIZE, (nbytes, resource.getrlimit(
            resource.RLIMIT_FSIZE)[1]))
    return set_limit


@pytest.mark.skipif(not hasattr(resource, "RLIMIT_FSIZE"), reason="no RLIMIT_FSIZE here")
def test_file_size_limit_in_a_real_process_then_resume(whole, tmp_path):
    """The real thing: SQLite's own 'disk I/O error' past RLIMIT_FSIZE (Python ignores
    SIGXFSZ, so the write fails with EFBIG instead of killing the process)."""
    out = tmp_path / "limited"
    proc = subprocess.run([sys.executable, "-m", "antsoccer", "reproduce", *ARGS, "--out",
                           str(out)], capture_output=True, text=True, timeout=600,
                          preexec_fn=_limit(130 * 1024))
    assert proc.returncode == 2, proc.stderr
    last = proc.stderr.strip().splitlines()[-1]
    assert "Traceback" not in proc.stderr
    assert last.startswith("antsoccer reproduce: error: cannot write "), last
    assert "results.sqlite" in last and "run the same command again to resume" in last
    assert len(rows(out)) < len(rows(whole))
    assert main(["reproduce", *ARGS, "--out", str(out)]) == 0
    assert rows(out) == rows(whole)
    assert recordings(out) == recordings(whole)
