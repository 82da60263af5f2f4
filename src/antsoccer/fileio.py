"""Writing the user's files safely: atomic replacement with ordinary permissions, and
refusing to overwrite what is not ours.

- :func:`atomic_write` writes a file through a temporary file in the same folder and
  ``os.replace``; the result has the mode an ordinary ``open()`` would give it
  (``0o666 & ~umask``), or the mode of the file it replaces (``mkstemp`` alone makes 0600).
- :func:`claim_run_dir` accepts a run directory that does not exist, is empty, or is
  recognisably ours (our marker file or an antsoccer results database), and refuses
  anything else with a :class:`~antsoccer.errors.ConfigError` before anything is written.
- :func:`check_output_file` does the same for a single output file (``render --out``,
  ``export --out``, ``tournament --out``, ``play --record``): an existing file is replaced
  only when it looks like one we write.
- :func:`writing` turns a want of room while writing a file (a full disk, a file-size
  limit, a quota; from the OS or from SQLite) into a
  :class:`~antsoccer.errors.DiskFullError` that names the file.
"""

from __future__ import annotations

import contextlib
import errno
import os
import sqlite3
import stat
import tempfile
from collections.abc import Callable
from pathlib import Path

from antsoccer.errors import ConfigError, DiskFullError

#: the file that marks a directory as an antsoccer run directory
RUN_MARKER = ".antsoccer-run"
#: the meta ``format`` of a results store (:mod:`antsoccer.experiments.store` writes it;
#: kept here so that recognising a run directory needs nothing above this module)
RESULTS_FORMAT = "antsoccer-results"
#: names that an antsoccer run directory may hold before it holds a results database
_OURS_ANYWAY = {RUN_MARKER, ".lock"}
#: errno values that mean "no room": a full disk, a file-size limit (RLIMIT_FSIZE), a quota
NO_ROOM_ERRNOS = frozenset({errno.ENOSPC, errno.EFBIG, errno.EDQUOT})


def no_room(exc: BaseException) -> str | None:
    """Why `exc` is a want of room, in words, or None if it is something else.

    An OSError with errno ENOSPC, EFBIG or EDQUOT; an SQLite error SQLITE_FULL ("database
    or disk is full") or SQLITE_IOERR ("disk I/O error": what SQLite reports when a write
    fails, a file-size limit included)."""
    if isinstance(exc, OSError):
        return {errno.ENOSPC: "no space left on the device",
                errno.EFBIG: "the file-size limit (ulimit -f) was reached",
                errno.EDQUOT: "the disk quota was reached"}.get(exc.errno)
    if isinstance(exc, sqlite3.OperationalError):
        code = getattr(exc, "sqlite_errorcode", None)
        base = code & 0xFF if code is not None else None
        if base == sqlite3.SQLITE_FULL or "disk is full" in str(exc):
            return "the disk is full (database or disk is full)"
        if base == sqlite3.SQLITE_IOERR or "disk I/O error" in str(exc):
            return "the disk is full or a file-size limit was reached (disk I/O error)"
    return None


@contextlib.contextmanager
def writing(path: str | Path):
    """Inside, a want of room (see :func:`no_room`) becomes a DiskFullError naming `path`;
    another OSError without a file name gets `path` as its ``filename``."""
    try:
        yield
    except (OSError, sqlite3.OperationalError) as exc:
        why = no_room(exc)
        if why is not None:
            raise DiskFullError(path, why) from None
        if isinstance(exc, OSError) and exc.filename is None:
            exc.filename = str(path)
        raise


def current_umask() -> int:
    """The process's umask (reading it means setting it; it is set straight back)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def ordinary_mode(path: Path) -> int:
    """The mode a file written at `path` should get: the existing file's permission bits
    (a rewrite keeps them), else what ``open()`` would create under the umask."""
    try:
        return stat.S_IMODE(os.stat(path).st_mode)
    except OSError:
        return 0o666 & ~current_umask()


def atomic_write(path: str | Path, write: Callable, binary: bool = True,
                 fsync: bool = False) -> Path:
    """Write `path` atomically: ``write(fh)`` fills a temporary file in the same folder,
    which then replaces `path`.  The folder is created when missing.  Returns the path."""
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    with writing(path):  # a full disk names `path`, not the temporary file
        folder.mkdir(parents=True, exist_ok=True)
        mode = ordinary_mode(path)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=folder)
        try:
            with os.fdopen(fd, "wb" if binary else "w",
                           **({} if binary else {"encoding": "utf-8"})) as fh:
                write(fh)
                if fsync:
                    fh.flush()
                    os.fsync(fh.fileno())
            os.chmod(tmp, mode)  # mkstemp made it 0600
            os.replace(tmp, path)
        except BaseException:
            with contextlib.suppress(OSError):
                os.unlink(tmp)
            raise
    return path


def is_results_db(path: Path) -> bool:
    """True if `path` is an SQLite file whose meta says it is an antsoccer results store
    (opened read-only: nothing is written)."""
    try:
        with path.open("rb") as fh:
            if fh.read(16) != b"SQLite format 3\x00":
                return False
        db = sqlite3.connect(f"file:{path.resolve()}?mode=ro", uri=True, timeout=2.0)
        try:
            row = db.execute("SELECT value FROM meta WHERE key='format'").fetchone()
        finally:
            db.close()
    except (OSError, sqlite3.Error):
        return False
    return bool(row) and row[0] == RESULTS_FORMAT


def is_run_dir(path: Path) -> bool:
    """A directory antsoccer made: our marker, or an antsoccer results database."""
    return (path / RUN_MARKER).is_file() or is_results_db(path / "results.sqlite")


def claim_run_dir(path: str | Path, option: str = "--out") -> Path:
    """Check that `path` may be used as a run directory, create it, and mark it as ours.

    Refuses (ConfigError, nothing written) a path that is a file, a non-empty directory
    that is not an antsoccer run directory, or one that cannot be created or written."""
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise ConfigError(f"{option} {path} is an existing file, not a run directory; "
                          "nothing was written: give a new or empty directory")
    if path.is_dir():
        try:
            names = {p.name for p in path.iterdir()}
        except OSError as exc:
            raise ConfigError(f"{option} {path}: cannot read the directory "
                              f"({exc.strerror}); nothing was written") from None
        if names - _OURS_ANYWAY and not is_run_dir(path):
            shown = ", ".join(sorted(names)[:3]) + (", ..." if len(names) > 3 else "")
            raise ConfigError(f"{option} {path} is not empty and not an antsoccer run "
                              f"directory (holds {shown}); nothing was touched: give a new "
                              "or empty directory, or an earlier run's")
    try:
        path.mkdir(parents=True, exist_ok=True)
        marker = path / RUN_MARKER
        if not marker.exists():
            atomic_write(marker, lambda fh: fh.write("antsoccer run directory\n"), binary=False)
    except DiskFullError:
        raise
    except OSError as exc:
        if no_room(exc):
            raise DiskFullError(path, no_room(exc)) from None
        raise ConfigError(f"{option} {path}: cannot create a run directory there "
                          f"({exc.strerror or exc}); nothing was written") from None
    return path


#: output kinds: suffix -> test of a file's first bytes (does it look like one we write?)
_MAGIC = {
    ".png": lambda head: head.startswith(b"\x89PNG\r\n\x1a\n"),
    ".gif": lambda head: head[:6] in (b"GIF87a", b"GIF89a"),
    ".mp4": lambda head: head[4:8] == b"ftyp",
    ".npz": lambda head: head.startswith(b"PK\x03\x04"),
    ".svg": lambda head: b"<svg" in head or head.lstrip().startswith(b"<?xml"),
}


def check_output_file(path: str | Path, option: str = "--out",
                      csv_header: list[str] | tuple[str, ...] | None = None,
                      make_folder: bool = False) -> Path:
    """Refuse (ConfigError) an output path that we must not overwrite: a directory, or an
    existing non-empty file that is not of the kind we write there (by its first bytes,
    or for CSV its header line), or a path in a missing folder (created instead when
    `make_folder`) or an unwritable one."""
    path = Path(path)
    if path.is_dir():
        raise ConfigError(f"{option} {path} is a directory; give a file name")
    if path.is_file() and path.stat().st_size > 0:
        try:
            with path.open("rb") as fh:
                head = fh.read(4096)
        except OSError as exc:
            raise ConfigError(f"{option} {path}: cannot read it ({exc.strerror})") from None
        suffix = path.suffix.lower()
        if csv_header is not None:
            first = head.split(b"\n", 1)[0].rstrip(b"\r").decode("utf-8", "replace")
            ours = first == ",".join(csv_header)
        else:
            ours = _MAGIC.get(suffix, lambda head: False)(head)
        if not ours:
            raise ConfigError(f"{option} {path} exists and is not a file antsoccer wrote "
                              "there; nothing was touched: remove it or choose another name")
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        if not make_folder:
            raise ConfigError(f"{option} {path}: the folder {folder} does not exist")
        try:
            folder.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise ConfigError(f"{option} {path}: cannot create its folder "
                              f"({exc.strerror or exc})") from None
    elif not os.access(folder, os.W_OK):
        raise ConfigError(f"{option} {path}: the folder {folder} is not writable")
    return path
