"""Replaying original TeamBots games through our physics.

The logged commands of every tick are fed into the compiled world, started from the
same seed; after each tick our state is compared with the next logged line.  The report
names the first tick whose state differs in any bit and the largest position error.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
from numba import njit

from antsoccer.config import MatchConfig, RulesConfig
from antsoccer.errors import FileFormatError
from antsoccer.sim.physics import init_world, physics_step
from antsoccer.sim.state import (
    BX,
    BY,
    HT,
    I_EAST_SCORE,
    I_WEST_SCORE,
    RX,
    RY,
    VX,
    VY,
    empty_state,
    formation_table,
    physics_of,
)
from antsoccer.sim.teambots_log import TeamBotsLog, read_log


@njit(cache=True)
def state_error(st, ph, ball, robots, score):
    """(exact match?, max position error in m) of the state against one logged line."""
    b = st.ball
    same = (b[BX] == ball[0] and b[BY] == ball[1] and b[VX] == ball[2] and b[VY] == ball[3]
            and st.ints[I_WEST_SCORE] == score[0] and st.ints[I_EAST_SCORE] == score[1])
    err = max(abs(b[BX] - ball[0]), abs(b[BY] - ball[1]))
    for k in range(ph.n_west + ph.n_east):
        r = st.robots
        if r[k, RX] != robots[k, 0] or r[k, RY] != robots[k, 1] or r[k, HT] != robots[k, 2]:
            same = False
        err = max(err, abs(r[k, RX] - robots[k, 0]), abs(r[k, RY] - robots[k, 1]))
    return same, err


@njit(cache=True, _nrt=False)  # allocation-free: no reference counting
def replay_commands(st, ph, spots, ball, robots, commands, score, kick_mismatch):
    """Feed logged commands tick by tick; returns (first divergent tick or -1, max error).

    ball float64[T, 4], robots float64[T, N, 3], commands float64[T, N, 3], score int64[T, 2];
    kick_mismatch int64[1] counts robot-ticks whose kick took effect differently.
    """
    first = -1
    max_err = 0.0
    T = ball.shape[0]
    n = ph.n_west + ph.n_east
    for t in range(T):
        same, err = state_error(st, ph, ball[t], robots[t], score[t])
        if not same and first < 0:
            first = t
        max_err = max(max_err, err)
        if t == T - 1:
            break
        for k in range(n):
            st.commands[k, 0] = commands[t, k, 0]
            st.commands[k, 1] = commands[t, k, 1]
            st.commands[k, 2] = commands[t, k, 2]
        physics_step(st, ph, spots)
        for k in range(n):
            if st.kicked[k] != (1 if commands[t, k, 2] != 0.0 else 0):
                kick_mismatch[0] += 1
    return first, max_err


@dataclass
class ReplayReport:
    log: str
    seed: int
    ticks_compared: int
    first_divergent_tick: int | None
    max_position_error: float
    kick_mismatches: int
    final_score: list
    logged_final_score: list

    def to_dict(self) -> dict:
        return asdict(self)


def teambots_config(log: TeamBotsLog) -> MatchConfig:
    """The original's standard game (600 s, 5 a side) sized to the logged ticks."""
    length = (log.n_ticks - 1) * 0.05
    return MatchConfig(rules=RulesConfig(length_s=length), west_size=5, east_size=5)


def replay_physics(log: TeamBotsLog | str, seed: int) -> ReplayReport:
    """Replay a log's commands through the compiled physics from the original's seed."""
    if not isinstance(log, TeamBotsLog):
        log = read_log(log)
    if log.robots.shape[1] != 10:
        raise FileFormatError(f"{log.path}: expected 10 robots per line")
    cfg = teambots_config(log)
    ph = physics_of(cfg)
    spots = formation_table(cfg)
    st = empty_state(10)
    init_world(st, ph, spots, int(seed))
    kick_mismatch = np.zeros(1, np.int64)
    first, max_err = replay_commands(st, ph, spots, log.ball, log.robots, log.commands,
                                     log.score, kick_mismatch)
    return ReplayReport(
        log=log.path,
        seed=int(seed),
        ticks_compared=log.n_ticks,
        first_divergent_tick=None if first < 0 else int(first),
        max_position_error=float(max_err),
        kick_mismatches=int(kick_mismatch[0]),
        final_score=[int(st.ints[I_WEST_SCORE]), int(st.ints[I_EAST_SCORE])],
        logged_final_score=list(log.final_score),
    )
