"""The learning study behind the learner's defaults: every cause, measured over seeds.

``python -m antsoccer.experiments.ablation [--seeds 8] [--out runs/ablation]
[--only NAME ...] [--doc docs/learning.md]`` trains each *variant* (a set of
:class:`~antsoccer.learning.config.LearnerConfig` changes) through the paper's curriculum
(300 two-minute games on the empty field, against NullTeam, BrianTeam and MarketTeam, one
table, learning online) on training seeds ``0 .. N-1``, then evaluates the table as it was
after the BrianTeam stage, frozen and greedy (K = 0), against BrianTeam on 50 evaluation
games whose seeds (:data:`EVAL_SEEDS`) are fixed here and never used in training.
Fixed policies (every field player always runs one action; the uniform table) are
evaluated on the same games: the ceiling and the floor.

Every unit (variant, seed) is written to ``OUT/units/VARIANT-SEED.json`` as it ends, so an
interrupted study started again resumes; ``--doc`` rewrites the generated section of
``docs/learning.md`` from the stored units.  Intervals are 95 % percentile-bootstrap
intervals over training seeds (seeded, 10,000 resamples).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path

import numpy as np

from antsoccer import limits
from antsoccer.config import MatchConfig, RulesConfig
from antsoccer.errors import ConfigError
from antsoccer.experiments.curriculum import game_seed
from antsoccer.learning.score import score_rate
from antsoccer.training import play_game

STAGES = (("empty", 300), ("null", 300), ("brian", 300), ("market", 300))
#: evaluation game seeds: fixed before any result was seen, disjoint from training seeds
EVAL_SEEDS = tuple(900_000_000 + i for i in range(50))
WINDOW = 30  #: games at each end of a stage compared (first vs last)
MATCH = MatchConfig(rules=RulesConfig(length_s=120.0))  #: the paper's two-minute games


@dataclass(frozen=True)
class Variant:
    name: str
    changes: dict
    why: str


#: the learning values of the first implementation (issue 5), the study's starting point;
#: every variant is this plus its changes, so no later change of the defaults moves it
STUDY_BASE = {"immediate_reward_mode": "own_touch", "delayed_reward_mode": "per_robot",
              "redecide_on_state_change": True, "redecide_after_kick": True, "alpha": 0.05,
              "exploration_k": 0.7, "exploration_tau_s": 10.0, "delayed_reward": 10.0,
              "step_size": "constant", "initial_q": 0.0, "action_gap": 0.0,
              "grid_rows": 3, "grid_cols": 3, "shared_choice": False}
PAPER = {k: STUDY_BASE[k] for k in ("immediate_reward_mode", "delayed_reward_mode",
                                    "redecide_on_state_change", "alpha", "exploration_k",
                                    "exploration_tau_s", "delayed_reward")}
_P = {**PAPER, "redecide_on_state_change": False}
_PR = {**_P, "immediate_reward_mode": "progress"}
_A = {**_PR, "alpha": 0.01}
_K = {**_A, "exploration_k": 0.6}
_C = {**_K, "step_size": "counted"}
DEFAULT = {**_C, "exploration_tau_s": 3.0}
_O = {**_K, "delayed_reward_mode": "once"}  # the branch with the goal reward once per entry
_OC = {**DEFAULT, "delayed_reward_mode": "once"}
_T = {**DEFAULT, "delayed_reward_mode": "target"}

#: (group, variant): "path" -- the cumulative steps from the first implementation to the
#: defaults; "back" -- the defaults with one departure set back to the paper's (spec's)
#: value; "tried" -- changes measured and not adopted
VARIANTS = (
    Variant("v0_first", dict(PAPER), "the first implementation (issue 5's defaults: own-touch "
            "reward, decide on every state change, alpha 0.05)"),
    Variant("v1_interval", _P, "+ decide on a fixed 1 s interval (and after a kick or a goal), "
            "not on every state change"),
    Variant("v2_progress", _PR, "+ immediate reward: the ball's progress towards their goal "
            "(+I/0/-I), no touch terms"),
    Variant("v3_alpha", _A, "+ alpha 0.01 (four robots update one shared table)"),
    Variant("v4_k", _K, "+ K = 0.6"),
    Variant("N_counted", _C, "+ count-based step size max(alpha, 1/n)"),
    Variant("defaults", DEFAULT, "+ exploration decays 3x faster (tau 3 s): **the defaults**"),
    # the defaults with one departure undone
    Variant("L_paper", {**PAPER, "immediate_reward_mode": "team_touch", "alpha": 0.1},
            "the paper as written, spec's values (`--param preset=paper`)"),
    Variant("N_change", {**DEFAULT, "redecide_on_state_change": True},
            "defaults, but decide again on every state change"),
    Variant("N_touch", {**DEFAULT, "immediate_reward_mode": "team_touch"},
            "defaults, but the spec's immediate reward (touches count)"),
    Variant("N_alpha", {**DEFAULT, "alpha": 0.1}, "defaults, but alpha 0.1 (spec)"),
    Variant("N_step", {**DEFAULT, "step_size": "constant"},
            "defaults, but a constant step size"),
    # tried, not adopted
    Variant("c_tau3", _OC, "defaults, but a goal's reward reaches each shared entry once"),
    Variant("C_t", _T, "defaults, but once and bounded: a step alpha/k towards +-D"),
    Variant("P_t", {**DEFAULT, "delayed_reward_mode": "per_robot_target"},
            "defaults, but bounded (per robot's history)"),
    Variant("t_terminal", {**_O, "delayed_reward_mode": "terminal"},
            "v4 + the goal as the TD reward of each robot's last action (traces carry it)"),
    Variant("v5_once", _O, "v4 + a goal's reward once per shared entry"),
    Variant("x_counted", {**_O, "step_size": "counted"}, "v4 + once + counted step"),
    Variant("x_tau3", {**_O, "exploration_tau_s": 3.0}, "v4 + once + tau 3 s"),
    Variant("x_d0", {**_O, "delayed_reward": 0.0}, "v4 + once, no goal reward (D = 0)"),
    Variant("x_alpha005", {**_O, "alpha": 0.005}, "v4 + once, alpha 0.005"),
    Variant("t_target", {**_O, "delayed_reward_mode": "target"}, "v4 + once and bounded"),
    Variant("t_target_counted", {**_C, "delayed_reward_mode": "target"},
            "v4 + counted + once and bounded"),
    Variant("C_D3", {**_OC, "delayed_reward": 3.0}, "defaults + once, D = 3"),
    Variant("C_D1", {**_OC, "delayed_reward": 1.0}, "defaults + once, D = 1"),
    Variant("C_HS3", {**_OC, "history_size": 3}, "defaults + once, HS = 3"),
    Variant("C_lin", {**_OC, "immediate_reward_mode": "progress_linear"},
            "defaults + once, I per metre of progress (potential-based shaping)"),
    Variant("C_g7", {**_OC, "gamma": 0.7}, "defaults + once, gamma 0.7"),
    Variant("Ct_D20", {**_T, "delayed_reward": 20.0}, "defaults + once and bounded, D = 20"),
    Variant("Ct_nokick", {**_T, "redecide_after_kick": False},
            "defaults + once and bounded, a kicking action runs on after the kick"),
    Variant("G5", {**_T, "action_gap": 0.5}, "defaults + once and bounded, advantage "
            "learning kappa 0.5"),
    Variant("G9", {**_T, "action_gap": 0.9}, "defaults + once and bounded, advantage "
            "learning kappa 0.9"),
    # what the paper's whole hyper-parameter study (docs/reproduce.md) pointed at: coarse grids and
    # small K scored the most goals over its three stages
    Variant("S_gd2x2", {**DEFAULT, "grid_rows": 2, "grid_cols": 2}, "defaults, GD = 2x2"),
    Variant("S_k04", {**DEFAULT, "exploration_k": 0.4}, "defaults, K = 0.4"),
    Variant("S_gd2x2_k04", {**DEFAULT, "grid_rows": 2, "grid_cols": 2, "exploration_k": 0.4},
            "defaults, GD = 2x2 and K = 0.4"),
)
GROUPS = {"path": VARIANTS[:7], "back": VARIANTS[6:12], "tried": VARIANTS[12:]}


def parse_variant(text: str) -> Variant:
    """``NAME:BASE:key=value,key=value`` -> a Variant (BASE: another variant's name)."""
    from antsoccer.learning.config import _normalise_keys

    name, base, changes = (text.split(":", 2) + ["", ""])[:3]
    known = {v.name: v for v in VARIANTS}
    if base not in known:
        raise ConfigError(f"unknown base variant {base!r}; known: {', '.join(known)}")
    d = dict(known[base].changes)
    for item in filter(None, changes.split(",")):
        k, _, v = item.partition("=")
        d.update(_normalise_keys({k.strip(): v.strip()}, from_text=True))
    return Variant(name, d, f"{base} + {changes}")


def _config(changes: dict):
    from antsoccer.learning.config import LearnerConfig

    return LearnerConfig().with_(**{**STUDY_BASE, **changes})


def _play(team, opponent: str, seed: int, match: MatchConfig = MATCH):
    r = play_game(team, opponent, seed=seed, config=match)
    return int(r.west_goals), int(r.east_goals)


def run_unit(variant: Variant, seed: int) -> dict:
    """Train one seed through the curriculum, then the frozen evaluation. Plain data."""
    from antsoccer.teams.braitenberg import LearningTeam

    cfg = _config(variant.changes)
    team = LearningTeam(cfg)
    t0 = time.perf_counter()
    games = []
    index = 0
    after = {}
    mix = {}
    for opponent, n in STAGES:
        counts = np.zeros(5, np.int64)
        for _ in range(n):
            games.append(_play(team, opponent, game_seed("ablation", seed, index)))
            counts += team.stats()["action_counts"]
            index += 1
        after[opponent] = team.table.copy()
        mix[opponent] = counts.tolist()
    frozen = LearningTeam(cfg.with_(exploration_k=0.0), after["brian"], freeze=True)
    evaluation = [_play(frozen, "brian", s) for s in EVAL_SEEDS]
    return {"variant": variant.name, "seed": seed, "changes": variant.changes,
            "games": games, "eval_brian": evaluation, "wall_s": time.perf_counter() - t0,
            "action_counts": mix, "tables": {k: v.tolist() for k, v in after.items()}}


def fixed_policy(action: int | None) -> list:
    """Greedy games vs BrianTeam on the evaluation seeds: every field player always runs
    ``action`` (0..4), or the uniform table (None: ties broken at random)."""
    from antsoccer.teams.braitenberg import LearningTeam

    cfg = _config({**DEFAULT, "exploration_k": 0.0,
                   "forced_action": -1 if action is None else action})
    team = LearningTeam(cfg, freeze=True)
    return [_play(team, "brian", s) for s in EVAL_SEEDS]


def closest_policy(actions: tuple) -> tuple[str, list]:
    """Greedy games vs BrianTeam on the evaluation seeds with the table that runs
    actions[closest] in every state (closest: me, teammate, opponent), e.g. (0, 2, 0):
    attack when I or an opponent is closest to the ball, defend when a teammate is."""
    from antsoccer.learning.state import decode
    from antsoccer.teams.braitenberg import LearningTeam

    cfg = _config({**DEFAULT, "exploration_k": 0.0})
    q = np.zeros((cfg.n_states, 5))
    for s in range(cfg.n_states):
        q[s, actions[decode(s)[1]]] = 1.0
    team = LearningTeam(cfg, q, freeze=True)
    return "".join("ASDCF"[a] for a in actions), [_play(team, "brian", s)
                                                  for s in EVAL_SEEDS]


#: which `closest` codes `repaired` sets to attack: none, me, opponent, me and opponent
REPAIRS = ((), (0,), (2,), (0, 2))


def repaired(args) -> float:
    """Frozen greedy score-rate vs BrianTeam (50 evaluation games) of a stored unit's table
    after the BrianTeam stage, with "attack" made the greedy action in every state whose
    `closest` is in ``fix``: how much the table's mistakes there cost."""
    from antsoccer.learning.state import decode
    from antsoccer.teams.braitenberg import LearningTeam

    path, fix = args
    u = json.loads(Path(path).read_text())
    q = np.array(u["tables"]["brian"])
    for s in range(len(q)):
        if decode(s)[1] in fix:
            q[s, 0] = q[s].max() + 1.0
    team = LearningTeam(_config({**u["changes"], "exploration_k": 0.0}), q, freeze=True)
    g = np.asarray([_play(team, "brian", s) for s in EVAL_SEEDS], dtype=np.float64)
    return float(score_rate(g[:, 0], g[:, 1]).mean())


# -- statistics ------------------------------------------------------------------------


def bootstrap(values, n: int = 10_000, seed: int = 0) -> tuple[float, float, float]:
    """(mean, low, high): 95 % percentile-bootstrap interval of the mean."""
    v = np.asarray(values, dtype=np.float64)
    rng = np.random.default_rng(seed)
    means = v[rng.integers(0, len(v), (n, len(v)))].mean(axis=1)
    lo, hi = np.percentile(means, [2.5, 97.5])
    return float(v.mean()), float(lo), float(hi)


def stage_metrics(games, stages) -> dict:
    """{opponent: first/last-WINDOW figures} of a curriculum's games [(for, against)] played
    through ``stages`` [(opponent, n)] in order."""
    g = np.asarray(games, dtype=np.float64)
    sr = score_rate(g[:, 0], g[:, 1])
    out = {}
    start = 0
    for opponent, n in stages:
        own, opp, rate = g[start:start + n, 0], g[start:start + n, 1], sr[start:start + n]
        out[opponent] = {"first_sr": rate[:WINDOW].mean(), "last_sr": rate[-WINDOW:].mean(),
                         "last_for": own[-WINDOW:].mean(), "first_against": opp[:WINDOW].mean(),
                         "last_against": opp[-WINDOW:].mean()}
        start += n
    return out


def unit_metrics(u: dict) -> dict:
    out = stage_metrics(u["games"], STAGES)
    e = np.asarray(u["eval_brian"], dtype=np.float64)
    out["eval_sr"] = float(score_rate(e[:, 0], e[:, 1]).mean())
    return out


def summarise(units: list[dict]) -> dict:
    m = [unit_metrics(u) for u in units]

    def col(f):
        return [f(x) for x in m]

    return {
        "seeds": len(m),
        "empty_last_for": bootstrap(col(lambda x: x["empty"]["last_for"])),
        "brian_first": bootstrap(col(lambda x: x["brian"]["first_sr"])),
        "brian_last": bootstrap(col(lambda x: x["brian"]["last_sr"])),
        "brian_gain": bootstrap(col(lambda x: x["brian"]["last_sr"] - x["brian"]["first_sr"])),
        "brian_improved": sum(x["brian"]["last_sr"] > x["brian"]["first_sr"] for x in m),
        "eval": bootstrap(col(lambda x: x["eval_sr"])),
        "eval_min": min(col(lambda x: x["eval_sr"])),
        "eval_positive": sum(x["eval_sr"] > 0 for x in m),
        "market_first_against": bootstrap(col(lambda x: x["market"]["first_against"])),
        "market_last_against": bootstrap(col(lambda x: x["market"]["last_against"])),
        "market_ratio": bootstrap(col(lambda x: x["market"]["last_against"]
                                      / max(x["market"]["first_against"], 1e-9))),
    }


# -- driver ----------------------------------------------------------------------------


def warm_cache() -> None:
    """Compile every game loop the study plays once, here, before the workers start, so
    they load machine code from numba's cache instead of each compiling it again."""
    from antsoccer.teams.braitenberg import LearningTeam

    short = MatchConfig(rules=RulesConfig(length_s=0.5))
    team = LearningTeam()
    for opponent, _ in STAGES:
        play_game(team, opponent, seed=0, config=short)


def _unit_path(out: Path, name: str, seed: int) -> Path:
    return out / "units" / f"{name}-{seed}.json"


def _job(args):
    variant, seed, out = args
    u = run_unit(variant, seed)
    path = _unit_path(out, variant.name, seed)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(u))
    os.replace(tmp, path)
    return variant.name, seed, u["wall_s"]


def load_units(out: Path, name: str, seeds: int) -> list[dict]:
    units = []
    for s in range(seeds):
        p = _unit_path(out, name, s)
        if p.exists():
            units.append(json.loads(p.read_text()))
    return units


def fmt(t, signed: bool = True) -> str:
    """mean [low, high]; signed for score-rates, plain for counts and ratios."""
    m, lo, hi = t
    f = "{:+.2f}" if signed else "{:.2f}"
    return f"{f.format(m)} [{f.format(lo)}, {f.format(hi)}]"


def table_markdown(out: Path, variants, seeds: int) -> str:
    """One row per variant with stored units: the issue's goals, with intervals."""
    lines = ["| variant | change | empty field: goals for, last 30 | BrianTeam online: first "
             "30 → last 30 (seeds better) | frozen vs BrianTeam, 50 new games (worst seed) | "
             "MarketTeam: goals against, first 30 → last 30 (ratio) |",
             "|---|---|---|---|---|---|"]
    for v in variants:
        units = load_units(out, v.name, seeds)
        if not units:
            continue
        s = summarise(units)
        n = "" if s["seeds"] == seeds else f" ({s['seeds']} seeds)"
        lines.append(
            f"| `{v.name}`{n} | {v.why} | {fmt(s['empty_last_for'], False)} | "
            f"{s['brian_first'][0]:+.2f} → {fmt(s['brian_last'])} "
            f"({s['brian_improved']}/{s['seeds']}) | {fmt(s['eval'])} ({s['eval_min']:+.2f}) | "
            f"{s['market_first_against'][0]:.2f} → {s['market_last_against'][0]:.2f} "
            f"({fmt(s['market_ratio'], False)}) |")
    return "\n".join(lines)


def _policy_rows(results: dict) -> list[tuple[str, float, float, float]]:
    rows = []
    for name, games in results.items():
        g = np.asarray(games, dtype=np.float64)
        rows.append((name, float(score_rate(g[:, 0], g[:, 1]).mean()), float(g[:, 0].mean()),
                     float(g[:, 1].mean())))
    return sorted(rows, key=lambda r: -r[1])


def fixed_markdown(out: Path) -> str:
    """The ceiling and the floor: fixed policies on the evaluation games."""
    lines = []
    fp, pp = out / "fixed.json", out / "closest_policies.json"
    if fp.exists():
        lines += ["| every field player always ... | score-rate | goals for | goals against |",
                  "|---|---|---|---|"]
        for name, sr, gf, ga in _policy_rows(json.loads(fp.read_text())):
            label = "the uniform table (ties at random)" if name == "None" else name
            lines.append(f"| {label} | {sr:+.2f} | {gf:.2f} | {ga:.2f} |")
    if pp.exists():
        rows = _policy_rows(json.loads(pp.read_text()))
        lines += ["", "| action when (I, a teammate, an opponent) is closest | score-rate | "
                  "goals for | goals against |", "|---|---|---|---|"]
        for name, sr, gf, ga in rows[:6] + [("...", np.nan, np.nan, np.nan)] + rows[-3:]:
            if name == "...":
                lines.append("| ... | | | |")
                continue
            words = ", ".join({"A": "attack", "S": "support", "D": "defend"}[c] for c in name)
            lines.append(f"| {words} | {sr:+.2f} | {gf:.2f} | {ga:.2f} |")
    return "\n".join(lines)


def repaired_markdown(out: Path) -> str:
    rp = out / "repaired.json"
    if not rp.exists():
        return "(not computed: run with --fixed)"
    names = {"": "the learned table as it is", "0": "attack wherever I am closest",
             "2": "attack wherever an opponent is closest",
             "0,2": "attack wherever I or an opponent is closest"}
    lines = ["| the defaults' tables after the BrianTeam stage, with ... | frozen score-rate "
             "vs BrianTeam | worst seed |", "|---|---|---|"]
    for key, values in json.loads(rp.read_text()).items():
        lines.append(f"| {names[key]} | {fmt(bootstrap(values))} | {min(values):+.2f} |")
    return "\n".join(lines)


def goals_markdown(out: Path, seeds: int) -> str:
    """The issue's four goals for the defaults, each with its interval and a verdict that
    says yes only where the interval resolves it."""
    units = load_units(out, "defaults", seeds)
    if not units:
        return "(no units of the defaults stored)"
    s = summarise(units)
    m = [unit_metrics(u) for u in units]

    def verdict(ok_lo: bool, ok_hi: bool) -> str:
        return "**yes**" if ok_lo else ("no" if not ok_hi else "not resolved")

    e, b, f, r = s["empty_last_for"], s["brian_last"], s["eval"], s["market_ratio"]
    every = all(x["brian"]["last_sr"] > x["brian"]["first_sr"] for x in m)
    pos = all(x["eval_sr"] > 0 for x in m)
    return "\n".join([
        "| goal | measured (95 % bootstrap interval over seeds) | met |", "|---|---|---|",
        f"| empty field: >= 10 goals per game over the last 30 | {fmt(e, False)} | "
        f"{verdict(e[1] >= 10, e[2] >= 10)} |",
        f"| BrianTeam stage: last 30 better than first 30 on every seed | "
        f"{s['brian_improved']}/{s['seeds']} seeds | {'**yes**' if every else 'no'} |",
        f"| BrianTeam stage: mean online score-rate of the last 30 > +1.0 | {fmt(b)} | "
        f"{verdict(b[1] > 1.0, b[2] > 1.0)} |",
        f"| frozen greedy vs BrianTeam, 50 new games: mean >= +2.5 | {fmt(f)} | "
        f"{verdict(f[1] >= 2.5, f[2] >= 2.5)} |",
        f"| ... and positive on every training seed | worst seed {s['eval_min']:+.2f} | "
        f"{'**yes**' if pos else 'no'} |",
        f"| MarketTeam stage: goals against, last 30 <= half of first 30 | ratio "
        f"{fmt(r, False)} | "
        f"{verdict(r[2] <= 0.5, r[1] <= 0.5)} |"])


def write_doc(path: Path, out: Path, seeds: int) -> None:
    """Rewrite the generated blocks of docs/learning.md (between ``<!-- study:NAME -->``
    and ``<!-- /study:NAME -->``) from the stored units; the prose around them stays."""
    blocks = {"goals": goals_markdown(out, seeds), "fixed": fixed_markdown(out),
              "repaired": repaired_markdown(out),
              **{g: table_markdown(out, vs, seeds) for g, vs in GROUPS.items()}}
    text = path.read_text()
    for name, body in blocks.items():
        begin, end = f"<!-- study:{name} -->", f"<!-- /study:{name} -->"
        if begin not in text:
            continue
        head, rest = text.split(begin, 1)
        _, tail = rest.split(end, 1)
        text = f"{head}{begin}\n{body}\n{end}{tail}"
    path.write_text(text)


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line and exit code 2, as the antsoccer command does
        self.exit(2, f"{self.prog}: error: {message}\n")


def main(argv=None) -> int:
    ap = _Parser(prog="python -m antsoccer.experiments.ablation",
                 description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", type=limits.bounded_int(1, limits.MAX_SEEDS, "a seed count"),
                    default=8, help="training seeds 0..N-1 (default 8)")
    ap.add_argument("--out", default="runs/ablation", help="unit files go here")
    ap.add_argument("--only", nargs="*", help="variant names to run (default: all; none: "
                    "only the --variant ones)")
    ap.add_argument("--workers", type=limits.workers, default=limits.cpu_count(),
                    help="worker processes (default: one per core)")
    ap.add_argument("--fixed", action="store_true", help="also the fixed-policy ceiling")
    ap.add_argument("--variant", action="append", default=[], metavar="NAME:BASE:K=V,...",
                    help="an extra variant: BASE's changes plus these")
    ap.add_argument("--doc", help="rewrite the generated tables of this file "
                    "(docs/learning.md) from the stored units")
    a = ap.parse_args(argv)
    out = Path(a.out)
    (out / "units").mkdir(parents=True, exist_ok=True)
    try:
        extra = [parse_variant(t) for t in a.variant]
    except ConfigError as exc:
        ap.error(str(exc))
    variants = [v for v in VARIANTS if not a.only or v.name in a.only] + extra
    jobs = [(v, s, out) for v in variants for s in range(a.seeds)
            if not _unit_path(out, v.name, s).exists()]
    print(f"ablation: {len(jobs)} units to run ({len(variants)} variants x {a.seeds} seeds)",
          file=sys.stderr, flush=True)
    warm_cache()
    with get_context("spawn").Pool(a.workers) as pool:
        for name, seed, wall in pool.imap_unordered(_job, jobs):
            print(f"  {name} seed {seed}: {wall:.0f} s", file=sys.stderr, flush=True)
    if a.fixed:
        fp = out / "fixed.json"
        if not fp.exists():
            names = ["attack", "support", "defend", "pass_closest", "pass_forward", None]
            with get_context("spawn").Pool(a.workers) as pool:
                res = pool.map(fixed_policy, [0, 1, 2, 3, 4, None])
            fp.write_text(json.dumps({str(n): r for n, r in zip(names, res)}))
        pp = out / "closest_policies.json"
        if not pp.exists():
            import itertools

            grid = list(itertools.product(range(3), repeat=3))  # attack, support, defend
            with get_context("spawn").Pool(a.workers) as pool:
                pp.write_text(json.dumps(dict(pool.map(closest_policy, grid))))
        rp = out / "repaired.json"
        paths = [str(_unit_path(out, "defaults", s)) for s in range(a.seeds)]
        if not rp.exists() and all(Path(x).exists() for x in paths):
            with get_context("spawn").Pool(a.workers) as pool:
                res = {",".join(map(str, fix)): pool.map(repaired, [(x, fix) for x in paths])
                       for fix in REPAIRS}
            rp.write_text(json.dumps(res))
    print(table_markdown(out, variants, a.seeds))
    if a.doc:
        write_doc(Path(a.doc), out, a.seeds)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
