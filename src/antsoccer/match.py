"""Playing games: the compiled game loop and its validating public wrapper.

``play_game("brian", "schema", seed=1)`` plays one game and returns a :class:`GameResult`.
Built-in teams run inside one compiled loop (no Python per tick); a Python
:class:`~antsoccer.teams.base.Team` makes the loop step tick by tick from Python.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
from numba import literally, njit

from antsoccer.config import MatchConfig
from antsoccer.errors import ConfigError
from antsoccer.sim.physics import init_world, physics_step
from antsoccer.sim.state import (
    BX,
    BY,
    C_HEADING,
    C_SPEED,
    HT,
    I_EAST_SCORE,
    I_GOAL,
    I_JUST_SCORED,
    I_TICK,
    I_WEST_SCORE,
    RX,
    RY,
    WorldState,
    empty_state,
    formation_table,
    physics_of,
    players_of,
)
from antsoccer.specialise import SpecialisedCache
from antsoccer.teams.base import Team, build_view
from antsoccer.teams.dispatch import decide_both, team_decision
from antsoccer.teams.registry import TeamSpec, get_team
from antsoccer.teams.statics import game_memories

MAX_GOALS = 4096


@njit(cache=True)
def record_frame(st, ph, t, rec_robots, rec_ball, rec_score, rec_aux, aux):
    n = ph.n_west + ph.n_east
    for k in range(n):
        rec_robots[t, k, 0] = st.robots[k, RX]
        rec_robots[t, k, 1] = st.robots[k, RY]
        rec_robots[t, k, 2] = st.robots[k, HT]
        rec_aux[t, k, 0] = aux[k, 0]
        rec_aux[t, k, 1] = aux[k, 1]
    rec_ball[t, 0] = st.ball[BX]
    rec_ball[t, 1] = st.ball[BY]
    rec_score[t, 0] = st.ints[I_WEST_SCORE]
    rec_score[t, 1] = st.ints[I_EAST_SCORE]


@njit(cache=True)
def record_commands(st, ph, t, rec_cmd):
    """The commanded heading (rad) and speed of every robot at tick t (after the decisions)."""
    for k in range(ph.n_west + ph.n_east):
        rec_cmd[t, k, 0] = st.commands[k, C_HEADING]
        rec_cmd[t, k, 1] = st.commands[k, C_SPEED]


@njit(cache=True)
def note_goal(st, goals, n_goals):
    """Append (tick, scorer: 0 West / 1 East) to goals after a goal tick; returns the count."""
    if st.ints[I_GOAL] != 0 and n_goals < goals.shape[0]:
        goals[n_goals, 0] = st.ints[I_TICK] - 1
        goals[n_goals, 1] = 0 if st.ints[I_JUST_SCORED] > 0 else 1
        return n_goals + 1
    return n_goals


@njit(cache=True, _nrt=False)  # no reference counting: the whole loop allocates nothing
def run_game(st, ph, spots, wid, eid, wf, wi, ef, ei, aux, mates, opps, goals):
    """Play all remaining ticks of a game between two built-in teams. Returns the goal count.

    The team ids are compile-time constants (``literally``): each pair of teams gets its
    own loop holding only those two teams' code, which runs 1.3-2x faster than one loop
    holding every team's.  Call it through ``game_loop``, which skips the dispatcher's
    slow path for literal arguments.  It holds no recording code either: the recorder's
    branches, never taken, slowed the loop in five of the six bench cases
    (docs/performance.md); :func:`run_recorded_game` is the recording loop.
    """
    n_goals = 0
    while st.ints[I_TICK] < ph.n_ticks:
        decide_both(st, ph, literally(wid), literally(eid), wf, wi, ef, ei, aux, mates, opps)
        physics_step(st, ph, spots)
        n_goals = note_goal(st, goals, n_goals)
    return n_goals


@njit(cache=True, _nrt=False)
def run_recorded_game(st, ph, spots, wid, eid, wf, wi, ef, ei, aux, mates, opps, goals,
                      rec_robots, rec_ball, rec_score, rec_aux, rec_cmd):
    """:func:`run_game`, recording every tick: the frame before the decisions (positions,
    headings, ``aux``, ball, score) and the commands after them, at row ``tick``."""
    n_goals = 0
    while st.ints[I_TICK] < ph.n_ticks:
        record_frame(st, ph, st.ints[I_TICK], rec_robots, rec_ball, rec_score, rec_aux, aux)
        decide_both(st, ph, literally(wid), literally(eid), wf, wi, ef, ei, aux, mates, opps)
        record_commands(st, ph, st.ints[I_TICK], rec_cmd)
        physics_step(st, ph, spots)
        n_goals = note_goal(st, goals, n_goals)
    return n_goals


#: run_game / run_recorded_game for a pair of team ids, compiled for that pair (see
#: :mod:`antsoccer.specialise`)
game_loop = SpecialisedCache(run_game, (3, 4))
recorded_game_loop = SpecialisedCache(run_recorded_game, (3, 4))


@dataclass
class GameResult:
    """The outcome of one game. goals: list of (tick, "west"|"east") in order."""

    seed: int
    west: str
    east: str
    west_goals: int
    east_goals: int
    goals: list = field(default_factory=list)
    recording: object = None  # antsoccer.recording.Recording when recorded

    def to_dict(self) -> dict:
        return {"seed": self.seed, "west_goals": self.west_goals, "east_goals": self.east_goals}


def _resolve(team) -> tuple[TeamSpec | None, Team | None]:
    """A registry name, a Team subclass or a Team instance."""
    if isinstance(team, str):
        spec = get_team(team)
        if spec.python_class is not None:
            return spec, spec.python_class()
        return spec, None
    if isinstance(team, type) and issubclass(team, Team):
        return None, team()
    if isinstance(team, Team):
        return None, team
    raise ConfigError(f"a team must be a registry name or an antsoccer.Team, got {team!r}")


def team_label(team) -> str:
    spec, obj = _resolve(team)
    return spec.name if spec is not None else getattr(obj, "name", type(obj).__name__)


def sized_config(cfg: MatchConfig, west, east) -> MatchConfig:
    """The config with team sizes forced by teams that need it (the empty field has none)."""
    ws, _ = _resolve(west)
    es, _ = _resolve(east)
    changes = {}
    if ws is not None and ws.robots is not None:
        changes["west_size"] = ws.robots
    if es is not None and es.robots is not None:
        changes["east_size"] = es.robots
    return cfg.with_(**changes) if changes else cfg


@lru_cache(maxsize=64)
def _layout(cfg: MatchConfig):
    """(Physics, formation table, player numbers) of a config: the same for every game of a
    run, and building them took a third of a game's Python set-up.  Callers copy the
    arrays (the cached ones must stay as built)."""
    return physics_of(cfg), formation_table(cfg), players_of(cfg)


#: (west, east, recorded) of the games played in this process (their loop is compiled or
#: loaded)
_SEEN_PAIRS: set = set()
#: the same keys, for the compile notices printed (once per process)
_NOTICED_PAIRS: set = set()


def _first_run_notice(west: str, east: str, record: bool = False):
    """The first game of a pair compiles its game loop (numba; or loads it from the cache,
    which says nothing): say so on stderr once it has compiled for NOTICE_AFTER_S.  A
    recorded game has a loop of its own."""
    from contextlib import nullcontext

    from antsoccer.notice import CompileNotice

    key = (west, east, record)
    if key in _SEEN_PAIRS or key in _NOTICED_PAIRS:
        return nullcontext()
    kind = "recording game loop" if record else "game loop"
    return CompileNotice(f"compiling the {kind} for {west} v {east} (first run only, "
                         f"{COLD_COMPILE_HINT}; later runs load it from the cache)",
                         on_print=lambda: _NOTICED_PAIRS.add(key))


#: what the first game of a pair costs with an empty numba cache (measured: docs/performance.md)
COLD_COMPILE_HINT = "about a minute"


class Game:
    """One game in progress: state, teams and the compiled kernels' arguments."""

    def __init__(self, west, east, seed: int, config: MatchConfig | None = None,
                 memories=None):
        with _first_run_notice(team_label(west), team_label(east)):
            self._setup(west, east, seed, config, memories)

    def _setup(self, west, east, seed, config, memories) -> None:
        cfg = sized_config(config or MatchConfig(), west, east)
        self.cfg = cfg
        self.seed = int(seed)
        self.ph, spots, players = _layout(cfg)
        self.spots = spots.copy()
        self.players = players.copy()
        n = cfg.west_size + cfg.east_size
        self.st: WorldState = empty_state(n)
        init_world(self.st, self.ph, self.spots, self.seed)
        self.specs = []
        self.objs = []
        for side, team in enumerate((west, east)):
            spec, obj = _resolve(team)
            self.specs.append(spec)
            self.objs.append(obj)
            if obj is not None:
                obj.reset("west" if side == 0 else "east",
                          cfg.west_size if side == 0 else cfg.east_size, self.seed)
        # built-in teams' memories, with the statics both sides share when a team plays
        # itself (antsoccer.teams.statics); a Python team keeps its own state
        self.mems = game_memories(
            cfg, [s if o is None else None for s, o in zip(self.specs, self.objs)],
            self.seed, memories if memories is not None else (None, None))
        self.names = [team_label(west), team_label(east)]
        self.aux = np.zeros((max(n, 1), 2), np.int64)
        self.mates = np.zeros((max(n, 1), 4))
        self.opps = np.zeros((max(n, 1), 4))
        self.goals = np.zeros((MAX_GOALS, 2), np.int64)
        self.n_goals = 0
        self._deciders = [None, None]  # see decide_side

    @property
    def compiled(self) -> bool:
        return all(o is None for o in self.objs)

    def _team_id(self, side):
        spec = self.specs[side]
        return -1 if spec is None or self.objs[side] is not None else spec.team_id

    def decide_side(self, side: int) -> None:
        """Team `side` (0 West, 1 East) decides this tick, for loops stepped from Python: a
        Python team by its ``decide``, a built-in one by its kernel compiled for its team
        id (fetched once per game)."""
        if self.objs[side] is not None:
            self._python_decide(side)
            return
        f, i = self.mems[side]
        args = (self._team_id(side), self.st, self.ph, side, f, i, self.aux, self.mates,
                self.opps)
        if self._deciders[side] is None:
            self._deciders[side] = team_decision.entry(*args)
        self._deciders[side](*args)

    def _python_decide(self, side: int) -> None:
        obj = self.objs[side]
        view = build_view(self.st, self.ph, side, self.players)
        if obj.mirrored:
            view = view.in_own_frame()
        heading, speed, kick = obj.decide(view)
        n = view.n
        heading = np.broadcast_to(np.asarray(heading, dtype=np.float64), (n,))
        speed = np.broadcast_to(np.asarray(speed, dtype=np.float64), (n,))
        kick = np.broadcast_to(np.asarray(kick, dtype=bool), (n,))
        if obj.mirrored and side == 1:
            heading = heading + np.pi
        first = 0 if side == 0 else self.ph.n_west
        self.st.commands[first : first + n, 0] = heading
        self.st.commands[first : first + n, 1] = speed
        self.st.commands[first : first + n, 2] = kick

    def run(self, record: bool = False) -> GameResult:
        with _first_run_notice(*self.names, record):
            result = self._run(record)
        _SEEN_PAIRS.add((*self.names, record))
        return result

    def _run(self, record: bool) -> GameResult:
        ph, st = self.ph, self.st
        n = ph.n_west + ph.n_east
        T = ph.n_ticks if record else 0
        rec_robots = np.zeros((T, n, 3), np.float32)
        rec_ball = np.zeros((T, 2), np.float32)
        rec_score = np.zeros((T, 2), np.int16)
        rec_aux = np.zeros((T, n, 2), np.int16)
        rec_cmd = np.zeros((T, n, 2), np.float32)
        (wf, wi), (ef, ei) = self.mems
        if self.compiled:
            args = (st, ph, self.spots, self._team_id(0), self._team_id(1), wf, wi, ef, ei,
                    self.aux, self.mates, self.opps, self.goals)
            if record:
                self.n_goals = recorded_game_loop(*args, rec_robots, rec_ball, rec_score,
                                                  rec_aux, rec_cmd)
            else:
                self.n_goals = game_loop(*args)
        else:
            while st.ints[I_TICK] < ph.n_ticks:
                if record:
                    record_frame(st, ph, st.ints[I_TICK], rec_robots, rec_ball, rec_score,
                                 rec_aux, self.aux)
                for side in (0, 1):
                    self.decide_side(side)
                if record:
                    record_commands(st, ph, st.ints[I_TICK], rec_cmd)
                physics_step(st, ph, self.spots)
                self.n_goals = note_goal(st, self.goals, self.n_goals)
        goals = [(int(t), "west" if s == 0 else "east") for t, s in self.goals[: self.n_goals]]
        result = GameResult(self.seed, self.names[0], self.names[1],
                            int(st.ints[I_WEST_SCORE]), int(st.ints[I_EAST_SCORE]), goals)
        if record:
            from antsoccer.recording import Recording
            from antsoccer.teams.info import game_team_info

            result.recording = Recording.from_arrays(
                self.cfg, self.names, self.seed, rec_robots, rec_ball, rec_score, rec_aux,
                goals, self.players, commands=rec_cmd, team_info=game_team_info(self))
        return result


def play_game(west, east, seed: int = 0, config: MatchConfig | None = None,
              record: bool = False) -> GameResult:
    """Play one game; `west`/`east` are registry names or :class:`~antsoccer.Team` objects."""
    return Game(west, east, seed, config).run(record=record)
