"""MarketTeam's kernel: one tick of the whole team, and its memory for one game.

Every robot in turn: observe (:mod:`~antsoccer.teams.market.view`), run the auction
(:mod:`~antsoccer.teams.market.roles`) unless it is the goalie or can copy the
identical auction of a teammate this tick, then behave
(:mod:`~antsoccer.teams.market.behaviours`).  Beliefs, motion and ball-velocity estimates
are reset on the first tick of a game.
"""

from __future__ import annotations

import os

import numpy as np
from numba import njit

from antsoccer.errors import ConfigError
from antsoccer.sim.sensing import mirror_sign, team_range, time_ms
from antsoccer.teams.market import params as MP
from antsoccer.teams.market.behaviours import behave
from antsoccer.teams.market.layout import (
    B_ATT,
    B_DEF,
    B_POINT,
    B_ROLE,
    F_OBS,
    F_PRM,
    F_SIZE,
    I_CLEARS,
    I_HAVE,
    I_KICKS,
    I_MEMO,
    I_N,
    I_OBS,
    I_RECOMPUTED,
    I_SHOTS,
    I_SIZE,
    NMAX,
    OBSI,
)
from antsoccer.teams.market.roles import auction, fixed_roles, remember, reuse
from antsoccer.teams.market.view import observe, track


@njit(cache=True)
def reset_game(fmem, imem, n):
    """A new game of `n` robots a side: beliefs, estimates, counters and scratch cleared
    (the parameters stay)."""
    imem[I_N] = n
    imem[I_KICKS] = 0
    imem[I_SHOTS] = 0
    imem[I_CLEARS] = 0
    imem[I_MEMO] = -1
    imem[I_RECOMPUTED] = 0
    for i in range(F_OBS, F_SIZE):  # estimates and scratch (the parameters stay)
        fmem[i] = 0.0
    for kl in range(NMAX):
        imem[I_HAVE + kl] = 0
        b = I_OBS + kl * OBSI
        imem[b + B_ATT] = -1
        imem[b + B_DEF] = -1
        for j in range(NMAX):
            imem[b + B_ROLE + j] = 0
            imem[b + B_POINT + j] = 0


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    """One tick of the team on `side`: each robot observes, runs (or reuses) the auction,
    writes its role and support point in aux[k, 0:2], and commands itself (the kernel
    :mod:`antsoccer.teams.dispatch` calls)."""
    first, stop = team_range(ph, side)
    n = stop - first
    if n <= 0:
        return
    tick0 = time_ms(st, ph) == 0
    if tick0 or imem[I_N] != n:
        reset_game(fmem, imem, n)
    imem[I_MEMO] = -1
    s = mirror_sign(ph, first)
    L = ph.half_length
    W = ph.half_width
    GW = ph.goal_half_width
    v_max = ph.max_speed
    omega_max = ph.max_turn / ph.dt
    for kl in range(n):
        k = first + kl
        n_m, n_o, bx, by = observe(st, ph, k, kl, n, s, fmem, mates, opps)
        b = I_OBS + kl * OBSI
        if tick0 or n_m < n - 1:
            fixed_roles(imem, kl, n)
        else:
            track(fmem, imem, kl, n, bx, by, ph.dt)
            if n > 1 and kl == n - 1:
                pass  # the goalie's role is fixed: it needs no auction
            elif not reuse(fmem, imem, kl, n, n_o, bx, by):
                remember(fmem, imem, kl, n, n_o, bx, by)
                auction(fmem, imem, kl, n, n_o, bx, by, L, W, v_max, omega_max, ph.dt)
                imem[I_RECOMPUTED] += 1
        role = imem[b + B_ROLE + kl]
        aux[k, 0] = role
        aux[k, 1] = imem[b + B_POINT + kl]
        behave(st, ph, k, kl, n, n_o, s, role, imem[b + B_POINT + kl], bx, by, fmem, imem,
               L, W, GW)


# -- Python side ------------------------------------------------------------


def memory(params=None, cfg=None, side: int = 0):
    """(fmem, imem) for one game with a parameter vector (default: the package's)."""
    if cfg is not None:
        n = cfg.west_size if side == 0 else cfg.east_size
        if n > NMAX:
            raise ConfigError(f"MarketTeam supports at most {NMAX} robots a side, got {n}")
    v = MP.default_params() if params is None else MP.check_vector(params)
    fmem = np.zeros(F_SIZE)
    fmem[F_PRM:F_PRM + MP.N_PARAMS] = v
    imem = np.zeros(I_SIZE, np.int64)
    imem[I_N] = -1
    return fmem, imem


#: a parameter file named by this environment variable replaces the package's defaults
PARAMS_ENV = "ANTSOCCER_MARKET_PARAMS"


def make_memory(cfg, side: int, seed: int):
    """Registry hook: fresh beliefs and the package's default parameters, or those of the
    file named by ``$ANTSOCCER_MARKET_PARAMS`` (e.g. a ``antsoccer tune`` result)."""
    path = os.environ.get(PARAMS_ENV)
    return memory(MP.load(path) if path else None, cfg, side)


def allocation(imem, kl: int, n: int) -> list[int]:
    """Robot kl's last computed allocation: the role of each local index (tests, tools)."""
    b = I_OBS + kl * OBSI
    return [int(imem[b + B_ROLE + j]) for j in range(n)]
