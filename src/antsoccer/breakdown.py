"""Where a game's time goes (``antsoccer bench --breakdown``): physics and each team apart.

One game between built-in teams is played once while the full world state before every
tick is kept (``GameTape``).  Each part is then timed alone over the same ticks, in the
same process: the physics (every tick's state with that tick's decided commands, then
``physics_step``), each team's decision (every tick's state, then that team's kernel,
with its own memory started afresh, so a team with memory meets exactly the states and
makes exactly the decisions of the game: :func:`verify_decisions`), and the cost of
putting a state back alone, which is subtracted from both.  All kernels are compiled per
team id, as the game loop is.  Costs are microseconds per tick (per *team-tick* for a
decision: one call deciding all of a team's robots).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from numba import literally, njit

from antsoccer.config import MatchConfig
from antsoccer.sim.physics import physics_step
from antsoccer.sim.state import I_TICK, WorldState
from antsoccer.specialise import SpecialisedCache
from antsoccer.teams.dispatch import decide_both, decide_team
from antsoccer.teams.statics import side_memory


@njit(cache=True)
def save_state(st, t, robots, ball, ints, commands, kicked, rng):
    """Copy the world state into row t of the tape arrays (element by element: the
    kernels run without reference counting, which array-slice copies need)."""
    for k in range(st.robots.shape[0]):
        for c in range(st.robots.shape[1]):
            robots[t, k, c] = st.robots[k, c]
        for c in range(st.commands.shape[1]):
            commands[t, k, c] = st.commands[k, c]
        kicked[t, k] = st.kicked[k]
    for c in range(st.ball.shape[0]):
        ball[t, c] = st.ball[c]
    for c in range(st.ints.shape[0]):
        ints[t, c] = st.ints[c]
    rng[t, 0] = st.rng[0]
    rng[t, 1] = st.mrandom[0]


@njit(cache=True)
def load_state(st, t, robots, ball, ints, commands, kicked, rng):
    """Put row t of the tape arrays back into the world state (commands from `commands`)."""
    for k in range(st.robots.shape[0]):
        for c in range(st.robots.shape[1]):
            st.robots[k, c] = robots[t, k, c]
        for c in range(st.commands.shape[1]):
            st.commands[k, c] = commands[t, k, c]
        st.kicked[k] = kicked[t, k]
    for c in range(st.ball.shape[0]):
        st.ball[c] = ball[t, c]
    for c in range(st.ints.shape[0]):
        st.ints[c] = ints[t, c]
    st.rng[0] = rng[t, 0]
    st.mrandom[0] = rng[t, 1]


@njit(cache=True, _nrt=False)
def record_kernel(st, ph, spots, wid, eid, wf, wi, ef, ei, aux, mates, opps,
                  robots, ball, ints, before, kicked, rng, after):
    """Play the game's remaining ticks as ``match.run_game`` does, keeping every tick's
    state before the decisions and the commands after them.  Returns the tick count."""
    t = 0
    while st.ints[I_TICK] < ph.n_ticks:
        save_state(st, t, robots, ball, ints, before, kicked, rng)
        decide_both(st, ph, literally(wid), literally(eid), wf, wi, ef, ei, aux, mates, opps)
        for k in range(st.commands.shape[0]):
            for c in range(3):
                after[t, k, c] = st.commands[k, c]
        physics_step(st, ph, spots)
        t += 1
    return t


@njit(cache=True, _nrt=False)
def load_kernel(st, n, robots, ball, ints, commands, kicked, rng):
    """The baseline: put every tick's state back, nothing else."""
    for t in range(n):
        load_state(st, t, robots, ball, ints, commands, kicked, rng)


@njit(cache=True, _nrt=False)
def physics_kernel(st, ph, spots, n, robots, ball, ints, after, kicked, rng):
    """Every tick's state with its decided commands, then the physics."""
    for t in range(n):
        load_state(st, t, robots, ball, ints, after, kicked, rng)
        physics_step(st, ph, spots)


@njit(cache=True, inline="always")
def differing_robots(st, after, t, lo, hi):
    """How many of robots lo..hi-1 have a command (heading, speed, kick) other than the
    game's after[t] (bit for bit; NaN equals NaN)."""
    bad = 0
    for k in range(lo, hi):
        for c in range(3):
            a = st.commands[k, c]
            b = after[t, k, c]
            if a != b and not (a != a and b != b):
                bad += 1
                break
    return bad


@njit(cache=True, _nrt=False)
def decide_kernel(st, ph, tid, side, fmem, imem, aux, mates, opps, n,
                  robots, ball, ints, before, kicked, rng, after, check):
    """Every tick's state, then team `tid`'s decision for `side`.  With `check`, returns
    the number of robot-ticks whose command (heading, speed, kick) differs from the game's
    (bit for bit; NaN equals NaN)."""
    lo = 0 if side == 0 else ph.n_west
    hi = ph.n_west if side == 0 else ph.n_west + ph.n_east
    bad = 0
    for t in range(n):
        load_state(st, t, robots, ball, ints, before, kicked, rng)
        decide_team(literally(tid), st, ph, side, fmem, imem, aux, mates, opps)
        if check:
            bad += differing_robots(st, after, t, lo, hi)
    return bad


_record = SpecialisedCache(record_kernel, (3, 4))
_decide = SpecialisedCache(decide_kernel, (2,))


@dataclass
class GameTape:
    """Every tick of one game: the state before the decisions and the commands after."""

    game: object  # the antsoccer.match.Game, played to its end
    n: int  # ticks
    robots: np.ndarray  # float64[T, N, 9]
    ball: np.ndarray  # float64[T, 8]
    ints: np.ndarray  # int64[T, 8]
    before: np.ndarray  # float64[T, N, 3]: commands before the decisions
    kicked: np.ndarray  # int8[T, N]
    rng: np.ndarray  # uint64[T, 2]: the ball's noise and the Math.random() streams
    after: np.ndarray  # float64[T, N, 3]: the decided commands


def record(west: str, east: str, seed: int, cfg: MatchConfig | None = None) -> GameTape:
    """Play one game between built-in teams, keeping every tick."""
    from antsoccer.match import Game

    g = Game(west, east, seed, cfg)
    if not g.compiled:
        raise ValueError("the breakdown measures built-in teams only")
    st, ph = g.st, g.ph
    T = ph.n_ticks - int(st.ints[I_TICK])
    N = st.robots.shape[0]
    robots = np.zeros((T, N, 9))
    ball = np.zeros((T, 8))
    ints = np.zeros((T, 8), np.int64)
    before = np.zeros((T, N, 3))
    kicked = np.zeros((T, N), np.int8)
    rng = np.zeros((T, 2), np.uint64)
    after = np.zeros((T, N, 3))
    (wf, wi), (ef, ei) = g.mems
    n = _record(st, ph, g.spots, g._team_id(0), g._team_id(1), wf, wi, ef, ei, g.aux,
                g.mates, g.opps, robots, ball, ints, before, kicked, rng, after)
    return GameTape(g, int(n), robots, ball, ints, before, kicked, rng, after)


def _scratch(tape: GameTape):
    """A fresh state of the game's shape (the kernels overwrite all of it every tick)."""
    return WorldState(*(np.zeros_like(a) for a in tape.game.st))


def _fresh_memory(tape: GameTape, side: int):
    g = tape.game
    return side_memory(g.specs[side], g.cfg, side, g.seed, g.specs[1 - side])


def run_decisions(tape: GameTape, side: int, check: bool = False) -> int:
    """Team `side`'s decision on every tick of the tape, from fresh memory; with `check`
    the number of robot-ticks whose commands differ from the game's (else 0)."""
    g = tape.game
    st = _scratch(tape)
    f, i = _fresh_memory(tape, side)
    return int(_decide(st, g.ph, g._team_id(side), side, f, i, np.zeros_like(g.aux),
                       np.zeros_like(g.mates), np.zeros_like(g.opps), tape.n, tape.robots,
                       tape.ball, tape.ints, tape.before, tape.kicked, tape.rng, tape.after,
                       check))


def verify_decisions(tape: GameTape, side: int) -> int:
    """Robot-ticks (of tape.n x team size) where the replayed decisions differ from the
    game's: 0 means the timed decisions are exactly the game's."""
    return run_decisions(tape, side, check=True)


def run_physics(tape: GameTape) -> WorldState:
    """The physics of every tick of the tape; returns the state after the last tick."""
    g = tape.game
    st = _scratch(tape)
    physics_kernel(st, g.ph, g.spots, tape.n, tape.robots, tape.ball, tape.ints, tape.after,
                   tape.kicked, tape.rng)
    return st


def run_loads(tape: GameTape) -> None:
    load_kernel(_scratch(tape), tape.n, tape.robots, tape.ball, tape.ints, tape.before,
                tape.kicked, tape.rng)


def run_game(tape: GameTape) -> None:
    """The same game again, whole (the compiled loop of ``antsoccer.match``)."""
    from antsoccer.match import Game

    g = tape.game
    Game(g.specs[0].name, g.specs[1].name, g.seed, g.cfg).run()


def _best_us_per_tick(fn, tape: GameTape, repeats: int) -> float:
    """The fastest of `repeats` runs of fn(tape), in microseconds per tick (the minimum:
    on a shared machine the other runs are this one plus someone else's work)."""
    best = float("inf")
    for _ in range(repeats):
        t0 = time.thread_time()
        fn(tape)
        best = min(best, time.thread_time() - t0)
    return best * 1e6 / tape.n


def measure_breakdown(west: str, east: str, seed: int = 0, repeats: int = 5,
                      cfg: MatchConfig | None = None) -> dict:
    """us per tick of the whole game, of its physics, and us per team-tick of each team's
    decision (the cost of putting states back subtracted), over one recorded game.

    ``verified`` counts robot-ticks whose replayed decision differs from the game's (0)."""
    tape = record(west, east, seed, cfg)
    parts = {
        "game": run_game,
        "load": run_loads,
        "physics": run_physics,
        "west": lambda tp: run_decisions(tp, 0),
        "east": lambda tp: run_decisions(tp, 1),
    }
    for fn in parts.values():  # compile / warm up
        fn(tape)
    us = {name: [] for name in parts}
    for _ in range(repeats):  # interleaved, so that every part sees the same load
        for name, fn in parts.items():
            us[name].append(_best_us_per_tick(fn, tape, 1))
    best = {name: min(v) for name, v in us.items()}
    g = tape.game
    physics = max(best["physics"] - best["load"], 0.0)
    west_us = max(best["west"] - best["load"], 0.0)
    east_us = max(best["east"] - best["load"], 0.0)
    return {
        "west": g.names[0],
        "east": g.names[1],
        "seed": seed,
        "ticks": tape.n,
        "game_us_per_tick": best["game"],
        "physics_us_per_tick": physics,
        "west_us_per_team_tick": west_us,
        "east_us_per_team_tick": east_us,
        "rest_us_per_tick": best["game"] - physics - west_us - east_us,
        "load_us_per_tick": best["load"],
        "mismatches": verify_decisions(tape, 0) + verify_decisions(tape, 1),
    }


def breakdown_cases(cases) -> list[tuple[str, str]]:
    """The bench cases, plus a mirror game for every team with robots that none plays in."""
    from antsoccer.teams.registry import all_teams, get_team

    out = list(cases)
    seen = {get_team(n).name for c in out for n in c}
    for spec in all_teams():
        if spec.team_id >= 0 and spec.robots != 0 and spec.name not in seen:
            out.append((spec.name, spec.name))
    return out


def team_costs(rows: list[dict]) -> list[dict]:
    """Per team, its dearest decision over the measured games (us per team-tick)."""
    worst: dict[str, dict] = {}
    for r in rows:
        for side in ("west", "east"):
            us = r[f"{side}_us_per_team_tick"]
            name = r[side]
            if name not in worst or us > worst[name]["us_per_team_tick"]:
                worst[name] = {"team": name, "us_per_team_tick": us,
                               "case": f"{r['west']} vs {r['east']}"}
    return sorted(worst.values(), key=lambda d: -d["us_per_team_tick"])
