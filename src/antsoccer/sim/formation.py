"""Formation spots: where robots stand at the start and after every goal.

Spots are given in East coordinates (West negates x) for the standard field and scaled
with the field's half length and half width.  Players 0-4 are the original's
(``robocup.dsc``); players 5-10, for teams larger than the original five, are ours.
The team that kicks off takes the kick-off spots, the other the receiving spots.
"""

from __future__ import annotations

import math

import numpy as np

from antsoccer.errors import ConfigError

STANDARD_HALF_LENGTH = 1.37
STANDARD_HALF_WIDTH = 0.7625

#: (kick-off spot, receiving spot) per player number, East coordinates, standard field.
SPOTS = (
    ((1.2, 0.0), (1.2, 0.0)),  # 0: the goal spot
    ((0.5, 0.0), (0.5, 0.25)),
    ((0.15, 0.5), (0.15, 0.5)),
    ((0.15, 0.0), (0.5, -0.25)),
    ((0.15, -0.5), (0.15, -0.5)),
    # ours, for teams of more than five
    ((0.85, 0.35), (0.85, 0.35)),
    ((0.85, -0.35), (0.85, -0.35)),
    ((0.5, 0.55), (0.5, 0.55)),
    ((0.5, -0.55), (0.5, -0.55)),
    ((1.0, 0.55), (1.0, 0.55)),
    ((1.0, -0.55), (1.0, -0.55)),
)


def player_numbers(n: int) -> np.ndarray:
    """Player number of each robot in scene (listing) order: the j-th listed is (j+1) mod n."""
    return np.array([(j + 1) % n for j in range(n)], dtype=np.int64)


def spots(n: int, east: bool, kickoff: bool, half_length: float, half_width: float) -> np.ndarray:
    """Spots of a team's robots in scene order, float64[n, 2] (x, y) in metres, global frame."""
    sx = half_length / STANDARD_HALF_LENGTH
    sy = half_width / STANDARD_HALF_WIDTH
    out = np.zeros((n, 2))
    for j, p in enumerate(player_numbers(n)):
        x, y = SPOTS[p][0 if kickoff else 1]
        x, y = x * sx, y * sy
        out[j] = (x, y) if east else (-x, y)
    return out


def check_formation(cfg) -> None:
    """Raise ConfigError when the formation does not fit the field (walls, corners, overlaps)."""
    f, r = cfg.field, cfg.robot.radius
    for west_kicks in (True, False):
        pts = []
        if cfg.west_size:
            pts.append(spots(cfg.west_size, False, west_kicks, f.half_length, f.half_width))
        if cfg.east_size:
            pts.append(spots(cfg.east_size, True, not west_kicks, f.half_length, f.half_width))
        if not pts:
            continue
        allp = np.vstack(pts)
        for x, y in allp:
            if abs(x) + r > f.half_length or abs(y) + r > f.half_width:
                raise ConfigError(
                    f"field too small for the formation: a robot spot at ({x:.3f}, {y:.3f}) "
                    f"lies outside the walls |x| <= {f.half_length}, |y| <= {f.half_width}"
                )
            for cx in (-f.corner_x, f.corner_x):
                for cy in (-f.corner_y, f.corner_y):
                    if math.hypot(x - cx, y - cy) < f.corner_radius + r:
                        raise ConfigError(
                            f"field too small for the formation: the spot ({x:.3f}, {y:.3f}) "
                            "is inside a corner piece"
                        )
            if math.hypot(x, y) <= r:
                raise ConfigError("field too small for the formation: a spot covers the ball")
        d = np.hypot(allp[:, None, 0] - allp[None, :, 0], allp[:, None, 1] - allp[None, :, 1])
        np.fill_diagonal(d, np.inf)
        if d.min() < 2 * r:
            raise ConfigError(
                f"field too small for the formation: two robot spots are {d.min():.3f} m apart "
                f"(robots need {2 * r:.3f} m)"
            )
