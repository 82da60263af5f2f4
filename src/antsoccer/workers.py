"""Worker processes that end with their parent, however it ends, and leave Ctrl-C to it.

:func:`init_worker` is the initializer of every process pool we start.  It

- asks Linux to send the worker SIGKILL when its parent dies (``prctl(PR_SET_PDEATHSIG)``),
  so a ``kill -9`` of ``antsoccer reproduce`` leaves no orphans behind;
- starts a watchdog thread that ends the worker when its parent's pid changes (the
  fallback where prctl is not available, e.g. macOS);
- ignores SIGINT: Ctrl-C reaches the whole process group, and the parent alone decides
  what to save and how to stop (no worker traceback on the terminal).

:func:`stop_pool` ends a pool's workers at once (Ctrl-C: nothing they compute is kept).
"""

from __future__ import annotations

import contextlib
import ctypes
import ctypes.util
import os
import signal
import sys
import threading

PR_SET_PDEATHSIG = 1
WATCHDOG_PERIOD_S = 1.0


def _set_parent_death_signal(sig: int) -> bool:
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6", use_errno=True)
        return libc.prctl(PR_SET_PDEATHSIG, int(sig), 0, 0, 0) == 0
    except (OSError, AttributeError):
        return False


def _watch_parent(parent: int) -> None:
    # os.getppid() changes (to 1 or a subreaper) when the parent has died
    event = threading.Event()
    while not event.wait(WATCHDOG_PERIOD_S):
        if os.getppid() != parent:
            os._exit(1)


def init_worker(parent: int | None = None, then=None, *args) -> None:
    """Pool initializer: die with the parent (pid `parent`, default the current parent),
    ignore SIGINT, then call ``then(*args)`` if given."""
    parent = os.getppid() if parent is None else parent
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _set_parent_death_signal(signal.SIGKILL)
    if os.getppid() != parent:  # the parent died before prctl took effect
        os._exit(1)
    threading.Thread(target=_watch_parent, args=(parent,), daemon=True,
                     name="antsoccer-parent-watchdog").start()
    if then is not None:
        then(*args)


def pool_initializer(then=None, *args) -> tuple:
    """(initializer, initargs) for a ProcessPoolExecutor started by this process."""
    return init_worker, (os.getpid(), then, *args)


def stop_pool(pool) -> None:
    """Cancel what is queued and end the workers of a ProcessPoolExecutor now."""
    # concurrent.futures has no public way to end busy workers before Python 3.14
    processes = list((getattr(pool, "_processes", None) or {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for proc in processes:
        with contextlib.suppress(OSError, AttributeError, ValueError):
            proc.terminate()
    for proc in processes:
        with contextlib.suppress(OSError, AttributeError, ValueError, AssertionError):
            proc.join(5)
