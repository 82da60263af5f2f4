"""The paper's incremental curriculum: stages of games with one experience table carried.

A *unit* of work is one (combo, seed): a sequence of stages (opponent, games), played in
order with one learning team whose table is carried from game to game and from stage to
stage, learning online throughout.  :func:`play_chunk` plays a few consecutive games of a
unit from a checkpoint (the table and the number of games played, which is all the
learner carries between games) and returns their rows and the checkpoint after them, so
that a unit can be cut anywhere, run on any process or machine, and resumed exactly.

A unit may also *evaluate* instead of learn (``freeze``, on its own game seeds
``seed_offset + i``) starting from the table another unit of the same seed had at the end
of one of its stages (``start_from``): the runner starts it once that table is stored.
With ``record`` the first and last game of every stage are recorded with the learner's
table at every tick (for ``antsoccer view RUN_DIR``); recording never changes a game.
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
    record: bool = False  #: record the first and last game of each stage (with the table)
    freeze: bool = False  #: play without learning (an evaluation unit)
    seed_offset: int = -1  #: >= 0: game i's seed is seed_offset + i (shared by every unit)
    start_from: tuple = ()  #: (combo, stage): start from that unit's table after that stage

    def __post_init__(self):
        if not self.stages:
            raise ConfigError("a curriculum needs at least one stage")
        for opp, n in self.stages:
            if not isinstance(n, int) or n <= 0:
                raise ConfigError(f"stage {opp!r}: games must be a positive integer, got {n!r}")
        if self.side not in ("west", "east"):
            raise ConfigError(f"side must be 'west' or 'east', got {self.side!r}")
        if self.start_from and len(self.start_from) != 2:
            raise ConfigError(f"start_from must be (combo, stage), got {self.start_from!r}")

    def to_dict(self) -> dict:
        d = asdict(self)
        d["stages"] = [list(s) for s in self.stages]
        d["start_from"] = list(self.start_from)
        # the optional fields only when set: the dict of a plain unit stays as it was
        for key, default in _OPTIONAL_DEFAULTS.items():
            if d[key] == default:
                del d[key]
        return d

    @classmethod
    def from_dict(cls, d: dict) -> UnitSpec:
        d = dict(d)
        d["stages"] = tuple((str(o), int(n)) for o, n in d["stages"])
        if "start_from" in d:
            d["start_from"] = tuple(d["start_from"])
        return cls(**d)

    def recorded(self, stage: int, game: int) -> bool:
        """Whether game `game` of stage `stage` is recorded for the viewer."""
        return self.record and game in (0, self.stages[stage][1] - 1)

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


_OPTIONAL_DEFAULTS = {"record": False, "freeze": False, "seed_offset": -1, "start_from": []}


def game_seed(combo: str, seed: int, index: int) -> int:
    """The seed of the index-th game of unit (combo, seed): distinct across units."""
    base = zlib.crc32(f"{combo}/{seed}".encode()) & 0x7FFFFFFF
    return (base * 1_000_003 + index) % (2**31 - 1)


@dataclass
class Checkpoint:
    """All the learner carries between games: its Q table, the table's visit counts (the
    count-based step size reads them), the policy table it acts on (when it averages) and
    how many games it played."""

    index: int  #: games of the unit done
    games_played: int
    q: np.ndarray  #: float64[n_states, 5]
    visits: np.ndarray | None = None  #: float64[n_states, 5]; None: not carried
    policy: np.ndarray | None = None  #: float64[n_states, 5]; None: the robots act on q

    def table(self, config):
        """This checkpoint as an :class:`~antsoccer.learning.table.ExperienceTable` (a
        stage's table carries no counts: its entries start unvisited)."""
        from antsoccer.learning.table import ExperienceTable

        visits = np.zeros_like(self.q) if self.visits is None else self.visits
        return ExperienceTable(config, self.q, self.games_played, visits, self.policy)


@dataclass
class ChunkExtras:
    """What a chunk produces besides its rows (all plain data, sent back to the driver)."""

    formations: list = field(default_factory=list)  #: [(stage, game, float32[T, n, 3])]
    #: [(stage, games_played, q float64[n_states, 5], policy float64[n_states, 5] or None)]:
    #: the table at the end of each stage
    stage_tables: list = field(default_factory=list)
    recordings: list = field(default_factory=list)  #: [(stage, game, Recording)]

    def __iter__(self):  # so that `for stage, game, data in extras` reads the formations
        return iter(self.formations)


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
               n_games: int) -> tuple[list[dict], Checkpoint, ChunkExtras]:
    """Play up to n_games consecutive games of unit (combo, seed) after `ckpt`.

    Returns (rows, checkpoint after them, :class:`ChunkExtras`).  An evaluation unit
    (``start_from``) must be given the checkpoint holding its starting table.
    Runs in worker processes and on Ray workers: arguments and results are plain data.
    """
    from antsoccer.teams.braitenberg import LearningTeam
    from antsoccer.training import play_game

    spec = UnitSpec.from_dict(spec_dict)
    team = LearningTeam(spec.learner_config(), freeze=spec.freeze)
    start = 0
    if ckpt is not None:
        team.set_table(ckpt.table(team.config))
        start = ckpt.index
    elif spec.start_from:
        raise ConfigError(f"unit {combo}/{seed} starts from {spec.start_from}: give its table")
    match = MatchConfig(rules=RulesConfig(length_s=spec.length_s))
    side = 0 if spec.side == "west" else 1
    rows, extras = [], ChunkExtras()
    for index in range(start, min(start + n_games, spec.total_games)):
        stage, g = spec.position(index)
        opponent, n_stage = spec.stages[stage]
        gseed = spec.seed_offset + index if spec.seed_offset >= 0 else game_seed(combo, seed,
                                                                                 index)
        formation = g >= n_stage - FORMATION_GAMES
        t0 = time.perf_counter()
        if spec.recorded(stage, g):
            rec, goals, score = _recorded_game(team, opponent, gseed, spec.side, match)
            extras.recordings.append((stage, g, rec))
        else:
            result = play_game(team, opponent, seed=gseed, side=spec.side, config=match,
                               record=formation)
            rec, goals = result.recording, list(result.goals)
            score = (result.west_goals, result.east_goals)
        wall = time.perf_counter() - t0
        mine = "west" if side == 0 else "east"
        own, opp = score if side == 0 else score[::-1]
        stats = team.stats()
        rows.append({
            "combo": combo, "seed": seed, "stage": stage, "game": g, "opponent": opponent,
            "game_seed": gseed, "own_goals": own, "opp_goals": opp,
            "score_rate": score_rate(own, opp),
            "own_goal_ticks": [t for t, s in goals if s == mine],
            "opp_goal_ticks": [t for t, s in goals if s != mine],
            "action_counts": stats["action_counts"], "decisions": stats["decisions"],
            "explored": stats["explored"], "wall_s": wall,
        })
        if formation:
            extras.formations.append((stage, g, formation_samples(rec, side)))
        if g == n_stage - 1:
            extras.stage_tables.append((stage, team.games_played, team.table.copy(),
                                        team.policy.copy() if team.averaging else None))
    done = start + len(rows)
    return rows, Checkpoint(done, team.games_played, team.table.copy(), team.visits.copy(),
                            team.policy.copy() if team.averaging else None), extras


def _recorded_game(team, opponent: str, gseed: int, side: str, match: MatchConfig):
    """Play one game of `team` tick by tick, recording the learner's table at every tick;
    the very game (and learning) that ``play_game`` would play.
    (recording, goals [(tick, "west"|"east")], final score (west, east))."""
    from antsoccer.live import record_game

    s = 0 if side == "west" else 1
    names = ("braitenberg", opponent) if s == 0 else (opponent, "braitenberg")
    rec = record_game(names[0], names[1], gseed, match, learner=(s, team))
    team.game_done()  # as play_game counts a game
    goals = [(int(t), str(w)) for t, w in rec.meta["goals"]]
    return rec, goals, tuple(int(x) for x in rec.meta["final_score"])
