"""One process at a time in an entry of numba's on-disk cache.

numba saves a compiled function by reading the function's index, adding an entry and
writing it back, then writing the data file the entry names.  Two processes that save
*different* specialisations of one function at once (two workers compiling the game loops
of two pairs of teams) can pick the same data file name, and the index can end up naming
the other pair's code: a later run would then load the wrong game loop.  Holding an
exclusive lock on the index (``flock`` on ``INDEX.lock``) around every save and load
makes each read-modify-write whole.  :func:`install` wraps numba's methods once.

A save that finds no room (a full disk, a file-size limit) is a
:class:`~antsoccer.errors.DiskFullError` naming the cache file, not numba's bare OSError.
"""

from __future__ import annotations

import contextlib
import functools
import os

from antsoccer.fileio import writing

_installed = False


@contextlib.contextmanager
def _locked(index_path: str):
    try:
        import fcntl

        fh = open(index_path + ".lock", "a")  # noqa: SIM115 (closed below)
    except (ImportError, OSError):  # no flock here, or a read-only cache: as numba does
        yield
        return
    try:
        fcntl.flock(fh, fcntl.LOCK_EX)
        yield
    finally:
        fh.close()  # closing releases the lock


def install() -> bool:
    """Wrap numba's cache-file save and load in the lock (idempotent); False if this numba
    has no such class (then nothing is changed)."""
    global _installed
    if _installed:
        return True
    try:
        from numba.core.caching import IndexDataCacheFile
    except ImportError:
        return False
    if not all(hasattr(IndexDataCacheFile, n) for n in ("save", "load", "__init__")):
        return False
    for name in ("save", "load"):
        original = getattr(IndexDataCacheFile, name)

        @functools.wraps(original)
        def wrapper(self, *args, _original=original, **kwargs):
            path = getattr(self, "_index_path", None)
            if path is None:
                return _original(self, *args, **kwargs)
            room = (writing(f"{os.path.dirname(path)} (numba's cache)")
                    if _original.__name__ == "save" else contextlib.nullcontext())
            with _locked(path), room:
                return _original(self, *args, **kwargs)

        setattr(IndexDataCacheFile, name, wrapper)
    _installed = True
    return True
