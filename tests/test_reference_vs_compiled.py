"""The compiled tick agrees with the slow reference world bit for bit on seeded random games."""

from __future__ import annotations

import numpy as np
import pytest

from antsoccer.config import MatchConfig
from antsoccer.sim.reference import ReferenceWorld
from antsoccer.sim.world import World


def states(ref: ReferenceWorld, w: World):
    b = ref.ball
    r_ball = [b.pos.x, b.pos.y, b.vel.x, b.vel.y, b.shot_clock, b.stag_avg]
    c_ball = [w.st.ball[i] for i in (0, 1, 2, 3, 6, 7)]
    r_rob = [[r.pos.x, r.pos.y, r.steer.x, r.steer.y, r.steer.t] for r in ref.robots]
    c_rob = w.st.robots[:, [0, 1, 2, 3, 5]].tolist()
    return (r_ball, r_rob, list(ref.score)), (c_ball, c_rob, list(w.score))


@pytest.mark.parametrize(("seed", "profile", "sizes"), [
    (1, "teambots", (5, 5)), (2, "symmetric", (5, 5)), (3, "teambots", (3, 0)),
    (4, "teambots", (2, 7)),
])
def test_random_games_agree_every_tick(seed, profile, sizes):
    cfg = MatchConfig(profile=profile, west_size=sizes[0], east_size=sizes[1])
    ref = ReferenceWorld(cfg, seed)
    w = World(cfg, seed)
    rng = np.random.default_rng(seed)
    n = cfg.west_size + cfg.east_size
    for t in range(600):
        # commands: mostly chase the ball (so that pushes, kicks and goals happen), some noise
        b = w.ball_position
        pos = w.robot_positions
        heading = np.arctan2(b[1] - pos[:, 1], b[0] - pos[:, 0]) + rng.normal(0, 0.6, n)
        speed = rng.uniform(0, 1.2, n)
        kick = rng.random(n) < 0.5
        ref_kicked = ref.step(heading, speed, kick)
        kicked = w.step(heading, speed, kick)
        assert [int(k) for k in ref_kicked] == kicked.tolist(), t
        r, c = states(ref, w)
        assert r == c, f"tick {t}"
