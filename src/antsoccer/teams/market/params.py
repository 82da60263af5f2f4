"""MarketTeam's parameter vector: names, bounds, defaults, and its versioned JSON file.

Every coefficient of :mod:`antsoccer.teams.market` (``opponents.md`` section 9) is one
named, bounded entry of a single float vector, in the order of :data:`PARAMS`; the slot
constants (``MU1``, ``RHO``, ...) index it inside the compiled kernel.  Distances in
metres, angles in radians, times in seconds, costs in seconds, all in the team's own
frame (it attacks +x).

A parameter file (JSON, written atomically)::

    {
      "format": "antsoccer-market-params", "version": 1,
      "params": {"mu1": 1.0, ...},                 # every name, no other key
      "provenance": {"command": "...", "seed": 1, "fitness": 2.3,
                     "package_version": "0.1.0", ...}     # optional, free-form
    }

Loading refuses, naming what is wrong: a file that is not JSON or is of another format
or version (:class:`~antsoccer.errors.FileFormatError`), and unknown, missing,
non-numeric or out-of-bounds parameters (:class:`~antsoccer.errors.ConfigError`).

:data:`HAND_DEFAULTS` are the starting values set by hand (the GA's seed individual; most
are rounded from an exploratory GA run of an earlier version of the team, the dodge and jam
values were chosen by a few trial games); the package's defaults, :func:`default_params`,
are read from ``antsoccer/data/market_default.json``, the best vector of the GA run
recorded in that file's provenance.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

from antsoccer.errors import ConfigError, FileFormatError
from antsoccer.fileio import atomic_write  # keeps the umask / the old file's mode

FORMAT = "antsoccer-market-params"
VERSION = 1
TOP_KEYS = ("format", "version", "params", "provenance")


@dataclass(frozen=True)
class Param:
    name: str
    lower: float
    upper: float
    default: float
    doc: str


#: the vector, in slot order (keep in step with the slot constants below)
PARAMS: tuple[Param, ...] = (
    # -- the auction (costs in seconds) --
    Param("mu1", 0.1, 3.0, 1.54, "attacker bid: weight of the distance to S over v_max"),
    Param("mu2", 0.0, 3.0, 1.309, "attacker bid: weight of the heading error over omega_max"),
    Param("mu3", 0.0, 5.0, 0.045, "attacker bid: seconds per robot blocking the path to S"),
    Param("mu4", 0.0, 5.0, 0.106, "attacker bid: hysteresis bonus of the current attacker"),
    Param("mu5", 0.1, 3.0, 0.495, "defender bid: weight of the distance to D over v_max"),
    Param("mu6", 0.0, 5.0, 1.101, "defender bid: hysteresis bonus of the current defender"),
    Param("behind", 0.02, 0.30, 0.1, "S = ball - behind * unit(aim - ball), the approach point"),
    Param("block_radius", 0.0, 0.20, 0.114, "a robot within this of a path blocks it"),
    Param("rho", 0.15, 1.20, 0.474, "defence point D = own goal + rho * unit(ball - own goal)"),
    Param("sup_a", -0.30, 0.90, 0.268, "support points: ball + a * u +- b * n (a along u)"),
    Param("sup_b", 0.10, 0.70, 0.483, "support points: b along the normal n"),
    Param("field_margin", 0.06, 0.30, 0.128, "support and defence points kept this far inside"),
    # -- force fields --
    Param("ramp", 0.01, 0.40, 0.103, "attraction: magnitude 1, fading to 0 inside this ramp"),
    Param("robot_sphere", 0.15, 0.60, 0.15, "robot repulsion: sphere of influence (centres)"),
    Param("robot_safety", 0.10, 0.14, 0.11, "robot repulsion: saturated inside this"),
    Param("mate_gain", 0.0, 2.0, 1.319, "gain of the repulsion from teammates"),
    Param("opp_gain", 0.0, 2.0, 0.83, "gain of the repulsion from opponents (non-attackers)"),
    Param("att_opp_gain", 0.0, 2.0, 0.532, "gain of the repulsion from opponents (attacker)"),
    Param("wall_sphere", 0.08, 0.40, 0.166, "wall repulsion: sphere of influence (centre-wall)"),
    Param("wall_safety", 0.0, 0.07, 0.055, "wall repulsion: saturated inside this"),
    Param("wall_gain", 0.0, 2.0, 0.81, "gain of the wall and corner repulsion"),
    # -- the attacker: circular approach, dribble, shot --
    Param("approach_radius", 0.10, 0.60, 0.193, "within this of the ball the approach circles"),
    Param("circle_radius", 0.07, 0.30, 0.072, "radius of the circle round the ball"),
    Param("cone_cos", 0.50, 0.99, 0.78, "cos of the cone behind the ball where it drives through"),
    Param("kick_range", 0.30, 2.00, 0.846, "shoot only when the goal line is this near (m)"),
    Param("kick_threshold", 0.02, 0.80, 0.206, "shoot only within this of the aim (rad)"),
    Param("aim_margin", 0.0, 0.20, 0.038, "the mouth shrunk by this at each post for aims"),
    Param("kick_noise_comp", -0.10, 0.10, 0.01, "expected kick deviation (rad, CCW)"),
    Param("shot_block_margin", -0.05, 0.10, -0.018, "extra clearance of opponents from a shot"),
    Param("clear_x", -1.37, 0.50, -0.315, "field players clear forward when the ball is behind x"),
    Param("clear_cos", 0.0, 1.0, 0.634, "clearing kick: cos of the angle to straight away"),
    # -- the secondary attackers and the defender --
    Param("sec_ball_sphere", 0.0, 0.60, 0.272, "secondary attackers keep this far from the ball"),
    Param("def_engage", 0.0, 0.80, 0.358, "the defender attacks a ball within this of it"),
    # -- the goalie --
    Param("goalie_line", 0.06, 0.30, 0.144, "goalie line: this far in front of the goal line"),
    Param("goalie_lookahead", 0.0, 2.0, 0.016, "seconds of ball velocity looked ahead"),
    Param("goalie_intercept", 0.0, 1.0, 1.0, "weight of the ball's path crossing the line"),
    Param("goalie_clamp", 0.10, 0.35, 0.255, "goalie target |y| clamped to this (the mouth)"),
    Param("goalie_ramp", 0.01, 0.30, 0.06, "goalie attraction ramp"),
    Param("goalie_engage", 0.0, 0.50, 0.083, "the goalie attacks a ball within this of it"),
    # -- the attacker's dodge round an opponent in front of the ball --
    Param("dodge_dist", 0.0, 0.50, 0.2, "an opponent this far ahead of the ball on the aim line"),
    Param("dodge_width", 0.04, 0.20, 0.07, "... and this near the line makes the attacker dodge"),
    Param("dodge_angle", 0.0, 1.20, 0.3, "the aim turned by this away from that opponent (rad)"),
    Param("dodge_x", -1.37, 1.37, 0.6, "... when the ball is beyond this x (or is jammed)"),
    # -- jams: the ball held in place by pushes from all sides --
    Param("jam_dist", 0.0, 0.10, 0.03, "a ball within this of its running mean is jammed"),
    Param("jam_radius", 0.0, 0.60, 0.3, "... and then the supporters this near it attack it"),
    Param("stuck_time", 0.2, 5.0, 1.0, "an attacker that has not moved for this long (s) ..."),
    Param("stuck_penalty", 0.0, 10.0, 3.0, "... loses its bonus and bids this much more (s)"),
)

(MU1, MU2, MU3, MU4, MU5, MU6, BEHIND, BLOCK_RADIUS, RHO, SUP_A, SUP_B, FIELD_MARGIN,
 RAMP, ROBOT_SPHERE, ROBOT_SAFETY, MATE_GAIN, OPP_GAIN, ATT_OPP_GAIN, WALL_SPHERE,
 WALL_SAFETY, WALL_GAIN, APPROACH_RADIUS, CIRCLE_RADIUS, CONE_COS, KICK_RANGE,
 KICK_THRESHOLD, AIM_MARGIN, KICK_NOISE_COMP, SHOT_BLOCK_MARGIN, CLEAR_X, CLEAR_COS,
 SEC_BALL_SPHERE, DEF_ENGAGE, GOALIE_LINE, GOALIE_LOOKAHEAD, GOALIE_INTERCEPT,
 GOALIE_CLAMP, GOALIE_RAMP, GOALIE_ENGAGE, DODGE_DIST, DODGE_WIDTH, DODGE_ANGLE, DODGE_X,
 JAM_DIST, JAM_RADIUS, STUCK_TIME, STUCK_PENALTY) = range(47)

N_PARAMS = len(PARAMS)
NAMES: tuple[str, ...] = tuple(p.name for p in PARAMS)
LOWER = np.array([p.lower for p in PARAMS])
UPPER = np.array([p.upper for p in PARAMS])
HAND_DEFAULTS = np.array([p.default for p in PARAMS])
INDEX = {n: i for i, n in enumerate(NAMES)}
assert N_PARAMS == 47 and len(set(NAMES)) == N_PARAMS
assert np.all(LOWER < UPPER) and np.all((LOWER <= HAND_DEFAULTS) & (HAND_DEFAULTS <= UPPER))

DEFAULT_RESOURCE = "market_default.json"


def check_vector(values) -> np.ndarray:
    """A float64 copy of a parameter vector, refused (ConfigError) unless in bounds."""
    v = np.asarray(values, dtype=np.float64)
    if v.shape != (N_PARAMS,):
        raise ConfigError(f"a MarketTeam parameter vector has {N_PARAMS} values, "
                          f"got shape {list(v.shape)}")
    bad = [f"{NAMES[i]}={float(v[i])!r} (allowed {LOWER[i]:g}..{UPPER[i]:g})"
           for i in range(N_PARAMS)
           if not (math.isfinite(v[i]) and LOWER[i] <= v[i] <= UPPER[i])]
    if bad:
        raise ConfigError("MarketTeam parameters out of bounds: " + ", ".join(bad))
    return v.copy()


def clip_vector(values) -> np.ndarray:
    """The vector clipped into the bounds (for search operators)."""
    return np.clip(np.asarray(values, dtype=np.float64), LOWER, UPPER)


def to_dict(values) -> dict:
    v = check_vector(values)
    return {n: float(x) for n, x in zip(NAMES, v)}


def from_dict(params, where: str = "parameters") -> np.ndarray:
    """The vector of a ``{"name": value}`` mapping holding every name and nothing else."""
    if not isinstance(params, dict):
        raise FileFormatError(f"{where}: 'params' must be an object of name: value")
    unknown = sorted(set(params) - set(NAMES))
    missing = [n for n in NAMES if n not in params]
    if unknown:
        raise ConfigError(f"{where}: unknown MarketTeam parameters: {', '.join(unknown)}")
    if missing:
        raise ConfigError(f"{where}: missing MarketTeam parameters: {', '.join(missing)}")
    nonnum = [n for n in NAMES if isinstance(params[n], bool)
              or not isinstance(params[n], (int, float))]
    if nonnum:
        raise ConfigError(f"{where}: MarketTeam parameters must be numbers: "
                          f"{', '.join(nonnum)}")
    try:
        return check_vector([float(params[n]) for n in NAMES])
    except ConfigError as exc:
        raise ConfigError(f"{where}: {exc}") from None


def document(values, provenance: dict | None = None) -> dict:
    doc = {"format": FORMAT, "version": VERSION, "params": to_dict(values)}
    if provenance is not None:
        doc["provenance"] = json.loads(json.dumps(provenance))
    return doc


def parse(doc, where: str = "parameter file") -> tuple[np.ndarray, dict]:
    """(vector, provenance) of a parsed JSON document."""
    if not isinstance(doc, dict):
        raise FileFormatError(f"{where}: not a MarketTeam parameter file (expected an object)")
    if doc.get("format") != FORMAT:
        raise FileFormatError(f"{where}: format {doc.get('format')!r} is not {FORMAT!r}")
    if doc.get("version") != VERSION:
        raise FileFormatError(f"{where}: {FORMAT} version {doc.get('version')!r} is not "
                              f"supported (this package reads version {VERSION})")
    extra = sorted(set(doc) - set(TOP_KEYS))
    if extra:
        raise FileFormatError(f"{where}: unknown keys: {', '.join(extra)}")
    if "params" not in doc:
        raise FileFormatError(f"{where}: no 'params'")
    prov = doc.get("provenance") or {}
    if not isinstance(prov, dict):
        raise FileFormatError(f"{where}: 'provenance' must be an object")
    return from_dict(doc["params"], where), prov


def save(path, values, provenance: dict | None = None) -> Path:
    """Write a parameter file atomically; returns its path."""
    text = json.dumps(document(values, provenance), indent=2) + "\n"
    return atomic_write(path, lambda fh: fh.write(text), binary=False)


def load_with_provenance(path) -> tuple[np.ndarray, dict]:
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise FileFormatError(f"cannot read MarketTeam parameter file {str(path)!r}: "
                              f"{exc.strerror or exc}") from None
    try:
        doc = json.loads(text)
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise FileFormatError(f"{path}: not JSON ({exc})") from None
    return parse(doc, str(path))


def load(path) -> np.ndarray:
    """The vector of a parameter file (validated)."""
    return load_with_provenance(path)[0]


_DEFAULT: list = []


def default_document() -> tuple[np.ndarray, dict]:
    """(vector, provenance) of the package's shipped defaults (read once)."""
    if not _DEFAULT:
        ref = resources.files("antsoccer.data").joinpath(DEFAULT_RESOURCE)
        doc = json.loads(ref.read_text(encoding="utf-8"))
        _DEFAULT.append(parse(doc, f"antsoccer/data/{DEFAULT_RESOURCE}"))
    v, prov = _DEFAULT[0]
    return v.copy(), dict(prov)


def default_params() -> np.ndarray:
    """The package's default MarketTeam parameters (a fresh copy)."""
    return default_document()[0]
