"""The TeamBots ladder: a seeded round robin on both sides, rated with Bradley-Terry.

Every pair of teams plays ``games`` games, half with each team as West.  Game ``i`` of the
pair {a, b} (names sorted) has the seed ``game_seed("ladder/a/b", seed, i)`` on both
sides, so the two sides meet the same ball noise and the same ``Math.random`` stream, and
a pair's games do not depend on which other teams are in the ladder.  Games are stored in
the run directory's ``results.sqlite`` (table ``pair_games``) as their chunk ends; a run
started again plays only what is missing and ends with the same rows.

The rating is the Bradley-Terry model, P(i beats j) = 1 / (1 + exp(theta_j - theta_i)),
fitted by ``choix.ilsr_pairwise_dense`` (maximum likelihood by iterative Luce spectral
ranking) on the games' outcomes only (win, draw, loss; the margin is not used):

- a draw counts half a win for each team (as chess and Elo count it);
- every pair gets one *virtual draw* (half a win each way) on top of its games, a weak
  prior that keeps the rating of a team that wins (or loses) every game finite;
- ratings are reported on the Elo scale (400 / ln 10 points per unit of theta, so 200
  points ahead means an expected score of 0.76), centred on the mean of the teams played.

Intervals are 95% bootstrap percentile intervals: each ordered pair's games are resampled
with replacement (a multinomial draw of its wins, draws and losses), ``resamples`` times
with a seeded generator, and the ladder refitted each time; the rank range is the same
percentiles of each team's rank.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from antsoccer.config import MatchConfig
from antsoccer.errors import ConfigError
from antsoccer.experiments.curriculum import game_seed
from antsoccer.teams import dispatch

#: Elo points per unit of Bradley-Terry log-strength
ELO = 400.0 / math.log(10.0)
#: virtual draws added to every pair (see the module docstring)
VIRTUAL_DRAWS = 1.0
BOOTSTRAP_RESAMPLES = 1000
#: games of one ordered pair per job: big enough that a job outlasts its overhead, small
#: enough that an interrupted run loses little
CHUNK = 10

#: team ids by where the team comes from (the picture's colours)
CLASSIC_IDS = frozenset(range(dispatch.GOTOBALL, dispatch.AIK + 1))
LADDER_IDS = frozenset(range(dispatch.BRISPEC, dispatch.SIBHETEROG + 1))


def default_teams() -> list[str]:
    """Every built-in team that fields robots (all but the empty field), by name, each
    compiled team once: the twenty TeamBots teams, NullTeam, MarketTeam and the learning
    team, and any built-in team registered later.  A second name of one kernel with
    another memory (``braitenberg-fresh``: the learner with a fresh table) and users'
    Python teams join only by name (--teams)."""
    from antsoccer.teams import registry

    first = {}
    for s in registry._REGISTRY.values():  # registration order: the first name of a kernel
        if s.python_class is None and s.robots != 0:
            first.setdefault(s.team_id, s.name)
    return sorted(first.values())


def head_to_head(games: list[dict], teams: list[str]) -> dict[str, dict[str, dict]]:
    """h[a][b]: team a against team b over their games on both sides: games, mean goal
    difference per game (a's goals minus b's), and a's wins, draws, losses."""
    h: dict[str, dict[str, dict]] = {a: {} for a in teams}
    for g in games:
        if g["west"] == g["east"]:
            continue
        for a, b, own, opp in ((g["west"], g["east"], g["west_goals"], g["east_goals"]),
                               (g["east"], g["west"], g["east_goals"], g["west_goals"])):
            c = h.setdefault(a, {}).setdefault(b, {"games": 0, "goal_diff": 0, "wins": 0,
                                                   "draws": 0, "losses": 0})
            c["games"] += 1
            c["goal_diff"] += own - opp
            c["wins" if own > opp else "draws" if own == opp else "losses"] += 1
    for row in h.values():
        for c in row.values():
            c["mean_goal_diff"] = c.pop("goal_diff") / c["games"]
    return h


def origin(name: str) -> str:
    """"classic", "ladder", "paper" (NullTeam, MarketTeam, the learner) or "user"."""
    from antsoccer.teams.registry import get_team

    spec = get_team(name)
    if spec.python_class is not None:
        return "user"
    if spec.team_id in CLASSIC_IDS:
        return "classic"
    return "ladder" if spec.team_id in LADDER_IDS else "paper"


@dataclass(frozen=True)
class LadderConfig:
    """What a ladder plays: teams (registry names, sorted), games per pair (even: half on
    each side), the first seed and the world of every game."""

    teams: tuple
    games: int = 20
    seed: int = 0
    match: MatchConfig = field(default_factory=MatchConfig)

    def __post_init__(self):
        if len(self.teams) < 2:
            raise ConfigError("a ladder needs at least two different teams")
        if self.games < 2 or self.games % 2:
            raise ConfigError(f"--games is per pair, half on each side: give an even number "
                              f"of at least 2, got {self.games}")

    @property
    def per_side(self) -> int:
        return self.games // 2

    @property
    def total_games(self) -> int:
        n = len(self.teams)
        return n * (n - 1) * self.per_side

    def pair_seed(self, a: str, b: str, index: int) -> int:
        """The seed of game `index` of the pair {a, b}, the same on both sides."""
        lo, hi = sorted((a, b))
        return game_seed(f"ladder/{lo}/{hi}", self.seed, index)

    def jobs(self, done: set = frozenset(), team_modules: tuple = ()) -> list[tuple]:
        """(west, east, [(game, seed), ...], match dict, team modules) for every chunk of
        games not in `done` ((west, east, game) triples), pairs interleaved so that the
        workers compile (or load) different pairs side by side."""
        from antsoccer.match import sized_config

        per_pair = []
        for a in self.teams:
            for b in self.teams:
                if a == b:
                    continue
                todo = [(i, self.pair_seed(a, b, i)) for i in range(self.per_side)
                        if (a, b, i) not in done]
                cfg = sized_config(self.match, a, b).to_dict()
                per_pair.append([(a, b, todo[k:k + CHUNK], cfg, tuple(team_modules))
                                 for k in range(0, len(todo), CHUNK)])
        out = []
        for k in range(max((len(p) for p in per_pair), default=0)):
            out += [p[k] for p in per_pair if k < len(p)]
        return out

    def to_dict(self) -> dict:
        return {"kind": "ladder", "teams": list(self.teams), "games_per_pair": self.games,
                "seed": self.seed, "match": self.match.to_dict()}


def play_pair_games(west: str, east: str, games: list, match: dict,
                    team_modules: tuple = ()) -> list[dict]:
    """Play games [(index, seed), ...] of `west` v `east`; their rows (PAIR_GAME_COLUMNS).
    Runs in worker processes and on Ray workers: arguments and results are plain data."""
    from antsoccer.parallel import play_one

    if team_modules:  # a spawned or remote worker knows only the built-in teams
        from antsoccer.teams.user import load_team_modules

        load_team_modules(team_modules)
    rows = []
    for index, seed in games:
        t0 = time.perf_counter()
        g = play_one((west, east, seed, match))
        rows.append({"west": west, "east": east, "game": index, "game_seed": seed,
                     "west_goals": g["west_goals"], "east_goals": g["east_goals"],
                     "west_goal_ticks": [t for t, s in g["goals"] if s == "west"],
                     "east_goal_ticks": [t for t, s in g["goals"] if s == "east"],
                     "wall_s": time.perf_counter() - t0})
    return rows


def warm_up(cfg: LadderConfig, team_modules: tuple = ()) -> None:
    """Compile (or load) the first pair's game loop here, with the code every pair shares
    (physics, sensing): on an empty numba cache the workers would otherwise all compile
    that same code at once."""
    from dataclasses import replace

    from antsoccer.match import sized_config

    a, b = cfg.teams[:2]
    short = cfg.match.with_(rules=replace(cfg.match.rules, length_s=0.1))
    play_pair_games(a, b, [(0, 0)], sized_config(short, a, b).to_dict(), team_modules)


def run(cfg: LadderConfig, store, executor, team_modules: tuple = (),
        on_progress=None) -> int:
    """Play (or resume) the ladder's missing games on `executor`, storing each chunk as
    it ends; returns how many games were played now."""
    from antsoccer.experiments.runner import InlineExecutor, run_jobs

    jobs = cfg.jobs(store.stored_pair_games(), team_modules)
    if not jobs:
        executor.shutdown()
        return 0
    if not isinstance(executor, InlineExecutor):
        warm_up(cfg, team_modules)
    played = 0

    def on_result(job, rows):
        nonlocal played
        store.add_pair_games(rows)
        played += len(rows)
        if on_progress:
            on_progress(rows)

    run_jobs(executor, play_pair_games, jobs, on_result)
    return played


# -- the rating -------------------------------------------------------------------------
def outcome_counts(games: list[dict], teams: list[str]) -> np.ndarray:
    """int64[n, n, 3]: [w, e] the (wins, draws, losses) of teams[w] as West against
    teams[e] as East (games of teams not listed are left out)."""
    idx = {t: k for k, t in enumerate(teams)}
    c = np.zeros((len(teams), len(teams), 3), np.int64)
    for g in games:
        w, e = idx.get(g["west"]), idx.get(g["east"])
        if w is None or e is None or w == e:
            continue
        d = g["west_goals"] - g["east_goals"]
        c[w, e, 0 if d > 0 else 1 if d == 0 else 2] += 1
    return c


def points_matrix(counts: np.ndarray) -> np.ndarray:
    """float64[n, n]: P[i, j] = i's wins plus half its draws against j, both sides
    (counts: [..., west, east, (W, D, L)] as :func:`outcome_counts`)."""
    as_west = counts[..., 0] + 0.5 * counts[..., 1]  # west's points
    as_east = counts[..., 2] + 0.5 * counts[..., 1]  # east's points
    return as_west + np.swapaxes(as_east, -1, -2)


def fit(points: np.ndarray, start: np.ndarray | None = None) -> np.ndarray:
    """Bradley-Terry log-strengths (mean 0) of the points matrix plus a virtual draw per
    pair, by choix's ILSR (from `start`, e.g. the full data's fit for a resample)."""
    import choix

    n = points.shape[0]
    comp = points + (VIRTUAL_DRAWS / 2.0) * (1.0 - np.eye(n))
    theta = choix.ilsr_pairwise_dense(comp, alpha=0.0, initial_params=start, max_iter=10_000,
                                      tol=1e-9)
    return theta - theta.mean()


@dataclass
class Rating:
    team: str
    rating: float  #: Elo scale, mean 0 over the ladder's teams
    low: float  #: 95% bootstrap interval
    high: float
    rank: int  #: 1 = best
    rank_low: int  #: 95% bootstrap range of the rank
    rank_high: int
    games: int
    wins: int
    draws: int
    losses: int
    goals_for: int
    goals_against: int

    @property
    def score(self) -> float:
        """Points per game: a win 1, a draw 1/2."""
        return (self.wins + 0.5 * self.draws) / self.games if self.games else float("nan")

    def to_dict(self) -> dict:
        d = dict(self.__dict__)
        d["score"] = self.score
        return d


def rate(games: list[dict], teams: list[str], resamples: int = BOOTSTRAP_RESAMPLES,
         seed: int = 0) -> list[Rating]:
    """Every team's rating with its interval, best first (see the module docstring)."""
    teams = list(teams)
    n = len(teams)
    counts = outcome_counts(games, teams)
    theta = fit(points_matrix(counts))
    rng = np.random.default_rng([seed, 0x1ADDE2])
    boot = np.empty((resamples, n))
    totals = counts.sum(axis=-1)
    probs = np.where(totals[..., None] > 0, counts / np.maximum(totals, 1)[..., None], 0.0)
    for r in range(resamples):
        sample = rng.multinomial(totals, probs)
        boot[r] = fit(points_matrix(sample), theta)
    ranks = (-boot).argsort(axis=1).argsort(axis=1) + 1
    lo, hi = np.percentile(boot, [2.5, 97.5], axis=0) if resamples else (theta, theta)
    rlo, rhi = (np.percentile(ranks, [2.5, 97.5], axis=0) if resamples
                else (np.zeros(n), np.zeros(n)))
    order = sorted(range(n), key=lambda k: (-theta[k], teams[k]))
    out = []
    for rank, k in enumerate(order, 1):
        t = teams[k]
        w = int(counts[k, :, 0].sum() + counts[:, k, 2].sum())
        d = int(counts[k, :, 1].sum() + counts[:, k, 1].sum())
        lo_ = int(counts[k, :, 2].sum() + counts[:, k, 0].sum())
        gf = sum(g["west_goals"] for g in games if g["west"] == t and g["east"] in teams) + \
            sum(g["east_goals"] for g in games if g["east"] == t and g["west"] in teams)
        ga = sum(g["east_goals"] for g in games if g["west"] == t and g["east"] in teams) + \
            sum(g["west_goals"] for g in games if g["east"] == t and g["west"] in teams)
        out.append(Rating(t, float(ELO * theta[k]), float(ELO * lo[k]), float(ELO * hi[k]),
                          rank, int(math.floor(rlo[k])), int(math.ceil(rhi[k])), w + d + lo_,
                          w, d, lo_, gf, ga))
    return out


def score_matrix(games: list[dict], order: list[str]) -> np.ndarray:
    """float64[n, n]: the row team's points per game against the column team (both sides;
    NaN on the diagonal and where they did not play)."""
    counts = outcome_counts(games, order)
    pts = points_matrix(counts)
    played = counts.sum(axis=-1)
    played = played + played.T
    with np.errstate(invalid="ignore", divide="ignore"):
        s = np.where(played > 0, pts / played, np.nan)
    np.fill_diagonal(s, np.nan)
    return s


# -- output -----------------------------------------------------------------------------
def table_lines(ratings: list[Rating]) -> list[str]:
    """The ranked table as text."""
    width = max(4, *(len(r.team) for r in ratings))
    lines = [f"{'#':>3} {'team':<{width}} {'rating':>7} {'95% interval':>15} {'rank':>7} "
             f"{'games':>6} {'W':>5} {'D':>5} {'L':>5} {'GF':>6} {'GA':>6} {'score':>6}"]
    for r in ratings:
        rank = f"{r.rank_low}-{r.rank_high}" if r.rank_low != r.rank_high else f"{r.rank_low}"
        lines.append(f"{r.rank:>3} {r.team:<{width}} {r.rating:>+7.0f} "
                     f"{f'[{r.low:+.0f}, {r.high:+.0f}]':>15} {rank:>7} {r.games:>6} "
                     f"{r.wins:>5} {r.draws:>5} {r.losses:>5} {r.goals_for:>6} "
                     f"{r.goals_against:>6} {r.score:>6.2f}")
    return lines


def matrix_lines(games: list[dict], order: list[str]) -> list[str]:
    """The head-to-head matrix as text: the row team's points per game (in %) against
    each column team, both sides; columns numbered by rank."""
    s = score_matrix(games, order)
    width = max(len(t) for t in order) + 4
    lines = ["head to head: the row team's score against the column team in % (a win 100, "
             "a draw 50), both sides; columns by rank",
             " " * width + "".join(f"{k:>4}" for k in range(1, len(order) + 1))]
    for i, t in enumerate(order):
        cells = "".join("   -" if not np.isfinite(v) else f"{round(100 * v):>4}"
                        for v in s[i])
        lines.append(f"{i + 1:>2} {t:<{width - 3}}" + cells)
    return lines


COLOURS = {"classic": "#1f77b4", "ladder": "#d62728", "paper": "#2ca02c", "user": "#9467bd"}


def draw(ratings: list[Rating], games: list[dict], path: Path, title: str) -> None:
    """ladder.png: each team's rating with its 95% interval (left, best on top) and the
    head-to-head scores (right)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    n = len(ratings)
    order = [r.team for r in ratings]
    fig, (ax, hx) = plt.subplots(1, 2, figsize=(15, 0.34 * n + 2.4),
                                 gridspec_kw={"width_ratios": [1, 1.15]})
    y = np.arange(n)[::-1]
    for yi, r in zip(y, ratings):
        c = COLOURS[origin(r.team)]
        ax.plot([r.low, r.high], [yi, yi], color=c, lw=2.2, solid_capstyle="butt")
        ax.plot(r.rating, yi, "o", color=c, ms=6)
    ax.set_yticks(y)
    ax.set_yticklabels([f"{r.rank}. {r.team}" for r in ratings], fontsize=9)
    ax.axvline(0, color="0.6", lw=0.8, ls=":")
    ax.set_xlabel("rating (Elo scale, mean 0): Bradley-Terry on wins, draws (half) and "
                  "losses, 95% bootstrap interval", fontsize=8)
    ax.grid(axis="x", color="0.9")
    ax.set_ylim(-0.7, n - 0.3)
    shown = sorted({origin(t) for t in order}, key=list(COLOURS).index)
    names = {"classic": "classic TeamBots team", "ladder": "TeamBots ladder team",
             "paper": "the paper's (NullTeam, MarketTeam, learner)", "user": "user team"}
    ax.legend([Line2D([], [], color=COLOURS[k], marker="o", lw=2) for k in shown],
              [names[k] for k in shown], loc="lower right", fontsize=8)
    s = score_matrix(games, order)
    im = hx.imshow(np.ma.masked_invalid(s), vmin=0, vmax=1, cmap="RdBu", aspect="auto")
    if n <= 30:
        for i in range(n):
            for j in range(n):
                if np.isfinite(s[i, j]):
                    hx.text(j, i, f"{round(100 * s[i, j])}", ha="center", va="center",
                            fontsize=6 if n > 12 else 8,
                            color="white" if abs(s[i, j] - 0.5) > 0.35 else "black")
    hx.set_xticks(range(n))
    hx.set_xticklabels(range(1, n + 1), fontsize=7)
    hx.set_yticks(range(n))
    hx.set_yticklabels([f"{k + 1}. {t}" for k, t in enumerate(order)], fontsize=7)
    hx.set_xlabel("opponent (by rank)", fontsize=8)
    hx.set_title("head to head: row team's score v column team (%)", fontsize=9)
    fig.colorbar(im, ax=hx, shrink=0.7, label="score (win 1, draw 1/2)")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def summary(cfg: LadderConfig, ratings: list[Rating], games: list[dict]) -> dict:
    """The ladder as plain data (ladder.json and --json)."""

    return {"teams": list(cfg.teams), "games_per_pair": cfg.games,
            "length_s": cfg.match.rules.length_s, "seed": cfg.seed, "games": len(games),
            "rating_model": "Bradley-Terry (choix.ilsr_pairwise_dense), draws half a win, "
                            f"{VIRTUAL_DRAWS:g} virtual draw per pair; Elo scale, mean 0",
            "ratings": [r.to_dict() for r in ratings],
            "head_to_head": head_to_head(games, [r.team for r in ratings])}


# -- the published ladder (package data) -------------------------------------------------
#: the ladders shipped with the package (written by ``--publish``, read by ladder_order)
PUBLISHED = "ladder.json"


def published() -> list[dict]:
    """The ladders shipped in ``antsoccer/data/ladder.json``: one dict per game length
    (command, length_s, games_per_pair, seed, ratings best first)."""
    import json
    from importlib import resources

    path = resources.files("antsoccer.data") / PUBLISHED
    return json.loads(path.read_text())["ladders"]


def ladder_order(length_s: float = 120.0, weakest_first: bool = True) -> list[str]:
    """The teams of the published ladder of games of `length_s` (120 or 600), from the
    weakest to the strongest (a curriculum of opponents, bottom up), or the reverse."""
    for lad in published():
        if lad["length_s"] == length_s:
            best_first = [r["team"] for r in lad["ratings"]]
            return best_first[::-1] if weakest_first else best_first
    lengths = ", ".join(f"{lad['length_s']:g}" for lad in published())
    raise ConfigError(f"no published ladder of {length_s:g}-s games (there are: {lengths})")


def publish(run_dirs: list[str], out: Path) -> Path:
    """Write the ladders of finished run directories (their ladder.json) as package data."""
    import json

    ladders = []
    for d in run_dirs:
        s = json.loads((Path(d) / "ladder.json").read_text())
        keep = ("team", "rating", "low", "high", "rank", "rank_low", "rank_high", "score")
        ladders.append({"command": s["command"], "length_s": s["length_s"],
                        "games_per_pair": s["games_per_pair"], "seed": s["seed"],
                        "games": s["games"], "bootstrap_resamples": s["bootstrap_resamples"],
                        "ratings": [{k: r[k] for k in keep} for r in s["ratings"]]})
    ladders.sort(key=lambda lad: lad["length_s"])
    out.write_text(json.dumps({"ladders": ladders}, indent=1) + "\n")
    return out


def main(argv=None) -> int:
    import argparse

    p = argparse.ArgumentParser(prog="python -m antsoccer.experiments.ladder",
                                description="publish finished ladders as package data "
                                            "(the order docs/envs.md shows)")
    p.add_argument("--publish", nargs="+", metavar="RUN_DIR", required=True,
                   help="run directories of `antsoccer ladder` (one per game length)")
    p.add_argument("--out", default=str(Path(__file__).resolve().parents[1] / "data" /
                                        PUBLISHED), help="file to write")
    a = p.parse_args(argv)
    print(f"wrote {publish(a.publish, Path(a.out))}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
