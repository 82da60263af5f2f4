"""Experience-table files: versioned, self-describing JSON (never pickle).

A file holds::

    {
      "format": "antsoccer-experience-table", "version": 1,
      "shape": [n_states, n_actions], "grid": [rows, cols],
      "state_variables": ["ballCell", "closest", "dominance"],
      "closest_values": ["me", "teammate", "opponent"],
      "dominance_values": ["equal", "theirs", "ours"],
      "actions": ["attack", "support", "defend", "pass_closest", "pass_forward"],
      "states": ["cell0(r0,c0)/me/equal", ...],       # one name per row
      "config": {...LearnerConfig...},                  # the config that produced it
      "games_played": 300,
      "q": [[...], ...],                                # n_states x n_actions
      "visits": [[...], ...],                           # updates per entry (optional)
      "policy": [[...], ...],                           # what a frozen team plays (optional)
      "probabilities": [[...], ...],                    # the normalised policy, for readers
      "provenance": {...}                               # how it was made (optional)
    }

``policy`` is the running average of ``q`` over games, kept when the config averages
(``policy_average_games > 0``): learning, the robots act on ``q``; frozen, on ``policy``.
Absent otherwise (a frozen team plays ``q``).

``visits`` (how often each entry was updated; the count-based step size reads them) may
be absent, as in files written before it existed: such a table is taken as fully visited
(:data:`UNKNOWN_VISITS`), so that its values move by alpha, not as fresh averages.

Files are written atomically (a temporary file in the same folder, then ``os.replace``).
Loading refuses, with :class:`~antsoccer.errors.FileFormatError` saying what differs, a
file that is not JSON, of another format or version, whose shape does not fit its grid,
holding non-finite values, or (when a config is given) made with another grid (GD).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from antsoccer.errors import ConfigError, FileFormatError
from antsoccer.learning.config import LearnerConfig
from antsoccer.learning.qlambda import N_ACTIONS, probabilities
from antsoccer.learning.state import CLOSEST_NAMES, DOMINANCE_NAMES, state_names

FORMAT = "antsoccer-experience-table"
VERSION = 1
ACTIONS = ("attack", "support", "defend", "pass_closest", "pass_forward")
UNKNOWN_VISITS = 1e9  #: the visit count of every entry of a table file without "visits"
STATE_VARIABLES = ("ballCell", "closest", "dominance")
assert len(ACTIONS) == N_ACTIONS


@dataclass
class ExperienceTable:
    """Q values q[n_states, 5] with the config that produced them and a game count."""

    config: LearnerConfig
    q: np.ndarray
    games_played: int = 0
    visits: np.ndarray | None = None  #: float64[n_states, 5] updates per entry; None: unknown
    policy: np.ndarray | None = None  #: float64[n_states, 5] what a frozen team plays; None: q
    provenance: dict | None = None  #: free-form: command, seeds, games, package version

    @classmethod
    def uniform(cls, config: LearnerConfig | None = None) -> ExperienceTable:
        """The initial table: all Q equal (``initial_q``), so every probability is 0.2."""
        config = config or LearnerConfig()
        shape = (config.n_states, N_ACTIONS)
        return cls(config, np.full(shape, config.initial_q), 0, np.zeros(shape))

    @property
    def acted(self) -> np.ndarray:
        """The values a frozen team plays: the policy where the file has one, else q."""
        return self.q if self.policy is None else self.policy

    @property
    def probabilities(self) -> np.ndarray:
        return probabilities(self.acted, self.config.prob_eps)

    def to_dict(self) -> dict:
        cfg = self.config
        return {
            "format": FORMAT,
            "version": VERSION,
            "shape": [int(cfg.n_states), N_ACTIONS],
            "grid": [cfg.grid_rows, cfg.grid_cols],
            "state_variables": list(STATE_VARIABLES),
            "closest_values": list(CLOSEST_NAMES),
            "dominance_values": list(DOMINANCE_NAMES),
            "actions": list(ACTIONS),
            "states": state_names(cfg.grid_rows, cfg.grid_cols, cfg.state_ranks),
            "config": cfg.to_dict(),
            "games_played": int(self.games_played),
            "q": np.asarray(self.q, dtype=np.float64).tolist(),
            **({} if self.visits is None else
               {"visits": np.asarray(self.visits, dtype=np.float64).tolist()}),
            **({} if self.policy is None else
               {"policy": np.asarray(self.policy, dtype=np.float64).tolist()}),
            "probabilities": self.probabilities.tolist(),
            **({} if self.provenance is None else {"provenance": self.provenance}),
        }

    def save(self, path) -> Path:
        """Write atomically (temp file + os.replace). Returns the path."""
        path = Path(path)
        if not np.all(np.isfinite(self.acted)) or not np.all(np.isfinite(self.q)):
            raise FileFormatError("refusing to save a table with non-finite Q values")
        text = json.dumps(self.to_dict(), indent=1, allow_nan=False)
        from antsoccer.fileio import atomic_write  # keeps the umask / the old file's mode

        atomic_write(path, lambda fh: fh.write(text + "\n"), binary=False, fsync=True)
        return path

    @classmethod
    def load(cls, path, expect: LearnerConfig | None = None) -> ExperienceTable:
        """Read and validate a table file; with ``expect``, also check it fits that grid."""
        path = Path(path)
        try:
            text = path.read_text()
        except FileNotFoundError:
            raise FileFormatError(f"table file {path} does not exist") from None
        except (OSError, UnicodeDecodeError) as exc:
            raise FileFormatError(f"cannot read table file {path}: {exc}") from None
        try:
            data = json.loads(text, parse_constant=_refuse_constant)
        except json.JSONDecodeError as exc:
            raise FileFormatError(f"{path} is not a valid table file (corrupt JSON: {exc})"
                                  ) from None
        except ValueError as exc:
            raise FileFormatError(f"{path}: {exc}") from None
        return cls.from_dict(data, where=str(path), expect=expect)

    @classmethod
    def from_dict(cls, data, where: str = "table", expect: LearnerConfig | None = None
                  ) -> ExperienceTable:
        if not isinstance(data, dict):
            raise FileFormatError(f"{where}: expected a JSON object, got {type(data).__name__}")
        fmt = data.get("format")
        if fmt != FORMAT:
            raise FileFormatError(f"{where}: not an experience table (format {fmt!r}, "
                                  f"expected {FORMAT!r})")
        version = data.get("version")
        if version != VERSION:
            raise FileFormatError(f"{where}: table format version {version!r} is not supported "
                                  f"(this antsoccer reads version {VERSION})")
        for key in ("shape", "config", "q", "actions", "games_played"):
            if key not in data:
                raise FileFormatError(f"{where}: missing field {key!r}")
        try:
            config = LearnerConfig.from_dict(data["config"])
        except (ConfigError, TypeError) as exc:
            raise FileFormatError(f"{where}: bad config in the table: {exc}") from None
        if list(data["actions"]) != list(ACTIONS):
            raise FileFormatError(f"{where}: actions {data['actions']} differ from "
                                  f"{list(ACTIONS)}")
        expected_shape = [config.n_states, N_ACTIONS]
        if list(data["shape"]) != expected_shape:
            raise FileFormatError(f"{where}: shape {data['shape']} does not fit its grid "
                                  f"{config.gd} (expected {expected_shape})")
        try:
            q = np.array(data["q"], dtype=np.float64)
        except (TypeError, ValueError):
            raise FileFormatError(f"{where}: q is not a table of numbers") from None
        if list(q.shape) != expected_shape:
            raise FileFormatError(f"{where}: q has shape {list(q.shape)}, expected "
                                  f"{expected_shape}")
        if not np.all(np.isfinite(q)):
            bad = int(np.count_nonzero(~np.isfinite(q)))
            raise FileFormatError(f"{where}: q holds {bad} non-finite value(s) (NaN or inf)")
        games = data["games_played"]
        if isinstance(games, bool) or not isinstance(games, int) or games < 0:
            raise FileFormatError(f"{where}: games_played must be a count, got {games!r}")
        visits = None
        if "visits" in data:
            try:
                visits = np.array(data["visits"], dtype=np.float64)
            except (TypeError, ValueError):
                raise FileFormatError(f"{where}: visits is not a table of numbers") from None
            if list(visits.shape) != expected_shape or not np.all(np.isfinite(visits)) \
                    or np.any(visits < 0):
                raise FileFormatError(f"{where}: visits must be {expected_shape} finite counts "
                                      ">= 0")
        policy = None
        if "policy" in data:
            try:
                policy = np.array(data["policy"], dtype=np.float64)
            except (TypeError, ValueError):
                raise FileFormatError(f"{where}: policy is not a table of numbers") from None
            if list(policy.shape) != expected_shape or not np.all(np.isfinite(policy)):
                raise FileFormatError(f"{where}: policy must be {expected_shape} finite values")
        provenance = data.get("provenance")
        if provenance is not None and not isinstance(provenance, dict):
            raise FileFormatError(f"{where}: provenance must be a JSON object")
        table = cls(config, q, games, visits, policy, provenance)
        if expect is not None:
            table.check_compatible(expect, where)
        return table

    def check_compatible(self, config: LearnerConfig, where: str = "table") -> None:
        """Refuse a table whose state space differs from the config's (GD, ranks)."""
        if (self.config.grid_rows, self.config.grid_cols) != (config.grid_rows,
                                                                config.grid_cols):
            raise FileFormatError(f"{where}: table grid GD {self.config.gd} differs from the "
                                  f"config's GD {config.gd}")
        if self.config.state_ranks != config.state_ranks:
            raise FileFormatError(f"{where}: table has state_ranks {self.config.state_ranks}, "
                                  f"the config {config.state_ranks}")


def _refuse_constant(name: str):
    raise ValueError(f"table holds {name}, which is not a finite number")
