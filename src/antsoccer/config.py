"""Validated, frozen configuration of one match: field, robots, ball, rules and physics profile.

Defaults are the original TeamBots 2.0e SoccerBots world (``robocup.dsc``, SocSmall robots),
except the game length, which defaults to the paper's 120 s (TeamBots' standard is 600 s).
Units: metres, seconds, radians.  Derived values (e.g. corner-disc centres) are computed
from the primary ones, never typed twice.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields, replace
from dataclasses import field as dc_field

from antsoccer.errors import ConfigError

PROFILES = ("teambots", "symmetric")
MAX_TEAM_SIZE = 11


@dataclass(frozen=True)
class FieldConfig:
    """The walled field, centred on the origin; x points East (towards the East goal)."""

    half_length: float = 1.37  #: m, end walls at x = +-half_length
    half_width: float = 0.7625  #: m, side walls at y = +-half_width
    goal_half_width: float = 0.25  #: m, the goal mouth is |y| < goal_half_width
    corner_radius: float = 1.0  #: m, radius of the four corner discs that cut the corners
    corner_offset_x: float = 0.677  #: m, disc centre beyond the end wall (2.047 - 1.37)
    corner_offset_y: float = 0.6771  #: m, disc centre beyond the side wall (1.4396 - 0.7625)

    @property
    def corner_x(self) -> float:
        return self.half_length + self.corner_offset_x

    @property
    def corner_y(self) -> float:
        return self.half_width + self.corner_offset_y


@dataclass(frozen=True)
class RobotConfig:
    """SocSmall robots: turn-then-move discs with a kicker."""

    radius: float = 0.06  #: m
    max_speed: float = 0.30  #: m/s at commanded speed 1
    max_turn_rate: float = 2 * math.pi  #: rad/s
    kick_speed: float = 0.5  #: m/s given to the ball by a kick
    kick_spot: float = 0.06  #: m ahead of the centre, where the ball must be to kick
    kick_range: float = 0.02  #: m, tolerance around the kick spot


@dataclass(frozen=True)
class BallConfig:
    radius: float = 0.02  #: m (used by the wall bounces only)
    deceleration: float = 0.1  #: m/s^2, constant rolling deceleration
    noise: float = 0.1  #: rad, width of the direction noise added on every push and kick


@dataclass(frozen=True)
class RulesConfig:
    length_s: float = 120.0  #: game length; the paper plays 120 s, TeamBots' standard is 600 s
    dt: float = 0.05  #: s per tick
    shot_clock_s: float = 60.0  #: s without a goal or reset before the ball is re-centred
    stagnation_decay: float = 0.9  #: avg = decay * avg + |ball step|
    stagnation_threshold: float = 0.01  #: m, ball re-centred when avg falls below this

    @property
    def n_ticks(self) -> int:
        """Control steps in a game: times 0, dt, ..., length (the check precedes the increment)."""
        return int(round(self.length_s / self.dt)) + 1


@dataclass(frozen=True)
class MatchConfig:
    """Everything that defines a game except the teams' code."""

    field: FieldConfig = dc_field(default_factory=FieldConfig)
    robot: RobotConfig = dc_field(default_factory=RobotConfig)
    ball: BallConfig = dc_field(default_factory=BallConfig)
    rules: RulesConfig = dc_field(default_factory=RulesConfig)
    #: ``teambots``: the original, quirks included; ``symmetric``: symmetric noise, both end
    #: walls bounce alike.
    profile: str = "teambots"
    west_size: int = 5  #: robots in the West team (0 = no robots, the empty field)
    east_size: int = 5

    def __post_init__(self):
        validate(self)

    def with_(self, **changes) -> MatchConfig:
        return replace(self, **changes)

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict) -> MatchConfig:
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise ConfigError(f"unknown match config keys: {', '.join(unknown)}")
        parts = {
            "field": FieldConfig,
            "robot": RobotConfig,
            "ball": BallConfig,
            "rules": RulesConfig,
        }
        kwargs = {}
        for key, value in data.items():
            if key in parts:
                sub_known = {f.name for f in fields(parts[key])}
                bad = sorted(set(value) - sub_known)
                if bad:
                    raise ConfigError(f"unknown {key} config keys: {', '.join(bad)}")
                kwargs[key] = parts[key](**value)
            else:
                kwargs[key] = value
        return cls(**kwargs)


def _positive(name: str, value: float) -> None:
    if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
        raise ConfigError(f"{name} must be a positive number, got {value!r}")


def validate(cfg: MatchConfig) -> None:
    """Refuse impossible worlds with a message naming the bad value and what is allowed."""
    if cfg.profile not in PROFILES:
        raise ConfigError(f"unknown physics profile {cfg.profile!r}; choose one of {PROFILES}")
    for side in ("west_size", "east_size"):
        n = getattr(cfg, side)
        if not isinstance(n, int) or not 0 <= n <= MAX_TEAM_SIZE:
            raise ConfigError(f"{side} must be an integer in 0..{MAX_TEAM_SIZE}, got {n!r}")
    f, r = cfg.field, cfg.robot
    for name in ("half_length", "half_width", "goal_half_width", "corner_radius"):
        _positive(f"field.{name}", getattr(f, name))
    for name in ("radius", "max_speed", "max_turn_rate", "kick_speed", "kick_spot", "kick_range"):
        _positive(f"robot.{name}", getattr(r, name))
    _positive("ball.radius", cfg.ball.radius)
    for name in ("deceleration", "noise"):
        v = getattr(cfg.ball, name)
        if not (math.isfinite(v) and v >= 0):
            raise ConfigError(f"ball.{name} must be >= 0, got {v!r}")
    _positive("rules.length_s", cfg.rules.length_s)
    _positive("rules.dt", cfg.rules.dt)
    _positive("rules.shot_clock_s", cfg.rules.shot_clock_s)
    if f.goal_half_width >= f.half_width:
        raise ConfigError(
            f"field.goal_half_width ({f.goal_half_width}) must be smaller than "
            f"field.half_width ({f.half_width})"
        )
    # The formation must fit: every spot inside the walls and no two robots overlapping.
    from antsoccer.sim.formation import check_formation

    check_formation(cfg)
