"""A friendly Python handle on one compiled world: set up any situation, step it, inspect it.

``World`` is what tests, notebooks and other RL code use to drive the simulator tick by
tick with their own commands, or to ask any team what it would command in a given
situation (:meth:`World.decide`)::

    w = World(MatchConfig(west_size=1, east_size=0), seed=3)
    w.place_robot(0, -0.3, 0.0, heading=0.0)
    w.place_ball(0.0, 0.0)
    w.step(headings=[0.0], speeds=[1.0])
"""

from __future__ import annotations

import math

import numpy as np

from antsoccer.config import MatchConfig
from antsoccer.errors import ConfigError
from antsoccer.sim import physics
from antsoccer.sim.state import (
    BX,
    BY,
    CLOCK,
    HT,
    I_EAST_SCORE,
    I_TICK,
    I_WEST_SCORE,
    RX,
    RY,
    STAG,
    VR,
    VT,
    VX,
    VY,
    WorldState,
    empty_state,
    formation_table,
    physics_of,
    players_of,
)
from antsoccer.sim.vec import clip_rad, vec


class World:
    """One game's world.  Robots are indexed in scene order (West first)."""

    def __init__(self, config: MatchConfig | None = None, seed: int = 0):
        self.cfg = config or MatchConfig()
        self.seed = int(seed)
        self.ph = physics_of(self.cfg)
        self.spots = formation_table(self.cfg)
        self.players = players_of(self.cfg)
        self.n = self.cfg.west_size + self.cfg.east_size
        self.st: WorldState = empty_state(self.n)
        physics.init_world(self.st, self.ph, self.spots, self.seed)

    # -- inspection -------------------------------------------------------------------
    @property
    def tick(self) -> int:
        return int(self.st.ints[I_TICK])

    @property
    def time_s(self) -> float:
        return self.tick * self.ph.dt

    @property
    def score(self) -> tuple[int, int]:
        return int(self.st.ints[I_WEST_SCORE]), int(self.st.ints[I_EAST_SCORE])

    @property
    def robot_positions(self) -> np.ndarray:
        """float64[N, 2] robot centres (m)."""
        return self.st.robots[:, [RX, RY]].copy()

    @property
    def robot_headings(self) -> np.ndarray:
        """float64[N] headings (rad)."""
        return self.st.robots[:, HT].copy()

    @property
    def ball_position(self) -> np.ndarray:
        return self.st.ball[[BX, BY]].copy()

    @property
    def ball_velocity(self) -> np.ndarray:
        return self.st.ball[[VX, VY]].copy()

    @property
    def ball_speed(self) -> float:
        return float(self.st.ball[VR])

    def can_kick(self, k: int) -> bool:
        return bool(physics.can_kick(self.st, self.ph, k))

    # -- set-up -------------------------------------------------------------------------
    def _check_robot(self, k: int) -> None:
        if not 0 <= k < self.n:
            raise ConfigError(f"robot index must be in 0..{self.n - 1}, got {k}")

    def place_robot(self, k: int, x: float, y: float, heading: float = 0.0) -> None:
        """Put robot k at (x, y) facing `heading` (heading vector of unit length)."""
        self._check_robot(k)
        r = self.st.robots
        r[k, RX], r[k, RY] = x, y
        h = vec(math.cos(heading), math.sin(heading))
        physics.set_heading(r, k, (h[0], h[1], 1.0, heading))

    def place_ball(self, x: float, y: float, vx: float = 0.0, vy: float = 0.0,
                   stagnation: float = 1.0) -> None:
        """Put the ball at (x, y) with velocity (vx, vy) m/s and a fresh shot clock.

        `stagnation` sets the stagnation average (m); the default 1.0 means "as if it had
        just been moving", so a resting ball is not re-centred on the next tick (with 0 it
        is: the rule fires while the average is below 0.01).
        """
        v = vec(vx, vy)
        b = self.st.ball
        b[BX], b[BY] = x, y
        b[VX], b[VY], b[VR], b[VT] = v
        b[CLOCK] = self.ph.shot_clock
        b[STAG] = stagnation

    # -- stepping -----------------------------------------------------------------------
    def step(self, headings=None, speeds=None, kicks=None) -> np.ndarray:
        """One tick with these commands (arrays of length N; defaults: keep heading, stop,
        no kick).  Returns int8[N]: 1 where a robot's kick changed the ball."""
        c = self.st.commands
        c[:, 0] = self.st.robots[:, HT] if headings is None else headings
        c[:, 1] = 0.0 if speeds is None else speeds
        c[:, 2] = 0.0 if kicks is None else np.asarray(kicks, dtype=np.float64)
        physics.physics_step(self.st, self.ph, self.spots)
        return self.st.kicked.copy()

    def decide(self, team, side: int, opponent=None) -> np.ndarray:
        """What a built-in team would command on `side` (0 West, 1 East) in this state,
        from fresh memory, in a game against `opponent` (a registry name; None: a team of
        another class).  The opponent matters only to a team with static fields, which
        both sides share when it plays itself (:mod:`antsoccer.teams.statics`).

        Returns float64[n_side, 3]: heading (rad, clipped to [0, 2pi)), speed, kick (0/1).
        The world itself is not changed.
        """
        from antsoccer.teams.dispatch import team_decision
        from antsoccer.teams.registry import get_team
        from antsoccer.teams.statics import side_memory

        spec = get_team(team) if isinstance(team, str) else team
        if spec.team_id < 0:
            raise ConfigError(f"team {spec.name!r} is not a built-in compiled team")
        other = get_team(opponent) if isinstance(opponent, str) else opponent
        st = self.st.copy()
        fmem, imem = side_memory(spec, self.cfg, side, self.seed, other)
        aux = np.zeros((max(self.n, 1), 2), np.int64)
        mates = np.zeros((max(self.n, 1), 4))
        opps = np.zeros((max(self.n, 1), 4))
        team_decision(spec.team_id, st, self.ph, side, fmem, imem, aux, mates, opps)
        first, stop = (0, self.ph.n_west) if side == 0 else (self.ph.n_west, self.n)
        out = st.commands[first:stop].copy()
        out[:, 0] = [clip_rad(h) for h in out[:, 0]]
        return out
