"""The results store: one SQLite database per run directory, written by the driver alone.

Tables (plain SQLite; read them with ``sqlite3`` or ``pandas.read_sql``):

- ``meta(key, value)``: ``format`` ("antsoccer-results"), ``version``, ``config`` (the run's
  full configuration as JSON: the unit spec, combos, seeds), ``package_version``,
  ``created``, ``command``.
- ``runs(combo, seed, config, package_version, status, started, finished, wall_s)``: one
  row per unit (a combination of parameters and a seed).
- ``stages(combo, seed, stage, opponent, games)``.
- ``games(combo, seed, stage, game, opponent, game_seed, own_goals, opp_goals,
  score_rate, own_goal_ticks, opp_goal_ticks, action_counts, decisions, explored, wall_s)``:
  one row per game; goal ticks and action counts are JSON lists.
- ``checkpoints(combo, seed, next_index, games_played, q)``: the learner after the last
  stored game (q: float64 bytes, little endian, n_states rows of the 5 Q values, the 5
  visit counts and, for a learner that averages, the 5 values of its policy table),
  written in the same transaction as the games, so a killed run resumes exactly where its
  rows end.
- ``formations(combo, seed, stage, game, n_ticks, n_players, data)``: each field player's
  (action, dx, dy) relative to the ball per tick (float32 bytes), for the formation study.
- ``stage_tables(combo, seed, stage, games_played, n_states, q)``: the learner's table at
  the end of each stage, with its policy table after the Q values when it averages (an
  evaluation unit starts from one of them).
- ``pair_games(west, east, game, game_seed, west_goals, east_goals, west_goal_ticks,
  east_goal_ticks, wall_s)``: one row per game between two fixed teams (``antsoccer
  ladder``): game ``game`` of the pair with ``west`` as West; goal ticks are JSON lists.

Recorded games (units with ``record``) are files beside the database:
``recordings/<combo>/seed<seed>/s<stage>-<opponent>-game<NNN>.npz`` (NNN counts from 1),
written before the rows of their chunk are committed, so a resumed run rewrites them
identically and never lists a game whose row is missing.
"""

from __future__ import annotations

import contextlib
import json
import sqlite3
import time
from pathlib import Path

import numpy as np

from antsoccer import __version__
from antsoccer.errors import AntsoccerError, DiskFullError, FileFormatError
from antsoccer.fileio import RESULTS_FORMAT, no_room, writing
from antsoccer.learning.qlambda import N_ACTIONS

FORMAT = RESULTS_FORMAT
VERSION = 1

SCHEMA = """
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS runs (
    combo TEXT NOT NULL, seed INTEGER NOT NULL, config TEXT NOT NULL,
    package_version TEXT NOT NULL, status TEXT NOT NULL, started REAL, finished REAL,
    wall_s REAL, PRIMARY KEY (combo, seed));
CREATE TABLE IF NOT EXISTS stages (
    combo TEXT NOT NULL, seed INTEGER NOT NULL, stage INTEGER NOT NULL,
    opponent TEXT NOT NULL, games INTEGER NOT NULL, PRIMARY KEY (combo, seed, stage));
CREATE TABLE IF NOT EXISTS games (
    combo TEXT NOT NULL, seed INTEGER NOT NULL, stage INTEGER NOT NULL, game INTEGER NOT NULL,
    opponent TEXT NOT NULL, game_seed INTEGER NOT NULL, own_goals INTEGER NOT NULL,
    opp_goals INTEGER NOT NULL, score_rate REAL NOT NULL, own_goal_ticks TEXT NOT NULL,
    opp_goal_ticks TEXT NOT NULL, action_counts TEXT NOT NULL, decisions INTEGER NOT NULL,
    explored INTEGER NOT NULL, wall_s REAL NOT NULL, PRIMARY KEY (combo, seed, stage, game));
CREATE TABLE IF NOT EXISTS checkpoints (
    combo TEXT NOT NULL, seed INTEGER NOT NULL, next_index INTEGER NOT NULL,
    games_played INTEGER NOT NULL, n_states INTEGER NOT NULL, q BLOB NOT NULL,
    PRIMARY KEY (combo, seed));
CREATE TABLE IF NOT EXISTS formations (
    combo TEXT NOT NULL, seed INTEGER NOT NULL, stage INTEGER NOT NULL, game INTEGER NOT NULL,
    n_ticks INTEGER NOT NULL, n_players INTEGER NOT NULL, data BLOB NOT NULL,
    PRIMARY KEY (combo, seed, stage, game));
CREATE TABLE IF NOT EXISTS stage_tables (
    combo TEXT NOT NULL, seed INTEGER NOT NULL, stage INTEGER NOT NULL,
    games_played INTEGER NOT NULL, n_states INTEGER NOT NULL, q BLOB NOT NULL,
    PRIMARY KEY (combo, seed, stage));
CREATE TABLE IF NOT EXISTS pair_games (
    west TEXT NOT NULL, east TEXT NOT NULL, game INTEGER NOT NULL, game_seed INTEGER NOT NULL,
    west_goals INTEGER NOT NULL, east_goals INTEGER NOT NULL, west_goal_ticks TEXT NOT NULL,
    east_goal_ticks TEXT NOT NULL, wall_s REAL NOT NULL, PRIMARY KEY (west, east, game));
"""

RECORDINGS = "recordings"


def recording_name(combo: str, seed: int, stage: int, opponent: str, game: int) -> str:
    """The recording's path relative to the run directory (see the module docstring)."""
    return f"{RECORDINGS}/{combo}/seed{seed}/s{stage}-{opponent}-game{game + 1:03d}.npz"


GAME_COLUMNS = ("combo", "seed", "stage", "game", "opponent", "game_seed", "own_goals",
                "opp_goals", "score_rate", "own_goal_ticks", "opp_goal_ticks", "action_counts",
                "decisions", "explored", "wall_s")
#: the columns that are results (the same whether or not a run was interrupted)
RESULT_COLUMNS = GAME_COLUMNS[:-1]
PAIR_GAME_COLUMNS = ("west", "east", "game", "game_seed", "west_goals", "east_goals",
                     "west_goal_ticks", "east_goal_ticks", "wall_s")
#: the pair games' result columns (all but the wall time)
PAIR_RESULT_COLUMNS = PAIR_GAME_COLUMNS[:-1]


def _lock_directory(run_dir: Path):
    """An exclusive lock on the run directory: one driver writes a results store."""
    import fcntl

    fh = open(run_dir / ".lock", "w")  # noqa: SIM115 (held for the store's lifetime)
    try:
        fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        fh.close()
        raise AntsoccerError(f"{run_dir} is in use by another antsoccer process "
                             "(one driver per run directory)") from None
    return fh


class ResultsStore:
    """The run directory's ``results.sqlite``; refuses to mix runs of different configs."""

    def __init__(self, path: str | Path, config: dict | None = None, command: str = ""):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._lock = _lock_directory(self.path.parent)
        try:
            self.db = sqlite3.connect(self.path, timeout=2.0, isolation_level=None)
            # WAL with normal syncing: a transaction per game stays cheap, and a crash can
            # lose at most the last games, which a resumed run plays again identically
            self.db.execute("PRAGMA journal_mode=WAL")
            self.db.execute("PRAGMA synchronous=NORMAL")
            self.db.executescript(SCHEMA)
            meta = dict(self.db.execute("SELECT key, value FROM meta"))
        except sqlite3.OperationalError as exc:
            self._lock.close()
            if no_room(exc):
                raise DiskFullError(self.path, no_room(exc)) from None
            if "locked" in str(exc) or "busy" in str(exc):
                raise AntsoccerError(f"{self.path} is locked by another program; "
                                     "nothing was written") from None
            raise FileFormatError(f"{self.path} is not a usable results database ({exc}); "
                                  "nothing was written") from None
        except sqlite3.DatabaseError as exc:
            self._lock.close()
            raise FileFormatError(f"{self.path} is not a results database ({exc}); "
                                  "nothing was written") from None
        if meta:
            if meta.get("format") != FORMAT:
                raise FileFormatError(f"{self.path} is not an antsoccer results database")
            if meta.get("version") != str(VERSION):
                raise FileFormatError(f"{self.path}: results format version "
                                      f"{meta.get('version')}, this antsoccer writes {VERSION}")
            old = json.loads(meta["config"])
            if config is not None and old != config:
                diff = sorted(k for k in set(old) | set(config) if old.get(k) != config.get(k))
                raise AntsoccerError(
                    f"{self.path.parent} holds a run with another configuration (differs in: "
                    f"{', '.join(diff)}); nothing was written: use another --out directory")
            self.config = old
        else:
            if config is None:
                raise FileFormatError(f"{self.path} holds no antsoccer results")
            self._write_meta(config, command)
            self.config = config

    @contextlib.contextmanager
    def _transaction(self):
        """BEGIN ... COMMIT; on a failure ROLLBACK (the rows of a failed chunk are not
        stored, so a resumed run plays them again).  A full disk or a file-size limit is a
        :class:`~antsoccer.errors.DiskFullError` naming the database."""
        with writing(self.path):
            self.db.execute("BEGIN")
            try:
                yield
                self.db.execute("COMMIT")
            except BaseException:
                with contextlib.suppress(sqlite3.Error):
                    self.db.execute("ROLLBACK")
                raise

    def _write_meta(self, config: dict, command: str) -> None:
        rows = {"format": FORMAT, "version": str(VERSION), "config": json.dumps(config),
                "package_version": __version__, "created": time.strftime("%Y-%m-%dT%H:%M:%S"),
                "command": command}
        with self._transaction():
            self.db.executemany("INSERT OR REPLACE INTO meta VALUES (?, ?)", rows.items())

    @classmethod
    def open_existing(cls, run_dir: str | Path) -> ResultsStore:
        path = Path(run_dir) / "results.sqlite"
        if not path.is_file():
            raise FileFormatError(f"no results.sqlite in {run_dir}")
        return cls(path, None)

    @classmethod
    def open_reader(cls, run_dir: str | Path) -> ResultsStore:
        """The store of `run_dir` opened read-only, without the driver's lock: a run that
        is still going can be read (WAL gives a reader a consistent snapshot)."""
        path = Path(run_dir) / "results.sqlite"
        if not path.is_file():
            raise FileFormatError(f"no results.sqlite in {run_dir}")
        self = cls.__new__(cls)
        self.path = path
        self._lock = None
        try:
            self.db = sqlite3.connect(f"file:{path.resolve()}?mode=ro", uri=True, timeout=5.0,
                                      isolation_level=None)
            meta = dict(self.db.execute("SELECT key, value FROM meta"))
        except sqlite3.DatabaseError as exc:
            raise FileFormatError(f"{path} is not a readable results database ({exc})"
                                  ) from None
        if meta.get("format") != FORMAT:
            self.db.close()
            raise FileFormatError(f"{path} is not an antsoccer results database")
        if meta.get("version") != str(VERSION):
            self.db.close()
            raise FileFormatError(f"{path}: results format version {meta.get('version')}, "
                                  f"this antsoccer reads {VERSION}")
        self.config = json.loads(meta["config"])
        return self

    def close(self) -> None:
        self.db.close()
        if self._lock is not None:
            self._lock.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # -- units --------------------------------------------------------------------------
    def start_unit(self, combo: str, seed: int, unit_config: dict, stages) -> None:
        with self._transaction():
            self.db.execute(
                "INSERT OR IGNORE INTO runs VALUES (?, ?, ?, ?, 'running', ?, NULL, NULL)",
                (combo, seed, json.dumps(unit_config), __version__, time.time()))
            self.db.executemany("INSERT OR IGNORE INTO stages VALUES (?, ?, ?, ?, ?)",
                                [(combo, seed, i, o, n) for i, (o, n) in enumerate(stages)])

    def unit_status(self, combo: str, seed: int) -> str | None:
        row = self.db.execute("SELECT status FROM runs WHERE combo=? AND seed=?",
                              (combo, seed)).fetchone()
        return row[0] if row else None

    def checkpoint(self, combo: str, seed: int):
        """The stored Checkpoint of a unit, or None."""
        from antsoccer.experiments.curriculum import Checkpoint

        row = self.db.execute("SELECT next_index, games_played, n_states, q FROM checkpoints "
                              "WHERE combo=? AND seed=?", (combo, seed)).fetchone()
        if row is None:
            return None
        q = np.frombuffer(row[3], dtype="<f8").reshape(row[2], -1).copy()
        # Q values, then (when carried) visit counts, then (when averaging) the policy
        parts = [q[:, i:i + N_ACTIONS].copy() for i in range(0, q.shape[1], N_ACTIONS)]
        return Checkpoint(int(row[0]), int(row[1]), *parts)

    def add_games(self, rows: list[dict], ckpt, formations=()) -> None:
        """Rows of consecutive games of one unit and the checkpoint after them, atomically.

        formations: a :class:`~antsoccer.experiments.curriculum.ChunkExtras` (or a plain
        list of formation samples); its recordings are saved first, its stage tables in the
        same transaction as the rows."""
        if not rows:
            return
        combo, seed = rows[0]["combo"], rows[0]["seed"]
        opponents = {r["stage"]: r["opponent"] for r in rows}
        for stage, game, rec in getattr(formations, "recordings", ()):
            rec.save(self.path.parent / recording_name(combo, seed, stage, opponents[stage],
                                                       game))
        values = []
        for r in rows:
            r = dict(r)
            for key in ("own_goal_ticks", "opp_goal_ticks", "action_counts"):
                r[key] = json.dumps(r[key])
            values.append(tuple(r[c] for c in GAME_COLUMNS))
        q = np.hstack([x for x in (ckpt.q, ckpt.visits, ckpt.policy) if x is not None])
        q = np.ascontiguousarray(q, dtype="<f8")
        with self._transaction():
            self.db.executemany(
                f"INSERT INTO games VALUES ({', '.join('?' * len(GAME_COLUMNS))})", values)
            self.db.execute("INSERT OR REPLACE INTO checkpoints VALUES (?, ?, ?, ?, ?, ?)",
                            (combo, seed, ckpt.index, ckpt.games_played, q.shape[0],
                             q.tobytes()))
            for stage, game, data in formations:
                data = np.ascontiguousarray(data, dtype="<f4")
                self.db.execute("INSERT OR REPLACE INTO formations VALUES (?, ?, ?, ?, ?, ?, ?)",
                                (combo, seed, stage, game, data.shape[0], data.shape[1],
                                 data.tobytes()))
            for stage, played, table, policy in getattr(formations, "stage_tables", ()):
                t = table if policy is None else np.hstack([table, policy])
                t = np.ascontiguousarray(t, dtype="<f8")
                self.db.execute("INSERT OR REPLACE INTO stage_tables VALUES (?, ?, ?, ?, ?, ?)",
                                (combo, seed, stage, played, t.shape[0], t.tobytes()))

    def stage_table(self, combo: str, seed: int, stage: int):
        """The Checkpoint (index 0) holding unit (combo, seed)'s table after `stage`, or None
        while that stage is not finished."""
        from antsoccer.experiments.curriculum import Checkpoint

        row = self.db.execute("SELECT games_played, n_states, q FROM stage_tables WHERE "
                              "combo=? AND seed=? AND stage=?", (combo, seed, stage)).fetchone()
        if row is None:
            return None
        q = np.frombuffer(row[2], dtype="<f8").reshape(row[1], -1).copy()
        policy = q[:, N_ACTIONS:].copy() if q.shape[1] == 2 * N_ACTIONS else None
        return Checkpoint(0, int(row[0]), q[:, :N_ACTIONS].copy(), policy=policy)

    def recordings(self) -> list[Path]:
        """The recorded games in the run directory, in the viewer's (natural) order."""
        from antsoccer.recording import natural_key

        return sorted((self.path.parent / RECORDINGS).rglob("*.npz"), key=natural_key)

    def finish_unit(self, combo: str, seed: int) -> None:
        with self._transaction():
            wall = self.db.execute("SELECT COALESCE(SUM(wall_s), 0) FROM games WHERE combo=? "
                                   "AND seed=?", (combo, seed)).fetchone()[0]
            self.db.execute("UPDATE runs SET status='done', finished=?, wall_s=? WHERE combo=? "
                            "AND seed=?", (time.time(), wall, combo, seed))

    # -- reading ------------------------------------------------------------------------
    def games(self, combo: str | None = None) -> list[dict]:
        sql = f"SELECT {', '.join(GAME_COLUMNS)} FROM games"
        args: tuple = ()
        if combo is not None:
            sql += " WHERE combo=?"
            args = (combo,)
        sql += " ORDER BY combo, seed, stage, game"
        out = []
        for row in self.db.execute(sql, args):
            r = dict(zip(GAME_COLUMNS, row))
            for key in ("own_goal_ticks", "opp_goal_ticks", "action_counts"):
                r[key] = json.loads(r[key])
            out.append(r)
        return out

    def formations(self, combo: str) -> list[tuple[int, int, int, np.ndarray]]:
        out = []
        for seed, stage, game, t, n, data in self.db.execute(
                "SELECT seed, stage, game, n_ticks, n_players, data FROM formations WHERE "
                "combo=? ORDER BY seed, stage, game", (combo,)):
            out.append((seed, stage, game, np.frombuffer(data, "<f4").reshape(t, n, 3)))
        return out

    # -- games between two fixed teams (antsoccer ladder) ---------------------------------
    def add_pair_games(self, rows: list[dict]) -> None:
        """Rows of games between fixed teams (keys: PAIR_GAME_COLUMNS), in one transaction."""
        if not rows:
            return
        values = [tuple(json.dumps(r[c]) if c.endswith("_ticks") else r[c]
                        for c in PAIR_GAME_COLUMNS) for r in rows]
        with self._transaction():
            self.db.executemany(f"INSERT INTO pair_games VALUES "
                                f"({', '.join('?' * len(PAIR_GAME_COLUMNS))})", values)

    def pair_games(self) -> list[dict]:
        """Every stored pair game, ordered by (west, east, game)."""
        out = []
        for row in self.db.execute(f"SELECT {', '.join(PAIR_GAME_COLUMNS)} FROM pair_games "
                                   "ORDER BY west, east, game"):
            r = dict(zip(PAIR_GAME_COLUMNS, row))
            for key in ("west_goal_ticks", "east_goal_ticks"):
                r[key] = json.loads(r[key])
            out.append(r)
        return out

    def stored_pair_games(self) -> set[tuple[str, str, int]]:
        """(west, east, game) of every stored pair game: what a resumed run skips."""
        return set(self.db.execute("SELECT west, east, game FROM pair_games"))

    def units(self) -> list[tuple[str, int, str, float | None]]:
        return list(self.db.execute("SELECT combo, seed, status, wall_s FROM runs ORDER BY "
                                    "combo, seed"))
