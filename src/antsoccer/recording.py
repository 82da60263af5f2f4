"""Recorded games: a documented, versioned file format (no pickles).

A recording is a NumPy ``.npz`` archive (zip) holding these arrays (T ticks, N robots):

============  ==================  ==========================================================
name          dtype, shape        meaning
============  ==================  ==========================================================
``meta``      uint8[bytes]        UTF-8 JSON: ``format`` ("antsoccer-recording"), ``version``
                                  (1), ``teams`` [west, east], ``seed``, ``config`` (the full
                                  MatchConfig), ``players`` (player numbers), ``goals``
                                  [[tick, "west"|"east"], ...], ``aux_labels`` (names of the
                                  two aux channels), ``package_version``
``robots``    float32[T, N, 3]    x, y (m), heading (rad) before each tick's control step
``ball``      float32[T, 2]       ball x, y (m)
``score``     int16[T, 2]         West, East score
``aux``       int16[T, N, 2]      per-robot labels written by the teams (e.g. the learner's
                                  action and state, MarketTeam's role); 0 when unused
============  ==================  ==========================================================

Files are written atomically (a temporary file in the same folder, then ``os.replace``),
so an interrupted run never leaves a half-written file that reads as valid.
"""

from __future__ import annotations

import json
import os
import tempfile
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from antsoccer import __version__
from antsoccer.errors import FileFormatError

FORMAT = "antsoccer-recording"
VERSION = 1


@dataclass
class Recording:
    meta: dict
    robots: np.ndarray
    ball: np.ndarray
    score: np.ndarray
    aux: np.ndarray = field(default=None)

    @property
    def n_ticks(self) -> int:
        return int(self.robots.shape[0])

    @property
    def n_west(self) -> int:
        return int(self.meta["config"]["west_size"])

    @property
    def dt(self) -> float:
        return float(self.meta["config"]["rules"]["dt"])

    @classmethod
    def from_arrays(cls, cfg, names, seed, robots, ball, score, aux, goals, players,
                    aux_labels=("label0", "label1")) -> Recording:
        meta = {
            "format": FORMAT,
            "version": VERSION,
            "teams": list(names),
            "seed": int(seed),
            "config": cfg.to_dict(),
            "players": [int(p) for p in players],
            "goals": [[int(t), s] for t, s in goals],
            "aux_labels": list(aux_labels),
            "package_version": __version__,
        }
        return cls(meta, robots, ball, score, aux)

    def save(self, path: str | Path) -> Path:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        meta = np.frombuffer(json.dumps(self.meta).encode(), dtype=np.uint8)
        fd, tmp = tempfile.mkstemp(prefix=path.name + ".", suffix=".tmp", dir=path.parent)
        try:
            with os.fdopen(fd, "wb") as fh:
                np.savez_compressed(fh, meta=meta, robots=self.robots, ball=self.ball,
                                    score=self.score, aux=self.aux)
            os.replace(tmp, path)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise
        return path

    @classmethod
    def load(cls, path: str | Path) -> Recording:
        path = Path(path)
        if not path.is_file():
            raise FileFormatError(f"cannot read recording {str(path)!r}: no such file")
        try:
            with np.load(path, allow_pickle=False) as z:
                arrays = {k: z[k] for k in z.files}
        except (OSError, ValueError, zipfile.BadZipFile, EOFError) as exc:
            raise FileFormatError(
                f"{str(path)!r} is not an antsoccer recording (unreadable: {exc})") from None
        missing = {"meta", "robots", "ball", "score", "aux"} - set(arrays)
        if missing:
            raise FileFormatError(f"{str(path)!r} is not an antsoccer recording "
                                  f"(missing {', '.join(sorted(missing))})")
        try:
            meta = json.loads(arrays["meta"].tobytes().decode())
        except (UnicodeDecodeError, json.JSONDecodeError) as exc:
            raise FileFormatError(f"{str(path)!r}: corrupt recording metadata ({exc})") from None
        if not isinstance(meta, dict) or meta.get("format") != FORMAT:
            raise FileFormatError(f"{str(path)!r} is not an antsoccer recording")
        if meta.get("version") != VERSION:
            raise FileFormatError(f"{str(path)!r}: recording format version "
                                  f"{meta.get('version')!r}, this antsoccer reads {VERSION}")
        rec = cls(meta, arrays["robots"], arrays["ball"], arrays["score"], arrays["aux"])
        T = rec.robots.shape[0] if rec.robots.ndim == 3 else -1
        n = int(meta.get("config", {}).get("west_size", 0)) + int(
            meta.get("config", {}).get("east_size", 0))
        if (rec.robots.shape != (T, n, 3) or rec.ball.shape != (T, 2)
                or rec.score.shape != (T, 2) or rec.aux.shape != (T, n, 2) or T < 1):
            raise FileFormatError(f"{str(path)!r}: recording arrays have inconsistent shapes")
        return rec
