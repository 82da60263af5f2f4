"""The paper's incremental curriculum: stages of games with one experience table carried.

A *unit* of work is one (combo, seed): a sequence of stages (opponent, games), played in
order with one learning team whose table is carried from game to game and from stage to
stage, learning online throughout.  :func:`play_chunk` plays a few consecutive games of a
unit from a checkpoint (the table and the number of games played, which is all the
learner carries between games) and returns their rows and the checkpoint after them, so
that a unit can be cut anywhere, run on any process or machine, and resumed exactly.
"""

from __future__ import annotations

import time
import zlib
from dataclasses import asdict, dataclass, field

import numpy as np

from antsoccer.config import MatchConfig, RulesConfig
from antsoccer.errors import ConfigError
from antsoccer.learning.score import score_rate

#: The paper's curriculum: 300 two-minute games per stage, one table through all four.
PAPER_STAGES = (("empty", 300), ("null", 300), ("brian", 300), ("market", 300))
#: How many games at the end of each stage are recorded for the formation analysis.
FORMATION_GAMES = 1


@dataclass(frozen=True)
class UnitSpec:
    """What one unit plays: stages, game length, the learner's config, the learner's side."""

    stages: tuple = PAPER_STAGES
    length_s: float = 120.0
    learner: dict = field(default_factory=dict)  #: LearnerConfig fields (defaults if empty)
    side: str = "west"

    def __post_init__(self):
        if not self.stages:
            raise ConfigError("a curriculum needs at least one stage")
        for opp, n in self.stages:
            if not isinstance(n, int) or n <= 0:
                raise ConfigError(f"stage {opp!r}: games must be a positive integer, got {n!r}")
        if self.side not in ("west", "east"):
            raise ConfigError(f"side must be 'west' or 'east', got {self.side!r}")

    def to_dict(self) -> dict:
        d = asdict(self)
        d["stages"] = [list(s) for s in self.stages]
        return d

    @classmethod
    def from_dict(cls, d: dict) -> UnitSpec:
        d = dict(d)
        d["stages"] = tuple((str(o), int(n)) for o, n in d["stages"])
        return cls(**d)

    @property
    def total_games(self) -> int:
        return sum(n for _, n in self.stages)

    def position(self, index: int) -> tuple[int, int]:
        """(stage, game in stage) of the index-th game of the unit."""
        for s, (_, n) in enumerate(self.stages):
            if index < n:
                return s, index
            index -= n
        raise IndexError(index)

    def learner_config(self):
        from antsoccer.learning.config import LearnerConfig

        return LearnerConfig.from_dict(self.learner) if self.learner else LearnerConfig()


def game_seed(combo: str, seed: int, index: int) -> int:
    """The seed of the index-th game of unit (combo, seed): distinct across units."""
    base = zlib.crc32(f"{combo}/{seed}".encode()) & 0x7FFFFFFF
    return (base * 1_000_003 + index) % (2**31 - 1)


@dataclass
class Checkpoint:
    """All the learner carries between games: its Q table and how many games it played."""

    index: int  #: games of the unit done
    games_played: int
    q: np.ndarray  #: float64[n_states, 5]


def formation_samples(rec, side: int) -> np.ndarray:
    """float32[T, n_field, 3]: each field player's (action, dx, dy) relative to the ball,
    in the team's own frame (it attacks +x), from a recorded game with action labels."""
    n_west = rec.n_west
    n = rec.robots.shape[1]
    idx = list(range(n_west)) if side == 0 else list(range(n_west, n))
    players = [rec.meta["players"][k] for k in idx]
    field_idx = [k for k, p in zip(idx, players) if p != 0]
    sign = 1.0 if side == 0 else -1.0
    pos = rec.robots[:, field_idx, :2].astype(np.float64)
    ball = rec.ball[:, None, :].astype(np.float64)
    rel = sign * (pos - ball)
    act = rec.aux[:, field_idx, 0].astype(np.float64)[..., None]
    return np.concatenate([act, rel], axis=2).astype(np.float32)


def play_chunk(combo: str, seed: int, spec_dict: dict, ckpt: Checkpoint | None,
               n_games: int) -> tuple[list[dict], Checkpoint, list[tuple]]:
    """Play up to n_games consecutive games of unit (combo, seed) after `ckpt`.

    Returns (rows, checkpoint after them, formation samples [(stage, game, array)]).
    Runs in worker processes and on Ray workers: arguments and results are plain data.
    """
    from antsoccer.teams.braitenberg import LearningTeam
    from antsoccer.training import play_game

    spec = UnitSpec.from_dict(spec_dict)
    team = LearningTeam(spec.learner_config())
    start = 0
    if ckpt is not None:
        team.set_table(ckpt.q)
        team.games_played = ckpt.games_played
        start = ckpt.index
    match = MatchConfig(rules=RulesConfig(length_s=spec.length_s))
    side = 0 if spec.side == "west" else 1
    rows, formations = [], []
    for index in range(start, min(start + n_games, spec.total_games)):
        stage, g = spec.position(index)
        opponent, n_stage = spec.stages[stage]
        gseed = game_seed(combo, seed, index)
        record = g >= n_stage - FORMATION_GAMES
        t0 = time.perf_counter()
        result = play_game(team, opponent, seed=gseed, side=spec.side, config=match,
                           record=record)
        wall = time.perf_counter() - t0
        own, opp = ((result.west_goals, result.east_goals) if side == 0
                    else (result.east_goals, result.west_goals))
        stats = team.stats()
        mine = "west" if side == 0 else "east"
        rows.append({
            "combo": combo, "seed": seed, "stage": stage, "game": g, "opponent": opponent,
            "game_seed": gseed, "own_goals": own, "opp_goals": opp,
            "score_rate": score_rate(own, opp),
            "own_goal_ticks": [t for t, s in result.goals if s == mine],
            "opp_goal_ticks": [t for t, s in result.goals if s != mine],
            "action_counts": stats["action_counts"], "decisions": stats["decisions"],
            "explored": stats["explored"], "wall_s": wall,
        })
        if record:
            formations.append((stage, g, formation_samples(result.recording, side)))
    done = start + len(rows)
    return rows, Checkpoint(done, team.games_played, team.table.copy()), formations
