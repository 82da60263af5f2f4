"""The environments' one typed config and the Python handle on a batch of games.

:class:`EnvConfig` is every option of every environment (the Gymnasium env, the vector
env and the PettingZoo env take its fields as keyword arguments); :class:`GameBatch` owns
the arrays of G games and calls the compiled kernels of :mod:`antsoccer.envs.kernels`.
Nothing here imports Gymnasium or PettingZoo.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field, fields, replace

import numpy as np

from antsoccer.behaviors import actions as A
from antsoccer.config import MatchConfig, RulesConfig
from antsoccer.envs import kernels as K
from antsoccer.errors import ConfigError
from antsoccer.learning.config import LearnerConfig
from antsoccer.sim.state import (
    BX,
    BY,
    HT,
    I_EAST_SCORE,
    I_TICK,
    I_WEST_SCORE,
    RX,
    RY,
    formation_table,
    physics_of,
    players_of,
)
from antsoccer.specialise import specialised
from antsoccer.teams.learner_tick import learner_params
from antsoccer.teams.registry import get_team
from antsoccer.teams.statics import side_memory

CONTROLS = ("macro", "raw")
DECISIONS = ("interval", "learner")
OBSERVATIONS = ("state", "vector")
STATE_ENCODINGS = ("discrete", "multidiscrete")
REWARDS = ("paper", "goals")
SIDES = ("west", "east")
ACTION_NAMES = A.ACTION_NAMES[:5]


@dataclass(frozen=True)
class EnvConfig:
    """Every option of the antsoccer environments (keyword arguments of each env)."""

    opponent: str = "brian"  #: registry name of the other side (any built-in team)
    side: str = "west"  #: the agents' side: west (attacks +x) or east
    team_size: int = 5  #: robots of the agents' side: team_size - 1 agents and a goalie
    control: str = "macro"  #: macro: the paper's five actions; raw: (heading, speed, kick)
    decision: str = "interval"  #: interval: everyone decides every decision_ticks ticks
    #: (and at a goal); learner: as the built-in learner (state change, kick done, goal,
    #: interval), agents that do not decide keep their action
    decision_ticks: int | None = None  #: ticks per decision (default: the learner's
    #: decision_interval_s, 20 ticks = 1 s, for macro; 1 tick for raw)
    observation: str = "state"  #: state: the paper's (ballCell, closest, dominance);
    #: vector: a continuous egocentric vector
    state_encoding: str = "discrete"  #: discrete: one index; multidiscrete: three numbers
    reward: str = "paper"  #: paper: immediate (+-I) and delayed (+-D per goal); goals:
    #: +1 per goal scored, -1 per goal conceded
    length_s: float = 120.0  #: game length (s); the paper's 2-minute games
    learner_config: LearnerConfig = field(default_factory=LearnerConfig)  #: behaviours,
    #: goalie, grid GD, reward magnitudes, touch rules
    match_config: MatchConfig | None = None  #: field, robots, profile (its team sizes and
    #: length are overridden by team_size / length_s / the opponent)

    def __post_init__(self):
        def one_of(name, allowed):
            v = getattr(self, name)
            if v not in allowed:
                raise ConfigError(f"{name} must be one of {', '.join(allowed)}; got {v!r}")

        one_of("control", CONTROLS)
        one_of("decision", DECISIONS)
        one_of("observation", OBSERVATIONS)
        one_of("state_encoding", STATE_ENCODINGS)
        one_of("reward", REWARDS)
        one_of("side", SIDES)
        spec = get_team(self.opponent)  # UnknownTeamError names the known teams
        if spec.team_id < 0:
            raise ConfigError(f"opponent {self.opponent!r} is a Python team; the environments "
                              "need a built-in compiled team")
        if not isinstance(self.team_size, int) or not 2 <= self.team_size <= 11:
            raise ConfigError(f"team_size must be an integer in 2..11 (a goalie and at "
                              f"least one agent), got {self.team_size!r}")
        if self.decision_ticks is not None and (
                not isinstance(self.decision_ticks, int) or self.decision_ticks < 1):
            raise ConfigError(f"decision_ticks must be a positive integer or None, got "
                              f"{self.decision_ticks!r}")
        if self.control == "raw" and self.decision == "learner":
            raise ConfigError("decision='learner' needs macro actions (control='macro'); "
                              "raw control decides every decision_ticks ticks")
        if not (isinstance(self.length_s, (int, float)) and math.isfinite(self.length_s)
                and self.length_s > 0):
            raise ConfigError(f"length_s must be a positive number, got {self.length_s!r}")
        if not isinstance(self.learner_config, LearnerConfig):
            raise ConfigError("learner_config must be an antsoccer LearnerConfig")
        if self.match_config is not None and not isinstance(self.match_config, MatchConfig):
            raise ConfigError("match_config must be an antsoccer MatchConfig or None")
        self.match()  # the field must fit the formation

    @classmethod
    def from_kwargs(cls, **kwargs) -> EnvConfig:
        """An EnvConfig from keyword arguments; unknown names are refused by name."""
        known = {f.name for f in fields(cls)}
        bad = sorted(set(kwargs) - known)
        if bad:
            raise ConfigError(f"unknown environment option(s) {', '.join(map(repr, bad))}; "
                              f"known: {', '.join(sorted(known))}")
        return cls(**kwargs)

    def with_(self, **changes) -> EnvConfig:
        return replace(self, **changes)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["match_config"] = self.match().to_dict()
        return d

    # -- derived --
    @property
    def side_index(self) -> int:
        return SIDES.index(self.side)

    @property
    def ticks_per_decision(self) -> int:
        if self.decision_ticks is not None:
            return self.decision_ticks
        if self.control == "raw":
            return 1
        dt = (self.match_config or MatchConfig()).rules.dt
        return max(1, int(round(self.learner_config.decision_interval_s / dt)))

    def match(self) -> MatchConfig:
        """The MatchConfig of a game of this environment."""
        base = self.match_config or MatchConfig()
        rules = RulesConfig(**{**asdict(base.rules), "length_s": float(self.length_s)})
        spec = get_team(self.opponent)
        m = spec.robots if spec.robots is not None else self.team_size
        sizes = (self.team_size, m) if self.side_index == 0 else (m, self.team_size)
        return base.with_(rules=rules, west_size=sizes[0], east_size=sizes[1])

    @property
    def n_agents(self) -> int:
        return self.team_size - 1

    @property
    def n_opponents(self) -> int:
        m = self.match()
        return m.east_size if self.side_index == 0 else m.west_size

    @property
    def n_states(self) -> int:
        return self.learner_config.n_states

    @property
    def vector_size(self) -> int:
        return K.O_FIXED + 2 * (self.team_size - 1) + 2 * self.n_opponents


class GameBatch:
    """G games of one EnvConfig, their arrays and the compiled kernels' arguments.

    ``reset(which, seeds)`` starts the chosen games; ``step(active)`` runs one environment
    step of the active games (after the caller wrote ``act_in`` / ``raw_in``).
    """

    def __init__(self, config: EnvConfig, n_games: int = 1):
        if not isinstance(n_games, (int, np.integer)) or n_games < 1:
            raise ConfigError(f"the number of games must be a positive integer, got {n_games!r}")
        self.config = c = config
        self.n_games = G = int(n_games)
        self.cfg = mc = c.match()
        self.ph = physics_of(mc)
        self.spots = formation_table(mc)
        self.players = players_of(mc)
        self.side = c.side_index
        self.other = 1 - self.side
        self.opponent = get_team(c.opponent)
        n = mc.west_size + mc.east_size
        self.n_robots = n
        self.first = 0 if self.side == 0 else mc.west_size
        nf = c.n_agents
        self.n_agents = nf
        lc = c.learner_config
        learner_rule = c.decision == "learner"
        # the learner's parameters, its decision rule on this env's clock (ticks)
        self.prm = learner_params(
            lc, interval=c.ticks_per_decision,
            on_kick=learner_rule and bool(lc.redecide_after_kick),
            on_change=learner_rule and bool(lc.redecide_on_state_change))
        self.ep = K.EnvParams(
            side=self.side, opponent=int(self.opponent.team_id), raw=c.control == "raw",
            learner_rule=learner_rule,
            reward_mode=K.REWARD_PAPER if c.reward == "paper" else K.REWARD_GOALS,
            rows=lc.grid_rows, cols=lc.grid_cols,
            vec_obs=c.observation == "vector")
        rows = max(n, 1)
        self.W = K.WorldBatch(
            robots=np.zeros((G, n, 9)), ball=np.zeros((G, 8)), ints=np.zeros((G, 8), np.int64),
            commands=np.zeros((G, n, 3)), kicked=np.zeros((G, n), np.int8),
            rng=np.zeros((G, 1), np.uint64), mrandom=np.zeros((G, 1), np.uint64))
        # the agents are no built-in team: the opponent never shares statics with them
        f0, i0 = side_memory(self.opponent, mc, self.other, 0, None)
        self.O = K.OpponentBatch(
            fmem=np.zeros((G, len(f0))), imem=np.zeros((G, len(i0)), np.int64),
            aux=np.zeros((G, rows, 2), np.int64), mates=np.zeros((G, rows, 4)),
            opps=np.zeros((G, rows, 4)))
        D = c.vector_size if c.observation == "vector" else 1
        self.S = K.AgentBatch(
            team=np.zeros((G, rows, 4)), opp=np.zeros((G, rows, 4)),
            gf=np.zeros((G, K.GF)), gi=np.zeros((G, K.GI), np.int64),
            ri=np.zeros((G, nf, K.RI), np.int64), rf=np.zeros((G, nf, K.RF)),
            act_in=np.zeros((G, nf), np.int64), raw_in=np.zeros((G, nf, 3)),
            obs_state=np.zeros((G, nf), np.int64), obs_vec=np.zeros((G, nf, D), np.float32),
            reward=np.zeros((G, nf)))
        self.seeds = np.zeros(G, np.int64)
        self._all = np.ones(G, np.bool_)
        self.done = np.zeros(G, np.bool_)
        self._step = None  # batch_step's entry point for this opponent, made at first step

    # -- running --
    def reset(self, which=None, seeds=None) -> None:
        """Kick off games (all by default) with the given seeds (int64[G], read where which)."""
        which = self._all if which is None else np.asarray(which, np.bool_)
        seeds = self.seeds if seeds is None else np.asarray(seeds, np.int64)
        for g in np.flatnonzero(which):
            f, i = side_memory(self.opponent, self.cfg, self.other, int(seeds[g]), None)
            self.O.fmem[g] = f
            self.O.imem[g] = i
            self.seeds[g] = seeds[g]
        K.batch_reset(self.W, self.O, self.S, self.ph, self.spots, self.ep, self.prm, which,
                      seeds)
        self.done[which] = False

    def step(self, active=None) -> np.ndarray:
        """One environment step of the active games; returns done (bool[G], a live array)."""
        active = self._all if active is None else np.ascontiguousarray(active, np.bool_)
        if active.shape != self.done.shape:
            raise ConfigError(f"active must be bool[{self.done.shape[0]}], got shape "
                              f"{active.shape}")
        args = (self.W, self.O, self.S, self.ph, self.spots, self.ep, self.prm, active,
                self.done, self.ep.opponent)
        if self._step is None:  # the step compiled for this opponent (a literal id)
            self._step = specialised(K.batch_step, args, (9,))
        self._step(*args)
        return self.done

    # -- reading --
    def tick(self, g: int = 0) -> int:
        return int(self.W.ints[g, I_TICK])

    def score(self, g: int = 0) -> tuple[int, int]:
        """(goals of the agents' side, goals of the opponent) of game g."""
        w, e = int(self.W.ints[g, I_WEST_SCORE]), int(self.W.ints[g, I_EAST_SCORE])
        return (w, e) if self.side == 0 else (e, w)

    def deciding(self, g: int = 0) -> np.ndarray:
        """bool[NF]: which agents of game g decide at this step."""
        return self.S.ri[g, :, K.RI_NEED] != 0

    def frame(self, g: int = 0) -> dict:
        """The current picture of game g (robots x, y, heading; ball; score; aux labels)."""
        n = self.n_robots
        return {
            "t": self.tick(g),
            "robots": self.W.robots[g][:, [RX, RY, HT]].astype(np.float32),
            "ball": self.W.ball[g][[BX, BY]].astype(np.float32),
            "score": np.array([self.W.ints[g, I_WEST_SCORE], self.W.ints[g, I_EAST_SCORE]],
                              np.int16),
            "aux": self._aux(g)[:n].astype(np.int16),
            "commands": self.W.commands[g][:, :2].astype(np.float32),
        }

    def _aux(self, g: int) -> np.ndarray:
        aux = self.O.aux[g].copy()
        nf = self.n_agents
        for i in range(nf + 1):
            k = self.first + i
            if i < nf:
                aux[k, 0] = self.S.ri[g, i, K.RI_ACTION]
                aux[k, 1] = self.S.obs_state[g, i]
            else:
                aux[k, 0] = A.GOALIE
        return aux
