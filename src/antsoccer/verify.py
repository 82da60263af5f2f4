"""Checking our team kernels against games recorded in the original TeamBots.

Two checks, both compiled loops over a whole log (well under a second once compiled):

- :func:`replay_decisions` keeps the world on the *logged* trajectory (the physics is fed
  the logged commands, as :func:`antsoccer.sim.replay.replay_physics` does) and, at every
  tick, before the physics step, asks our kernels of both teams what they would command
  in that state.  Their commands are compared with the logged ones: heading
  (``clip_rad(ours)`` against the logged desired heading, within 1e-6 rad modulo 2pi),
  speed (within 1e-9) and kick ("we asked to kick and ``can_kick`` holds" against the
  logged ``kicked`` flag).
- :func:`replay_closed_loop` lets the two teams play the game from the log's seed
  through our physics, with no logged input, and compares the trajectory every tick.

``west`` / ``east`` are registry names (``"brian"``, ``"schema"``, ...) of built-in teams.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np
from numba import literally, njit

from antsoccer.errors import ConfigError, FileFormatError
from antsoccer.sim.physics import can_kick, init_world, physics_step
from antsoccer.sim.replay import ReplayReport, state_error, teambots_config
from antsoccer.sim.state import (
    C_HEADING,
    C_KICK,
    C_SPEED,
    I_EAST_SCORE,
    I_WEST_SCORE,
    empty_state,
    formation_table,
    physics_of,
    players_of,
)
from antsoccer.sim.teambots_log import TeamBotsLog, read_log
from antsoccer.sim.vec import clip_rad
from antsoccer.specialise import SpecialisedCache
from antsoccer.teams.dispatch import decide_both
from antsoccer.teams.registry import get_team
from antsoccer.teams.statics import game_memories

HEADING_TOL = 1e-6  # rad
SPEED_TOL = 1e-9
KINDS = ("heading", "speed", "kick")


@njit(cache=True)
def _decisions_loop(st, ph, spots, wid, eid, wf, wi, ef, ei, aux, mates, opps,
                    ball, robots, commands, score, ours):
    """Replay the logged commands; ours[t, k] = (clipped heading, speed, kick taken 0/1)
    of our kernels in the state of tick t.  Returns (first divergent tick or -1, max err)."""
    first = -1
    max_err = 0.0
    T = ball.shape[0]
    n = ph.n_west + ph.n_east
    for t in range(T):
        same, err = state_error(st, ph, ball[t], robots[t], score[t])
        if not same and first < 0:
            first = t
        max_err = max(max_err, err)
        decide_both(st, ph, literally(wid), literally(eid), wf, wi, ef, ei, aux, mates, opps)
        for k in range(n):
            ours[t, k, 0] = clip_rad(st.commands[k, C_HEADING])
            ours[t, k, 1] = st.commands[k, C_SPEED]
            kicks = st.commands[k, C_KICK] != 0.0 and can_kick(st, ph, k)
            ours[t, k, 2] = 1.0 if kicks else 0.0
        if t == T - 1:
            break
        for k in range(n):
            st.commands[k, 0] = commands[t, k, 0]
            st.commands[k, 1] = commands[t, k, 1]
            st.commands[k, 2] = commands[t, k, 2]
        physics_step(st, ph, spots)
    return first, max_err


@njit(cache=True)
def _closed_loop(st, ph, spots, wid, eid, wf, wi, ef, ei, aux, mates, opps,
                 ball, robots, commands, score, kick_mismatch):
    """Play both teams from the current state; compare with the log every tick."""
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
        decide_both(st, ph, literally(wid), literally(eid), wf, wi, ef, ei, aux, mates, opps)
        physics_step(st, ph, spots)
        for k in range(n):
            if st.kicked[k] != (1 if commands[t, k, 2] != 0.0 else 0):
                kick_mismatch[0] += 1
    return first, max_err


#: the loops compiled per pair of team ids, as the game loop is (antsoccer.specialise)
_decisions = SpecialisedCache(_decisions_loop, (3, 4))
_closed = SpecialisedCache(_closed_loop, (3, 4))


@dataclass
class DecisionReport:
    """Our teams' decisions against the logged ones, on the logged trajectory.

    decisions_compared: robot-ticks compared (ticks x robots);
    decision_mismatches: {"heading": n, "speed": n, "kick": n} over all robots;
    by_side: {"west": {...}, "east": {...}} the same counts per team;
    per_robot: one dict per robot (scene order) with its side, player number and counts;
    examples: {robot: [(tick, kind, ours, logged), ...]} the first few mismatches of each
    robot; exact_mismatches: {"west": {"heading": n, "speed": n}, "east": ...} robot-ticks
    whose command differs from the logged one in any bit (the log holds every double
    exactly); first_divergent_tick: first tick where the replayed state left the log (None).
    """

    log: str
    seed: int
    west: str
    east: str
    ticks_compared: int
    decisions_compared: int
    decision_mismatches: dict
    by_side: dict
    per_robot: list
    examples: dict = field(default_factory=dict)
    exact_mismatches: dict = field(default_factory=dict)
    first_divergent_tick: int | None = None
    max_position_error: float = 0.0

    @property
    def total_mismatches(self) -> int:
        return sum(self.decision_mismatches.values())

    def to_dict(self) -> dict:
        return asdict(self)


def _load(log) -> TeamBotsLog:
    if not isinstance(log, TeamBotsLog):
        log = read_log(log)
    if log.robots.shape[1] != 10:
        raise FileFormatError(f"{log.path}: expected 10 robots per line")
    return log


def _world(log: TeamBotsLog, seed: int, west: str, east: str):
    """Everything a compiled loop needs, from the seed and the two registry names."""
    specs = [get_team(west), get_team(east)]
    for spec in specs:
        if spec.team_id < 0:
            raise ConfigError(f"team {spec.name!r} is not a compiled team; only built-in "
                              "teams can be verified")
    cfg = teambots_config(log)
    ph = physics_of(cfg)
    spots = formation_table(cfg)
    st = empty_state(10)
    init_world(st, ph, spots, int(seed))
    (wf, wi), (ef, ei) = game_memories(cfg, specs, int(seed))  # statics shared in mirrors
    n = ph.n_west + ph.n_east
    scratch = (np.zeros((n, 2), np.int64), np.zeros((n, 4)), np.zeros((n, 4)))
    return specs, cfg, ph, spots, st, (wf, wi, ef, ei), scratch


def _heading_error(ours: np.ndarray, logged: np.ndarray) -> np.ndarray:
    d = np.abs(ours - np.mod(logged, 2 * math.pi))
    return np.minimum(d, np.abs(2 * math.pi - d))


def replay_decisions(log: TeamBotsLog | str, seed: int, west: str, east: str,
                     max_examples: int = 5) -> DecisionReport:
    """Compare our teams' commands with the logged ones at every tick of a recorded game."""
    log = _load(log)
    specs, cfg, ph, spots, st, (wf, wi, ef, ei), (aux, mates, opps) = _world(log, seed, west,
                                                                             east)
    T, n = log.n_ticks, ph.n_west + ph.n_east
    ours = np.zeros((T, n, 3))
    first, max_err = _decisions(st, ph, spots, specs[0].team_id, specs[1].team_id,
                                wf, wi, ef, ei, aux, mates, opps, log.ball, log.robots,
                                log.commands, log.score, ours)
    logged = log.commands
    bad = {
        "heading": _heading_error(ours[:, :, 0], logged[:, :, 0]) > HEADING_TOL,
        "speed": np.abs(ours[:, :, 1] - logged[:, :, 1]) > SPEED_TOL,
        "kick": (ours[:, :, 2] != 0.0) != (logged[:, :, 2] != 0.0),
    }
    col = {"heading": 0, "speed": 1, "kick": 2}
    players = players_of(cfg)
    per_robot, examples = [], {}
    for k in range(n):
        row = {"robot": k, "side": "west" if k < ph.n_west else "east",
               "player": int(players[k])}
        row.update({kind: int(bad[kind][:, k].sum()) for kind in KINDS})
        per_robot.append(row)
        ex = []
        for t in np.flatnonzero(bad["heading"][:, k] | bad["speed"][:, k] | bad["kick"][:, k]):
            for kind in KINDS:
                if bad[kind][t, k] and len(ex) < max_examples:
                    c = col[kind]
                    ex.append((int(t), kind, float(ours[t, k, c]), float(logged[t, k, c])))
            if len(ex) >= max_examples:
                break
        if ex:
            examples[k] = ex
    by_side, exact = {}, {}
    for side, cols in (("west", slice(0, ph.n_west)), ("east", slice(ph.n_west, n))):
        by_side[side] = {kind: int(bad[kind][:, cols].sum()) for kind in KINDS}
        exact[side] = {kind: int((ours[:, cols, c] != logged[:, cols, c]).sum())
                       for kind, c in (("heading", 0), ("speed", 1))}
    return DecisionReport(
        log=log.path,
        seed=int(seed),
        west=specs[0].name,
        east=specs[1].name,
        ticks_compared=T,
        decisions_compared=T * n,
        decision_mismatches={kind: int(bad[kind].sum()) for kind in KINDS},
        by_side=by_side,
        per_robot=per_robot,
        examples=examples,
        exact_mismatches=exact,
        first_divergent_tick=None if first < 0 else int(first),
        max_position_error=float(max_err),
    )


def replay_closed_loop(log: TeamBotsLog | str, seed: int, west: str, east: str) -> ReplayReport:
    """Play the two teams from the log's seed through our physics and compare every tick.

    kick_mismatches counts robot-ticks whose kick took effect differently from the log.
    """
    log = _load(log)
    specs, cfg, ph, spots, st, (wf, wi, ef, ei), (aux, mates, opps) = _world(log, seed, west,
                                                                             east)
    kick_mismatch = np.zeros(1, np.int64)
    first, max_err = _closed(st, ph, spots, specs[0].team_id, specs[1].team_id,
                             wf, wi, ef, ei, aux, mates, opps, log.ball, log.robots,
                             log.commands, log.score, kick_mismatch)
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
