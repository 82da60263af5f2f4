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

Optional arrays (version 1 files may or may not hold them; readers must not require them):

============  ==================  ==========================================================
``commands``  float32[T, N, 2]    each robot's commanded heading (rad, field frame) and speed
                                  (0..1) of tick t: the force-field vector it follows (aux[t]
                                  is recorded before tick t's decisions, so it holds the
                                  labels of tick t-1's; commands[t] are tick t's)
``table``     float32[T, S, 5]    the learning team's action probabilities after tick t's
                                  decisions (S states, row = state index; the side is
                                  ``meta["table_side"]``)
============  ==================  ==========================================================

Optional ``meta`` keys: ``team_info`` [west, east], each null or an object describing what
that team writes in ``aux`` (``kind`` plus kind-specific keys), e.g.
``{"kind": "braitenberg", "grid": [3, 3], "actions": ["attack", ...]}`` (aux[k, 0] the
action id, aux[k, 1] the state index ballCell * 9 + closest * 3 + dominance, in the team's
own frame) or ``{"kind": "market", "roles": ["goalie", ...]}`` (aux[k, 0] the role id);
``table_side`` (0 West, 1 East) when ``table`` is present.  A team provides its
``team_info`` as :mod:`antsoccer.teams.info` describes (this module knows no team);
:meth:`Recording.set_team_info`,
:meth:`Recording.add_commands` and :meth:`Recording.add_table` add them to a recording.

Compatibility: adding optional arrays or meta keys keeps ``version`` 1 (older readers ignore
them); a change of the layout of the required arrays would make it version 2.

Files are written atomically (a temporary file in the same folder, then ``os.replace``),
so an interrupted run never leaves a half-written file that reads as valid.
"""

from __future__ import annotations

import contextlib
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from antsoccer import __version__
from antsoccer.errors import FileFormatError

FORMAT = "antsoccer-recording"
VERSION = 1
#: optional arrays (name -> dtype); their shapes are checked by the loader
OPTIONAL_ARRAYS = {"commands": np.float32, "table": np.float32}


@dataclass
class Recording:
    meta: dict
    robots: np.ndarray
    ball: np.ndarray
    score: np.ndarray
    aux: np.ndarray = field(default=None)
    commands: np.ndarray | None = None  #: optional float32[T, N, 2] heading, speed
    table: np.ndarray | None = None  #: optional float32[T, S, 5] learner's probabilities

    @property
    def n_ticks(self) -> int:
        return int(self.robots.shape[0])

    @property
    def n_west(self) -> int:
        return int(self.meta["config"]["west_size"])

    @property
    def dt(self) -> float:
        return float(self.meta["config"]["rules"]["dt"])

    @property
    def n_robots(self) -> int:
        return int(self.robots.shape[1])

    @property
    def team_info(self) -> list:
        """[west, east]: each None or the side's team_info dict."""
        info = self.meta.get("team_info")
        if not isinstance(info, list) or len(info) != 2:
            return [None, None]
        return [i if isinstance(i, dict) else None for i in info]

    def set_team_info(self, side: int, info: dict | None) -> Recording:
        """Describe what side 0 (West) / 1 (East) writes in aux (a JSON-able dict)."""
        if side not in (0, 1):
            raise ValueError(f"side must be 0 (West) or 1 (East), got {side!r}")
        infos = self.team_info
        infos[side] = None if info is None else json.loads(json.dumps(info))
        self.meta["team_info"] = infos
        return self

    def add_commands(self, commands) -> Recording:
        """Attach the commanded heading (rad) and speed of every robot and tick."""
        commands = np.asarray(commands, dtype=np.float32)
        if commands.shape != (self.n_ticks, self.n_robots, 2):
            raise ValueError(f"commands must be [T={self.n_ticks}, N={self.n_robots}, 2], "
                             f"got {list(commands.shape)}")
        self.commands = commands
        return self

    def add_table(self, table, side: int) -> Recording:
        """Attach the learner's action probabilities per tick, float32[T, S, 5]."""
        table = np.asarray(table, dtype=np.float32)
        if table.ndim != 3 or table.shape[0] != self.n_ticks or table.shape[2] != 5:
            raise ValueError(f"table must be [T={self.n_ticks}, S, 5], got {list(table.shape)}")
        if side not in (0, 1):
            raise ValueError(f"side must be 0 (West) or 1 (East), got {side!r}")
        self.table = table
        self.meta["table_side"] = int(side)
        return self

    @classmethod
    def from_arrays(cls, cfg, names, seed, robots, ball, score, aux, goals, players,
                    aux_labels=("label0", "label1"), commands=None,
                    team_info=None) -> Recording:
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
        rec = cls(meta, robots, ball, score, aux)
        if commands is not None:
            rec.add_commands(commands)
        for side, info in enumerate(team_info or ()):
            if info is not None:
                rec.set_team_info(side, info)
        return rec

    def save(self, path: str | Path) -> Path:
        from antsoccer.fileio import atomic_write

        meta = np.frombuffer(json.dumps(self.meta).encode(), dtype=np.uint8)
        optional = {k: getattr(self, k) for k in OPTIONAL_ARRAYS if getattr(self, k) is not None}

        def write(fh):
            np.savez_compressed(fh, meta=meta, robots=self.robots, ball=self.ball,
                                score=self.score, aux=self.aux, **optional)

        return atomic_write(path, write)

    @classmethod
    def load(cls, path: str | Path) -> Recording:
        path = Path(path)
        if not path.is_file():
            raise FileFormatError(f"cannot read recording {str(path)!r}: no such file")
        try:
            with np.load(path, allow_pickle=False) as z:
                arrays = _read_bounded(path, z)
        except FileFormatError:
            raise
        except Exception as exc:  # zip, zlib, npy header, pickle refusal: all "unreadable"
            raise FileFormatError(
                f"{str(path)!r} is not an antsoccer recording (unreadable: "
                f"{type(exc).__name__}: {exc})".replace("\n", " ")) from None
        meta = _parse_meta(path, arrays)
        missing = {"robots", "ball", "score", "aux"} - set(arrays)
        if missing:
            raise FileFormatError(f"{str(path)!r} is not an antsoccer recording "
                                  f"(missing {', '.join(sorted(missing))})")
        rec = cls(meta, arrays["robots"], arrays["ball"], arrays["score"], arrays["aux"])
        T = rec.robots.shape[0] if rec.robots.ndim == 3 else -1
        n = int(meta.get("config", {}).get("west_size", 0)) + int(
            meta.get("config", {}).get("east_size", 0))
        if (rec.robots.shape != (T, n, 3) or rec.ball.shape != (T, 2)
                or rec.score.shape != (T, 2) or rec.aux.shape != (T, n, 2) or T < 1):
            raise FileFormatError(f"{str(path)!r}: recording arrays have inconsistent shapes")
        _check_meta(path, meta)
        _check_finite(path, rec.robots, rec.ball)
        if "commands" in arrays:
            if arrays["commands"].shape != (T, n, 2):
                raise FileFormatError(f"{str(path)!r}: optional array 'commands' has shape "
                                      f"{list(arrays['commands'].shape)}, expected {[T, n, 2]}")
            _check_finite(path, arrays["commands"])
            rec.commands = arrays["commands"]
        if "table" in arrays:
            tb = arrays["table"]
            if tb.ndim != 3 or tb.shape[0] != T or tb.shape[2] != 5 or tb.shape[1] < 1:
                raise FileFormatError(f"{str(path)!r}: optional array 'table' has shape "
                                      f"{list(tb.shape)}, expected [{T}, S, 5]")
            if meta.get("table_side") not in (0, 1):
                raise FileFormatError(f"{str(path)!r}: 'table' present without a valid "
                                      "meta 'table_side' (0 or 1)")
            _check_finite(path, tb)
            rec.table = tb
        return rec


def natural_key(path) -> list:
    """Sort key for recording paths: numbers compare as numbers (seed2 before seed10)."""
    import re

    return [(0, int(part), "") if part.isdigit() else (1, 0, part)
            for part in re.split(r"(\d+)", Path(path).as_posix())]


#: bytes of the meta member (UTF-8 JSON of a few kB)
MAX_META_BYTES = 1 << 20
#: ticks of the longest game a recording may hold (3600 s at the default 0.05 s)
MAX_TICKS = 72_002
#: states of a table channel without a grid in meta (a 12 x 12 grid)
MAX_TABLE_STATES = 9 * 12 * 12
#: the arrays a reader reads; other members are never decompressed
KNOWN_ARRAYS = ("meta", "robots", "ball", "score", "aux", *OPTIONAL_ARRAYS)


def _npy_header(z, name: str):
    """(shape, dtype) from a member's .npy header, reading only the header."""
    with z.zip.open(name + ".npy") as fh:
        version = np.lib.format.read_magic(fh)
        read = (np.lib.format.read_array_header_1_0 if version == (1, 0)
                else np.lib.format.read_array_header_2_0)
        shape, _, dtype = read(fh)
    return tuple(int(d) for d in shape), np.dtype(dtype)


def _read_bounded(path, z) -> dict:
    """The known arrays of an open NpzFile, each one's shape (from its .npy header) checked
    against what a game of the recording's own length and size can hold *before* it is
    decompressed: a small zip can inflate to gigabytes."""
    names = {n[:-4] for n in z.zip.namelist() if n.endswith(".npy")}
    where = repr(str(path))
    if "meta" not in names:
        return {}  # load() says what is missing
    info = z.zip.getinfo("meta.npy")
    if info.file_size > MAX_META_BYTES:
        raise FileFormatError(f"{where}: its meta member is {info.file_size:,} bytes, more "
                              f"than the {MAX_META_BYTES:,} a recording needs; not read")
    arrays = {"meta": z["meta"]}
    meta = _parse_meta(path, arrays)
    cfg = meta["config"]  # checked by _parse_meta
    ticks = int(round(float(cfg["rules"]["length_s"]) / float(cfg["rules"]["dt"]))) + 1
    n = int(cfg["west_size"]) + int(cfg["east_size"])
    if not 0 < ticks <= MAX_TICKS or not 0 <= n <= 22:
        raise FileFormatError(f"{where}: a game of {ticks:,} ticks and {n} robots; "
                              f"recordings hold at most {MAX_TICKS:,} ticks and 22 robots")
    states = MAX_TABLE_STATES
    with contextlib.suppress(Exception):
        side = meta.get("table_side")
        grid = meta["team_info"][side]["grid"]
        states = max(states, 9 * int(grid[0]) * int(grid[1]))
    limits = {"robots": (ticks, n, 3), "ball": (ticks, 2), "score": (ticks, 2),
              "aux": (ticks, n, 2), "commands": (ticks, n, 2), "table": (ticks, states, 5)}
    for name in KNOWN_ARRAYS[1:]:
        if name not in names:
            continue
        shape, dtype = _npy_header(z, name)
        most = limits[name]
        if (len(shape) != len(most) or any(d > m for d, m in zip(shape, most))
                or dtype.itemsize > 8):
            raise FileFormatError(
                f"{where}: array {name!r} has shape {list(shape)} of {dtype}, beyond what a "
                f"game of {ticks:,} ticks and {n} robots holds (at most {list(most)}); not read")
        arrays[name] = z[name]
    return arrays


def _parse_meta(path, arrays: dict) -> dict:
    """The recording's meta, checked (format, version, the keys readers rely on)."""
    if "meta" not in arrays:
        raise FileFormatError(f"{str(path)!r} is not an antsoccer recording (missing meta)")
    try:
        meta = json.loads(arrays["meta"].tobytes().decode())
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise FileFormatError(f"{str(path)!r}: corrupt recording metadata ({exc})") from None
    if not isinstance(meta, dict) or meta.get("format") != FORMAT:
        raise FileFormatError(f"{str(path)!r} is not an antsoccer recording")
    if meta.get("version") != VERSION:
        raise FileFormatError(f"{str(path)!r}: recording format version "
                              f"{meta.get('version')!r}, this antsoccer reads {VERSION}")
    _check_meta(path, meta)
    return meta


def _check_finite(path, *arrays) -> None:
    for a in arrays:
        if a.dtype.kind == "f" and not np.all(np.isfinite(a)):
            raise FileFormatError(f"{str(path)!r}: the recording holds non-finite values "
                                  "(NaN or infinity); it cannot be drawn")


def _check_meta(path, meta: dict) -> None:
    """The meta keys every reader relies on (a foreign or hand-made file may lack them)."""
    try:
        cfg = meta["config"]
        for key in ("half_length", "half_width", "goal_half_width", "corner_offset_x",
                    "corner_offset_y", "corner_radius"):
            float(cfg["field"][key])
        float(cfg["robot"]["radius"])
        if not float(cfg["rules"]["dt"]) > 0:
            raise ValueError("dt")
        if not float(cfg["rules"]["length_s"]) > 0:
            raise ValueError("length_s")
        int(cfg["west_size"]), int(cfg["east_size"])
        teams = meta["teams"]
        if not (isinstance(teams, list) and len(teams) == 2):
            raise ValueError("teams")
    except (KeyError, TypeError, ValueError) as exc:
        raise FileFormatError(f"{str(path)!r}: corrupt recording metadata "
                              f"(bad or missing {exc})") from None


# -- the labels of the two built-in kinds (readers fall back on them) ----------------

#: the learning team's action names, by aux[k, 0] id
BRAITENBERG_ACTIONS = ("attack", "support", "defend", "pass_closest", "pass_forward", "goalie")
#: MarketTeam's role names, by aux[k, 0] id
MARKET_ROLES = ("goalie", "attacker", "defender", "support")
