"""The learning team's parameters: one frozen, validated dataclass, every value named.

Defaults are the paper's values where it gives them (K in (0.5, 1), HS = 10) and otherwise
the spec's proposals (``shared/spec/learning-team.md``), except where the learning study
(``docs/learning.md``: ``python -m antsoccer.experiments.ablation`` and ``.stability``)
measured that the team does not learn, or does not hold, with them: the decision rule, the
immediate reward, the step size, alpha, the exploration schedule, the fielded table (a
running average), the grid (one cell, not the paper's 3 x 3) and the robots' choice in a
shared state.  ``--param preset=paper`` (:data:`PRESETS`) restores the
paper's system as written.
The paper's short names are accepted as aliases wherever a config is read from text
(``--param K=0.7``, JSON files): ``K``, ``GD`` (``3x3`` or ``3``), ``HS``, ``I``, ``D``,
``lambda``.  Units: metres, seconds, degrees where the name says so.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, fields, replace
from pathlib import Path

from antsoccer.errors import ConfigError

#: the paper's names -> field names (GD is special: it sets grid_rows and grid_cols)
ALIASES = {
    "K": "exploration_k",
    "HS": "history_size",
    "I": "immediate_reward",
    "D": "delayed_reward",
    "lambda": "lam",
    "H": "policy_average_games",
}


#: how a goal's delayed reward reaches the shared table (``delayed_reward_mode``)
DELAYED_MODES = ("per_robot", "once", "target", "terminal", "per_robot_target")
#: the learning rate's rule (``step_size``)
STEP_SIZES = ("constant", "counted")
#: the temporal-difference rule (``td_rule``)
TD_RULES = ("watkins", "sarsa")


@dataclass(frozen=True)
class LearnerConfig:
    """Everything the Braitenberg learning team can be told (see the module docstring)."""

    # -- learning (paper section III, spec 4) --
    exploration_k: float = 0.6  #: K: exploration rate epsilon(t) = K ** (t / exploration_tau_s)
    exploration_tau_s: float = 3.0  #: s of game time per factor K (restarts each game;
    #: the spec proposes 10)
    exploration_floor: float = 0.0  #: epsilon never falls below this during a learning
    #: game (0: the paper's schedule, which leaves the last ~100 s of a game unexplored)
    grid_rows: int = 1  #: GD rows (across the field, y; the paper's 3: docs/learning.md
    #: measured why the default has one cell)
    grid_cols: int = 1  #: GD columns (along the field, x; column 0 at the own goal)
    state_ranks: int = 1  #: R: 1, the paper's state; 2..4, the state also holds the
    #: robot's rank by distance to the ball among the field players (ranks >= R-1 merged)
    history_size: int = 10  #: HS: (state, action) entries rewarded by a goal
    immediate_reward: float = 1.0  #: I: magnitude of the immediate reward / punishment
    delayed_reward: float = 10.0  #: D: a goal adds alpha * (+-D / k) to the k-th latest entry
    alpha: float = 0.01  #: learning rate (the spec proposes 0.1: four robots update one
    #: shared table, and the signal is small against the noise)
    step_size: str = "counted"  #: constant (alpha) or counted (max(alpha, 1/visits) per
    #: entry: a sample average for an entry's first 1/alpha updates)
    td_rule: str = "watkins"  #: watkins (Q(lambda), the paper's: bootstrap on the best next
    #: action, exploration cuts the traces) or sarsa (SARSA(lambda): on the next action taken)
    negative_step: float = 1.0  #: beta of hysteretic Q-learning: a negative TD error moves
    #: Q by this fraction of the step (1: Watkins's rule, the paper's)
    action_gap: float = 0.0  #: kappa of advantage learning (0: Watkins's Q(lambda) as is)
    gamma: float = 0.9  #: discount per decision
    lam: float = 0.8  #: lambda of the eligibility traces
    replacing_traces: bool = True  #: replacing (True) or accumulating (False) traces
    prob_eps: float = 0.01  #: eps of the normalisation p = (Q - min Q + eps) / sum(...)
    decision_interval_s: float = 1.0  #: re-decide at least this often (s of game time)
    redecide_on_state_change: bool = False  #: also re-decide whenever the state changes
    #: (the spec's rule: ~1,500 decisions a game, each too short to tell actions apart)
    shared_choice: bool = True  #: a field player deciding in the state in which a teammate
    #: started its action less than decision_interval_s ago takes that action (greedy or
    #: explored), so Q measures the group of robots sharing a state acting together, as a
    #: shared greedy table makes them play; False: each robot draws its own (the paper's)
    redecide_after_kick: bool = True  #: also re-decide the tick after the robot kicked
    #: (False: a kicking action runs on, so its reward sees where the kicked ball went)
    progress_threshold: float = 0.05  #: m the ball must gain (lose) towards their goal
    touch_margin: float = 0.01  #: m beyond contact (robot radius) that counts as a touch
    immediate_reward_mode: str = "progress"  #: what the immediate reward measures:
    #: own_touch (only actions in which the robot itself touched the ball), team_touch (the
    #: team's ball events), progress (+I/0/-I by ball progress, no touch terms),
    #: progress_linear (I per metre of ball progress), own_progress (progress, only for
    #: actions in which the robot itself touched the ball)
    delayed_reward_mode: str = "per_robot"  #: per_robot (each robot's history, so a shared
    #: entry can get D/k once per robot), once (each table entry once per goal), target
    #: (once, as a step alpha/k towards +-D: bounded) or terminal (the goal is the TD
    #: reward of each robot's last action, no bootstrap; traces carry it back) or
    #: per_robot_target (each robot's history, as steps alpha/k towards +-D: bounded)
    initial_q: float = 0.0  #: Q value of every entry of a new table (probabilities 0.2 either way)
    policy_average_games: float = 300.0  #: H: keep P, a running average of the Q table over
    #: games (after each learning game P += (Q - P) / min(games, H)); learning, the robots
    #: act on Q, and a frozen team (and a saved table) fields P; 0: no average (the paper's)
    forced_action: int = -1  #: debug: every field player runs this action (0..4), no learning
    # -- motion (spec 1, Arkin/Balch motor-schema shapes) --
    kick_threshold_deg: float = 15.0  #: kick when the aim point is this close to the heading
    attraction_ramp: float = 0.10  #: m: attraction fades linearly inside this distance
    robot_sphere: float = 0.30  #: m (centre distance): robots repel inside this
    robot_safety: float = 0.12  #: m (centre distance): robot repulsion saturates (at 1)
    wall_sphere: float = 0.15  #: m (centre to wall): walls repel inside this
    wall_safety: float = 0.06  #: m: wall repulsion saturates (at 1)
    robot_gain: float = 1.0  #: weight of the robot repulsion
    wall_gain: float = 1.0  #: weight of the wall repulsion
    approach_radius: float = 0.30  #: m: farther from the ball, head for the point behind it
    circle_radius: float = 0.15  #: m: the distance kept while circling round the ball
    behind_distance: float = 0.10  #: m: the point behind the ball on the ball-target line
    dribble_cone_deg: float = 20.0  #: inside this cone behind the ball, drive through it
    defend_ball_gain: float = 1.0  #: defend: pull towards the ball
    defend_goal_gain: float = 1.0  #: defend: pull towards the home goal
    support_goal_gain: float = 0.5  #: support: pull towards the opponent goal
    support_sphere: float = 0.45  #: m: support's push from the ball is 0 at this distance
    support_safety: float = 0.15  #: m: ... and 1 at this one (a spring: pulls back beyond)
    support_lane_sphere: float = 0.35  #: m: support keeps out of the ball-goal lane this far
    support_lane_gain: float = 1.0  #: weight of the lane push (0: pure two-primitive support)
    pass_to_goalie: bool = False  #: may the passes choose the goalie as receiver
    goalie_line: float = 0.12  #: m in front of the goal line (one robot diameter)
    goalie_kicks: bool = False  #: goalie kicks when it can and faces away from its goal

    def __post_init__(self):
        validate(self)

    # -- derived --
    @property
    def n_cells(self) -> int:
        return self.grid_rows * self.grid_cols

    @property
    def n_states(self) -> int:
        return self.n_cells * 9 * self.state_ranks

    @property
    def gd(self) -> str:
        return f"{self.grid_rows}x{self.grid_cols}"

    # -- conversions --
    def with_(self, **changes) -> LearnerConfig:
        return replace(self, **changes)

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict) -> LearnerConfig:
        """Build from a mapping; the paper's names are accepted; unknown keys are refused."""
        if not isinstance(data, dict):
            raise ConfigError(f"a learner config must be a JSON object, got {type(data).__name__}")
        return cls(**_normalise_keys(data))

    def to_json_file(self, path) -> None:
        Path(path).write_text(json.dumps(self.to_dict(), indent=2) + "\n")

    @classmethod
    def from_json_file(cls, path) -> LearnerConfig:
        p = Path(path)
        try:
            data = json.loads(p.read_text())
        except FileNotFoundError:
            raise ConfigError(f"config file {p} does not exist") from None
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
            raise ConfigError(f"config file {p} is not valid JSON: {exc}") from None
        return cls.from_dict(data)

    def with_params(self, params) -> LearnerConfig:
        """Apply ``NAME=VALUE`` strings (``K=0.7``, ``GD=4x4``, ``alpha=0.2`` ...).

        ``preset=paper`` (see :data:`PRESETS`) is applied first, wherever it stands, so
        ``--param preset=paper --param K=0.9`` is the paper's setting with K = 0.9."""
        changes = {}
        preset = None
        for text in params or ():
            if "=" not in text:
                raise ConfigError(f"--param expects NAME=VALUE, got {text!r}")
            key, _, value = text.partition("=")
            if key.strip() == "preset":
                preset = value.strip()
                if preset not in PRESETS:
                    raise ConfigError(f"unknown preset {preset!r}; known: {', '.join(PRESETS)}")
                continue
            changes[key.strip()] = value.strip()
        merged = self.to_dict()
        if preset is not None:
            merged.update(PRESETS[preset])
        merged.update(_normalise_keys(changes, from_text=True))
        return LearnerConfig(**merged)


#: named settings for ``--param preset=NAME``.  ``paper``: the paper's system as written,
#: with the spec's proposed values where the paper is silent (docs/learning.md says why
#: and by how much each default departs from it).
PRESETS = {
    "paper": {
        "redecide_on_state_change": True,  # decide again whenever the state changes
        "immediate_reward_mode": "team_touch",  # ball closer to their goal, or the robot or
        # a teammate touches it again; punished: ball back, or an opponent got it
        "delayed_reward_mode": "per_robot",  # each robot's last HS actions, D / k
        "step_size": "constant",
        "alpha": 0.1,
        "exploration_k": 0.7,
        "exploration_tau_s": 10.0,
        "delayed_reward": 10.0,
        "immediate_reward": 1.0,
        "initial_q": 0.0,
        "policy_average_games": 0.0,
        "grid_rows": 3,  # GD = 3x3
        "grid_cols": 3,
        "shared_choice": False,
    },
}


def _field_types() -> dict:
    return {f.name: f.type for f in fields(LearnerConfig)}


def _parse_gd(value) -> tuple[int, int]:
    text = str(value).lower().replace(" ", "")
    try:
        if "x" in text:
            r, c = text.split("x")
            return int(r), int(c)
        n = int(text)
        return n, n
    except ValueError:
        raise ConfigError(f"GD must look like ROWSxCOLS (e.g. 3x3) or N, got {value!r}") from None


def _convert(name: str, value, typ: str):
    if typ == "bool":
        if isinstance(value, bool):
            return value
        text = str(value).strip().lower()
        if text in ("1", "true", "yes", "on"):
            return True
        if text in ("0", "false", "no", "off"):
            return False
        raise ConfigError(f"{name} must be true or false, got {value!r}")
    if typ == "str":
        return str(value)
    if typ == "int":
        if isinstance(value, bool):
            raise ConfigError(f"{name} must be an integer, got {value!r}")
        if isinstance(value, int):
            return value
        if isinstance(value, float) and value.is_integer():
            return int(value)
        try:
            return int(str(value))
        except ValueError:
            raise ConfigError(f"{name} must be an integer, got {value!r}") from None
    try:
        if isinstance(value, bool):
            raise ValueError
        return float(value)
    except (TypeError, ValueError):
        raise ConfigError(f"{name} must be a number, got {value!r}") from None


def _normalise_keys(data: dict, from_text: bool = False) -> dict:
    types = _field_types()
    out = {}
    for key, value in data.items():
        if key == "GD":
            out["grid_rows"], out["grid_cols"] = _parse_gd(value)
            continue
        if key == "require_touch":  # files of format 1 (before immediate_reward_mode)
            own = _convert(key, value, "bool")
            out["immediate_reward_mode"] = "own_touch" if own else "team_touch"
            continue
        name = ALIASES.get(key, key)
        if name not in types:
            known = ", ".join(sorted([*types, *ALIASES, "GD"]))
            raise ConfigError(f"unknown learner parameter {key!r}; known: {known}")
        out[name] = _convert(name, value, types[name])
    return out


def validate(cfg: LearnerConfig) -> None:
    """Refuse impossible values with a message naming the value and what is allowed."""
    for f in fields(cfg):
        v = getattr(cfg, f.name)
        if f.type == "str":
            if not isinstance(v, str):
                raise ConfigError(f"{f.name} must be a string, got {v!r}")
        elif f.type == "bool":
            if not isinstance(v, bool):
                raise ConfigError(f"{f.name} must be true or false, got {v!r}")
        elif f.type == "int":
            if isinstance(v, bool) or not isinstance(v, int):
                raise ConfigError(f"{f.name} must be an integer, got {v!r}")
        elif isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ConfigError(f"{f.name} must be a finite number, got {v!r}")

    def need(ok: bool, msg: str) -> None:
        if not ok:
            raise ConfigError(msg)

    need(0.0 <= cfg.exploration_k <= 1.0,
         f"K (exploration_k) must be in [0, 1], got {cfg.exploration_k}")
    need(0.0 <= cfg.exploration_floor <= 1.0,
         f"exploration_floor must be in [0, 1], got {cfg.exploration_floor}")
    need(cfg.exploration_tau_s > 0, f"exploration_tau_s must be > 0, got {cfg.exploration_tau_s}")
    need(1 <= cfg.grid_rows <= 64 and 1 <= cfg.grid_cols <= 64,
         f"GD must be 1..64 x 1..64, got {cfg.grid_rows}x{cfg.grid_cols}")
    need(1 <= cfg.state_ranks <= 4,
         f"state_ranks must be 1 (the paper's state) .. 4, got {cfg.state_ranks}")
    need(1 <= cfg.history_size <= 10_000,
         f"HS (history_size) must be in 1..10000, got {cfg.history_size}")
    need(cfg.immediate_reward >= 0,
         f"I (immediate_reward) must be >= 0, got {cfg.immediate_reward}")
    need(cfg.delayed_reward >= 0,
         f"D (delayed_reward) must be >= 0, got {cfg.delayed_reward}")
    need(0.0 < cfg.alpha <= 1.0, f"alpha must be in (0, 1], got {cfg.alpha}")
    need(0.0 < cfg.negative_step <= 1.0,
         f"negative_step must be in (0, 1], got {cfg.negative_step}")
    need(0.0 <= cfg.action_gap < 1.0, f"action_gap must be in [0, 1), got {cfg.action_gap}")
    need(0.0 <= cfg.gamma <= 1.0, f"gamma must be in [0, 1], got {cfg.gamma}")
    need(0.0 <= cfg.lam <= 1.0, f"lambda (lam) must be in [0, 1], got {cfg.lam}")
    need(cfg.prob_eps > 0, f"prob_eps must be > 0, got {cfg.prob_eps}")
    need(cfg.decision_interval_s > 0,
         f"decision_interval_s must be > 0, got {cfg.decision_interval_s}")
    need(cfg.progress_threshold >= 0,
         f"progress_threshold must be >= 0, got {cfg.progress_threshold}")
    need(cfg.touch_margin >= 0, f"touch_margin must be >= 0, got {cfg.touch_margin}")
    need(cfg.policy_average_games >= 0,
         f"policy_average_games must be >= 0 (0: off), got {cfg.policy_average_games}")
    need(-1 <= cfg.forced_action <= 4,
         f"forced_action must be -1 (off) or 0..4, got {cfg.forced_action}")
    need(0.0 < cfg.dribble_cone_deg < 90.0,
         f"dribble_cone_deg must be in (0, 90), got {cfg.dribble_cone_deg}")
    need(0.0 < cfg.kick_threshold_deg <= 180.0,
         f"kick_threshold_deg must be in (0, 180], got {cfg.kick_threshold_deg}")
    for name in ("attraction_ramp", "approach_radius", "circle_radius", "behind_distance",
                 "goalie_line"):
        need(getattr(cfg, name) > 0, f"{name} must be > 0, got {getattr(cfg, name)}")
    for name in ("robot_gain", "wall_gain", "defend_ball_gain", "defend_goal_gain",
                 "support_goal_gain", "support_lane_gain"):
        need(getattr(cfg, name) >= 0, f"{name} must be >= 0, got {getattr(cfg, name)}")
    for sphere, safety in (("robot_sphere", "robot_safety"), ("wall_sphere", "wall_safety"),
                           ("support_sphere", "support_safety")):
        s_val, f_val = getattr(cfg, sphere), getattr(cfg, safety)
        need(0 <= f_val < s_val, f"{safety} ({f_val}) must be >= 0 and below {sphere} ({s_val})")
    from antsoccer.learning.rewards import REWARD_MODES

    need(cfg.immediate_reward_mode in REWARD_MODES,
         f"immediate_reward_mode must be one of {', '.join(REWARD_MODES)}, "
         f"got {cfg.immediate_reward_mode!r}")
    need(cfg.delayed_reward_mode in DELAYED_MODES,
         f"delayed_reward_mode must be one of {', '.join(DELAYED_MODES)}, "
         f"got {cfg.delayed_reward_mode!r}")
    need(cfg.td_rule in TD_RULES,
         f"td_rule must be one of {', '.join(TD_RULES)}, got {cfg.td_rule!r}")
    need(cfg.step_size in STEP_SIZES,
         f"step_size must be one of {', '.join(STEP_SIZES)}, got {cfg.step_size!r}")
    need(cfg.support_lane_sphere > 0,
         f"support_lane_sphere must be > 0, got {cfg.support_lane_sphere}")
