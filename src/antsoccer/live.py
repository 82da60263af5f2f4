"""A game stepped tick by tick from Python, for watching it live (and recording extras).

:class:`LiveGame` wraps :class:`antsoccer.match.Game` and replays exactly the loop of
``Game.run``'s Python path (record the frame, both teams decide, record the commands,
physics step, note the goal), so a watched game is the very game ``play`` would play with
the same seed.  Each :meth:`LiveGame.step` returns one frame in recording semantics:
robots, ball, score and aux *before* tick t's decisions, the commands *of* tick t, and the
learning team's table after tick t's decisions (a table update happens in a decision).

:func:`record_game` plays a whole game this way and returns a
:class:`~antsoccer.recording.Recording` with the optional ``commands``, ``team_info`` and
``table`` (the learner's probabilities at every tick) filled in.

It sits beside :mod:`antsoccer.match`, below the experiments and the viewer: the
curriculum records a training game with it, ``watch`` shows one live.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from antsoccer import __version__
from antsoccer.config import MatchConfig
from antsoccer.errors import ConfigError
from antsoccer.match import Game, note_goal, record_commands, record_frame, sized_config
from antsoccer.recording import FORMAT, VERSION, Recording
from antsoccer.sim.physics import physics_step
from antsoccer.sim.state import (
    BX,
    BY,
    C_HEADING,
    C_SPEED,
    HT,
    I_EAST_SCORE,
    I_TICK,
    I_WEST_SCORE,
    RX,
    RY,
)
from antsoccer.teams.dispatch import BRAITENBERG
from antsoccer.teams.info import game_team_info
from antsoccer.teams.registry import get_team

LEARNER = "braitenberg"


def _learner(table, name: str):
    from antsoccer.learning.packaged import packaged_table
    from antsoccer.teams.braitenberg import LearningTeam, frozen_team

    if table is None:  # braitenberg: the packaged table, frozen; braitenberg-fresh: learning
        return frozen_team(packaged_table()) if name == LEARNER else LearningTeam()
    path = Path(table)
    if not path.is_file():
        raise ConfigError(f"--table {str(table)!r}: no such file (an experience table written "
                          "by `antsoccer train`)")
    return LearningTeam.from_file(path)


class LiveGame:
    """One game between two registry teams, stepped by :meth:`step`.

    ``table``: an experience-table file for the learning team (``braitenberg``); a
    :class:`~antsoccer.errors.ConfigError` when neither side is the learning team.
    ``learner``: (side, LearningTeam) to play that side with a team object the caller
    holds (its table learns in place, as in ``LearningTeam.play``); its table is the one
    recorded.
    """

    def __init__(self, west: str, east: str, seed: int = 0, config: MatchConfig | None = None,
                 table=None, learner: tuple | None = None):
        specs = [get_team(west), get_team(east)]
        names = [s.name for s in specs]
        # the sides that play the learning kernel (braitenberg, braitenberg-fresh)
        learner_sides = [s for s in (0, 1) if specs[s].team_id == BRAITENBERG]
        if table is not None and not learner_sides:
            raise ConfigError(f"--table is for the learning team ({LEARNER}); neither "
                              f"{names[0]} nor {names[1]} takes a table")
        cfg = sized_config(config or MatchConfig(), *names)
        self.learners = {s: _learner(table, names[s]) for s in learner_sides}
        if learner is not None:
            side, team = learner
            if side not in learner_sides:
                raise ConfigError(f"learner side {side} does not play {LEARNER}")
            self.learners[side] = team
            learner_sides = [side] + [s for s in learner_sides if s != side]
        memories = tuple(self.learners[s].memory(cfg, s, seed) if s in self.learners else None
                         for s in (0, 1))
        self.game = Game(names[0], names[1], seed, cfg, memories=memories)
        self.cfg = self.game.cfg
        self.table_side = learner_sides[0] if learner_sides else None
        self.n = self.cfg.west_size + self.cfg.east_size
        self.n_ticks = int(self.game.ph.n_ticks)
        self.team_info = game_team_info(self.game)
        self._q_prev = self.q.copy() if self.table_side is not None else None
        self._p = self.probabilities() if self.table_side is not None else None

    # -- the learner's table --
    @property
    def q(self) -> np.ndarray | None:
        team = self.learners.get(self.table_side)
        return None if team is None else team.table

    def probabilities(self) -> np.ndarray | None:
        team = self.learners.get(self.table_side)
        return None if team is None else team.probabilities.astype(np.float32)

    # -- stepping --
    @property
    def tick(self) -> int:
        return int(self.game.st.ints[I_TICK])

    @property
    def dt(self) -> float:
        return float(self.cfg.rules.dt)

    @property
    def over(self) -> bool:
        return self.tick >= self.n_ticks

    def meta(self) -> dict:
        """The recording meta of this game (goals so far)."""
        g = self.game
        meta = {
            "format": FORMAT, "version": VERSION, "teams": list(g.names), "seed": g.seed,
            "config": self.cfg.to_dict(), "players": [int(p) for p in g.players],
            "goals": self.goals(), "aux_labels": ["label0", "label1"],
            "package_version": __version__, "team_info": self.team_info,
        }
        if self.table_side is not None:
            meta["table_side"] = self.table_side
        return meta

    def goals(self) -> list:
        g = self.game
        return [[int(t), "west" if s == 0 else "east"] for t, s in g.goals[: g.n_goals]]

    def step(self) -> dict | None:
        """Play one tick; the frame (see the module docstring) or None when the game is over.

        Frame: t, robots float32[N, 3], ball float32[2], score int16[2], aux int16[N, 2],
        commands float32[N, 2], table float32[S, 5] or None, changed: flat indices of the
        table entries this tick changed (int64[k])."""
        g = self.game
        st, ph = g.st, g.ph
        t = int(st.ints[I_TICK])
        if t >= ph.n_ticks:
            return None
        frame = {
            "t": t,
            "robots": st.robots[:, [RX, RY, HT]].astype(np.float32),
            "ball": np.array([st.ball[BX], st.ball[BY]], np.float32),
            "score": np.array([st.ints[I_WEST_SCORE], st.ints[I_EAST_SCORE]], np.int16),
            "aux": g.aux[: self.n].astype(np.int16),
        }
        for side in (0, 1):
            g.decide_side(side)
        frame["commands"] = st.commands[: self.n, [C_HEADING, C_SPEED]].astype(np.float32)
        physics_step(st, ph, g.spots)
        g.n_goals = note_goal(st, g.goals, g.n_goals)
        frame["table"] = None
        frame["changed"] = np.zeros(0, np.int64)
        if self.table_side is not None:
            q = self.q
            if not np.array_equal(q, self._q_prev):
                self._q_prev[:] = q
                p = self.probabilities()
                frame["changed"] = np.flatnonzero(p.ravel() != self._p.ravel())
                self._p = p
            frame["table"] = self._p
        return frame


def record_game(west: str, east: str, seed: int = 0, config: MatchConfig | None = None,
                table=None, with_table: bool = True, learner: tuple | None = None
                ) -> Recording:
    """Play a game tick by tick and return its recording with commands, team_info and (when
    a side learns and `with_table`) the learner's table at every tick; ``meta
    ["final_score"]`` is [west, east] after the last tick.  `learner`: see
    :class:`LiveGame`."""
    live = LiveGame(west, east, seed, config, table, learner)
    T, n = live.n_ticks, live.n
    robots = np.zeros((T, n, 3), np.float32)
    ball = np.zeros((T, 2), np.float32)
    score = np.zeros((T, 2), np.int16)
    aux = np.zeros((T, n, 2), np.int16)
    commands = np.zeros((T, n, 2), np.float32)
    tables = None
    if with_table and live.table_side is not None:
        tables = np.zeros((T,) + live.probabilities().shape, np.float32)
        q_prev, p = live.q.copy(), live.probabilities()
    # Game.run's Python loop with the compiled recorders (a LiveGame.step per tick would
    # build a frame dict each time: this is the same game, a few times faster)
    g = live.game
    st, ph = g.st, g.ph
    while st.ints[I_TICK] < ph.n_ticks:
        t = int(st.ints[I_TICK])
        record_frame(st, ph, t, robots, ball, score, aux, g.aux)
        for side in (0, 1):
            g.decide_side(side)
        record_commands(st, ph, t, commands)
        physics_step(st, ph, g.spots)
        g.n_goals = note_goal(st, g.goals, g.n_goals)
        if tables is not None:
            q = live.q
            if not np.array_equal(q, q_prev):  # a decision updated the table this tick
                q_prev[:] = q
                p = live.probabilities()
            tables[t] = p
    g = live.game
    rec = Recording.from_arrays(live.cfg, g.names, g.seed, robots, ball, score, aux,
                                [(t, s) for t, s in live.goals()], g.players,
                                commands=commands, team_info=live.team_info)
    if tables is not None:
        rec.add_table(tables, live.table_side)
    rec.meta["final_score"] = [int(g.st.ints[I_WEST_SCORE]), int(g.st.ints[I_EAST_SCORE])]
    return rec
