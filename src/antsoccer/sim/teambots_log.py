"""Reader for games recorded tick by tick in the original TeamBots 2.0e.

Format (one line per tick, space separated, gzipped): ``step time_ms west_score
east_score``, the ball ``x y vx vy``, ten robots ``x y heading`` (scene order: West
1st..5th listed, then East), then ten commands ``desired_heading desired_speed kicked``.
States are those *before* the tick's control step; commands are those set during it.
"""

from __future__ import annotations

import gzip
import io
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from antsoccer.errors import FileFormatError

N_ROBOTS = 10
N_FIELDS = 4 + 4 + 3 * N_ROBOTS + 3 * N_ROBOTS


@dataclass(frozen=True)
class TeamBotsLog:
    """A recorded game; arrays indexed by tick (T = number of logged ticks).

    step: int64[T]; time_ms: int64[T]; score: int64[T, 2] (West, East);
    ball: float64[T, 4] (x, y, vx, vy); robots: float64[T, 10, 3] (x, y, heading);
    commands: float64[T, 10, 3] (desired heading, desired speed, kicked 0/1).
    """

    path: str
    step: np.ndarray
    time_ms: np.ndarray
    score: np.ndarray
    ball: np.ndarray
    robots: np.ndarray
    commands: np.ndarray

    @property
    def n_ticks(self) -> int:
        return len(self.step)

    @property
    def final_score(self) -> tuple[int, int]:
        return int(self.score[-1, 0]), int(self.score[-1, 1])


def read_log(path: str | Path) -> TeamBotsLog:
    """Parse a (gzipped or plain) TeamBots log; malformed files raise FileFormatError."""
    p = Path(path)
    if not p.is_file():
        raise FileFormatError(f"cannot read TeamBots log {str(p)!r}: no such file")
    try:
        raw = p.read_bytes()
        if raw[:2] == b"\x1f\x8b":
            raw = gzip.decompress(raw)
        text = raw.decode("ascii")
    except (OSError, EOFError, UnicodeDecodeError, gzip.BadGzipFile) as exc:
        raise FileFormatError(f"cannot read TeamBots log {str(p)!r}: {exc}") from None
    try:
        data = np.loadtxt(io.StringIO(text), dtype=np.float64, ndmin=2)
    except ValueError as exc:
        raise FileFormatError(f"malformed TeamBots log {str(p)!r}: {exc}") from None
    if data.shape[0] == 0 or data.shape[1] != N_FIELDS:
        raise FileFormatError(
            f"malformed TeamBots log {str(p)!r}: expected {N_FIELDS} numbers per line, "
            f"got {data.shape[1] if data.size else 0}"
        )
    step = data[:, 0].astype(np.int64)
    if not np.array_equal(step, np.arange(len(step))):
        raise FileFormatError(f"malformed TeamBots log {str(p)!r}: steps are not 0, 1, 2, ...")
    robots = data[:, 8 : 8 + 3 * N_ROBOTS].reshape(-1, N_ROBOTS, 3)
    commands = data[:, 8 + 3 * N_ROBOTS :].reshape(-1, N_ROBOTS, 3)
    return TeamBotsLog(
        path=str(p),
        step=step,
        time_ms=data[:, 1].astype(np.int64),
        score=data[:, 2:4].astype(np.int64),
        ball=data[:, 4:8].copy(),
        robots=robots.copy(),
        commands=commands.copy(),
    )
