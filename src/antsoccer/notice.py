"""Telling the user what a command is doing while it cannot show results yet.

- :class:`SlowNotice`: a line on stderr when a block takes longer than NOTICE_AFTER_S;
  nothing when it is quick.  :class:`CompileNotice`: the same, counted from when numba
  starts compiling in the block (nothing at all when it loads from its cache).
- :class:`PlainProgress`: progress lines on stderr every few seconds when stderr is not a
  terminal (a log file, a pipe, CI), where rich's live bar shows nothing.
"""

from __future__ import annotations

import contextlib
import os
import sys
import threading

#: seconds between plain progress lines (ANTSOCCER_PROGRESS_S overrides; tests use it)
PROGRESS_EVERY_S = 5.0
#: a block slower than this gets its notice line (loading a pair from the cache takes
#: ~0.2 s; compiling it, a minute)
NOTICE_AFTER_S = 0.7


def say(line: str) -> None:
    """One line on stderr, now."""
    with contextlib.suppress(OSError, ValueError):  # stderr closed (a pipe gone away)
        print(line, file=sys.stderr, flush=True)


def progress_every() -> float:
    try:
        return max(0.05, float(os.environ.get("ANTSOCCER_PROGRESS_S", PROGRESS_EVERY_S)))
    except ValueError:
        return PROGRESS_EVERY_S


class SlowNotice:
    """``with SlowNotice("compiling ..."):`` prints the message on stderr if the block is
    still running after `after` seconds (once); a quick block prints nothing."""

    def __init__(self, message: str, after: float = NOTICE_AFTER_S, on_print=None):
        self.message = message
        self.after = after
        self.on_print = on_print
        self.timer: threading.Timer | None = None
        self.printed = False

    def _fire(self) -> None:
        self.printed = True
        say(self.message)
        if self.on_print is not None:
            self.on_print()

    def __enter__(self):
        self.timer = threading.Timer(self.after, self._fire)
        self.timer.daemon = True
        self.timer.start()
        return self

    def __exit__(self, *exc):
        if self.timer is not None:
            self.timer.cancel()
        return False


class CompileNotice:
    """``with CompileNotice("compiling ..."):`` prints the message on stderr once numba has
    been compiling for `after` seconds inside the block.  Code loaded from numba's cache
    compiles nothing, so it prints nothing, however slowly a loaded machine loads it."""

    def __init__(self, message: str, after: float = NOTICE_AFTER_S, on_print=None):
        self.notice = SlowNotice(message, after, on_print)
        self.listener = None

    def __enter__(self):
        from numba.core import event

        notice = self.notice

        class FirstCompile(event.Listener):
            def on_start(self, ev):  # numba starts compiling (a cache miss)
                if notice.timer is None:
                    notice.__enter__()

            def on_end(self, ev):
                pass

        self.listener = FirstCompile()
        event.register("numba:compile", self.listener)
        return self

    def __exit__(self, *exc):
        from numba.core import event

        event.unregister("numba:compile", self.listener)
        return self.notice.__exit__(*exc)


def _duration(seconds: float | None) -> str:
    if seconds is None or seconds != seconds:
        return "?"
    seconds = int(round(seconds))
    if seconds < 60:
        return f"{seconds} s"
    if seconds < 3600:
        return f"{seconds // 60} min {seconds % 60:02d} s"
    return f"{seconds // 3600} h {seconds % 3600 // 60:02d} min"


class PlainProgress:
    """A thread that prints each task of a rich ``Progress`` as a line on stderr every
    `every` seconds: ``description: done/total (pct %), elapsed, about N left``."""

    def __init__(self, progress, every: float | None = None):
        self.progress = progress
        self.every = progress_every() if every is None else every
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._loop, daemon=True,
                                        name="antsoccer-progress")
        self._last: dict = {}

    def start(self) -> None:
        self._thread.start()

    def stop(self) -> None:
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(1.0)

    def line(self, task) -> str:
        done, total = int(task.completed), task.total
        text = f"{task.description}: {done:,}"
        if total:
            text += f"/{int(total):,} ({100.0 * done / total:.0f} %)"
        text += f", {_duration(task.elapsed or 0.0)} elapsed"
        if total and 0 < done < total and task.elapsed:
            text += f", about {_duration(task.elapsed * (total - done) / done)} left"
        return text

    def _loop(self) -> None:
        wait = min(0.5, self.every)  # the first line soon, saying what the command does
        while not self._stop.wait(wait):
            wait = self.every
            for task in list(self.progress.tasks):
                if task.finished:
                    continue
                say(self.line(task))
