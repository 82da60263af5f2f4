"""Synthetic recordings for tests and demos of the viewers (no physics, no compilation).

:func:`synthetic_recording` makes a valid recording in which the West team is labelled as
the learning team (actions, states, a table that changes) and the East team as MarketTeam
(roles), with commands and goals: every overlay has something to draw.
"""

from __future__ import annotations

import numpy as np

from antsoccer.config import MatchConfig, RulesConfig
from antsoccer.recording import Recording
from antsoccer.sim.state import players_of
from antsoccer.viewer.labels import cell_of


def synthetic_recording(seconds: float = 6.0, table: bool = True, seed: int = 0,
                        goals_at=(0.4, 0.75)) -> Recording:
    """A made-up game of `seconds` (West "braitenberg", East "market", 5 a side).

    goals_at: fractions of the game at which a goal is scored (alternating West, East)."""
    cfg = MatchConfig(rules=RulesConfig(length_s=seconds))
    T = cfg.rules.n_ticks
    n_w, n_e = cfg.west_size, cfg.east_size
    n = n_w + n_e
    L, W = cfg.field.half_length, cfg.field.half_width
    rng = np.random.default_rng(seed)
    t = np.arange(T)[:, None]
    phase = rng.uniform(0, 2 * np.pi, n)[None, :]
    home_x = np.concatenate([np.linspace(-1.1, -0.2, n_w), np.linspace(1.1, 0.2, n_e)])
    home_y = np.concatenate([np.linspace(-0.5, 0.5, n_w), np.linspace(0.5, -0.5, n_e)])
    w = 2 * np.pi / 200.0
    x = home_x[None, :] + 0.15 * np.cos(w * t + phase)
    y = home_y[None, :] + 0.15 * np.sin(w * t + phase)
    heading = np.mod(w * t + phase + np.pi / 2, 2 * np.pi)
    robots = np.stack([x, y, heading], axis=-1).astype(np.float32)
    ball = np.stack([0.9 * L * np.sin(2 * np.pi * t[:, 0] / T),
                     0.6 * W * np.sin(4 * np.pi * t[:, 0] / T)], axis=-1).astype(np.float32)
    score = np.zeros((T, 2), np.int16)
    goals = []
    for i, f in enumerate(goals_at):
        tick = int(f * (T - 1))
        side = i % 2
        score[tick + 1:, side] += 1
        goals.append((tick, "west" if side == 0 else "east"))
    aux = np.zeros((T, n, 2), np.int16)
    rows, cols = 3, 3
    for k in range(n_w):
        action = (t[:, 0] // 40 + k) % 5
        if k == n_w - 1:
            action = np.full(T, 5)
        aux[:, k, 0] = action
        for s in range(T):
            r, c = cell_of(float(ball[s, 0]), float(ball[s, 1]), L, W, rows, cols)
            aux[s, k, 1] = (r * cols + c) * 9 + (k % 3) * 3 + (s // 60) % 3
    for k in range(n_e):
        aux[:, n_w + k, 0] = (np.arange(T) // 50 + k) % 4
        aux[:, n_w + k, 0][:] = 0 if k == n_e - 1 else aux[:, n_w + k, 0]
    commands = np.stack([np.mod(heading + 0.3, 2 * np.pi),
                         0.5 + 0.5 * np.abs(np.sin(w * t + phase))], axis=-1).astype(np.float32)
    rec = Recording.from_arrays(
        cfg, ["braitenberg", "market"], seed, robots, ball, score, aux, goals,
        players_of(cfg), commands=commands,
        team_info=[{"kind": "braitenberg", "grid": [rows, cols]}, {"kind": "market"}])
    rec.set_team_info(0, {"kind": "braitenberg", "grid": [rows, cols],
                          "actions": ["attack", "support", "defend", "pass_closest",
                                      "pass_forward", "goalie"]})
    if table:
        S = rows * cols * 9
        tab = np.full((T, S, 5), 0.2, np.float32)
        p = np.full((S, 5), 0.2)
        for s in range(1, T):
            if s % 7 == 0:  # an update: one row moves towards one action
                row = int(aux[s, s % (n_w - 1), 1])
                a = int(aux[s, s % (n_w - 1), 0])
                p[row] *= 0.9
                p[row, a] += 0.1
            tab[s] = p
        rec.add_table(tab, side=0)
    return rec
