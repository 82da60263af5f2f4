"""The world's per-step state as plain arrays, and its per-game parameters.

A game's state is a :class:`WorldState` of numpy arrays that compiled kernels mutate in
place; everything fixed for a game is a :class:`Physics` tuple of numbers, derived once
from a :class:`~antsoccer.config.MatchConfig`.  Robots are indexed in scene order:
West robots ``0 .. n_west-1`` (listing order), then East robots.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from antsoccer.config import MatchConfig
from antsoccer.sim.formation import player_numbers, spots

# Robot columns of WorldState.robots (float64[N, 9]): position, the heading *vector*
# (whose length is the distance to the opponent goal at the robot's last reset), and its
# direction atan2(hy, hx) with that angle's cosine and sine, cached because the velocity
# and the kick spot are built along that direction.
RX, RY, HX, HY, HR, HT, DC, DS, DA = range(9)
# Ball entries of WorldState.ball (float64[8]).
BX, BY, VX, VY, VR, VT, CLOCK, STAG = range(8)
# Integer entries of WorldState.ints (int64[8]).
I_TICK, I_WEST_SCORE, I_EAST_SCORE, I_KICKOFF, I_JUST_SCORED, I_GOAL, I_LAST_TOUCH = range(7)
# Command columns of WorldState.commands (float64[N, 3]).
C_HEADING, C_SPEED, C_KICK = range(3)


class WorldState(NamedTuple):
    """Mutable per-step state (arrays are changed in place by the kernels).

    robots:   float64[N, 9]  x, y (m), heading vector hx, hy, hr (m), ht (rad), and
                             cos, sin and angle of atan2(hy, hx) (a cache of the physics)
    ball:     float64[8]     x, y (m), velocity vx, vy, vr (m/s), stored angle vt (rad),
                             shot clock (s), stagnation average (m)
    ints:     int64[8]       tick, West score, East score, team to kick off (0 W / 1 E),
                             just_scored (+1 West scored last tick, -1 East, 0 none),
                             goal-this-tick flag, last robot to touch the ball (-1 none),
                             (one spare)
    commands: float64[N, 3]  desired heading (rad), speed in [0, 1], kick (0/1)
    kicked:   int8[N]        1 where a robot's kick changed the ball this tick
    rng:      uint64[1]      java.util.Random state of the ball's noise stream
                             (``new Random(seed + 5)``; one draw per push or kick)
    mrandom:  uint64[1]      java.util.Random state of the game's ``Math.random()``
                             stream (``new Random(seed)``), see below

    ``mrandom`` is the one JVM-wide generator behind Java's ``Math.random()``, as the
    ladder games were recorded (``shared/spec/ladder/README.md``, "The Math.random
    stream"): :func:`~antsoccer.sim.physics.init_world` seeds it with the game's seed N
    (the same N whose N + 5 seeds ``rng``) and takes its first ``nextDouble()`` for the
    ball's construction; after that only teams draw from it, through
    :func:`~antsoccer.sim.jrandom.math_random`, one ``nextDouble()`` per
    ``Math.random()`` call, in control order (West robots 1st..5th listed, then East),
    so both teams share it and an opponent's draws interleave with a team's own.  It is
    part of the state so that the same seed gives the same game on every path (game
    loops, recordings, environments, replays of original logs).  No physics reads it:
    a game whose teams never draw plays exactly as it would without it.
    """

    robots: np.ndarray
    ball: np.ndarray
    ints: np.ndarray
    commands: np.ndarray
    kicked: np.ndarray
    rng: np.ndarray
    mrandom: np.ndarray

    def copy(self) -> WorldState:
        return WorldState(*(a.copy() for a in self))


class Physics(NamedTuple):
    """Per-game constants for the compiled kernels (all derived from a MatchConfig)."""

    half_length: float
    half_width: float
    goal_half_width: float
    robot_radius: float
    ball_radius: float
    dt: float
    max_turn: float  # rad per tick
    max_speed: float  # m/s
    kick_speed: float
    kick_spot: float
    kick_range: float
    decel_step: float  # m/s lost per tick
    noise: float  # rad
    noise_offset: float  # 0 (teambots: counter-clockwise) or -0.5 (symmetric)
    shot_clock: float
    stag_decay: float
    stag_threshold: float
    corner_x: float
    corner_y: float
    corner_radius: float
    west_quirk: bool  # teambots' wrong-sign West end-wall bounce
    n_west: int
    n_east: int
    n_ticks: int


def physics_of(cfg: MatchConfig) -> Physics:
    f, r, b, ru = cfg.field, cfg.robot, cfg.ball, cfg.rules
    teambots = cfg.profile == "teambots"
    return Physics(
        half_length=f.half_length,
        half_width=f.half_width,
        goal_half_width=f.goal_half_width,
        robot_radius=r.radius,
        ball_radius=b.radius,
        dt=ru.dt,
        max_turn=r.max_turn_rate * ru.dt,
        max_speed=r.max_speed,
        kick_speed=r.kick_speed,
        kick_spot=r.kick_spot,
        kick_range=r.kick_range,
        decel_step=b.deceleration * ru.dt,
        noise=b.noise,
        noise_offset=0.0 if teambots else -0.5,
        shot_clock=ru.shot_clock_s,
        stag_decay=ru.stagnation_decay,
        stag_threshold=ru.stagnation_threshold,
        corner_x=f.corner_x,
        corner_y=f.corner_y,
        corner_radius=f.corner_radius,
        west_quirk=teambots,
        n_west=cfg.west_size,
        n_east=cfg.east_size,
        n_ticks=ru.n_ticks,
    )


def formation_table(cfg: MatchConfig) -> np.ndarray:
    """float64[2, N, 2]: robot spots (x, y) when West (0) or East (1) kicks off."""
    f = cfg.field
    n = cfg.west_size + cfg.east_size
    table = np.zeros((2, n, 2))
    for kickoff in (0, 1):
        parts = []
        if cfg.west_size:
            parts.append(spots(cfg.west_size, False, kickoff == 0, f.half_length, f.half_width))
        if cfg.east_size:
            parts.append(spots(cfg.east_size, True, kickoff == 1, f.half_length, f.half_width))
        if parts:
            table[kickoff] = np.vstack(parts)
    return table


def players_of(cfg: MatchConfig) -> np.ndarray:
    """int64[N]: player number of each robot (scene order)."""
    parts = [player_numbers(n) for n in (cfg.west_size, cfg.east_size) if n]
    return np.concatenate(parts) if parts else np.zeros(0, np.int64)


def empty_state(n_robots: int) -> WorldState:
    return WorldState(
        robots=np.zeros((n_robots, 9)),
        ball=np.zeros(8),
        ints=np.zeros(8, np.int64),
        commands=np.zeros((n_robots, 3)),
        kicked=np.zeros(n_robots, np.int8),
        rng=np.zeros(1, np.uint64),
        mrandom=np.zeros(1, np.uint64),
    )
